/* Decimal text to double for the row readers (FLD data), the counterpart of the one formatter
 * (fuzzyface/number.h, base/number.c). Never installed. SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_BASE_NUMBER_H
#define FFACE_BASE_NUMBER_H

/* strtod(s, end): the same double, the same end and the same errno, in the C locale; faster on
 * plain decimals of up to 19 significant digits and exponents of up to 4 digits (exact integer
 * arithmetic), strtod itself for the rest (more digits, inf, nan, hexadecimal, leading white
 * space, overflow, underflow). */
double base_strtod(const char *s, char **end);

/* fface_number_format(x, 0, out, BASE_NUMBER_EXACT_ROOM) for a finite x other than 0 (the exact
 * form in place, without the checks of nan, inf, 0, the precision and the size): for the writers of
 * many numbers (FLD rows). */
#define BASE_NUMBER_EXACT_ROOM 40
int base_number_exact(double x, char *out);

#endif
