/* Unit tests of fuzzy.c: constructors and validation, FLL term syntax, membership and shape, and the
 * exact areas of min/max against hand values and against GSL's adaptive integration.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "random_sets.h"
#include "fuzzyface/fuzzy.h"

enum { NPAIRS = 10000 };

static fface_set parse_ok(const char *text)
{
    fface_set s;
    fface_error err;
    int status = fface_set_parse(text, &s, &err);
    if (status != FFACE_OK)
        fail_msg("'%s' did not parse: %s", text, err.message);
    return s;
}

/* ---- Constructors ---- */

static void test_constructors_write_explicit_points(void **state)
{
    (void)state;
    fface_set s;
    assert_int_equal(fface_set_trapezoid(&s, -1.5, 0.25, 2, 7, 0.75, NULL), FFACE_OK);
    assert_int_equal(s.n, 4);
    assert_true(s.p[0].x == -1.5 && s.p[0].mu == 0 && s.p[1].x == 0.25 && s.p[1].mu == 0.75);
    assert_true(s.p[2].x == 2 && s.p[2].mu == 0.75 && s.p[3].x == 7 && s.p[3].mu == 0);
    assert_int_equal(fface_set_triangle(&s, 1, 2, 4, 1, NULL), FFACE_OK);
    assert_true(s.p[1].x == 2 && s.p[2].x == 2 && s.p[3].x == 4);
    assert_int_equal(fface_set_interval(&s, -2, 3, NULL), FFACE_OK);
    assert_true(s.p[0].x == -2 && s.p[1].x == -2 && s.p[1].mu == 1 && s.p[2].x == 3 && s.p[3].x == 3);
    assert_int_equal(fface_set_singleton(&s, 4.5, NULL), FFACE_OK);
    for (int i = 0; i < 4; i++)
        assert_true(s.p[i].x == 4.5);
    double a, b, c, d, h;
    assert_true(fface_set_as_trapezoid(&s, &a, &b, &c, &d, &h));
    assert_true(a == 4.5 && d == 4.5 && h == 1);
    assert_true(fface_set_as_trapezoid(&s, NULL, NULL, NULL, NULL, NULL));
}

static void test_constructors_reject_bad_arguments(void **state)
{
    (void)state;
    fface_set s, before;
    fface_error err;
    fface_set_singleton(&s, 9, NULL);
    before = s;
    assert_int_equal(fface_set_trapezoid(&s, 0, 2, 1, 3, 1, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "a <= b <= c <= d"));
    assert_int_equal(fface_set_trapezoid(&s, NAN, 1, 2, 3, 1, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "finite"));
    assert_int_equal(fface_set_trapezoid(&s, 0, 1, 2, INFINITY, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_trapezoid(&s, 0, 1, 2, 3, 0, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "height"));
    assert_int_equal(fface_set_trapezoid(&s, 0, 1, 2, 3, 1.5, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_trapezoid(&s, 0, 1, 2, 3, NAN, NULL), FFACE_EINVAL);
    assert_int_equal(fface_set_triangle(&s, 0, 3, 2, 1, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "a <= b <= c"));
    assert_int_equal(fface_set_triangle(&s, 0, NAN, 2, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_interval(&s, 2, 1, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "interval"));
    assert_int_equal(fface_set_interval(&s, -INFINITY, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_singleton(&s, NAN, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_trapezoid(&s, -1e301, 0, 1, 2, 1, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "beyond +-1e300"));
    assert_int_equal(fface_set_singleton(&s, 2e300, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_trapezoid(&s, -1e300, 0, 1, 1e300, 1, &err), FFACE_OK);
    assert_true(isfinite(fface_set_area(&s)));
    fface_set_singleton(&s, 9, NULL);
    assert_true(fface_set_equal(&s, &before));   /* failures leave the set alone */
}

static void test_polyline_validation(void **state)
{
    (void)state;
    fface_set s;
    fface_error err;
    fface_point ok[3] = {{0, 0.2}, {1, 0.9}, {1, 0.4}};
    assert_int_equal(fface_set_polyline(&s, ok, 3, &err), FFACE_OK);
    assert_int_equal(s.n, 3);
    assert_int_equal(fface_set_polyline(&s, ok, 0, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "1 to 12 points"));
    fface_point many[13] = {{0, 1}};
    assert_int_equal(fface_set_polyline(&s, many, 13, &err), FFACE_EINVAL);
    fface_point cases[][2] = {{{0, 0.5}, {NAN, 0.5}}, {{0, 0.5}, {1, INFINITY}}, {{0, -0.1}, {1, 0.5}},
                              {{0, 0.5}, {1, 1.25}}, {{1, 0.5}, {0, 0.5}}, {{0, 0}, {1, 0}},
                              {{0, 0.5}, {1.5e300, 0.5}}};
    const char *why[] = {"not finite", "not finite", "outside [0, 1]", "outside [0, 1]", "less than the previous",
                         "empty set", "beyond +-1e300"};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        assert_int_equal(fface_set_polyline(&s, cases[i], 2, &err), FFACE_EINVAL);
        assert_non_null(strstr(err.message, why[i]));
    }
    fface_set hand = {.n = 0};
    assert_int_equal(fface_set_validate(&hand, &err), FFACE_EINVAL);
    hand.n = 2;
    hand.p[0] = (fface_point){0, 0};
    hand.p[1] = (fface_point){1, 0.3};
    assert_int_equal(fface_set_validate(&hand, NULL), FFACE_OK);
}

/* ---- Parsing and formatting ---- */

static void test_parse_every_shape(void **state)
{
    (void)state;
    fface_set s = parse_ok("  trapezoid 0 1 2 3 ");
    double a, b, c, d, h;
    assert_true(fface_set_as_trapezoid(&s, &a, &b, &c, &d, &h));
    assert_true(a == 0 && b == 1 && c == 2 && d == 3 && h == 1);
    s = parse_ok("TRAPEZOID -1.5e1 -2 +3 4.25 0.5");
    assert_true(fface_set_as_trapezoid(&s, &a, &b, &c, &d, &h));
    assert_true(a == -15 && b == -2 && c == 3 && d == 4.25 && h == 0.5);
    s = parse_ok("Triangle\t0 .5 1");
    assert_true(fface_set_as_trapezoid(&s, &a, &b, &c, &d, &h) && b == 0.5 && c == 0.5 && d == 1);
    s = parse_ok("triangle 0 5. 10 0.25");
    assert_true(s.p[1].mu == 0.25 && s.p[1].x == 5);
    s = parse_ok("rectangle 2 4");
    assert_true(s.p[0].x == 2 && s.p[1].x == 2 && s.p[1].mu == 1 && s.p[3].x == 4);
    s = parse_ok("Rectangle 2 4 0.5");
    assert_true(s.p[1].mu == 0.5);
    s = parse_ok("singleton 7");
    assert_true(s.p[0].x == 7 && s.p[3].x == 7 && s.p[1].mu == 1);
    fface_set t = parse_ok("Constant 7");
    assert_true(fface_set_equal(&s, &t));
    fface_set full = parse_ok("Discrete 0 0 1 1 2 0 3 0 4 0 5 0 6 0 7 0 8 0 9 0 10 0 11 1 0.5");
    assert_true(full.n == FFACE_SET_MAX_POINTS && full.p[11].mu == 0.5 && full.p[1].mu == 0.5);
    fface_set scaled = parse_ok("Discrete 0 0 1 1 1 0.5 3 0 0.5");   /* fuzzylite's height */
    assert_true(scaled.n == 4 && scaled.p[1].mu == 0.5 && scaled.p[2].mu == 0.25);
    s = parse_ok("Discrete 0 0 1 1 1 0.5 3 0");
    assert_int_equal(s.n, 4);
    assert_false(fface_set_as_trapezoid(&s, NULL, NULL, NULL, NULL, NULL));
    assert_true(s.p[2].x == 1 && s.p[2].mu == 0.5);
}

static void expect_parse_error(const char *text, int code, long column, const char *words)
{
    fface_set s;
    fface_error err;
    int status = fface_set_parse(text, &s, &err);
    if (status != code || err.column != column || !strstr(err.message, words))
        fail_msg("'%s': status %d column %ld message '%s'; expected %d at %ld with '%s'", text ? text : "(null)", status,
                 err.column, err.message, code, column, words);
    assert_int_equal(err.line, 1);
}

static void test_parse_errors(void **state)
{
    (void)state;
    expect_parse_error("", FFACE_EPARSE, 1, "empty");
    expect_parse_error(NULL, FFACE_EPARSE, 1, "empty");
    expect_parse_error("   \t", FFACE_EPARSE, 5, "empty");
    expect_parse_error("Gaussian 0 1", FFACE_EPARSE, 1, "unknown set type 'Gaussian'");
    expect_parse_error("trapez 0 1 2 3", FFACE_EPARSE, 1, "unknown set type");
    expect_parse_error("trapezoidx 0 1 2 3", FFACE_EPARSE, 1, "unknown set type");
    expect_parse_error("Trapezoid 0 1 2", FFACE_EPARSE, 1, "Trapezoid takes a b c d [height], got 3 numbers");
    expect_parse_error("Trapezoid 0 1 2 3 1 1", FFACE_EPARSE, 1, "got 6");
    expect_parse_error("Triangle 0 1", FFACE_EPARSE, 1, "Triangle takes");
    expect_parse_error("Rectangle 0", FFACE_EPARSE, 1, "got 1 number");
    expect_parse_error("Singleton", FFACE_EPARSE, 1, "got 0 numbers");
    expect_parse_error("Singleton 1 2", FFACE_EPARSE, 1, "Singleton takes x");
    expect_parse_error("Discrete 0", FFACE_EPARSE, 1, "Discrete takes pairs x1 mu1 x2 mu2 ... [height], got 1");
    expect_parse_error("Discrete", FFACE_EPARSE, 1, "pairs");
    expect_parse_error("Trapezoid 0 1x 2 3", FFACE_EPARSE, 13, "expected a number, got '1x'");
    expect_parse_error("Trapezoid 0 nan 2 3", FFACE_EPARSE, 13, "'nan'");
    expect_parse_error("Trapezoid 0 1 inf 3", FFACE_EPARSE, 15, "'inf'");
    expect_parse_error("Trapezoid 0x0 1 2 3", FFACE_EPARSE, 11, "'0x0'");
    expect_parse_error("Trapezoid 0 1 2 3e", FFACE_EPARSE, 17, "'3e'");
    expect_parse_error("Trapezoid . 1 2 3", FFACE_EPARSE, 11, "'.'");
    expect_parse_error("Trapezoid 0,1,2,3", FFACE_EPARSE, 11, "'0,1,2,3'");
    expect_parse_error("Trapezoid 0 1 2 1e999", FFACE_EINVAL, 17, "out of range");
    expect_parse_error("Discrete 0 0 1 1 2 0 3 0 4 0 5 0 6 0 7 0 8 0 9 0 10 0 11 0 12 0", FFACE_EPARSE, 63,
                       "too many numbers (at most 25)");
    expect_parse_error("Discrete 0 0 1 1 2 0 3 0 4 0 5 0 6 0 7 0 8 0 9 0 10 0 11 0 12", FFACE_EINVAL, 10,
                       "height must be in (0, 1], got 12");
    /* Values that parse but do not make a set: the column is the first number's. */
    expect_parse_error("Trapezoid 3 2 1 0", FFACE_EINVAL, 11, "a <= b <= c <= d");
    expect_parse_error("triangle  0 2 1", FFACE_EINVAL, 11, "a <= b <= c");
    expect_parse_error("Rectangle 4 2", FFACE_EINVAL, 11, "a <= b");
    expect_parse_error("Trapezoid 0 1 2 3 1.5", FFACE_EINVAL, 11, "height");
    expect_parse_error("Trapezoid 0 1 2 1e301", FFACE_EINVAL, 11, "beyond +-1e300");
    expect_parse_error("Discrete 0 1 -2e300 1", FFACE_EINVAL, 10, "beyond +-1e300");
    expect_parse_error("Discrete 0 0 1 2", FFACE_EINVAL, 10, "outside [0, 1]");
    expect_parse_error("Discrete 1 1 0 1", FFACE_EINVAL, 10, "less than the previous");
    expect_parse_error("Discrete 0 0 1 0", FFACE_EINVAL, 10, "empty set");
    expect_parse_error("Discrete 0 0 1 1 2 0 1.5", FFACE_EINVAL, 10, "height must be in (0, 1], got 1.5");
    expect_parse_error("Discrete 0 0 1 1 2 0 0", FFACE_EINVAL, 10, "height");
    /* blanks of every kind separate */
    fface_set s = parse_ok("\v Triangle\f0\r1\n2\t");
    assert_true(s.n == 4 && s.p[1].x == 1 && s.p[2].x == 1 && s.p[3].x == 2);
    expect_parse_error("Singleton +", FFACE_EPARSE, 11, "'+'");
    expect_parse_error("Singleton 1e+", FFACE_EPARSE, 11, "'1e+'");
    expect_parse_error("Singleton -.5e-1x", FFACE_EPARSE, 11, "'-.5e-1x'");
    s = parse_ok("Singleton -.5e-1");
    assert_true(s.p[0].x == -0.05);
}

/* The constructors on non-finite and out-of-order input; equality by points. */
static void test_constructor_refusals(void **state)
{
    (void)state;
    fface_set s, t;
    fface_error err;
    /* a non-finite parameter is the trapezoid's error, whichever constructor is called */
    assert_int_equal(fface_set_triangle(&s, NAN, 0, 1, 1, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "trapezoid parameters must be finite");
    assert_int_equal(fface_set_triangle(&s, 0, INFINITY, 1, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_triangle(&s, 0, 0.5, NAN, 1, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "trapezoid parameters must be finite");
    assert_int_equal(fface_set_triangle(&s, 0, 2, 1, 1, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "triangle needs a <= b <= c"));
    assert_int_equal(fface_set_triangle(&s, 1, 0, 2, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_interval(&s, NAN, 1, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "trapezoid parameters must be finite");
    assert_int_equal(fface_set_interval(&s, 0, -INFINITY, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_interval(&s, 2, 1, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "interval needs a <= b"));
    assert_int_equal(fface_set_trapezoid(&s, 0, 1, 2, 3, NAN, &err), FFACE_EINVAL);
    assert_int_equal(fface_set_singleton(&s, INFINITY, &err), FFACE_EINVAL);
    /* equal: same points; a different abscissa or membership is another set */
    assert_int_equal(fface_set_trapezoid(&s, 0, 1, 2, 3, 1, &err), FFACE_OK);
    t = s;
    assert_true(fface_set_equal(&s, &t));
    t.p[2].x = 2.5;
    assert_false(fface_set_equal(&s, &t));
    t = s;
    t.p[1].mu = 0.5;
    assert_false(fface_set_equal(&s, &t));
    assert_int_equal(fface_set_triangle(&t, 0, 1, 3, 1, &err), FFACE_OK);
    assert_false(fface_set_equal(&s, &t));
}

static void expect_format(const char *text, const char *want)
{
    fface_set s = parse_ok(text), back;
    char buf[256];
    assert_int_equal(fface_set_format(&s, buf, sizeof buf), FFACE_OK);
    assert_string_equal(buf, want);
    assert_int_equal(fface_set_parse(buf, &back, NULL), FFACE_OK);
    assert_true(fface_set_equal(&s, &back));
}

static void test_format_shortest_forms(void **state)
{
    (void)state;
    expect_format("trapezoid 0 1 2 3", "Trapezoid 0 1 2 3");
    expect_format("trapezoid -0 1 2 3 0.5", "Trapezoid 0 1 2 3 0.5");
    expect_format("trapezoid 0.1 0.2 0.30000000000000004 1e300 1e-300",
                  "Trapezoid 0.1 0.2 0.30000000000000004 1e+300 1e-300");
    expect_format("triangle 0 0.5 1", "Triangle 0 0.5 1");
    expect_format("trapezoid 0 0 0 1", "Triangle 0 0 1");
    expect_format("rectangle -2 4 0.25", "Rectangle -2 4 0.25");
    expect_format("trapezoid 1 1 1 1 0.5", "Rectangle 1 1 0.5");
    expect_format("constant 12345.678", "Singleton 12345.678");
    expect_format("trapezoid -100 -50 50 150", "Trapezoid -100 -50 50 150");
    /* from 1e15 on, whole numbers take %.15g's exponent form (fface_number_format) */
    expect_format("trapezoid 1e14 2e16 3e16 1e17", "Trapezoid 100000000000000 2e+16 3e+16 1e+17");
    expect_format("triangle 0.001 0.5 99999.5", "Triangle 0.001 0.5 99999.5");
    expect_format("Discrete 0 0.5 1 1 2 0", "Discrete 0 0.5 1 1 2 0");
    expect_format("Discrete 0 0 1 1 2 1 3 0", "Trapezoid 0 1 2 3");
    fface_set s = parse_ok("trapezoid 0 1 2 3");
    char small[12];
    assert_int_equal(fface_set_format(&s, small, sizeof small), FFACE_ERANGE);
    assert_string_equal(small, "Trapezoid 0");
}

static void test_format_round_trips_random_sets(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 20261213);
    char buf[1024];
    for (int i = 0; i < 2000; i++) {
        fface_set s = random_set(r, i % 2), back;
        assert_int_equal(fface_set_format(&s, buf, sizeof buf), FFACE_OK);
        assert_int_equal(fface_set_parse(buf, &back, NULL), FFACE_OK);
        if (!fface_set_equal(&s, &back))
            fail_msg("'%s' did not read back", buf);
    }
    gsl_rng_free(r);
}

/* ---- Membership and shape ---- */

static void test_membership_trapezoid(void **state)
{
    (void)state;
    fface_set s = parse_ok("Trapezoid 0 2 3 7 0.8");
    double xs[] = {-1, 0, 0.5, 2, 2.5, 3, 5, 7, 8};
    double want[] = {0, 0, 0.2, 0.8, 0.8, 0.8, 0.4, 0, 0};
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
        assert_close(fface_set_membership(&s, xs[i]), want[i], 1e-15);
        assert_close(fface_set_membership_left(&s, xs[i]), want[i], 1e-15);
        assert_close(fface_set_membership_right(&s, xs[i]), want[i], 1e-15);
    }
}

static void test_membership_vertical_edges(void **state)
{
    (void)state;
    fface_set s = parse_ok("Rectangle 1 3");
    assert_true(fface_set_membership(&s, 1) == 1 && fface_set_membership(&s, 3) == 1);   /* closed */
    assert_true(fface_set_membership_left(&s, 1) == 0 && fface_set_membership_right(&s, 1) == 1);
    assert_true(fface_set_membership_left(&s, 3) == 1 && fface_set_membership_right(&s, 3) == 0);
    assert_true(fface_set_membership(&s, 0.999) == 0 && fface_set_membership(&s, 2) == 1);
    s = parse_ok("Singleton 2");
    assert_true(fface_set_membership(&s, 2) == 1);
    assert_true(fface_set_membership_left(&s, 2) == 0 && fface_set_membership_right(&s, 2) == 0);
    assert_true(fface_set_membership(&s, 2.0001) == 0);
    /* A spike inside a polyline, and a polyline that starts and ends above 0. */
    s = parse_ok("Discrete 0 0.4 1 0.2 1 0.9 1 0.6 2 0.6");
    assert_true(fface_set_membership_left(&s, 0) == 0 && fface_set_membership_right(&s, 0) == 0.4);
    assert_close(fface_set_membership(&s, 0.5), 0.3, 1e-15);
    assert_true(fface_set_membership(&s, 1) == 0.9);
    assert_true(fface_set_membership_left(&s, 1) == 0.2 && fface_set_membership_right(&s, 1) == 0.6);
    assert_true(fface_set_membership_left(&s, 2) == 0.6 && fface_set_membership_right(&s, 2) == 0);
    fface_set one = {.n = 1, .p = {{5, 0.7}}};
    assert_true(fface_set_membership(&one, 5) == 0.7 && fface_set_membership_left(&one, 5) == 0);
}

static void test_height_support_core(void **state)
{
    (void)state;
    double lo, hi;
    fface_set s = parse_ok("Trapezoid 0 2 3 7 0.8");
    assert_true(fface_set_height(&s) == 0.8);
    fface_set_support(&s, &lo, &hi);
    assert_true(lo == 0 && hi == 7);
    fface_set_core(&s, &lo, &hi);
    assert_true(lo == 2 && hi == 3);
    s = parse_ok("Discrete -1 0 0 0 1 0.5 2 1 3 0.25 4 1 5 0 6 0");
    fface_set_support(&s, &lo, &hi);
    assert_true(lo == 0 && hi == 5);
    fface_set_core(&s, &lo, &hi);   /* hull of the two peaks */
    assert_true(lo == 2 && hi == 4);
    assert_true(fface_set_height(&s) == 1);
    s = parse_ok("Discrete 1 0.3 4 0.3");
    fface_set_support(&s, &lo, &hi);
    assert_true(lo == 1 && hi == 4);
    s = parse_ok("Singleton -3");
    fface_set_support(&s, &lo, &hi);
    assert_true(lo == -3 && hi == -3);
}

static void test_alpha_cut(void **state)
{
    (void)state;
    double lo, hi;
    fface_set s = parse_ok("Trapezoid 0 2 3 7 0.8");
    assert_int_equal(fface_set_alpha_cut(&s, 0.4, &lo, &hi), FFACE_OK);
    assert_close(lo, 1, 1e-15);
    assert_close(hi, 5, 1e-15);
    assert_int_equal(fface_set_alpha_cut(&s, 0.8, &lo, &hi), FFACE_OK);
    assert_true(lo == 2 && hi == 3);
    assert_int_equal(fface_set_alpha_cut(&s, 0.81, &lo, &hi), FFACE_ENOTFOUND);
    assert_int_equal(fface_set_alpha_cut(&s, 0, &lo, &hi), FFACE_EINVAL);
    assert_int_equal(fface_set_alpha_cut(&s, 1.01, &lo, &hi), FFACE_EINVAL);
    assert_int_equal(fface_set_alpha_cut(&s, NAN, &lo, &hi), FFACE_EINVAL);
    s = parse_ok("Rectangle 1 3 0.5");
    assert_int_equal(fface_set_alpha_cut(&s, 0.3, &lo, &hi), FFACE_OK);
    assert_true(lo == 1 && hi == 3);
    s = parse_ok("Discrete 0 0 1 1 2 0.2 3 0.8 4 0");   /* non-convex: the hull */
    assert_int_equal(fface_set_alpha_cut(&s, 0.5, &lo, &hi), FFACE_OK);
    assert_close(lo, 0.5, 1e-15);
    assert_close(hi, 3.375, 1e-15);
}

static void test_scale_and_shift(void **state)
{
    (void)state;
    fface_set s = parse_ok("Trapezoid 1 2 4 8 0.5"), t;
    assert_int_equal(fface_set_scale(&s, 2.5), FFACE_OK);
    assert_true(s.p[0].x == 2.5 && s.p[3].x == 20 && s.p[1].mu == 0.5);
    assert_int_equal(fface_set_scale(&s, -1), FFACE_OK);   /* mirror: still ordered */
    assert_int_equal(fface_set_validate(&s, NULL), FFACE_OK);
    assert_true(s.p[0].x == -20 && s.p[1].x == -10 && s.p[2].x == -5 && s.p[3].x == -2.5);
    assert_int_equal(fface_set_shift(&s, 20.5), FFACE_OK);
    assert_true(s.p[0].x == 0.5 && s.p[3].x == 18);
    assert_close(fface_set_area(&s), 0.5 * 0.5 * (17.5 + 5), 1e-14);
    t = s;
    assert_int_equal(fface_set_scale(&s, NAN), FFACE_EINVAL);
    assert_int_equal(fface_set_scale(&s, 1e308), FFACE_EINVAL);   /* 18e308 overflows */
    assert_int_equal(fface_set_scale(&s, 1e299), FFACE_EINVAL);   /* 1.8e300: beyond the limit */
    assert_int_equal(fface_set_shift(&s, INFINITY), FFACE_EINVAL);
    assert_true(fface_set_equal(&s, &t));
    fface_set big = parse_ok("Singleton 1e300");
    assert_int_equal(fface_set_shift(&big, 1e300), FFACE_EINVAL);
    assert_int_equal(fface_set_scale(&s, 0), FFACE_OK);
    assert_true(fface_set_area(&s) == 0 && fface_set_membership(&s, 0) == 0.5);
    assert_false(signbit(s.p[0].x));
}

/* ---- Exact areas ---- */

/* The reference table of the issue (computed by hand from the pieces of min and max). */
static void test_area_reference_table(void **state)
{
    (void)state;
    struct {
        const char *a, *b;
        double inter, uni;
    } rows[] = {
        {"Trapezoid 0 1 2 3", "Trapezoid 0 1 2 3", 2, 2},
        {"Trapezoid 0 1 2 3", "Trapezoid 1 2 3 4", 1, 3},
        {"Trapezoid 0 1 2 3", "Trapezoid 2 3 4 5", 0.25, 3.75},
        {"Trapezoid 0 1 2 3", "Trapezoid 3 4 5 6", 0, 4},
        {"Trapezoid 0 0 1 1", "Trapezoid 0 0.5 0.5 1", 0.5, 1},
        {"Trapezoid -100 -50 50 100", "Trapezoid 0 50 100 150", 50, 200},
        {"Trapezoid 10 20 30 40", "Trapezoid 15 20 25 30", 10, 20},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        fface_set a = parse_ok(rows[i].a), b = parse_ok(rows[i].b);
        assert_close(fface_set_area_min(&a, &b), rows[i].inter, 1e-12);
        assert_close(fface_set_area_max(&a, &b), rows[i].uni, 1e-12);
        assert_close(fface_set_area_min(&b, &a), rows[i].inter, 1e-12);
        /* The same sets as 5-point polylines take the general path. */
        fface_point pa[5] = {a.p[0], {0.5 * (a.p[0].x + a.p[1].x), 0.5 * a.p[1].mu}, a.p[1], a.p[2], a.p[3]};
        fface_set ga;
        assert_int_equal(fface_set_polyline(&ga, pa, 5, NULL), FFACE_OK);
        assert_close(fface_set_area_min(&ga, &b), rows[i].inter, 1e-12);
        assert_close(fface_set_area_max(&ga, &b), rows[i].uni, 1e-12);
        double in, un;
        fface_set_areas(&a, &b, &in, &un);
        assert_close(in, rows[i].inter, 1e-12);
        assert_close(un, rows[i].uni, 1e-12);
        fface_set_areas(&ga, &b, NULL, NULL);
    }
}

static void test_area_by_hand(void **state)
{
    (void)state;
    fface_set a = parse_ok("Trapezoid 0 1 2 3 0.5"), b = parse_ok("Trapezoid 0 1 2 3");
    assert_close(fface_set_area(&a), 1, 1e-15);
    assert_close(fface_set_area_min(&a, &b), 1, 1e-15);   /* different heights: A under B */
    assert_close(fface_set_area_max(&a, &b), 2, 1e-15);
    /* Triangle 0 2 4 against a rectangle [1, 5] of height 0.5: min = 0.5 on [1, 3], then the
     * triangle; the crossings at x = 1 and x = 3 (mu = 0.5). */
    fface_set t = parse_ok("Triangle 0 2 4"), r = parse_ok("Rectangle 1 5 0.5");
    assert_close(fface_set_area_min(&t, &r), 0.5 * 2 + 0.25, 1e-15);
    assert_close(fface_set_area_max(&t, &r), 2 + 2 - 1.25, 1e-15);
    assert_close(fface_set_height_min(&t, &r), 0.5, 1e-15);
    /* Polyline with a vertical edge at x = 1 (0.2 -> 0.9) against a flat 0.5 rectangle. */
    fface_set p = parse_ok("Discrete 0 0.2 1 0.2 1 0.9 2 0.9"), q = parse_ok("Rectangle 0 2 0.5");
    assert_close(fface_set_area_min(&p, &q), 0.2 + 0.5, 1e-15);
    assert_close(fface_set_area_max(&p, &q), 0.5 + 0.9, 1e-15);
    assert_close(fface_set_area(&p), 1.1, 1e-15);
    /* Singletons have no area; spikes count for the height of the intersection. */
    fface_set s = parse_ok("Singleton 1.5");
    assert_true(fface_set_area(&s) == 0 && fface_set_area_min(&s, &t) == 0);
    assert_close(fface_set_area_max(&s, &t), 4 * 0.5, 1e-15);
    assert_close(fface_set_height_min(&s, &t), 0.75, 1e-15);
    assert_close(fface_set_height_min(&s, &s), 1, 0);
    /* Consistency of (0,1,2,3) and (2,3,4,5): the edges cross at x = 2.5, mu = 0.5. */
    fface_set u = parse_ok("Trapezoid 0 1 2 3"), v = parse_ok("Trapezoid 2 3 4 5");
    assert_close(fface_set_height_min(&u, &v), 0.5, 1e-15);
    /* Closed crisp intervals that touch at one point are consistent to degree 1. */
    fface_set i1 = parse_ok("Rectangle 0 1"), i2 = parse_ok("Rectangle 1 2");
    assert_true(fface_set_height_min(&i1, &i2) == 1 && fface_set_area_min(&i1, &i2) == 0);
}

/* Properties on random pairs: symmetry, idempotence, bounds, I + U = M(A) + M(B), and agreement of
 * both areas with GSL's adaptive integration of min and max. */
static void check_random_pairs(int polyline, unsigned long seed)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, seed);
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    double worst = 0;
    for (int k = 0; k < NPAIRS; k++) {
        fface_set a = random_set(r, polyline), b = random_set(r, polyline);
        if (k % 4 == 0) {   /* one pair in four overlaps strongly: b is a near copy of a */
            b = a;
            fface_set_shift(&b, gsl_rng_uniform(r) - 0.5);
        }
        double ma = fface_set_area(&a), mb = fface_set_area(&b);
        double in = fface_set_area_min(&a, &b), un = fface_set_area_max(&a, &b);
        double scale = fmax(1, un);
        assert_close(in, fface_set_area_min(&b, &a), 1e-12 * scale);
        assert_close(un, fface_set_area_max(&b, &a), 1e-12 * scale);
        assert_close(fface_set_area_min(&a, &a), ma, 1e-12 * scale);
        assert_close(fface_set_area_max(&a, &a), ma, 1e-12 * scale);
        assert_true(in >= 0 && in <= fmin(ma, mb) + 1e-12 * scale);
        assert_true(un >= fmax(ma, mb) - 1e-12 * scale);
        assert_close(in + un, ma + mb, 1e-12 * scale);
        double gi = gsl_integral(&a, &b, INTEGRAND_MIN, w), gu = gsl_integral(&a, &b, INTEGRAND_MAX, w);
        worst = fmax(worst, fmax(fabs(in - gi), fabs(un - gu)) / scale);
        assert_close(in, gi, 1e-9 * scale);
        assert_close(un, gu, 1e-9 * scale);
        double h = fface_set_height_min(&a, &b);
        assert_true(h <= fmin(fface_set_height(&a), fface_set_height(&b)));
        for (int j = 0; j <= 50; j++) {   /* the supremum bounds the sampled values */
            double x = a.p[0].x + (a.p[a.n - 1].x - a.p[0].x) * j / 50.0;
            assert_true(fmin(fface_set_membership(&a, x), fface_set_membership(&b, x)) <= h + 1e-12);
        }
    }
    print_message("%s: %d pairs, largest |exact - GSL| / max(1, M(A∪B)) = %.3g\n",
                  polyline ? "polylines" : "trapezoids", NPAIRS, worst);
    gsl_integration_workspace_free(w);
    gsl_rng_free(r);
}

static void test_random_trapezoid_pairs(void **state)
{
    (void)state;
    check_random_pairs(0, 1);
}

static void test_random_polyline_pairs(void **state)
{
    (void)state;
    check_random_pairs(1, 2);
}

/* The closed form for trapezoids and the general sweep agree (a redundant collinear point moves a
 * trapezoid to the general path without changing it). */
static void test_fast_path_matches_general_path(void **state)
{
    (void)state;
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 3);
    for (int k = 0; k < NPAIRS; k++) {
        fface_set a = random_trapezoid(r), b = random_trapezoid(r), g;
        if (k % 3 == 0) {
            b = a;
            fface_set_shift(&b, 0.3 * (gsl_rng_uniform(r) - 0.5));
        }
        fface_point p[5] = {a.p[0], a.p[1], {0.5 * (a.p[1].x + a.p[2].x), a.p[1].mu}, a.p[2], a.p[3]};
        assert_int_equal(fface_set_polyline(&g, p, 5, NULL), FFACE_OK);
        double scale = fmax(1, fface_set_area_max(&a, &b));
        assert_close(fface_set_area_min(&a, &b), fface_set_area_min(&g, &b), 1e-12 * scale);
        assert_close(fface_set_area_max(&a, &b), fface_set_area_max(&g, &b), 1e-12 * scale);
    }
    gsl_rng_free(r);
}

int main(void)
{
    gsl_set_error_handler_off();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_constructors_write_explicit_points),
        cmocka_unit_test(test_constructors_reject_bad_arguments),
        cmocka_unit_test(test_polyline_validation),
        cmocka_unit_test(test_parse_every_shape),
        cmocka_unit_test(test_parse_errors),
        cmocka_unit_test(test_constructor_refusals),
        cmocka_unit_test(test_format_shortest_forms),
        cmocka_unit_test(test_format_round_trips_random_sets),
        cmocka_unit_test(test_membership_trapezoid),
        cmocka_unit_test(test_membership_vertical_edges),
        cmocka_unit_test(test_height_support_core),
        cmocka_unit_test(test_alpha_cut),
        cmocka_unit_test(test_scale_and_shift),
        cmocka_unit_test(test_area_reference_table),
        cmocka_unit_test(test_area_by_hand),
        cmocka_unit_test(test_random_trapezoid_pairs),
        cmocka_unit_test(test_random_polyline_pairs),
        cmocka_unit_test(test_fast_path_matches_general_path),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
