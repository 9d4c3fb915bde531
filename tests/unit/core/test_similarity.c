/* Unit tests of similarity.c: hand-computed similarities of two 3-FAP expressions for every measure
 * and OWA, the greta2007 variant, per-area breakdown, the skip options, properties on a random
 * library (symmetry, diagonal, range, perturbation), matrices, nearest-K, FAP lists.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzzyface/similarity.h"

/* ---- The hand-computed pair ----
 * Every FAP range is [-15, 15], so w = 30 and with divisor 15 a crisp x becomes the trapezoid
 * (x-3, x-1, x+1, x+3): core 2, slopes 2, area (2 + 6)/2 = 4. The fuzzified 0 is Z = (-3,-1,1,3).
 *
 *   A: FAP 19 crisp 2 -> (-1,1,3,5);  FAP 31 given set (0,2,4,6), area 4;  FAP 59 crisp 3 -> (0,2,4,6)
 *   B: FAP 31 given set (1,2,4,5), area (2 + 4)/2 = 3;  FAPs 19 and 59 absent -> Z
 *
 * FAP 19, (-1,1,3,5) vs Z: on [-1,1] min is A's rise (x+1)/2 (area 1), on [1,3] Z's fall (area 1):
 *   M(A∩B) = 2, M(A∪B) = 4 + 4 - 2 = 6. Consistency: both are 1 at x = 1.
 *   Alpha-cuts [-1+2a, 5-2a] and [-3+2a, 3-2a]: |∩| = 4-4a, |∪| = 8-4a,
 *   integral_0^1 (1-a)/(2-a) da = 1 - ln 2.
 * FAP 31, (0,2,4,6) vs (1,2,4,5): B lies under A (at x=1: A 0.5, B 0; at 2 both 1), so
 *   M(A∩B) = M(B) = 3, M(A∪B) = M(A) = 4. Consistency 1.
 *   Cuts [2a, 6-2a] ⊃ [1+a, 5-a]: integral_0^1 (4-2a)/(6-4a) da = (1/8) [2 ln u + u]_2^6
 *   (u = 6-4a) = 1/2 + ln(3)/4.
 * FAP 59, (0,2,4,6) vs Z: min is x/2 on [0,1] (1/4), x/2 on [1,1.5] (0.3125), (3-x)/2 on [1.5,2]
 *   (0.3125) and on [2,3] (1/4): M(A∩B) = 1.125, M(A∪B) = 8 - 1.125 = 6.875. The edges cross at
 *   x = 1.5, height 0.75 = consistency. Cuts [2a, 6-2a] and [-3+2a, 3-2a] meet for a <= 3/4:
 *   integral_0^{3/4} (3-4a)/(9-4a) da = 3/4 - (3/2) ln(3/2). */
#define R19 (1.0 / 3)
#define R31 (3.0 / 4)
#define R59 (9.0 / 55)      /* 1.125 / 6.875 */
#define TOL 1e-12

static fface_fuzzifier fz30;

static void init_fuzzifier(fface_fuzzifier *fz, double lo, double hi)
{
    fface_ranges r;
    for (int k = 0; k <= FFACE_NFAPS; k++) {
        r.lo[k] = lo;
        r.hi[k] = hi;
    }
    fface_fuzzifier_init(fz, &r, 15);
}

static fface_set trap(double a, double b, double c, double d)
{
    fface_set s;
    assert_int_equal(fface_set_trapezoid(&s, a, b, c, d, 1.0, NULL), FFACE_OK);
    return s;
}

static void make_pair(fface_expr *a, fface_expr *b)
{
    fface_set a31 = trap(0, 2, 4, 6), b31 = trap(1, 2, 4, 5);
    assert_int_equal(fface_expr_init(a, "A"), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(a, 19, 2), FFACE_OK);
    assert_int_equal(fface_expr_set_set(a, 31, &a31), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(a, 59, 3), FFACE_OK);
    assert_int_equal(fface_expr_init(b, "B"), FFACE_OK);
    assert_int_equal(fface_expr_set_set(b, 31, &b31), FFACE_OK);
}

static void opts_with(fface_simopts *o, const char *measure, const char *owa)
{
    fface_simopts_default(o);
    o->fuzzifier = &fz30;
    if (measure)
        assert_int_equal(fface_simopts_set_measure(o, measure, NULL), FFACE_OK);
    if (owa)
        assert_int_equal(fface_owa_parse(owa, &o->owa, NULL), FFACE_OK);
}

static double sim_of(const fface_expr *a, const fface_expr *b, const fface_simopts *o)
{
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    assert_non_null(ws);
    double s = -1;
    assert_int_equal(fface_similarity(a, b, o, ws, &s), FFACE_OK);
    fface_sim_workspace_free(ws);
    return s;
}

static void test_per_fap_degrees(void **state)
{
    (void)state;
    fface_expr a, b;
    make_pair(&a, &b);
    fface_simopts o;
    opts_with(&o, NULL, NULL);
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    int faps[FFACE_NFAPS];
    double val[FFACE_NFAPS];
    size_t n = 0;
    assert_int_equal(fface_similarity_faps(&a, &b, &o, ws, faps, val, &n), FFACE_OK);
    assert_int_equal(n, 3);
    assert_int_equal(faps[0], 19);
    assert_int_equal(faps[1], 31);
    assert_int_equal(faps[2], 59);
    assert_close(val[0], R19, TOL);
    assert_close(val[1], R31, TOL);
    assert_close(val[2], R59, TOL);
    fface_sim_workspace_free(ws);
    fface_expr_free(&a);
    fface_expr_free(&b);
}

/* Every measure of the table on the pair, aggregated by the mean (values per FAP 19, 31, 59). */
static void test_each_measure_by_hand(void **state)
{
    (void)state;
    static const struct { const char *name; double f19, f31, f59; } cases[] = {
        {"resemblance", R19, R31, R59},
        {"satisfiability", 2.0 / 4, 3.0 / 3, 1.125 / 4},   /* M(A∩B)/M(B) */
        {"inclusion", 2.0 / 4, 3.0 / 4, 1.125 / 4},        /* M(A∩B)/M(A) */
        {"consistency", 1, 1, 0.75},
        {"hamming", 2 * 2.0 / 8, 2 * 3.0 / 7, 2 * 1.125 / 8}, /* 2 M(A∩B)/(M(A)+M(B)) */
        {"alphacut", 0, 0, 0},                             /* filled below: logarithms */
    };
    fface_expr a, b;
    make_pair(&a, &b);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        double f19 = cases[i].f19, f31 = cases[i].f31, f59 = cases[i].f59;
        if (strcmp(cases[i].name, "alphacut") == 0) {
            f19 = 1 - log(2);
            f31 = 0.5 + log(3) / 4;
            f59 = 0.75 - 1.5 * log(1.5);
        }
        fface_simopts o;
        opts_with(&o, cases[i].name, NULL);
        print_message("measure %s\n", cases[i].name);
        assert_close(sim_of(&a, &b, &o), (f19 + f31 + f59) / 3, 1e-10);
    }
    fface_expr_free(&a);
    fface_expr_free(&b);
}

/* Resemblance degrees sorted decreasingly: 3/4, 1/3, 9/55. */
static void test_each_owa_by_hand(void **state)
{
    (void)state;
    static const struct { const char *owa; double want; } cases[] = {
        {"mean", 823.0 / 1980},          /* (495 + 220 + 108)/660 / 3 */
        {"min", 9.0 / 55},
        {"max", 3.0 / 4},
        /* Q(r) = r^2: w = (1/9, 3/9, 5/9): 3/4*1/9 + 1/3*3/9 + 9/55*5/9 = 1/12 + 1/9 + 1/11 */
        {"quantifier:2", 113.0 / 396},
        /* Max-entropy weights are geometric, (1, h, h^2)/(1+h+h^2); h = 1/2 gives (4/7, 2/7, 1/7),
         * of orness (2*4/7 + 2/7)/2 = 5/7: 3/7 + 2/21 + 9/385 = 632/1155 */
        {"orness:0.7142857142857143", 632.0 / 1155},
        {"weights:0.5,0.3,0.2", 0.5 * 0.75 + 0.3 / 3 + 0.2 * 9.0 / 55},
    };
    fface_expr a, b;
    make_pair(&a, &b);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fface_simopts o;
        opts_with(&o, NULL, cases[i].owa);
        print_message("owa %s\n", cases[i].owa);
        assert_close(sim_of(&a, &b, &o), cases[i].want, 1e-10);
    }
    fface_expr_free(&a);
    fface_expr_free(&b);
}

/* Every measure with every OWA: the per-FAP degrees of test_each_measure_by_hand, sorted
 * decreasingly, dotted with the weights each OWA has for 3 values (derived in
 * test_each_owa_by_hand: mean 1/3 each; max (1,0,0); min (0,0,1); quantifier:2 (1/9,3/9,5/9);
 * orness 5/7 (4/7,2/7,1/7); explicit (0.5,0.3,0.2)). */
static void test_every_measure_with_every_owa(void **state)
{
    (void)state;
    static const char *const owas[] = {"mean", "max", "min", "quantifier:2", "orness:0.7142857142857143",
                                       "weights:0.5,0.3,0.2"};
    static const double w[6][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {1, 0, 0}, {0, 0, 1},
                                   {1.0 / 9, 3.0 / 9, 5.0 / 9}, {4.0 / 7, 2.0 / 7, 1.0 / 7}, {0.5, 0.3, 0.2}};
    const char *measures[] = {"resemblance", "satisfiability", "inclusion", "consistency", "hamming", "alphacut",
                              "greta2007"};
    const double deg[7][3] = {
        {R19, R31, R59},
        {0.5, 1, 0.28125},
        {0.5, 0.75, 0.28125},
        {1, 1, 0.75},
        {0.5, 6.0 / 7, 0.28125},
        {1 - log(2), 0.5 + log(3) / 4, 0.75 - 1.5 * log(1.5)},
        {0.5, 1, 0},   /* test_greta2007_by_hand */
    };
    fface_expr a, b;
    make_pair(&a, &b);
    for (int m = 0; m < 7; m++) {
        double v[3] = {deg[m][0], deg[m][1], deg[m][2]};
        for (int i = 0; i < 3; i++)   /* sort decreasingly */
            for (int j = i + 1; j < 3; j++)
                if (v[j] > v[i]) {
                    double t = v[i];
                    v[i] = v[j];
                    v[j] = t;
                }
        for (int k = 0; k < 6; k++) {
            fface_simopts o;
            opts_with(&o, measures[m], owas[k]);
            double want = w[k][0] * v[0] + w[k][1] * v[1] + w[k][2] * v[2];
            double got = sim_of(&a, &b, &o);
            if (fabs(got - want) > 1e-10)
                fail_msg("%s with %s: %.17g, by hand %.17g", measures[m], owas[k], got, want);
        }
    }
    fface_expr_free(&a);
    fface_expr_free(&b);
}

/* greta2007: membership of B's crisp value (0 when absent, the core centre of a given set) in A's set.
 * FAP 19: mu_(-1,1,3,5)(0) = 1/2; FAP 31: mu_(0,2,4,6)(3) = 1 (B's core [2,4]); FAP 59:
 * mu_(0,2,4,6)(0) = 0. Mean 1/2. */
static void test_greta2007_by_hand(void **state)
{
    (void)state;
    fface_expr a, b;
    make_pair(&a, &b);
    fface_simopts o;
    opts_with(&o, "greta2007", NULL);
    assert_true(o.greta2007);
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    int faps[FFACE_NFAPS];
    double val[FFACE_NFAPS];
    size_t n;
    assert_int_equal(fface_similarity_faps(&a, &b, &o, ws, faps, val, &n), FFACE_OK);
    assert_int_equal(n, 3);
    assert_close(val[0], 0.5, TOL);
    assert_close(val[1], 1.0, TOL);
    assert_close(val[2], 0.0, TOL);
    assert_close(sim_of(&a, &b, &o), 0.5, TOL);

    /* Asymmetry: P gives the set (0,1,5,6) for FAP 31 (core centre 3), Q the crisp 5.5.
     * sim(P,Q) = mu_(0,1,5,6)(5.5) = (6 - 5.5)/1 = 0.5;
     * sim(Q,P) = mu_(2.5,4.5,6.5,8.5)(3) = (3 - 2.5)/2 = 0.25. */
    fface_expr p, q;
    fface_set p31 = trap(0, 1, 5, 6);
    assert_int_equal(fface_expr_init(&p, "P"), FFACE_OK);
    assert_int_equal(fface_expr_set_set(&p, 31, &p31), FFACE_OK);
    assert_int_equal(fface_expr_init(&q, "Q"), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(&q, 31, 5.5), FFACE_OK);
    assert_close(sim_of(&p, &q, &o), 0.5, TOL);
    assert_close(sim_of(&q, &p, &o), 0.25, TOL);
    fface_sim_workspace_free(ws);
    fface_expr_free(&a);
    fface_expr_free(&b);
    fface_expr_free(&p);
    fface_expr_free(&q);
}

static void hand_map(fface_areamap *m)
{
    memset(m, 0, sizeof *m);
    strcpy(m->name, "test");
    m->n_areas = 4;
    strcpy(m->area_name[0], "upper");   /* FAPs 19 and 31 */
    strcpy(m->area_name[1], "mouth");   /* FAP 59 */
    strcpy(m->area_name[2], "nose");    /* no FAP of A or B */
    strcpy(m->area_name[3], "empty");   /* no FAP at all */
    for (int k = 0; k <= FFACE_NFAPS; k++)
        m->area_of_fap[k] = -1;
    m->area_of_fap[19] = m->area_of_fap[31] = 0;
    m->area_of_fap[59] = m->area_of_fap[60] = 1;
    m->area_of_fap[61] = 2;
}

static void test_per_area_breakdown(void **state)
{
    (void)state;
    fface_expr a, b;
    make_pair(&a, &b);
    fface_simopts o;
    opts_with(&o, NULL, NULL);
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    fface_areamap m;
    hand_map(&m);
    double per[FFACE_MAX_AREAS];
    assert_int_equal(fface_similarity_areas(&a, &b, &o, &m, ws, per), FFACE_OK);
    assert_close(per[0], (R19 + R31) / 2, TOL);   /* 13/24 */
    assert_close(per[1], R59, TOL);
    assert_close(per[2], 1.0, TOL);               /* nothing left to compare: 1 */
    assert_close(per[3], 1.0, TOL);
    opts_with(&o, NULL, "min");
    assert_int_equal(fface_similarity_areas(&a, &b, &o, &m, ws, per), FFACE_OK);
    assert_close(per[0], R19, TOL);

    /* The bundled masking map: F1 brows holds 31, F2 upper eyelids 19, F7 upper lip 59. */
    fface_areamap mask;
    fface_error err;
    assert_int_equal(fface_areamap_load_bundled("masking", &mask, &err), FFACE_OK);
    assert_int_equal(mask.n_areas, 8);
    opts_with(&o, NULL, NULL);
    assert_int_equal(fface_similarity_areas(&a, &b, &o, &mask, ws, per), FFACE_OK);
    for (int k = 0; k < 8; k++) {
        double want = k == fface_areamap_index(&mask, "brows")           ? R31
                      : k == fface_areamap_index(&mask, "upper_eyelids") ? R19
                      : k == fface_areamap_index(&mask, "upper_lip")     ? R59
                                                                         : 1.0;
        assert_close(per[k], want, TOL);
    }
    m.n_areas = FFACE_MAX_AREAS + 1;
    assert_int_equal(fface_similarity_areas(&a, &b, &o, &m, ws, per), FFACE_EINVAL);
    assert_int_equal(fface_similarity_areas(&a, &b, &o, NULL, ws, per), FFACE_EINVAL);
    fface_sim_workspace_free(ws);
    fface_expr_free(&a);
    fface_expr_free(&b);
}

/* Crisp entries are fuzzified by the options' fuzzifier: a set stored by an earlier fuzzification
 * with other ranges (what fface_library_fuzzify leaves in the entries) is not used. */
static void test_crisp_uses_opts_fuzzifier(void **state)
{
    (void)state;
    fface_expr a, b;
    make_pair(&a, &b);
    fface_library *lib = fface_library_alloc();
    assert_int_equal(fface_library_add(lib, &a), FFACE_OK);
    fface_fuzzifier wide;
    init_fuzzifier(&wide, -300, 300);
    fface_library_fuzzify(lib, &wide);
    assert_true(lib->expr[0].v[0].set.p[3].x > 40);   /* FAP 19 now wide: 2 + 600/10 */
    fface_simopts o;
    opts_with(&o, NULL, NULL);
    assert_close(sim_of(&lib->expr[0], &b, &o), 823.0 / 1980, TOL);
    fface_library_free(lib);
    fface_expr_free(&a);
    fface_expr_free(&b);
}

static void test_skip_neutral(void **state)
{
    (void)state;
    fface_expr a, b, none1, none2;
    make_pair(&a, &b);
    /* A crisp 0 in both is neutral in both: it does not count (the result stays the 3-FAP mean). */
    assert_int_equal(fface_expr_set_crisp(&a, 20, 0), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(&b, 20, 0), FFACE_OK);
    fface_simopts o;
    opts_with(&o, NULL, NULL);
    assert_close(sim_of(&a, &b, &o), 823.0 / 1980, TOL);
    /* Two expressions with every FAP 0: similarity 1. */
    assert_int_equal(fface_expr_init(&none1, "neutral"), FFACE_OK);
    assert_int_equal(fface_expr_init(&none2, "zeros"), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(&none2, 3, 0), FFACE_OK);
    assert_close(sim_of(&none1, &none2, &o), 1.0, TOL);
    /* Without the skip, every FAP 3..68 but the 27 unused ones is compared (39 FAPs): the 36 that
     * are Z in both have resemblance 1. (823/660 + 36) / 39. */
    o.skip_neutral = 0;
    assert_close(sim_of(&a, &b, &o), (823.0 / 660 + 36) / 39, TOL);
    assert_close(sim_of(&none1, &none2, &o), 1.0, TOL);
    fface_expr_free(&a);
    fface_expr_free(&b);
    fface_expr_free(&none1);
    fface_expr_free(&none2);
}

/* FAP 48 (head pitch) is on the never-used list. Compared, crisp 5 -> (2,4,6,8) against Z: A rises
 * (x-2)/2, Z falls (3-x)/2, they cross at x = 2.5 at height 1/4: M(A∩B) = 1/2 * 1 * 1/4 = 1/8,
 * M(A∪B) = 8 - 1/8: resemblance 1/63. */
static void test_skip_unused(void **state)
{
    (void)state;
    fface_expr a, b;
    make_pair(&a, &b);
    assert_int_equal(fface_expr_set_crisp(&a, 48, 5), FFACE_OK);
    fface_simopts o;
    opts_with(&o, NULL, NULL);
    assert_true(o.unused[48]);
    assert_false(o.unused[31]);
    assert_close(sim_of(&a, &b, &o), 823.0 / 1980, TOL);
    o.skip_unused = 0;
    assert_close(sim_of(&a, &b, &o), (823.0 / 660 + 1.0 / 63) / 4, TOL);
    /* A user list: leaving out 31 as well gives the mean of 1/3 and 9/55. */
    o.skip_unused = 1;
    assert_int_equal(fface_fapset_parse("31 48", NULL, o.unused, NULL), FFACE_OK);
    assert_close(sim_of(&a, &b, &o), (R19 + R59) / 2, TOL);
    fface_expr_free(&a);
    fface_expr_free(&b);
}

static void test_truncation(void **state)
{
    (void)state;
    assert_close(fface_similarity_truncate(0.3, 4), 0.3, 0);
    assert_close(fface_similarity_truncate(823.0 / 1980, 4), 0.4156, 0);   /* 0.41565..., not 0.4157 */
    assert_close(fface_similarity_truncate(0.99999, 4), 0.9999, 0);
    assert_close(fface_similarity_truncate(1.0, 4), 1.0, 0);
    assert_close(fface_similarity_truncate(0.123456, 0), 0.123456, 0);    /* no decimals: as it is */
    assert_true(isnan(fface_similarity_truncate(NAN, 4)));
    assert_close(fface_similarity_round(0.123456, -1), 0.123456, 0);
    assert_true(isinf(fface_similarity_round(INFINITY, 2)));
    assert_close(fface_similarity_round(-0.125, 2), -0.13, 1e-15);         /* halves away from zero */
    assert_close(fface_similarity_truncate(0.123456, 2), 0.12, 0);
    assert_close(fface_similarity_truncate(0.123456, 0), 0.123456, 0);
    fface_expr a, b;
    make_pair(&a, &b);
    fface_simopts o;
    opts_with(&o, NULL, NULL);
    o.truncate_decimals = 4;
    assert_close(sim_of(&a, &b, &o), 0.4156, 0);
    fface_expr_free(&a);
    fface_expr_free(&b);
}

/* ---- Properties on a random library ---- */

#define NLIB 24

/* FAPs an expression may carry: 3..68 without the never-used ones. */
static size_t usable_faps(int *faps)
{
    fface_simopts o;
    fface_simopts_default(&o);
    size_t n = 0;
    for (int k = FFACE_FAP_FIRST; k <= FFACE_NFAPS; k++)
        if (!o.unused[k])
            faps[n++] = k;
    return n;
}

/* Expression i: 10..25 FAPs, crisp values in [-200, 200] (range w = 400), every fourth FAP a given
 * trapezoid of random widths. */
static void random_expr(gsl_rng *rng, int i, fface_expr *e)
{
    int pool[FFACE_NFAPS];
    size_t np = usable_faps(pool);
    char name[16];
    snprintf(name, sizeof name, "e%02d", i);
    assert_int_equal(fface_expr_init(e, name), FFACE_OK);
    size_t want = 10 + gsl_rng_uniform_int(rng, 16);
    for (size_t k = 0; k < want; k++) {
        size_t pick = k + gsl_rng_uniform_int(rng, np - k);   /* partial Fisher-Yates */
        int fap = pool[pick];
        pool[pick] = pool[k];
        pool[k] = fap;
        double x = -200 + 400 * gsl_rng_uniform(rng);
        if (k % 4 == 3) {
            double c = 5 + 20 * gsl_rng_uniform(rng), s = 5 + 30 * gsl_rng_uniform(rng);
            fface_set set = trap(x - c - s, x - c, x + c, x + c + s);
            assert_int_equal(fface_expr_set_set(e, fap, &set), FFACE_OK);
        } else {
            assert_int_equal(fface_expr_set_crisp(e, fap, x), FFACE_OK);
        }
    }
}

typedef struct lib_fixture {
    fface_expr e[NLIB];
    fface_fuzzifier fz;
} lib_fixture;

static int lib_setup(void **state)
{
    lib_fixture *f = calloc(1, sizeof *f);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 20070101);
    for (int i = 0; i < NLIB; i++)
        random_expr(rng, i, &f->e[i]);
    gsl_rng_free(rng);
    init_fuzzifier(&f->fz, -200, 200);
    *state = f;
    return 0;
}

static int lib_teardown(void **state)
{
    lib_fixture *f = *state;
    for (int i = 0; i < NLIB; i++)
        fface_expr_free(&f->e[i]);
    free(f);
    return 0;
}

static void test_properties(void **state)
{
    lib_fixture *f = *state;
    static const char *const owas[] = {"mean", "min", "max", "quantifier:0.5", "orness:0.3"};
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    size_t nm = fface_measure_count();
    for (size_t m = 0; m <= nm; m++) {              /* m == nm: greta2007 */
        for (size_t w = 0; w < sizeof owas / sizeof owas[0]; w++) {
            fface_simopts o;
            fface_simopts_default(&o);
            o.fuzzifier = &f->fz;
            assert_int_equal(fface_simopts_set_measure(&o, m < nm ? fface_measure_at(m)->name : "greta2007", NULL),
                             FFACE_OK);
            assert_int_equal(fface_owa_parse(owas[w], &o.owa, NULL), FFACE_OK);
            int symmetric = m < nm && fface_measure_at(m)->symmetric;
            for (int i = 0; i < NLIB; i++) {
                double self;
                assert_int_equal(fface_similarity(&f->e[i], &f->e[i], &o, ws, &self), FFACE_OK);
                /* greta2007 on a given set: its core centre has membership 1 too. */
                assert_close(self, 1.0, 1e-12);
                for (int j = 0; j < NLIB; j++) {
                    double sij, sji;
                    assert_int_equal(fface_similarity(&f->e[i], &f->e[j], &o, ws, &sij), FFACE_OK);
                    assert_int_equal(fface_similarity(&f->e[j], &f->e[i], &o, ws, &sji), FFACE_OK);
                    if (!(sij >= 0 && sij <= 1))
                        fail_msg("%s vs %s, measure %zu, owa %s: %.17g", f->e[i].name, f->e[j].name, m, owas[w], sij);
                    if (symmetric)
                        assert_close(sij, sji, 1e-12);
                }
            }
        }
    }
    fface_sim_workspace_free(ws);
}

/* Shift every value of e by a fraction of the range width 400 in [lo, hi], random sign. */
static void perturbed(gsl_rng *rng, const fface_expr *e, double lo, double hi, fface_expr *out)
{
    assert_int_equal(fface_expr_copy(out, e), FFACE_OK);
    for (size_t k = 0; k < out->n; k++) {
        double d = 400 * (lo + (hi - lo) * gsl_rng_uniform(rng)) * (gsl_rng_uniform(rng) < 0.5 ? -1 : 1);
        const fface_fapvalue v = out->v[k];   /* a copy: the setters replace the entry */
        if (v.kind == FFACE_VALUE_SET) {
            fface_set s = v.set;
            assert_int_equal(fface_set_shift(&s, d), FFACE_OK);
            assert_int_equal(fface_expr_set_set(out, v.fap, &s), FFACE_OK);
        } else {
            assert_int_equal(fface_expr_set_crisp(out, v.fap, v.value + d), FFACE_OK);
        }
    }
}

/* A mild copy moves each FAP by 1-3 % of its range, a strong one by 12-20 %: for every measure the
 * per-FAP degree falls with the shift, so the mild copy is more similar. */
static void test_perturbation(void **state)
{
    lib_fixture *f = *state;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 42);
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    size_t nm = fface_measure_count();
    for (int i = 0; i < NLIB; i++) {
        fface_expr mild, strong;
        perturbed(rng, &f->e[i], 0.01, 0.03, &mild);
        perturbed(rng, &f->e[i], 0.12, 0.20, &strong);
        for (size_t m = 0; m <= nm; m++) {
            fface_simopts o;
            fface_simopts_default(&o);
            o.fuzzifier = &f->fz;
            fface_simopts_set_measure(&o, m < nm ? fface_measure_at(m)->name : "greta2007", NULL);
            double sm, ss;
            assert_int_equal(fface_similarity(&f->e[i], &mild, &o, ws, &sm), FFACE_OK);
            assert_int_equal(fface_similarity(&f->e[i], &strong, &o, ws, &ss), FFACE_OK);
            if (!(sm > ss))
                fail_msg("%s, measure %zu: mild %g <= strong %g", f->e[i].name, m, sm, ss);
        }
        fface_expr_free(&mild);
        fface_expr_free(&strong);
    }
    fface_sim_workspace_free(ws);
    gsl_rng_free(rng);
}

/* ---- Matrices ---- */

typedef struct collected {
    size_t calls, next_row, ncols, stop_at;
    int n_areas;
    double *sim, *areas;   /* nrows * ncols, and * n_areas */
} collected;

static int collect_row(const fface_sim_row *row, void *user)
{
    collected *c = user;
    assert_int_equal(row->row, c->next_row);   /* in order, one at a time */
    assert_int_equal(row->ncols, c->ncols);
    assert_int_equal(row->n_areas, c->n_areas);
    memcpy(c->sim + row->row * c->ncols, row->sim, c->ncols * sizeof(double));
    if (c->n_areas)
        memcpy(c->areas + row->row * c->ncols * (size_t)c->n_areas, row->areas,
               c->ncols * (size_t)c->n_areas * sizeof(double));
    c->next_row++;
    c->calls++;
    return c->calls == c->stop_at ? 42 : 0;
}

static void test_matrix_matches_pairs(void **state)
{
    lib_fixture *f = *state;
    const fface_expr *rows[NLIB];
    for (int i = 0; i < NLIB; i++)
        rows[i] = &f->e[i];
    fface_simopts o;
    fface_simopts_default(&o);
    o.fuzzifier = &f->fz;
    fface_areamap m;
    hand_map(&m);
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    for (int threads = 1; threads <= 3; threads++) {
        collected c = {0, 0, NLIB - 4, 0, m.n_areas, calloc(NLIB * NLIB, sizeof(double)),
                       calloc(NLIB * NLIB * (size_t)m.n_areas, sizeof(double))};
        fface_error err;
        /* Columns: a different set (the last NLIB - 4 expressions) than the rows. */
        assert_int_equal(fface_similarity_matrix(rows, NLIB, rows + 4, NLIB - 4, &o, &m, threads, collect_row, &c, &err),
                         FFACE_OK);
        assert_int_equal(c.calls, NLIB);
        for (int i = 0; i < NLIB; i++)
            for (int j = 0; j < NLIB - 4; j++) {
                double s, per[FFACE_MAX_AREAS];
                assert_int_equal(fface_similarity(rows[i], rows[j + 4], &o, ws, &s), FFACE_OK);
                assert_int_equal(fface_similarity_areas(rows[i], rows[j + 4], &o, &m, ws, per), FFACE_OK);
                assert_true(c.sim[i * (NLIB - 4) + j] == s);   /* the same computation: bit-equal */
                for (int k = 0; k < m.n_areas; k++)
                    assert_true(c.areas[(i * (NLIB - 4) + j) * (size_t)m.n_areas + k] == per[k]);
            }
        free(c.sim);
        free(c.areas);
    }
    fface_sim_workspace_free(ws);
}

static void test_matrix_stops_and_fails(void **state)
{
    lib_fixture *f = *state;
    const fface_expr *rows[NLIB];
    for (int i = 0; i < NLIB; i++)
        rows[i] = &f->e[i];
    fface_simopts o;
    fface_simopts_default(&o);
    o.fuzzifier = &f->fz;
    fface_error err;
    for (int threads = 1; threads <= 2; threads++) {
        /* The callback's non-zero value stops the run and comes back; no row after it is delivered. */
        collected c = {0, 0, NLIB, 4, 0, calloc(NLIB * NLIB, sizeof(double)), NULL};
        assert_int_equal(fface_similarity_matrix(rows, NLIB, rows, NLIB, &o, NULL, threads, collect_row, &c, &err), 42);
        assert_int_equal(c.calls, 4);
        free(c.sim);
    }
    /* Explicit weights for 2 values cannot aggregate 10..25 FAPs: the first pair fails. */
    assert_int_equal(fface_owa_parse("weights:0.6,0.4", &o.owa, NULL), FFACE_OK);
    collected c = {0, 0, NLIB, 0, 0, calloc(NLIB * NLIB, sizeof(double)), NULL};
    assert_int_equal(fface_similarity_matrix(rows, NLIB, rows, NLIB, &o, NULL, 2, collect_row, &c, &err), FFACE_EINVAL);
    assert_int_equal(c.calls, 0);
    assert_non_null(strstr(err.message, "similarity of 'e00' and 'e00'"));
    assert_non_null(strstr(err.message, "OWA"));
    free(c.sim);
    /* Bad arguments. */
    fface_simopts_default(&o);
    assert_int_equal(fface_similarity_matrix(rows, NLIB, rows, NLIB, &o, NULL, 1, collect_row, &c, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "fuzzifier"));
    o.fuzzifier = &f->fz;
    assert_int_equal(fface_similarity_matrix(rows, NLIB, rows, NLIB, &o, NULL, 1, NULL, &c, &err), FFACE_EINVAL);
    assert_int_equal(fface_similarity_matrix(NULL, 3, rows, NLIB, &o, NULL, 1, collect_row, &c, &err), FFACE_EINVAL);
    assert_int_equal(fface_similarity_matrix(rows, NLIB, NULL, 2, &o, NULL, 1, collect_row, &c, &err), FFACE_EINVAL);
    assert_int_equal(fface_similarity_matrix(rows, NLIB, rows, NLIB, NULL, NULL, 1, collect_row, &c, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "similarity matrix: NULL argument");
    /* an area map of more areas than any can hold, or fewer than none */
    fface_areamap big;
    hand_map(&big);
    big.n_areas = FFACE_MAX_AREAS + 1;
    assert_int_equal(fface_similarity_matrix(rows, NLIB, rows, NLIB, &o, &big, 1, collect_row, &c, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "area map with 17 areas");
    big.n_areas = -1;
    assert_int_equal(fface_similarity_matrix(rows, NLIB, rows, NLIB, &o, &big, 1, collect_row, &c, &err), FFACE_EINVAL);
    double per[FFACE_MAX_AREAS];
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    assert_int_equal(fface_similarity_areas(rows[0], rows[1], &o, &big, ws, per), FFACE_EINVAL);
    assert_int_equal(fface_similarity_areas(rows[0], rows[1], &o, NULL, ws, per), FFACE_EINVAL);
    assert_int_equal(fface_similarity_areas(rows[0], rows[1], &o, NULL, NULL, per), FFACE_EINVAL);
    hand_map(&big);
    assert_int_equal(fface_similarity_areas(rows[0], rows[1], &o, &big, ws, NULL), FFACE_EINVAL);
    fface_sim_workspace_free(ws);
    /* An empty matrix calls nothing and succeeds. */
    assert_int_equal(fface_similarity_matrix(NULL, 0, rows, NLIB, &o, NULL, 0, collect_row, &c, &err), FFACE_OK);
}

/* The callback runs on the calling thread only (fface_sim_row_fn's contract): a thread-local flag
 * set here is seen in every call, with several threads and over several chunks of rows. */
static _Thread_local int on_calling_thread;

static int caller_row(const fface_sim_row *row, void *user)
{
    collected *c = user;
    if (!on_calling_thread)
        return 7;
    return collect_row(row, c);
}

static void test_matrix_delivers_on_calling_thread(void **state)
{
    lib_fixture *f = *state;
    enum { REPEAT = 20, N = NLIB * REPEAT };   /* 480 rows: blocks of 16, two chunks with 2 threads */
    const fface_expr *rows[N];
    for (int i = 0; i < N; i++)
        rows[i] = &f->e[i % NLIB];
    fface_simopts o;
    fface_simopts_default(&o);
    o.fuzzifier = &f->fz;
    on_calling_thread = 1;
    collected one = {0, 0, NLIB, 0, 0, calloc((size_t)N * NLIB, sizeof(double)), NULL};
    fface_error err;
    assert_int_equal(fface_similarity_matrix(rows, N, rows, NLIB, &o, NULL, 1, caller_row, &one, &err), FFACE_OK);
    for (int threads = 2; threads <= 4; threads++) {
        collected c = {0, 0, NLIB, 0, 0, calloc((size_t)N * NLIB, sizeof(double)), NULL};
        assert_int_equal(fface_similarity_matrix(rows, N, rows, NLIB, &o, NULL, threads, caller_row, &c, &err), FFACE_OK);
        assert_int_equal(c.calls, N);
        assert_memory_equal(c.sim, one.sim, (size_t)N * NLIB * sizeof(double));
        /* Row 300 lies in the second chunk: stopping there delivers nothing after it. */
        collected s = {0, 0, NLIB, 300, 0, calloc((size_t)N * NLIB, sizeof(double)), NULL};
        assert_int_equal(fface_similarity_matrix(rows, N, rows, NLIB, &o, NULL, threads, caller_row, &s, &err), 42);
        assert_int_equal(s.calls, 300);
        free(s.sim);
        free(c.sim);
    }
    on_calling_thread = 0;
    free(one.sim);
}

static void test_nearest(void **state)
{
    (void)state;
    const double sim[] = {0.2, 0.9, 0.5, 0.9, 0.1, 0.5};
    size_t idx[6];
    assert_int_equal(fface_similarity_nearest(sim, 6, 3, (size_t)-1, idx), 3);
    assert_int_equal(idx[0], 1);   /* tie 0.9: lower index first */
    assert_int_equal(idx[1], 3);
    assert_int_equal(idx[2], 2);
    assert_int_equal(fface_similarity_nearest(sim, 6, 3, 1, idx), 3);
    assert_int_equal(idx[0], 3);
    assert_int_equal(idx[1], 2);
    assert_int_equal(idx[2], 5);
    assert_int_equal(fface_similarity_nearest(sim, 6, 10, 3, idx), 5);   /* k beyond n */
    const size_t want[] = {1, 2, 5, 0, 4};
    for (size_t i = 0; i < 5; i++)
        assert_int_equal(idx[i], want[i]);
    assert_int_equal(fface_similarity_nearest(sim, 6, 0, (size_t)-1, idx), 0);
    assert_int_equal(fface_similarity_nearest(sim, 1, 4, 0, idx), 0);
}

/* The fast path must print exactly what printf prints, ties and all. */
static void test_format_matches_printf(void **state)
{
    (void)state;
    char want[64], got[64];
    static const double special[] = {0, -0.0, 1, 0.5, 0.125, 0.00005, 0.99995, 0.41565656565656567, 2.5,
                                     -0.00001, 1e-300, 123456.789, 1e10, 0.1 + 0.2};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
        for (int d = 0; d <= 10; d++) {
            int lw = snprintf(want, sizeof want, "%.*f", d, special[i]);
            int lg = fface_similarity_format(special[i], d, got, sizeof got);
            if (lw != lg || strcmp(want, got) != 0)
                fail_msg("%.17g with %d decimals: '%s', printf '%s'", special[i], d, got, want);
        }
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    for (int i = 0; i < 200000; i++) {
        double x = gsl_rng_uniform(rng);
        if (i % 4 == 1)
            x = floor(x * 1e4) / 1e4 + 0.00005;   /* near the ties of 4 decimals */
        else if (i % 4 == 2)
            x = (x - 0.5) * 2000;
        int d = (int)(i % 9);
        snprintf(want, sizeof want, "%.*f", d, x);
        fface_similarity_format(x, d, got, sizeof got);
        if (strcmp(want, got) != 0)
            fail_msg("%.17g with %d decimals: '%s', printf '%s'", x, d, got, want);
    }
    gsl_rng_free(rng);
    /* A short buffer goes through snprintf, which truncates. */
    char small[4];
    assert_int_equal(fface_similarity_format(0.4157, 4, small, sizeof small), 6);
    assert_string_equal(small, "0.4");
}

/* ---- Options ---- */

static void test_fapset_parse(void **state)
{
    (void)state;
    unsigned char mask[FFACE_NFAPS + 1];
    fface_error err;
    assert_int_equal(fface_fapset_parse("# comment 99\n3,5-7  68\n\t12 # tail 0\n", "l.txt", mask, &err), FFACE_OK);
    int count = 0;
    for (int k = 0; k <= FFACE_NFAPS; k++)
        count += mask[k];
    assert_int_equal(count, 6);
    assert_true(mask[3] && mask[5] && mask[6] && mask[7] && mask[12] && mask[68]);
    memset(mask, 7, sizeof mask);
    assert_int_equal(fface_fapset_parse("", NULL, mask, &err), FFACE_OK);
    assert_int_equal(mask[10], 0);

    static const struct { const char *text; int code; long line; } bad[] = {
        {"3 x4", FFACE_EPARSE, 1}, {"\n\n5-", FFACE_EPARSE, 3}, {"7-9-11", FFACE_EPARSE, 1},
        {"-3", FFACE_EPARSE, 1},   {"1.5", FFACE_EPARSE, 1},     {"0", FFACE_ERANGE, 1},
        {"\n69", FFACE_ERANGE, 2}, {"10-5", FFACE_ERANGE, 1},    {"99999999999", FFACE_EPARSE, 1},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        memset(mask, 9, sizeof mask);
        assert_int_equal(fface_fapset_parse(bad[i].text, "l.txt", mask, &err), bad[i].code);
        assert_int_equal(err.line, bad[i].line);
        assert_string_equal(err.file, "l.txt");
        assert_int_equal(mask[3], 9);   /* untouched on failure */
    }
    assert_int_equal(fface_fapset_parse("3 x4", NULL, mask, &err), FFACE_EPARSE);
    assert_non_null(strstr(err.message, "'x4'"));
    /* a number ends at any separator: tab, return, comma, newline, comment, end */
    assert_int_equal(fface_fapset_parse("3\t4\r\n5,6#x\n7-8\t9-10\r11-12,13-14#y\n15", NULL, mask, &err), FFACE_OK);
    for (int k = 1; k <= FFACE_NFAPS; k++)
        assert_int_equal(mask[k], k >= 3 && k <= 15);
    /* a token cut to 40 characters in the message; a range whose end is no number */
    char junk[80];
    memset(junk, 'j', 60);
    junk[60] = '\0';
    junk[0] = '3';
    assert_int_equal(fface_fapset_parse(junk, NULL, mask, &err), FFACE_EPARSE);
    assert_non_null(strstr(err.message, "found '3jjjjjjjjjjjjjjjjjjjjjjjjjjjjjjjjjjjjjjj'"));
    assert_int_equal(fface_fapset_parse("5-x", NULL, mask, &err), FFACE_EPARSE);
    assert_non_null(strstr(err.message, "found '5-x'"));
    assert_int_equal(fface_fapset_parse(NULL, NULL, mask, &err), FFACE_OK);
}

/* The shipped list and the built-in default are the same 27 FAPs of MODEL.md §3. */
static void test_unused_list(void **state)
{
    (void)state;
    char path[1024];
    fface_simopts def, o;
    fface_simopts_default(&def);
    int count = 0;
    for (int k = 0; k <= FFACE_NFAPS; k++)
        count += def.unused[k];
    assert_int_equal(count, 27);
    const int listed[] = {14, 15, 16, 23, 30, 39, 40, 43, 50, 63, 68};
    for (size_t i = 0; i < sizeof listed / sizeof listed[0]; i++)
        assert_true(def.unused[listed[i]]);
    assert_false(def.unused[17] || def.unused[22] || def.unused[41] || def.unused[62]);
    fface_simopts_default(&o);
    memset(o.unused, 0, sizeof o.unused);
    fface_error err;
    assert_int_equal(fface_simopts_load_unused(&o, fface_test_src("datasets/unused-faps.txt", path, sizeof path), &err),
                     FFACE_OK);
    assert_memory_equal(o.unused, def.unused, sizeof def.unused);

    assert_int_equal(fface_simopts_load_unused(&o, "/nonexistent/unused.txt", &err), FFACE_EIO);
    assert_string_equal(err.file, "/nonexistent/unused.txt");
    const char bad[] = "14 15\n16 seventeen\n";
    char tmp[256];
    assert_non_null(fface_test_tmpfile(bad, sizeof bad - 1, tmp, sizeof tmp));
    assert_int_equal(fface_simopts_load_unused(&o, tmp, &err), FFACE_EPARSE);
    assert_int_equal(err.line, 2);
    assert_memory_equal(o.unused, def.unused, sizeof def.unused);   /* unchanged */
    unlink(tmp);
    const char nul[] = "14\0 15";
    assert_non_null(fface_test_tmpfile(nul, sizeof nul - 1, tmp, sizeof tmp));
    assert_int_equal(fface_simopts_load_unused(&o, tmp, &err), FFACE_EPARSE);
    unlink(tmp);
    /* A file beyond the 64 KiB limit is refused rather than read on. */
    size_t big = 70000;
    char *text = malloc(big);
    memset(text, ' ', big);
    assert_non_null(fface_test_tmpfile(text, big, tmp, sizeof tmp));
    assert_int_equal(fface_simopts_load_unused(&o, tmp, &err), FFACE_ERANGE);
    unlink(tmp);
    free(text);
}

static void test_set_measure(void **state)
{
    (void)state;
    fface_simopts o;
    fface_simopts_default(&o);
    assert_null(o.measure);
    assert_false(o.greta2007);
    assert_true(o.skip_neutral && o.skip_unused);
    assert_int_equal(o.owa.kind, FFACE_OWA_MEAN);
    assert_int_equal(o.truncate_decimals, 0);
    fface_error err;
    assert_int_equal(fface_simopts_set_measure(&o, "greta2007", &err), FFACE_OK);
    assert_true(o.greta2007);
    assert_int_equal(fface_simopts_set_measure(&o, "consistency", &err), FFACE_OK);
    assert_false(o.greta2007);
    assert_string_equal(o.measure->name, "consistency");
    assert_int_equal(fface_simopts_set_measure(&o, "cosine", &err), FFACE_ENOTFOUND);
    assert_non_null(strstr(err.message, "'cosine'"));
    assert_non_null(strstr(err.message, "resemblance"));
    assert_non_null(strstr(err.message, "greta2007"));
    assert_string_equal(o.measure->name, "consistency");   /* unchanged */
    assert_int_equal(fface_simopts_set_measure(&o, NULL, &err), FFACE_EINVAL);
}

static void test_errors(void **state)
{
    (void)state;
    fface_expr a, b;
    make_pair(&a, &b);
    fface_simopts o;
    fface_simopts_default(&o);   /* no fuzzifier */
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    double s = -1;
    assert_int_equal(fface_similarity(&a, &b, &o, ws, &s), FFACE_EINVAL);
    assert_non_null(strstr(fface_sim_workspace_error(ws), "fuzzifier"));
    o.fuzzifier = &fz30;
    assert_int_equal(fface_similarity(&a, &b, &o, ws, &s), FFACE_OK);
    assert_string_equal(fface_sim_workspace_error(ws), "");
    assert_int_equal(fface_owa_parse("weights:0.5,0.5", &o.owa, NULL), FFACE_OK);
    assert_int_equal(fface_similarity(&a, &b, &o, ws, &s), FFACE_EINVAL);   /* 3 FAPs, 2 weights */
    assert_non_null(strstr(fface_sim_workspace_error(ws), "3 values"));
    assert_int_equal(fface_similarity(NULL, &b, &o, ws, &s), FFACE_EINVAL);
    assert_int_equal(fface_similarity(&a, &b, &o, NULL, &s), FFACE_EINVAL);
    assert_string_equal(fface_sim_workspace_error(NULL), "");
    fface_sim_workspace_free(ws);
    fface_sim_workspace_free(NULL);
    fface_expr_free(&a);
    fface_expr_free(&b);
}

/* A hand-made expression that breaks the contract (FAP 31 seventy times) is refused, not overrun. */
static void test_broken_expression(void **state)
{
    (void)state;
    fface_expr bad, fine;
    bad.name = "bad";
    bad.source = bad.notes = NULL;
    bad.n = 70;
    bad.v = calloc(70, sizeof *bad.v);
    for (size_t k = 0; k < 70; k++) {
        bad.v[k].fap = 31;
        bad.v[k].kind = FFACE_VALUE_CRISP;
        bad.v[k].value = 5;
    }
    assert_int_equal(fface_expr_init(&fine, "fine"), FFACE_OK);
    fface_simopts o;
    opts_with(&o, NULL, NULL);
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    double s;
    assert_int_equal(fface_similarity(&bad, &fine, &o, ws, &s), FFACE_EINVAL);
    assert_non_null(strstr(fface_sim_workspace_error(ws), "70 entries"));
    const fface_expr *rows[2] = {&bad, &fine};
    collected c = {0, 0, 2, 0, 0, calloc(4, sizeof(double)), NULL};
    fface_error err;
    assert_int_equal(fface_similarity_matrix(rows, 2, rows, 2, &o, NULL, 1, collect_row, &c, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "not sorted or repeat a FAP"));
    free(c.sim);
    free(bad.v);
    fface_sim_workspace_free(ws);
    fface_expr_free(&fine);
}

int main(void)
{
    init_fuzzifier(&fz30, -15, 15);
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_per_fap_degrees),
        cmocka_unit_test(test_each_measure_by_hand),
        cmocka_unit_test(test_each_owa_by_hand),
        cmocka_unit_test(test_every_measure_with_every_owa),
        cmocka_unit_test(test_greta2007_by_hand),
        cmocka_unit_test(test_per_area_breakdown),
        cmocka_unit_test(test_crisp_uses_opts_fuzzifier),
        cmocka_unit_test(test_skip_neutral),
        cmocka_unit_test(test_skip_unused),
        cmocka_unit_test(test_truncation),
        cmocka_unit_test_setup_teardown(test_properties, lib_setup, lib_teardown),
        cmocka_unit_test_setup_teardown(test_perturbation, lib_setup, lib_teardown),
        cmocka_unit_test_setup_teardown(test_matrix_matches_pairs, lib_setup, lib_teardown),
        cmocka_unit_test_setup_teardown(test_matrix_stops_and_fails, lib_setup, lib_teardown),
        cmocka_unit_test_setup_teardown(test_matrix_delivers_on_calling_thread, lib_setup, lib_teardown),
        cmocka_unit_test(test_nearest),
        cmocka_unit_test(test_format_matches_printf),
        cmocka_unit_test(test_fapset_parse),
        cmocka_unit_test(test_unused_list),
        cmocka_unit_test(test_set_measure),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_broken_expression),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
