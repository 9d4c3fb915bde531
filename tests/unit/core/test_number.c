/* Unit tests of the one number formatter (fuzzyface/number.h, base/number.c): hand-checked forms,
 * the exact round trip over awkward doubles, fixed precision, truncation; its printf-free path
 * against the printf definition (fixed edge cases and random doubles); base_strtod against strtod.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <errno.h>
#include <float.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/number.h"
#include "base/number.h"

static const char *fmt(double x, int precision)
{
    static char buf[64];
    fface_number_format(x, precision, buf, sizeof buf);
    return buf;
}

static void test_shortest_forms_by_hand(void **state)
{
    (void)state;
    assert_string_equal(fmt(0.1, 0), "0.1");
    assert_string_equal(fmt(0.525, 0), "0.525");
    assert_string_equal(fmt(150, 0), "150");          /* not %.2g's 1.5e+02 */
    assert_string_equal(fmt(100, 0), "100");
    assert_string_equal(fmt(-37.25, 0), "-37.25");
    assert_string_equal(fmt(1e-5, 0), "1e-05");
    assert_string_equal(fmt(0.0001, 0), "0.0001");
    assert_string_equal(fmt(1e20, 0), "1e+20");
    assert_string_equal(fmt(1.0 / 3.0, 0), "0.3333333333333333");     /* 16 digits */
    assert_string_equal(fmt(0.1 + 0.2, 0), "0.30000000000000004");    /* 17 digits */
    assert_string_equal(fmt(-0.0, 0), "0");
    assert_string_equal(fmt(0, 0), "0");
    assert_string_equal(fmt(NAN, 0), "nan");
    assert_string_equal(fmt(-NAN, 0), "nan");
    assert_string_equal(fmt(INFINITY, 0), "inf");
    assert_string_equal(fmt(-INFINITY, 3), "-inf");
    assert_string_equal(fmt(DBL_MAX, 0), "1.7976931348623157e+308");
    assert_string_equal(fmt(5e-324, 0), "4.94065645841247e-324");   /* a subnormal: fewer bits to match */
    assert_string_equal(fmt(123456789012345, 0), "123456789012345");
    assert_string_equal(fmt(1e15, 0), "1e+15");   /* %.15g's exponent form from 15 whole digits on */
    assert_string_equal(fmt(1234567890123456, 0), "1234567890123456");
}

/* Every form reads back exactly; a short decimal comes out as it is written. */
static void test_round_trip(void **state)
{
    (void)state;
    srand(20261224);
    for (int i = 0; i < 20000; i++) {
        double x = ldexp((double)rand() / RAND_MAX - 0.5, rand() % 200 - 100);
        if (i % 4 == 0)
            x = round(x * 1000) / 1000;   /* short decimals, where %.15g must give the short form */
        char buf[64], again[64];
        int len = fface_number_format(x, 0, buf, sizeof buf);
        assert_int_equal((size_t)len, strlen(buf));
        assert_true(strtod(buf, NULL) == x);
        if (i % 4 == 0 && fabs(x) < 1e9) {   /* 12 significant digits at most */
            snprintf(again, sizeof again, "%.3f", x);   /* x has at most 3 decimals: trailing zeros trimmed */
            size_t k = strlen(again);
            while (again[k - 1] == '0')
                again[--k] = '\0';
            if (again[k - 1] == '.')
                again[--k] = '\0';
            if (strcmp(again, "-0") == 0)
                strcpy(again, "0");
            if (fabs(x) >= 1e-4 || x == 0)
                assert_string_equal(buf, again);
        }
    }
}

static void test_fixed_precision(void **state)
{
    (void)state;
    assert_string_equal(fmt(2.0 / 3.0, 3), "0.667");
    assert_string_equal(fmt(150, 2), "1.5e+02");
    assert_string_equal(fmt(-0.0, 5), "0");
    assert_string_equal(fmt(0.1, 17), "0.10000000000000001");
    assert_string_equal(fmt(0.1, 18), "0.1");   /* out of range: the exact form */
    assert_string_equal(fmt(0.1, -1), "0.1");
}

static void test_truncates_like_snprintf(void **state)
{
    (void)state;
    char small[4];
    assert_int_equal(fface_number_format(0.30000000000000004, 0, small, sizeof small), 19);
    assert_string_equal(small, "0.3");
    assert_int_equal(fface_number_format(12345, 0, NULL, 0), 5);
}

/* The formatter's definition in printf and strtod alone (what fface_number_format did before its
 * printf-free path): nan, inf, -inf, 0 for both zeros, else the first of %.15g, %.16g, %.17g that
 * reads back. */
static int by_definition(double x, char *buf, size_t n)
{
    if (isnan(x))
        return snprintf(buf, n, "nan");
    if (isinf(x))
        return snprintf(buf, n, "%s", x < 0 ? "-inf" : "inf");
    if (x == 0)
        x = 0;
    char tmp[64];
    for (int digits = 15; digits < 17; digits++) {
        snprintf(tmp, sizeof tmp, "%.*g", digits, x);
        if (strtod(tmp, NULL) == x)
            return snprintf(buf, n, "%s", tmp);
    }
    return snprintf(buf, n, "%.17g", x);
}

static void check_definition(double x)
{
    char fast[64], slow[64];
    int lf = fface_number_format(x, 0, fast, sizeof fast);
    int ls = by_definition(x, slow, sizeof slow);
    if (strcmp(fast, slow) != 0 || lf != ls)
        fail_msg("%a (%.17g): formatted %s (%d), by definition %s (%d)", x, x, fast, lf, slow, ls);
    char small[40];   /* below the in-place size: the copy path */
    fface_number_format(x, 0, small, sizeof small - 1);
    if (strcmp(small, slow) != 0)
        fail_msg("%.17g: %s through a small buffer, %s by definition", x, small, slow);
    if (isfinite(x) && x != 0) {   /* the FLD writer's entry: the same text, without the checks */
        char exact[BASE_NUMBER_EXACT_ROOM];
        int le = base_number_exact(x, exact);
        if (le != ls || strcmp(exact, slow) != 0)
            fail_msg("%.17g: base_number_exact %s (%d), by definition %s (%d)", x, exact, le, slow, ls);
    }
}

static void check_with_neighbours(double x)
{
    check_definition(x);
    check_definition(-x);
    check_definition(nextafter(x, INFINITY));
    check_definition(nextafter(x, -INFINITY));
}

/* The printf-free path (1e-4 <= |x| < 2^53) gives the definition's text, and so does the fallback
 * outside it: at its boundaries, on powers of ten and two, halfway cases of 15 and 16 digits (a
 * tie rounds half to even, as printf does), 99...9 rounding up, subnormals, the extremes. */
static void test_fast_path_is_the_definition_fixed(void **state)
{
    (void)state;
    const double fixed[] = {0.0, -0.0, NAN, INFINITY, -INFINITY, 1e-4, 9.9999999999999991e-05, 0.00010000000000000002,
                            1e-3, 0.1, 0.5, 0.525, 1.0, 9.5, 99.5, 150.0, 1e15, 1e16, 123456789012345.0,
                            1234567890123456.0, 9007199254740991.0, 9007199254740992.0, 9007199254740993.0,
                            4503599627370496.0, 4503599627370495.5, 0.30000000000000004, 1.0 / 3.0, 2.0 / 3.0,
                            /* ties: the 16th (or 17th) significant digit a 5 with nothing after it */
                            123456789012345.5, 123456789012344.5, 999999999999999.5, 1234567890123456.5,
                            1234567890123455.5, 0.000122070312500000, 0.0001220703125, 1.00000000000000050,
                            /* nines rounding up to one more digit */
                            9.9999999999999982, 9.9999999999999964, 99999.999999999985, 0.00099999999999999991,
                            0.099999999999999992, 999999999999999.88, 9999999999999998.0,
                            5e-324, 1e-310, DBL_MIN, DBL_MIN / 3, 2.2250738585072009e-308, 1e-5, 1e-100, 1e20, 1e22,
                            1e23, 1e300, DBL_MAX, DBL_EPSILON, 1.0 + DBL_EPSILON, 0.1 + 0.2, 0.85, 0.6, 0.95};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        check_with_neighbours(fixed[i]);
    for (int e = -323; e <= 308; e++)
        check_with_neighbours(pow(10.0, e));
    for (int e = -1074; e <= 1023; e++)
        check_with_neighbours(ldexp(1.0, e));
    for (int k = 1; k <= 17; k++)   /* 9, 99, 999, ... and 0.9, 0.99, ... */
        for (int e = -6; e <= 17; e++)
            check_with_neighbours((pow(10.0, k) - 1) * pow(10.0, e - k));
}

static void test_fast_path_is_the_definition_random(void **state)
{
    (void)state;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 1224);
    for (int i = 0; i < 100000; i++) {
        uint64_t bits = ((uint64_t)gsl_rng_get(rng) << 32) ^ (uint64_t)gsl_rng_get(rng);
        double x;
        memcpy(&x, &bits, sizeof x);
        check_definition(x);   /* any bit pattern: mostly the fallback's magnitudes */
        double u = gsl_rng_uniform(rng);
        check_definition(u);   /* what engines output */
        check_definition(ldexp(u + 0.5, (int)gsl_rng_uniform_int(rng, 70) - 16));   /* 2^-15 .. 2^54 */
        check_definition((double)gsl_rng_uniform_int(rng, 1000000) / 1000);    /* 123.456 */
        check_definition(round(u * 1e6) * 1e-9);
        /* a tie of the 15th or 16th digit: n + 0.5 with n of 15 or 16 digits (exact below 2^52) */
        uint64_t n = 100000000000000ULL + (uint64_t)(u * 4e15);
        check_definition((double)n + 0.5);
        check_definition(((double)n + 0.5) / 8);   /* still exact: the tie moves down 3 digits */
    }
    gsl_rng_free(rng);
}

/* Two million doubles of the printf-free path's range (1e-4 <= |x| < 2^53: random 52-bit
 * fractions at every binary exponent from 2^-14 to 2^52, both signs) against the definition: the
 * 15-, 16- and 17-digit roundings and their read-back intervals, all computed without branches. */
static void test_fast_path_millions(void **state)
{
    (void)state;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 20261225);
    for (int i = 0; i < 2000000; i++) {
        uint64_t frac = (((uint64_t)gsl_rng_get(rng) << 32) ^ (uint64_t)gsl_rng_get(rng)) & ((1ULL << 52) - 1);
        uint64_t exp = 1023 - 14 + (uint64_t)gsl_rng_uniform_int(rng, 67);
        if (i % 8 == 0)
            frac &= ~0ULL << gsl_rng_uniform_int(rng, 53);   /* short mantissas: ties and short forms */
        uint64_t bits = (exp << 52) | frac | ((uint64_t)(i & 1) << 63);
        double x;
        memcpy(&x, &bits, sizeof x);
        char fast[64], slow[64];
        int lf = fface_number_format(x, 0, fast, sizeof fast);
        int ls = by_definition(x, slow, sizeof slow);
        if (lf != ls || strcmp(fast, slow) != 0)
            fail_msg("%a (%.17g): formatted %s (%d), by definition %s (%d)", x, x, fast, lf, slow, ls);
    }
    gsl_rng_free(rng);
}

/* Cut like snprintf at every buffer size, on both paths. */
static void test_fast_path_truncates(void **state)
{
    (void)state;
    const double xs[] = {0.30000000000000004, -0.0001234, 150, 1e15, -2.5e-7, 1.0 / 3.0};
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
        char full[64];
        int len = by_definition(xs[i], full, sizeof full);
        for (size_t n = 0; n <= (size_t)len + 1; n++) {
            char buf[64];
            memset(buf, 'x', sizeof buf);
            assert_int_equal(fface_number_format(xs[i], 0, n ? buf : NULL, n), len);
            if (n) {
                assert_int_equal(strlen(buf), n - 1 < (size_t)len ? n - 1 : (size_t)len);
                assert_memory_equal(buf, full, strlen(buf));
            }
        }
    }
}

/* base_strtod gives strtod's double (bit for bit), end and errno. */
static void check_parse(const char *text)
{
    char *e1, *e2;
    errno = 0;
    double a = strtod(text, &e1);
    int er1 = errno;
    errno = 0;
    double b = base_strtod(text, &e2);
    int er2 = errno;
    if (memcmp(&a, &b, sizeof a) != 0 || e1 != e2 || er1 != er2)
        fail_msg("'%s': strtod %a (end +%d, errno %d), base_strtod %a (end +%d, errno %d)", text, a,
                 (int)(e1 - text), er1, b, (int)(e2 - text), er2);
}

static void test_strtod_fixed(void **state)
{
    (void)state;
    const char *fixed[] = {"0", "-0", "+0", "00", "0.000", "-0.0e5", "1", "-1", "1.", "1.5", ".5", "-.5", ".", "-", "+",
                           "", "e5", "1e", "1e+", "1e-", "1e5", "1E5", "1e-5", "1e+05", "00001.2500", "0.0000000000000000000001",
                           "123456789012345678901234", "18446744073709551615", "18446744073709551616",
                           "9999999999999999999", "99999999999999999999", "1234567890123456789", "12345678901234567890",
                           "9007199254740993", "9007199254740992.5", "9007199254740995", "0.1", "0.30000000000000004",
                           "inf", "-inf", "nan", "infinity", "0x1p3", "-0x10", "0X1", " 1", "\t1", "1 ", "1x", "1.2.3", "1..2",
                           "1e400", "1e-400", "1e99999", "1e0005", "1e00005", "4.9406564584124654e-324",
                           "2.2250738585072009e-308", "1.7976931348623157e308", "1.7976931348623159e308",
                           "0.85", "0.84999999999999998", "1e22", "1e23", "0.9999999999999999999", "5e-20",
                           "1.0000000000000000001", "12345678901234567890e-19", "1234567890123456789e-19",
                           "0.50000000000000011102230246251565404236316680908203125", "2251799813685248.25",
                           "2251799813685248.75", "4503599627370495.75", "4503599627370496.5", "0.32665615854784846",
                           "-0.70446413848549128", "9.9999999999999999999", "1e-19", "9999999999999999999e-19",
                           "9999999999999999999e-20", "9999999999999999999e-22", "9999999999999999999e-23"};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
        check_parse(fixed[i]);
    char zeros[5000];   /* 4,100 digits after the point: beyond base_strtod's own range */
    memset(zeros, '0', sizeof zeros);
    memcpy(zeros, "0.", 2);
    memcpy(zeros + 4100, "1", 2);
    check_parse(zeros);
}

/* Random printed doubles (%.17g, %.15g, shortest), random digit strings, and the exact midpoints
 * between neighbouring doubles of 16 whole digits (ties to even). */
static void test_strtod_random(void **state)
{
    (void)state;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 61);
    char buf[128];
    for (int i = 0; i < 50000; i++) {
        uint64_t bits = ((uint64_t)gsl_rng_get(rng) << 32) ^ (uint64_t)gsl_rng_get(rng);
        double x;
        memcpy(&x, &bits, sizeof x);
        if (isfinite(x)) {
            snprintf(buf, sizeof buf, "%.17g", x);
            check_parse(buf);
            snprintf(buf, sizeof buf, "%.15g", x);
            check_parse(buf);
        }
        double y = gsl_rng_uniform(rng);
        snprintf(buf, sizeof buf, "%.17g", y);
        check_parse(buf);
        fface_number_format(y * 1000, 0, buf, sizeof buf);
        check_parse(buf);
        snprintf(buf, sizeof buf, "%.*g", (int)gsl_rng_uniform_int(rng, 19) + 1,
                 y * pow(10, (double)gsl_rng_uniform_int(rng, 30) - 15));
        check_parse(buf);
        int len = (int)gsl_rng_uniform_int(rng, 22) + 1, o = 0;
        int dot = (int)gsl_rng_uniform_int(rng, (unsigned long)len + 1);
        if (gsl_rng_uniform_int(rng, 3) == 0)
            buf[o++] = '-';
        for (int k = 0; k < len; k++) {
            if (k == dot)
                buf[o++] = '.';
            buf[o++] = (char)('0' + gsl_rng_uniform_int(rng, 10));
        }
        if (gsl_rng_uniform_int(rng, 2))
            o += snprintf(buf + o, sizeof buf - (size_t)o, "e%d", (int)gsl_rng_uniform_int(rng, 60) - 30);
        buf[o] = '\0';
        check_parse(buf);
        /* C/2 + 1/4 and C/4 + 1/8, C of 53 bits: midpoints of doubles with 2 and 3 decimals */
        uint64_t C = (1ULL << 52) | (bits & ((1ULL << 52) - 1));
        snprintf(buf, sizeof buf, "%llu.%02llu", (unsigned long long)((2 * C + 1) / 4),
                 (unsigned long long)((2 * C + 1) % 4 * 25));
        check_parse(buf);
        snprintf(buf, sizeof buf, "%llu.%03llu", (unsigned long long)((2 * C + 1) / 8),
                 (unsigned long long)((2 * C + 1) % 8 * 125));
        check_parse(buf);
    }
    gsl_rng_free(rng);
}

/* Two million decimals of base_strtod's product path (M / 10^q from M's 64-bit product with 1/10^q,
 * M >= 2^53 or q > 22, q <= 19) against strtod: random doubles printed with 17 and 16 digits at
 * magnitudes 1e-19 to 1e19, and random digit strings of 16 to 19 significant digits with 1 to 19
 * of them after the point; every value of q, near ties included (digit strings ending in 5, 50). */
static void test_strtod_millions(void **state)
{
    (void)state;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 1225);
    char buf[64];
    for (int i = 0; i < 500000; i++) {
        double y = gsl_rng_uniform_pos(rng) * pow(10, (double)gsl_rng_uniform_int(rng, 38) - 19);
        snprintf(buf, sizeof buf, "%.17g", y);
        check_parse(buf);
        snprintf(buf, sizeof buf, "%.16g", -y);
        check_parse(buf);
        int len = 16 + (int)gsl_rng_uniform_int(rng, 4);     /* significant digits */
        int after = 1 + (int)gsl_rng_uniform_int(rng, 19);  /* digits after the point */
        int o = 0;
        if (after >= len) {   /* 0.000ddd */
            buf[o++] = '0';
            buf[o++] = '.';
            for (int k = 0; k < after - len; k++)
                buf[o++] = '0';
        }
        for (int k = 0; k < len; k++) {
            if (after < len && k == len - after)
                buf[o++] = '.';
            buf[o++] = (char)(k == 0 ? '1' + gsl_rng_uniform_int(rng, 9) : '0' + gsl_rng_uniform_int(rng, 10));
        }
        buf[o] = '\0';
        check_parse(buf);
        buf[o - 1] = '5';   /* last digit 5: nearer the midpoints */
        check_parse(buf);
    }
    gsl_rng_free(rng);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shortest_forms_by_hand),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_fixed_precision),
        cmocka_unit_test(test_truncates_like_snprintf),
        cmocka_unit_test(test_fast_path_is_the_definition_fixed),
        cmocka_unit_test(test_fast_path_is_the_definition_random),
        cmocka_unit_test(test_fast_path_millions),
        cmocka_unit_test(test_fast_path_truncates),
        cmocka_unit_test(test_strtod_fixed),
        cmocka_unit_test(test_strtod_random),
        cmocka_unit_test(test_strtod_millions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
