/* Numbers as a person writes them, for the command line and the study's
 * text (variables, limits) alike. */
#ifndef ROTORSFD_NUMBER_UTIL_H
#define ROTORSFD_NUMBER_UTIL_H

/* Whether s is a decimal number as written by hand: [+-] digits [. digits]
 * [(e|E) [+-] digits], with a digit before or after the point (no hex,
 * "inf" or "nan", no spaces). */
int number_is_decimal(const char *s);

/* s as a finite double into *out: 0, or -1 (out untouched) if s is not
 * number_is_decimal or overflows. */
int number_parse(const char *s, double *out);

#endif /* ROTORSFD_NUMBER_UTIL_H */
