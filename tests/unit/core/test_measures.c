/* Unit tests of measures.c: the reference table of the M-measure of resemblance, hand values of
 * every measure, the zero-area conventions, the measure table, and properties on random pairs
 * (against GSL integration for the areas and for the alpha-cut integral).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "random_sets.h"
#include "fuzzyface/fuzzy.h"

enum { NPAIRS = 10000 };

static fface_set set(const char *text)
{
    fface_set s;
    fface_error err;
    if (fface_set_parse(text, &s, &err) != FFACE_OK)
        fail_msg("'%s': %s", text, err.message);
    return s;
}

/* The table: S = M(A∩B)/M(A∪B). */
static void test_resemblance_reference_table(void **state)
{
    (void)state;
    struct {
        const char *a, *b;
        double s;
    } rows[] = {
        {"Trapezoid 0 1 2 3", "Trapezoid 0 1 2 3", 1},
        {"Trapezoid 0 1 2 3", "Trapezoid 1 2 3 4", 1.0 / 3},
        {"Trapezoid 0 1 2 3", "Trapezoid 2 3 4 5", 1.0 / 15},
        {"Trapezoid 0 1 2 3", "Trapezoid 3 4 5 6", 0},
        {"Rectangle 0 1", "Triangle 0 0.5 1", 0.5},
        {"Trapezoid -100 -50 50 100", "Trapezoid 0 50 100 150", 0.25},
        {"Trapezoid 10 20 30 40", "Trapezoid 15 20 25 30", 0.5},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        fface_set a = set(rows[i].a), b = set(rows[i].b);
        assert_close(fface_resemblance(&a, &b), rows[i].s, 1e-12);
        assert_close(fface_resemblance(&b, &a), rows[i].s, 1e-12);
    }
}

static void test_asymmetric_measures_by_hand(void **state)
{
    (void)state;
    /* (10,20,30,40) has area 20, (15,20,25,30) area 10, the intersection 10: B lies inside A. */
    fface_set a = set("Trapezoid 10 20 30 40"), b = set("Trapezoid 15 20 25 30");
    assert_close(fface_satisfiability(&a, &b), 1, 1e-12);    /* M(A∩B)/M(B) */
    assert_close(fface_inclusion(&a, &b), 0.5, 1e-12);       /* M(A∩B)/M(A) */
    assert_close(fface_satisfiability(&b, &a), 0.5, 1e-12);
    /* (0,1,2,3) and (2,3,4,5): intersection 0.25, both areas 2. */
    fface_set c = set("Trapezoid 0 1 2 3"), d = set("Trapezoid 2 3 4 6");
    assert_close(fface_satisfiability(&c, &d), 0.25 / 2.5, 1e-12);
    assert_close(fface_inclusion(&c, &d), 0.25 / 2, 1e-12);
}

static void test_consistency_and_hamming_by_hand(void **state)
{
    (void)state;
    fface_set a = set("Trapezoid 0 1 2 3"), b = set("Trapezoid 2 3 4 5");
    assert_close(fface_consistency(&a, &b), 0.5, 1e-15);
    /* M(|A-B|) = M(A) + M(B) - 2 M(A∩B) = 3.5, so 1 - 3.5 / 4 */
    assert_close(fface_hamming(&a, &b), 0.125, 1e-15);
    fface_set c = set("Trapezoid 0 1 2 3 0.4");
    assert_close(fface_consistency(&a, &c), 0.4, 1e-15);
    assert_close(fface_hamming(&a, &c), 1 - 1.2 / 2.8, 1e-15);
    fface_set far = set("Triangle 10 11 12");
    assert_true(fface_consistency(&a, &far) == 0 && fface_hamming(&a, &far) == 0);
}

/* Hand integrals over alpha (see the comments); the alpha-cuts are written out. */
static void test_alphacut_by_hand(void **state)
{
    (void)state;
    fface_set a = set("Trapezoid 0 1 2 3");
    /* B = (1,2,3,4): |A∩B| = 2 - 2a, |A∪B| = 4 - 2a, integral of (1-a)/(2-a) = 1 - ln 2. */
    fface_set b = set("Trapezoid 1 2 3 4");
    assert_close(fface_alphacut_similarity(&a, &b), 1 - log(2), 1e-12);
    /* B = (2,3,4,5): (1-2a)/(5-2a) on [0, 1/2], then disjoint: 1/2 - 2 ln(5/4). */
    b = set("Trapezoid 2 3 4 5");
    assert_close(fface_alphacut_similarity(&a, &b), 0.5 - 2 * log(1.25), 1e-12);
    /* B = A at half height: cut [2a, 3-2a] inside [a, 3-a] up to a = 1/2: 1 - 1.5 ln 1.5. */
    b = set("Trapezoid 0 1 2 3 0.5");
    assert_close(fface_alphacut_similarity(&a, &b), 1 - 1.5 * log(1.5), 1e-12);
    /* Crisp intervals: every cut is the interval itself. */
    fface_set i1 = set("Rectangle 0 4"), i2 = set("Rectangle 1 5");
    assert_close(fface_alphacut_similarity(&i1, &i2), 3.0 / 5, 1e-15);
    assert_close(fface_alphacut_similarity(&a, &a), 1, 1e-15);
    /* Non-convex: the hull of the cuts of a two-peak polyline against a trapezoid. The hull of
     * (0,0)(1,1)(2,0.5)(3,1)(4,0) is [a, 4-a], that of (0,1,3,4) is [a, 4-a] too: S = 1. */
    fface_set two = set("Discrete 0 0 1 1 2 0.5 3 1 4 0"), t = set("Trapezoid 0 1 3 4");
    assert_close(fface_alphacut_similarity(&two, &t), 1, 1e-12);
}

/* Zero-area sets: the limit for narrow triangles replaces the 0/0 ratio (docs/fuzzy.md). */
static void test_zero_area_conventions(void **state)
{
    (void)state;
    fface_set s1 = set("Singleton 2"), s2 = set("Singleton 2"), s3 = set("Singleton 3");
    fface_set half = set("Discrete 2 0.5"), t = set("Triangle 0 2 4"), r = set("Rectangle 1 3");
    for (size_t i = 0; i < fface_measure_count(); i++) {
        const fface_measure *m = fface_measure_at(i);
        assert_close(m->fn(&s1, &s2), 1, 0);
        assert_close(m->fn(&s1, &s3), 0, 0);
    }
    assert_close(fface_resemblance(&s1, &half), 0.5, 0);
    assert_close(fface_hamming(&s1, &half), 2 * 0.5 / 1.5, 1e-15);
    assert_close(fface_resemblance(&half, &half), 1, 0);   /* not its height 0.5 */
    assert_close(fface_hamming(&half, &half), 1, 0);
    assert_close(fface_satisfiability(&half, &half), 1, 0);
    assert_close(fface_alphacut_similarity(&s1, &half), 0.5, 1e-15);
    /* A singleton against a set with area: the union has area, the intersection none. */
    fface_set s15 = set("Singleton 1.5");
    assert_true(fface_resemblance(&s15, &t) == 0 && fface_inclusion(&t, &s15) == 0);
    /* ... but B = the singleton is satisfied to the degree muA(1.5) = 0.75 (reference area 0). */
    assert_close(fface_satisfiability(&t, &s15), 0.75, 1e-15);
    assert_close(fface_inclusion(&s15, &t), 0.75, 1e-15);
    assert_close(fface_satisfiability(&r, &half), 1, 0);           /* 0.5 / height 0.5 */
    assert_close(fface_satisfiability(&t, &half), 1, 0);
    assert_close(fface_consistency(&s15, &r), 1, 0);
}

static void test_measure_table(void **state)
{
    (void)state;
    const char *names[] = {"resemblance", "satisfiability", "inclusion", "consistency", "hamming", "alphacut"};
    fface_measure_fn fns[] = {fface_resemblance, fface_satisfiability, fface_inclusion,
                              fface_consistency, fface_hamming, fface_alphacut_similarity};
    int symmetric[] = {1, 0, 0, 1, 1, 1};
    assert_int_equal(fface_measure_count(), 6);
    for (size_t i = 0; i < 6; i++) {
        const fface_measure *m = fface_measure_lookup(names[i]);
        assert_non_null(m);
        assert_ptr_equal(m, fface_measure_at(i));
        assert_ptr_equal(m->fn, fns[i]);
        assert_int_equal(m->symmetric, symmetric[i]);
        assert_true(m->formula && strlen(m->formula) > 5);
    }
    assert_ptr_equal(fface_measure_lookup("ReSemblance"), fface_measure_at(0));
    assert_null(fface_measure_lookup("resemblanc"));
    assert_null(fface_measure_lookup("resemblances"));
    assert_null(fface_measure_lookup(""));
    assert_null(fface_measure_lookup(NULL));
    assert_null(fface_measure_at(6));
}

/* Integrand for the alpha-cut check: the ratio of the cut lengths, from fface_set_alpha_cut. */
struct cut_pair {
    const fface_set *a, *b;
};

static double cut_ratio(double alpha, void *params)
{
    const struct cut_pair *c = params;
    double la, ha, lb, hb;
    if (fface_set_alpha_cut(c->a, alpha, &la, &ha) != FFACE_OK ||
        fface_set_alpha_cut(c->b, alpha, &lb, &hb) != FFACE_OK)
        return 0;
    double inter = fmax(0, fmin(ha, hb) - fmax(la, lb)), uni = (ha - la) + (hb - lb) - inter;
    return uni > 0 ? inter / uni : (la == lb ? 1 : 0);
}

/* Difference of two cut ends (0: loA - loB, 1: hiA - hiB, 2: hiA - loB, 3: hiB - loA). */
struct cut_difference {
    const fface_set *a, *b;
    int which;
};

static double end_difference(double alpha, void *params)
{
    const struct cut_difference *d = params;
    double la, ha, lb, hb;
    fface_set_alpha_cut(d->a, alpha, &la, &ha);
    fface_set_alpha_cut(d->b, alpha, &lb, &hb);
    double x[4][2] = {{la, lb}, {ha, hb}, {ha, lb}, {hb, la}};
    return x[d->which][0] - x[d->which][1];
}

static int by_value(const void *x, const void *y)
{
    double u = *(const double *)x, v = *(const double *)y;
    return (u > v) - (u < v);
}

/* The alpha integral by GSL: QAG over pieces where the ratio is smooth, split at the breakpoint
 * levels of both sets and at the levels where two cut ends meet (found by Brent's method on
 * fface_set_alpha_cut), since QAGS alone misjudges its error at those kinks. */
static double gsl_alphacut(const fface_set *a, const fface_set *b, gsl_integration_workspace *w,
                           gsl_root_fsolver *solver)
{
    double top = fmax(fface_set_height(a), fface_set_height(b)), cuts[256];
    size_t n = 0;
    cuts[n++] = 0;
    for (unsigned i = 0; i < a->n; i++)
        cuts[n++] = a->p[i].mu;
    for (unsigned i = 0; i < b->n; i++)
        cuts[n++] = b->p[i].mu;
    qsort(cuts, n, sizeof cuts[0], by_value);
    double hm = fmin(fface_set_height(a), fface_set_height(b));
    size_t levels = n;
    for (size_t k = 0; k + 1 < levels; k++) {
        double lo = cuts[k] + 1e-9, hi = fmin(cuts[k + 1], hm) - 1e-9;
        for (int which = 0; which < 4 && lo < hi; which++) {
            struct cut_difference d = {a, b, which};
            gsl_function fn = {end_difference, &d};
            if (end_difference(lo, &d) * end_difference(hi, &d) >= 0)
                continue;
            gsl_root_fsolver_set(solver, &fn, lo, hi);
            for (int it = 0; it < 100; it++) {
                gsl_root_fsolver_iterate(solver);
                if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver),
                                           0, 1e-15) == GSL_SUCCESS)
                    break;
            }
            cuts[n++] = gsl_root_fsolver_root(solver);
        }
    }
    qsort(cuts, n, sizeof cuts[0], by_value);
    struct cut_pair c = {a, b};
    gsl_function fn = {cut_ratio, &c};
    double total = 0;
    for (size_t k = 0; k + 1 < n; k++) {
        double result, abserr;
        if (cuts[k + 1] > cuts[k]) {
            gsl_integration_qag(&fn, cuts[k], cuts[k + 1], 1e-13, 1e-12, 1000, GSL_INTEG_GAUSS21, w, &result,
                                &abserr);
            total += result;
        }
    }
    return total / top;
}

/* Properties of every measure on random pairs, and the independent checks: GSL integration of |A-B|
 * for hamming, of the cut ratio over alpha for alphacut. */
static void check_random_pairs(int polyline, unsigned long seed)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, seed);
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    gsl_root_fsolver *solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    double worst_cut = 0;
    for (int k = 0; k < NPAIRS; k++) {
        fface_set a = random_set(r, polyline), b = random_set(r, polyline);
        if (k % 4 == 0) {
            b = a;
            fface_set_shift(&b, gsl_rng_uniform(r) - 0.5);
        }
        for (size_t i = 0; i < fface_measure_count(); i++) {
            const fface_measure *m = fface_measure_at(i);
            double ab = m->fn(&a, &b), ba = m->fn(&b, &a), aa = m->fn(&a, &a);
            if (!(ab >= 0 && ab <= 1))
                fail_msg("%s = %.17g out of [0, 1] (pair %d)", m->name, ab, k);
            if (m->symmetric)
                assert_close(ab, ba, 1e-12);
            /* sup min(muA, muA) is the height: the only measure that is not 1 on (A, A). */
            assert_close(aa, m->fn == fface_consistency ? fface_set_height(&a) : 1, 1e-12);
        }
        double s = fface_resemblance(&a, &b), h = fface_hamming(&a, &b);
        assert_close(h, 2 * s / (1 + s), 1e-12);   /* both from I and U: a consistency check */
        if (k % 10 == 0) {   /* the integrations are slower: one pair in ten */
            double total = fface_set_area(&a) + fface_set_area(&b);
            if (total > 0)
                assert_close(h, 1 - gsl_integral(&a, &b, INTEGRAND_ABSDIFF, w) / total, 1e-9);
            double g = gsl_alphacut(&a, &b, w, solver), e = fface_alphacut_similarity(&a, &b);
            worst_cut = fmax(worst_cut, fabs(g - e));
            if (fabs(g - e) > 1e-9)
                fail_msg("alphacut %.17g, GSL %.17g (pair %d)", e, g, k);
        }
    }
    print_message("%s: largest |alphacut - GSL| = %.3g\n", polyline ? "polylines" : "trapezoids", worst_cut);
    gsl_root_fsolver_free(solver);
    gsl_integration_workspace_free(w);
    gsl_rng_free(r);
}

static void test_random_trapezoid_pairs(void **state)
{
    (void)state;
    check_random_pairs(0, 11);
}

static void test_random_polyline_pairs(void **state)
{
    (void)state;
    check_random_pairs(1, 12);
}

/* The asymmetric measures really are asymmetric, and S(A,B) <= both of them. */
/* A copy of s with abscissae times 2^ex and memberships times 2^eh (exact: powers of two). */
static fface_set scaled_copy(const fface_set *s, int ex, int eh)
{
    fface_set t = *s;
    for (unsigned i = 0; i < s->n; i++)
        t.p[i] = (fface_point){ldexp(s->p[i].x, ex), ldexp(s->p[i].mu, eh)};
    return t;
}

/* Sets of subnormal area (issue #16: a tiny trapezoid against itself gave 0.999999998): the ratio
 * measures are invariant under scaling both axes by powers of two, so the tiny pair must give the
 * bits of the same pair at an ordinary scale. */
static void test_tiny_sets_keep_precision(void **state)
{
    (void)state;
    fface_set t;
    assert_int_equal(fface_set_parse("Trapezoid 0 0 2e-300 3e-300 1e-15", &t, NULL), FFACE_OK);
    assert_true(fabs(fface_resemblance(&t, &t) - 1) <= 2 * DBL_EPSILON);
    assert_true(fabs(fface_satisfiability(&t, &t) - 1) <= 2 * DBL_EPSILON);
    assert_true(fabs(fface_hamming(&t, &t) - 1) <= 2 * DBL_EPSILON);
    /* a subnormal height under a huge width: the area (2e-15) is not small, the height's few bits
     * are (CI's fuzzing of fuzz_set found it: the pair is rescaled too; 1e-9, the harness's bound, as the
     * widths' sums round at 1e300) */
    assert_int_equal(fface_set_parse("Trapezoid -1e300 1 9e299 1e300 1e-315", &t, NULL), FFACE_OK);
    assert_true(fabs(fface_resemblance(&t, &t) - 1) <= 1e-9);
    assert_true(fabs(fface_satisfiability(&t, &t) - 1) <= 1e-9);
    assert_true(fabs(fface_inclusion(&t, &t) - 1) <= 1e-9);
    assert_true(fabs(fface_hamming(&t, &t) - 1) <= 1e-9);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 16);
    for (int k = 0; k < 2000; k++) {
        fface_set a = k % 2 ? random_trapezoid(r) : random_polyline(r);
        fface_set b = k % 2 ? random_trapezoid(r) : random_polyline(r);
        /* [-10, 13] times 2^-1000 and heights times 2^-40: areas near 1e-313, subnormal. */
        fface_set ta = scaled_copy(&a, -1000, -40), tb = scaled_copy(&b, -1000, -40);
        fface_set na = scaled_copy(&a, -4, 0), nb = scaled_copy(&b, -4, 0);   /* |x| < 1, normal */
        assert_true(fface_resemblance(&ta, &tb) == fface_resemblance(&na, &nb));
        assert_true(fface_satisfiability(&ta, &tb) == fface_satisfiability(&na, &nb));
        assert_true(fface_inclusion(&ta, &tb) == fface_inclusion(&na, &nb));
        assert_true(fface_hamming(&ta, &tb) == fface_hamming(&na, &nb));
    }
    gsl_rng_free(r);
}

static void test_asymmetry(void **state)
{
    (void)state;
    fface_set a = set("Trapezoid 0 1 2 3"), b = set("Trapezoid 0.5 1.5 4 8 0.6");
    /* M(A) = 2, M(B) = 3: the two ratios of the same intersection differ. */
    assert_close(fface_satisfiability(&a, &b) * 3, fface_satisfiability(&b, &a) * 2, 1e-12);
    assert_true(fface_satisfiability(&b, &a) - fface_satisfiability(&a, &b) > 0.1);
    assert_close(fface_satisfiability(&a, &b), fface_inclusion(&b, &a), 1e-15);
    double s = fface_resemblance(&a, &b);
    assert_true(s <= fface_satisfiability(&a, &b) && s <= fface_inclusion(&a, &b));
}

int main(void)
{
    gsl_set_error_handler_off();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_resemblance_reference_table),
        cmocka_unit_test(test_asymmetric_measures_by_hand),
        cmocka_unit_test(test_consistency_and_hamming_by_hand),
        cmocka_unit_test(test_alphacut_by_hand),
        cmocka_unit_test(test_zero_area_conventions),
        cmocka_unit_test(test_measure_table),
        cmocka_unit_test(test_random_trapezoid_pairs),
        cmocka_unit_test(test_random_polyline_pairs),
        cmocka_unit_test(test_asymmetry),
        cmocka_unit_test(test_tiny_sets_keep_precision),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
