/* Numbers as text (fuzzyface/number.h) and text as numbers (base/number.h): the one formatter, with
 * an exact integer path that gives printf's text without printf for the usual magnitudes, and a
 * strtod that skips glibc's big-number path on plain decimals of up to 19 digits.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "base/number.h"
#include "fuzzyface/number.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

__extension__ typedef unsigned __int128 u128;   /* GCC and Clang on 64-bit targets */

static const uint64_t pow10_u64[20] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL,
    10000000ULL, 100000000ULL, 1000000000ULL, 10000000000ULL, 100000000000ULL, 1000000000000ULL,
    10000000000000ULL, 100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
    100000000000000000ULL, 1000000000000000000ULL, 10000000000000000000ULL};

/* ---- the exact form without printf ----
 * For 1e-4 <= a < 2^53, a = m 2^e with m of 53 bits and e <= 0; with S = 2 - e, a = 4m / 2^S exactly.
 * For E = floor(log10 a) and Q = 16 - E (1 <= Q <= 20), X = a 10^Q = 4m 10^Q / 2^S: its whole part
 * N has 17 digits and the bits shifted out, r, are its exact fraction (r / 2^S). The P-digit
 * rounding D of a (half to even on the exact value, as glibc's printf rounds) follows from N and r;
 * %.Pg's text is D with its exponent. strtod reads that text back to a exactly when D 10^(17-P) is
 * within half an ulp of X, i.e. |D 10^(17-P) 2^S - 4m 10^Q| <= 2 10^Q (10^Q below a power of two,
 * whose lower neighbour is nearer), the bound itself included when m is even (strtod rounds ties
 * to even). Every product stays below 2^126. That interval, LO < k 2^S < HI for the 17-digit
 * integer k = D 10^(17-P), is lo < k <= hi with lo = floor(LO / 2^S) and hi = floor((HI - 1) / 2^S):
 * two 64-bit comparisons a candidate. */
typedef struct exact_digits {
    uint64_t n17;   /* N: floor(a 10^Q), 17 digits */
    u128 rest;      /* r: 4m 10^Q mod 2^S */
    uint64_t lo;    /* the 17-digit integers that read back to a: lo < k <= hi */
    uint64_t hi;
    int shift;      /* S */
    int exp10;      /* E */
} exact_digits;

/* floor(k log10 2) for |k| < 1000 (78913 / 2^18 is log10 2 to 7 digits). */
static int floor_log10_pow2(int k)
{
    return k >= 0 ? (int)(((unsigned)k * 78913u) >> 18) : -(int)((((unsigned)-k * 78913u) >> 18) + 1);
}

/* Fill d for a (finite, 1e-4 <= a < 2^53); 0 when the magnitude is outside that range. */
static int exact_digits_of(double a, exact_digits *d)
{
    if (!(a >= 1e-4 && a < 9007199254740992.0))
        return 0;
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);   /* a normal double here */
    uint64_t m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
    int e = (int)(bits >> 52) - 1075;
    int S = 2 - e;
    /* 2^(e+52) <= a < 2^(e+53): the estimate is E or E - 1 */
    int E = floor_log10_pow2(e + 52);
    if (E < -4)
        E = -4;   /* a >= 1e-4 */
    u128 p10, scaled;
    if (E > -4) {   /* 10^Q below 2^64: one 64 x 64 multiplication */
        p10 = pow10_u64[16 - E];
        scaled = (u128)(4 * m) * pow10_u64[16 - E];
    } else {
        p10 = (u128)pow10_u64[19] * 10;
        scaled = (u128)(4 * m) * p10;
    }
    uint64_t q = (uint64_t)(scaled >> S);
    if (q >= pow10_u64[17]) {
        E++;
        p10 = pow10_u64[16 - E];
        scaled = (u128)(4 * m) * pow10_u64[16 - E];
        q = (uint64_t)(scaled >> S);
    }
    d->n17 = q;
    d->rest = scaled & ((((u128)1) << S) - 1);
    /* the largest distances (scaled by 2^S) accepted above X and below it; when m is even the
     * bounds themselves are: strictly below bound + 1 */
    u128 above = 2 * p10 + ((m & 1) == 0), below = (m == (1ULL << 52) ? p10 : 2 * p10) + ((m & 1) == 0);
    d->lo = (uint64_t)((scaled - below) >> S);
    d->hi = (uint64_t)((scaled + above - 1) >> S);
    d->shift = S;
    d->exp10 = E;
    return 1;
}

/* Whether the 17-digit decimal k (D 10^(17-P)) reads back to a. */
static inline int reads_back(const exact_digits *d, uint64_t k)
{
    return k > d->lo && k <= d->hi;
}

/* The P-digit rounding of X (P = 17 - log10 unit: unit 100 or 10), half to even on the exact
 * value, as D 10^(17-P) (10^17 when nines rounded up). */
static inline uint64_t round_at(const exact_digits *d, uint64_t unit)
{
    uint64_t n = d->n17, dd = n / unit, r = n - dd * unit, half = unit / 2;   /* constant divisors */
    uint64_t up = (r > half) | ((r == half) & ((d->rest != 0) | (dd & 1)));
    return (dd + up) * unit;
}

/* The first of the 15-, 16- and 17-digit roundings that reads back (17 digits always do), as
 * D 10^(17-P), and its P. All three are computed and the choice made without a branch: which one
 * reads back is data, unpredictable (a fifth, three fifths and a fifth on engine outputs). */
static inline uint64_t first_reading_back(const exact_digits *d, int *P)
{
    u128 h = ((u128)1) << (d->shift - 1);
    uint64_t k17 = d->n17 + (uint64_t)(d->rest > h || (d->rest == h && (d->n17 & 1)));
    uint64_t k15 = round_at(d, 100), k16 = round_at(d, 10);
    int ok15 = reads_back(d, k15), ok16 = reads_back(d, k16);
    *P = ok15 ? 15 : ok16 ? 16 : 17;
    return ok15 ? k15 : ok16 ? k16 : k17;
}

static const char two_digits[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* The 8 digits of v < 10^8 into out. */
static inline void put8(uint32_t v, char *out)
{
    uint32_t hi = v / 10000, lo = v % 10000;
    memcpy(out, two_digits + 2 * (hi / 100), 2);
    memcpy(out + 2, two_digits + 2 * (hi % 100), 2);
    memcpy(out + 4, two_digits + 2 * (lo / 100), 2);
    memcpy(out + 6, two_digits + 2 * (lo % 100), 2);
}

/* The 17 digits of v < 10^17 (leading zeros kept) into out. */
static inline void put17(uint64_t v, char *out)
{
    uint64_t top = v / 100000000;   /* < 10^9 */
    out[0] = (char)('0' + top / 100000000);
    put8((uint32_t)(top % 100000000), out + 1);
    put8((uint32_t)(v % 100000000), out + 9);
}

/* %.Pg's text of D (P digits; given as D 10^(17-P), 17 digits, 10^17 when nines rounded up) with
 * decimal exponent x, into out: glibc's layout, trailing zeros and a bare point dropped, at least
 * two exponent digits. Returns its length. */
static int layout_g(int negative, uint64_t d17, int P, int x, char *out)
{
    if (d17 == pow10_u64[17]) {
        d17 /= 10;
        x++;
    }
    int o = 0;
    if (negative)
        out[o++] = '-';
    if (x < -4 || x >= P) {   /* d.ddde+xx */
        put17(d17, out + o + 1);
        out[o] = out[o + 1];
        out[o + 1] = '.';
        int end = o + P;   /* the last digit */
        while (end > o + 1 && out[end] == '0')
            end--;
        o = end == o + 1 ? o + 1 : end + 1;
        int ax = x < 0 ? -x : x;
        out[o++] = 'e';
        out[o++] = x < 0 ? '-' : '+';
        if (ax >= 100)
            out[o++] = (char)('0' + ax / 100);
        memcpy(out + o, two_digits + 2 * (ax % 100), 2);
        o += 2;
    } else if (x >= 0) {   /* ddd.ddd: x + 1 whole digits, moved left over the point's place */
        put17(d17, out + o + 1);
        for (int i = 0; i <= x; i++)
            out[o + i] = out[o + i + 1];
        out[o + x + 1] = '.';
        int end = o + P;
        while (end > o + x + 1 && out[end] == '0')
            end--;
        o = end == o + x + 1 ? end : end + 1;
    } else {   /* 0.000ddd */
        out[o++] = '0';
        out[o++] = '.';
        for (int i = 0; i < -x - 1; i++)
            out[o++] = '0';
        put17(d17, out + o);
        int end = o + P - 1;
        while (out[end] == '0')
            end--;
        o = end + 1;
    }
    out[o] = '\0';
    return o;
}

/* The exact form of x (finite, not 0) into out (at least 32 bytes) without printf when its
 * magnitude allows; returns the length, or -1 to let printf do it. */
static int exact_form_fast(double x, char *out)
{
    exact_digits d;
    if (!exact_digits_of(fabs(x), &d))
        return -1;
    int P;
    uint64_t k = first_reading_back(&d, &P);
    return layout_g(x < 0, k, P, d.exp10, out);
}

/* tmp (length len) into buf as snprintf would copy it: cut to n - 1 bytes, always terminated. */
static int copy_out(const char *tmp, int len, char *buf, size_t n)
{
    if (n > 0) {
        size_t c = (size_t)len < n - 1 ? (size_t)len : n - 1;
        memcpy(buf, tmp, c);
        buf[c] = '\0';
    }
    return len;
}

/* The exact form by printf and strtod: the first of %.15g, %.16g and %.17g that reads back. From 15
 * digits on, %g's own choice of fixed or exponent form is the plain one (150, not the 1.5e+02 that
 * %.2g gives), and a shorter exact form would have come out of %.15g already. */
static int exact_form_printf(double x, char *buf, size_t n)
{
    char tmp[32];
    for (int digits = 15; digits < FFACE_NUMBER_MAX_PRECISION; digits++) {
        snprintf(tmp, sizeof tmp, "%.*g", digits, x);
        if (strtod(tmp, NULL) == x)
            return snprintf(buf, n, "%s", tmp);
    }
    return snprintf(buf, n, "%.17g", x);
}

int base_number_exact(double x, char *out)
{
    int len = exact_form_fast(x, out);
    return len >= 0 ? len : exact_form_printf(x, out, BASE_NUMBER_EXACT_ROOM);
}

int fface_number_format(double x, int precision, char *buf, size_t n)
{
    if (isnan(x))
        return snprintf(buf, n, "nan");
    if (isinf(x))
        return snprintf(buf, n, "%s", x < 0 ? "-inf" : "inf");
    if (x == 0)
        return copy_out("0", 1, buf, n);   /* -0 is the same point */
    if (precision >= 1 && precision <= FFACE_NUMBER_MAX_PRECISION)
        return snprintf(buf, n, "%.*g", precision, x);
    char tmp[40];
    int len;
    if (n >= sizeof tmp) {   /* room for any exact form: written in place */
        len = exact_form_fast(x, buf);
        return len >= 0 ? len : exact_form_printf(x, buf, n);
    }
    len = exact_form_fast(x, tmp);
    return len >= 0 ? copy_out(tmp, len, buf, n) : exact_form_printf(x, buf, n);
}

/* ---- decimal to double without strtod's big-number path ----
 * The text holds M 10^-q with M < 10^19 < 2^64. Clinger's case: M < 2^53 and 0 <= q <= 22 are both
 * exact doubles, so one division rounds correctly. Whole numbers below 2^64 convert correctly
 * rounded in hardware. Otherwise, for 0 < q <= 19, c = (double)M / 10^q is within about one ulp of
 * M / 10^q (two roundings of half an ulp), and comparing M / 10^q exactly with the midpoints
 * between c and its neighbours (integer products below 2^120, no division) moves c to the correctly
 * rounded double, ties to even, in at most two steps. The rest is strtod's. */

/* The sign of M / 10^q - y 2^g (y < 2^55; the callers' magnitudes keep both sides below 2^120). */
static int compare_decimal(uint64_t M, int q, uint64_t y, int g)
{
    u128 lhs = M, rhs = (u128)y * pow10_u64[q];
    if (g >= 0)
        rhs <<= g;
    else
        lhs <<= -g;
    return (lhs > rhs) - (lhs < rhs);
}

/* M / 10^q correctly rounded, from the estimate c (positive, normal, within two ulps); 0 when the
 * estimate was further off (not expected; the caller then uses strtod). */
static double correct_quotient(uint64_t M, int q, double c)
{
    for (int step = 0; step < 4; step++) {
        uint64_t bits;
        memcpy(&bits, &c, sizeof bits);
        uint64_t C = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
        int F = (int)(bits >> 52) - 1075;   /* c = C 2^F */
        int s = compare_decimal(M, q, 2 * C + 1, F - 1);
        if (s > 0 || (s == 0 && (C & 1))) {
            bits++;   /* above the upper midpoint: the next double up */
        } else {
            s = C == (1ULL << 52) ? compare_decimal(M, q, 4 * C - 1, F - 2) : compare_decimal(M, q, 2 * C - 1, F - 1);
            if (!(s < 0 || (s == 0 && (C & 1))))
                return c;
            bits--;
        }
        memcpy(&c, &bits, sizeof c);
    }
    return 0;
}

/* 1/10^q in 64 bits: R = ceil(2^(63+k) / 10^q) (2^63 <= R < 2^64) with k the bit length of 10^q. */
static const struct {
    uint64_t r;
    int k;
} recip10[20] = {
    {0, 0}, {0xcccccccccccccccdULL, 4}, {0xa3d70a3d70a3d70bULL, 7}, {0x83126e978d4fdf3cULL, 10},
    {0xd1b71758e219652cULL, 14}, {0xa7c5ac471b478424ULL, 17}, {0x8637bd05af6c69b6ULL, 20},
    {0xd6bf94d5e57a42bdULL, 24}, {0xabcc77118461cefdULL, 27}, {0x89705f4136b4a598ULL, 30},
    {0xdbe6fecebdedd5bfULL, 34}, {0xafebff0bcb24aaffULL, 37}, {0x8cbccc096f5088ccULL, 40},
    {0xe12e13424bb40e14ULL, 44}, {0xb424dc35095cd810ULL, 47}, {0x901d7cf73ab0acdaULL, 50},
    {0xe69594bec44de15cULL, 54}, {0xb877aa3236a4b44aULL, 57}, {0x9392ee8e921d5d08ULL, 60},
    {0xec1e4a7db69561a6ULL, 64}};

/* M / 10^q correctly rounded (M > 0, 1 <= q <= 19) from one 64 x 64 product, or 0 when the product
 * cannot tell. With M shifted to 64 bits (M' = M 2^z), Z = M' R = T + err where T = M' 2^(63+k) / 10^q
 * exactly and 0 <= err < M' < 2^64; Z is in [2^126, 2^128), shifted by s (0 or 1) to [2^127, 2^128)
 * (err then below 2^65). The double's 53 bits are Z's top ones (bits 75..127); the 75 bits below,
 * L, decide the rounding: T's are L - err. Of L only the top 11 bits w (Z's high word) are looked at:
 * 2 <= w < 0x400 means 2^65 <= L < half (2^74): rounds down, nothing borrowed from the 53 bits;
 * w > 0x402 means L > half + 2^65: rounds up; the rest (w < 2, or 0x400 to 0x402: a tie, or too near
 * one; about 1 in 200) is left to the exact comparison. */
static double quotient_by_reciprocal(uint64_t M, int q)
{
    int z = __builtin_clzll(M);
    u128 prod = (u128)(M << z) * recip10[q].r;
    uint64_t hi = (uint64_t)(prod >> 64), lo = (uint64_t)prod;
    int s = (int)(1 - (hi >> 63));
    hi = (hi << s) | ((lo >> 63) & (uint64_t)s);
    uint64_t w = hi & 0x7ff;
    if (w < 2 || w - 0x400 <= 2)
        return 0;
    uint64_t sig = (hi >> 11) + (w > 0x402);   /* 2^53 after the carry: the next binade, as the bits add up */
    int F = 12 - z - recip10[q].k - s;   /* the value is sig 2^F: a normal double here */
    uint64_t bits = ((uint64_t)(F + 52 + 1023) << 52) + (sig - (1ULL << 52));
    double v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

/* The digits of s from *pp on: the significand M (at most 19 significant digits, else -1 is
 * returned), the count q of digits after the point, whether any digit was seen; *pp moves past
 * them. Leading zeros are skipped first so the digit loops only multiply and add. */
static int scan_significand(const char **pp, uint64_t *m, int *q, int *seen)
{
    const char *p = *pp, *start = p;
    while (*p == '0')
        p++;
    const char *first = p;
    uint64_t v = 0;   /* wraps on more than 19 digits: refused below */
    while ((unsigned)(*p - '0') < 10)
        v = v * 10 + (uint64_t)(*p++ - '0');
    long significant = p - first;
    int any = p > start;
    long frac = 0;
    if (*p == '.') {
        const char *f = ++p;
        if (significant == 0)
            while (*p == '0')
                p++;
        const char *sig = p;
        while ((unsigned)(*p - '0') < 10)
            v = v * 10 + (uint64_t)(*p++ - '0');
        significant += p - sig;
        frac = p - f;
        any |= p > f;
    }
    if (significant > 19 || frac > 4000)   /* 4000: the exponent arithmetic stays small */
        return -1;
    *m = v;
    *q = (int)frac;
    *seen = any;
    *pp = p;
    return 0;
}

/* A short exponent "e[+-]ddd" at *pp (at most 4 digits, else -1); none there leaves *pp alone. */
static int scan_exponent(const char **pp, int *x)
{
    const char *p = *pp;
    *x = 0;
    if (*p != 'e' && *p != 'E')
        return 0;
    p++;
    int negative = 0, v = 0, digits = 0;
    if (*p == '-' || *p == '+')
        negative = *p++ == '-';
    for (; *p >= '0' && *p <= '9'; p++) {
        if (++digits > 4)
            return -1;
        v = v * 10 + (*p - '0');
    }
    if (digits) {
        *x = negative ? -v : v;
        *pp = p;
    }
    return 0;
}

static const double pow10_exact[23] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

double base_strtod(const char *s, char **end)
{
    const char *p = s;
    int negative = 0;
    if (*p == '-' || *p == '+')
        negative = *p++ == '-';
    if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X'))
        return strtod(s, end);   /* hexadecimal */
    uint64_t m;
    int q, seen, x;
    if (scan_significand(&p, &m, &q, &seen) < 0 || !seen || scan_exponent(&p, &x) < 0)
        return strtod(s, end);   /* long, inf, nan, white space first, not a number */
    q -= x;   /* the value is m 10^-q */
    double v;
    if (m == 0) {
        v = 0.0;
    } else if (q <= 0) {
        if (-q > 19 || (u128)m * pow10_u64[-q] > (u128)UINT64_MAX)
            return strtod(s, end);
        v = (double)(m * pow10_u64[-q]);
    } else if (m < (1ULL << 53) && q <= 22) {
        v = (double)m / pow10_exact[q];
    } else if (q <= 19 && ((v = quotient_by_reciprocal(m, q)) != 0 ||
                           (v = correct_quotient(m, q, (double)m / pow10_exact[q])) != 0)) {
        /* v set */
    } else {
        return strtod(s, end);
    }
    if (end)
        *end = (char *)(uintptr_t)p;
    return negative ? -v : v;
}
