/* A model's stations, springs and elements as the study's text names them
 * (study_spec.h): by name, an unnamed one as "station<i>", "spring<i>",
 * "element<i>"; matched by glob (fnmatch); listed for messages. */
#ifndef ROTORSFD_STUDY_SPEC_ITEMS_H
#define ROTORSFD_STUDY_SPEC_ITEMS_H

#include <stddef.h>

#include <rotorsfd/rotorsfd.h>

enum { SPEC_LABEL = RSFD_NAME_MAX + 16 };

/* "station", "spring", "element" for an rsfd_item. */
const char *spec_item_word(int item);
/* How many items of that kind m has. */
int spec_item_count(const rsfd_model *m, int item);
/* Item i's name, or "<word><i>" when it has none, into buf (SPEC_LABEL bytes). */
void spec_item_label(const rsfd_model *m, int item, int i, char *buf);
/* The index of the item labelled label, or -1. */
int spec_item_find(const rsfd_model *m, int item, const char *label);
/* Whether element i is of kind (0: any kind). */
int spec_element_is(const rsfd_model *m, int i, int kind);
/* The items of that kind (elements of element kind `kind`, 0 any) whose
 * label glob matches, in index order: up to max of them into idx; returns
 * how many match in all. */
size_t spec_item_match(const rsfd_model *m, int item, int kind, const char *glob, int *idx,
                       size_t max);
/* Their labels joined by ", " into buf of n bytes ("none" for none);
 * glob NULL lists them all. */
void spec_item_list(const rsfd_model *m, int item, int kind, const char *glob, char *buf,
                    size_t n);

/* snprintf into buf[0 .. n), cut short if it does not fit (labels). */
void spec_printf(char *buf, size_t n, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* snprintf into msg[0 .. n) and return -1, for the parsers' errors. */
int spec_fail(char *msg, size_t n, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif /* ROTORSFD_STUDY_SPEC_ITEMS_H */
