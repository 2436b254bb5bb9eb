/* A model's items as the study's text names them (study_spec_items.h). */
#define _POSIX_C_SOURCE 200809L
#include <fnmatch.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "study_spec_items.h"

const char *spec_item_word(int item) {
  switch (item) {
  case RSFD_ITEM_STATION: return "station";
  case RSFD_ITEM_SPRING: return "spring";
  case RSFD_ITEM_ELEMENT: return "element";
  }
  return "item";
}

int spec_item_count(const rsfd_model *m, int item) {
  switch (item) {
  case RSFD_ITEM_STATION: return rsfd_model_station_count(m);
  case RSFD_ITEM_SPRING: return rsfd_model_spring_count(m);
  case RSFD_ITEM_ELEMENT: return rsfd_model_element_count(m);
  }
  return 0;
}

void spec_item_label(const rsfd_model *m, int item, int i, char *buf) {
  const char *nm = rsfd_model_get_name(m, (rsfd_item)item, i);
  if (nm && nm[0])
    snprintf(buf, SPEC_LABEL, "%s", nm);
  else
    snprintf(buf, SPEC_LABEL, "%s%d", spec_item_word(item), i);
}

int spec_item_find(const rsfd_model *m, int item, const char *label) {
  char buf[SPEC_LABEL];
  for (int i = 0, n = spec_item_count(m, item); i < n; ++i) {
    spec_item_label(m, item, i, buf);
    if (strcmp(buf, label) == 0) return i;
  }
  return -1;
}

int spec_element_is(const rsfd_model *m, int i, int kind) {
  rsfd_element_kind k;
  return rsfd_model_get_element_kind(m, i, &k) == RSFD_OK && (kind == 0 || (int)k == kind);
}

size_t spec_item_match(const rsfd_model *m, int item, int kind, const char *glob, int *idx,
                       size_t max) {
  char buf[SPEC_LABEL];
  size_t count = 0;
  for (int i = 0, n = spec_item_count(m, item); i < n; ++i) {
    if (item == RSFD_ITEM_ELEMENT && !spec_element_is(m, i, kind)) continue;
    spec_item_label(m, item, i, buf);
    if (glob && fnmatch(glob, buf, 0) != 0) continue;
    if (count < max) idx[count] = i;
    ++count;
  }
  return count;
}

void spec_item_list(const rsfd_model *m, int item, int kind, const char *glob, char *buf,
                    size_t n) {
  char label[SPEC_LABEL];
  size_t used = 0, count = 0;
  if (n) buf[0] = '\0';
  for (int i = 0, ni = spec_item_count(m, item); i < ni; ++i) {
    if (item == RSFD_ITEM_ELEMENT && !spec_element_is(m, i, kind)) continue;
    spec_item_label(m, item, i, label);
    if (glob && fnmatch(glob, label, 0) != 0) continue;
    if (used < n) {
      const int w = snprintf(buf + used, n - used, "%s%s", count ? ", " : "", label);
      used += w > 0 ? (size_t)w : 0;
    }
    ++count;
  }
  if (count == 0) snprintf(buf, n, "none");
}

void spec_printf(char *buf, size_t n, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, n, fmt, ap);
  va_end(ap);
}

int spec_fail(char *msg, size_t n, const char *fmt, ...) {
  if (msg && n) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, n, fmt, ap);
    va_end(ap);
  }
  return -1;
}
