/* Unit tests of the similarity module's pair kernel (similarity/kernel.c), which computes the pairs
 * of fface_similarity_matrix: on random libraries (crisp values from a small grid, so that degrees
 * tie across FAPs of different importance; crisp zeros; given trapezoids and polylines of more than
 * four points; FAPs of zero range), every measure with every option the similarity has, the
 * matrix must equal the reference path (fface_similarity and fface_similarity_areas on each pair)
 * bit for bit. Then the kernel's own decisions: which options it takes, which views it refuses, a
 * measure outside [0,1] handed back to the reference (which names it).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/similarity.h"
#include "similarity/kernel.h"

enum { NEXPR = 32 };

typedef struct fixture {
    fface_expr e[NEXPR];
    const fface_expr *ptr[NEXPR];
    fface_fuzzifier fz;
    fface_areamap map;
} fixture;

/* A given set: a trapezoid (height below 1 at times) or a polyline of 5..8 points. */
static fface_set given_set(gsl_rng *r)
{
    fface_set s;
    double a = -25 + 40 * gsl_rng_uniform(r);
    if (gsl_rng_uniform(r) < 0.5) {
        double h = gsl_rng_uniform(r) < 0.5 ? 1 : 0.3 + 0.7 * gsl_rng_uniform(r);
        assert_int_equal(fface_set_trapezoid(&s, a, a + 2, a + 2 + 4 * gsl_rng_uniform(r), a + 9, h, NULL), FFACE_OK);
        return s;
    }
    fface_point p[8];
    size_t n = 5 + gsl_rng_uniform_int(r, 4);
    for (size_t i = 0; i < n; i++) {
        p[i].x = a + 2.0 * (double)i;
        p[i].mu = i == 0 || i == n - 1 ? 0 : 0.2 + 0.8 * gsl_rng_uniform(r);
    }
    assert_int_equal(fface_set_polyline(&s, p, n, NULL), FFACE_OK);
    return s;
}

/* Expression i: 0..24 FAPs of 3..68 (never-used ones included), crisp values on a grid of 5 with
 * zeros, a given set one time in six; expression 1 is a copy of expression 0 (degrees of 1). */
static void random_expr(gsl_rng *r, fface_expr *e, int i)
{
    char name[16];
    snprintf(name, sizeof name, "x%02d", i);
    assert_int_equal(fface_expr_init(e, name), FFACE_OK);
    size_t want = gsl_rng_uniform_int(r, 25);
    for (size_t k = 0; k < want; k++) {
        int fap = FFACE_FAP_FIRST + (int)gsl_rng_uniform_int(r, FFACE_NFAPS - FFACE_FAP_FIRST + 1);
        double u = gsl_rng_uniform(r);
        if (u < 1.0 / 6) {
            fface_set s = given_set(r);
            assert_int_equal(fface_expr_set_set(e, fap, &s), FFACE_OK);
        } else {
            double x = u < 0.3 ? 0 : 5.0 * ((double)gsl_rng_uniform_int(r, 11) - 5);
            assert_int_equal(fface_expr_set_crisp(e, fap, x), FFACE_OK);
        }
    }
}

static int setup(void **state)
{
    fixture *f = calloc(1, sizeof *f);
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(r, 20261224);
    for (int i = 0; i < NEXPR; i++) {
        if (i == 1) {
            assert_int_equal(fface_expr_init(&f->e[1], "x01"), FFACE_OK);
            for (size_t k = 0; k < f->e[0].n; k++) {
                const fface_fapvalue *v = &f->e[0].v[k];
                int rc = v->kind == FFACE_VALUE_SET ? fface_expr_set_set(&f->e[1], v->fap, &v->set)
                                                    : fface_expr_set_crisp(&f->e[1], v->fap, v->value);
                assert_int_equal(rc, FFACE_OK);
            }
        } else {
            random_expr(r, &f->e[i], i);
        }
        f->ptr[i] = &f->e[i];
    }
    /* Ranges [-30, 30], three FAPs of zero range (widened to +-2 by the fuzzifier). */
    fface_ranges rg;
    for (int k = 0; k <= FFACE_NFAPS; k++) {
        rg.lo[k] = k % 23 == 0 ? 0 : -30;
        rg.hi[k] = k % 23 == 0 ? 0 : 30;
    }
    fface_fuzzifier_init(&f->fz, &rg, 15);
    memset(&f->map, 0, sizeof f->map);
    strcpy(f->map.name, "thirds");
    f->map.n_areas = 3;
    for (int k = 0; k <= FFACE_NFAPS; k++)
        f->map.area_of_fap[k] = k % 4 == 3 ? -1 : k % 3;
    strcpy(f->map.area_name[0], "a");
    strcpy(f->map.area_name[1], "b");
    strcpy(f->map.area_name[2], "c");
    gsl_rng_free(r);
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    fixture *f = *state;
    for (int i = 0; i < NEXPR; i++)
        fface_expr_free(&f->e[i]);
    free(f);
    return 0;
}

typedef struct rows {
    size_t ncols;
    int n_areas;
    double *sim, *areas;
} rows;

static int keep_row(const fface_sim_row *row, void *user)
{
    rows *c = user;
    memcpy(c->sim + row->row * c->ncols, row->sim, c->ncols * sizeof(double));
    if (c->n_areas)
        memcpy(c->areas + row->row * c->ncols * (size_t)c->n_areas, row->areas,
               c->ncols * (size_t)c->n_areas * sizeof(double));
    return 0;
}

/* The matrix of the fixture against its last NEXPR - 3 expressions (and, when `square`, against
 * itself: the views shared) equals the reference on every pair, bit for bit (memcmp: even the sign
 * of a zero). Returns the number of pairs compared. */
static size_t check_matrix(const fixture *f, const fface_simopts *o, const fface_areamap *map, int threads, int square)
{
    const fface_expr *const *cols = square ? f->ptr : f->ptr + 3;
    size_t nc = square ? NEXPR : NEXPR - 3;
    int na = map ? map->n_areas : 0;
    rows c = {nc, na, calloc(NEXPR * nc, sizeof(double)), calloc(NEXPR * nc * (size_t)(na ? na : 1), sizeof(double))};
    fface_error err;
    assert_int_equal(fface_similarity_matrix(f->ptr, NEXPR, cols, nc, o, map, threads, keep_row, &c, &err), FFACE_OK);
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    for (size_t i = 0; i < NEXPR; i++)
        for (size_t j = 0; j < nc; j++) {
            double s, per[FFACE_MAX_AREAS];
            assert_int_equal(fface_similarity(f->ptr[i], cols[j], o, ws, &s), FFACE_OK);
            if (memcmp(&s, &c.sim[i * nc + j], sizeof s) != 0)
                fail_msg("pair %zu,%zu: matrix %.17g, reference %.17g", i, j, c.sim[i * nc + j], s);
            if (map) {
                assert_int_equal(fface_similarity_areas(f->ptr[i], cols[j], o, map, ws, per), FFACE_OK);
                assert_memory_equal(per, c.areas + (i * nc + j) * (size_t)na, (size_t)na * sizeof(double));
            }
        }
    fface_sim_workspace_free(ws);
    free(c.sim);
    free(c.areas);
    return NEXPR * nc;
}

/* Options from the bits of `flags`: weighted (random importances, zeros among them), keep neutral
 * FAPs, keep the never-used ones, the one-FAP shortcut, truncation to 2 decimals (rounded to the
 * nearest with bit 5). */
static void options(const fixture *f, fface_simopts *o, int measure, const char *owa, unsigned flags)
{
    fface_simopts_default(o);
    o->fuzzifier = &f->fz;
    if (measure < (int)fface_measure_count())
        o->measure = fface_measure_at((size_t)measure);
    else
        assert_int_equal(fface_simopts_set_measure(o, "greta2007", NULL), FFACE_OK);
    assert_int_equal(fface_owa_parse(owa, &o->owa, NULL), FFACE_OK);
    o->weighted = (flags & 1) != 0;
    for (int k = 0; k <= FFACE_NFAPS; k++)
        o->importance[k] = k % 7 == 0 ? 0 : 0.25 + (double)(k % 5) * 0.6180339887;
    o->skip_neutral = !(flags & 2);
    o->skip_unused = !(flags & 4);
    o->one_fap_shortcut = (flags & 8) != 0;
    o->truncate_decimals = flags & 16 ? 2 : 0;
    o->round_nearest = (flags & 32) != 0;
}

static void test_matrix_equals_reference(void **state)
{
    fixture *f = *state;
    size_t pairs = 0;
    int nm = (int)fface_measure_count() + 1;   /* and greta2007 */
    for (int m = 0; m < nm; m++) {
        fface_simopts o;
        /* The kernel's own aggregations (plain and weighted mean) under every flag. */
        for (unsigned flags = 0; flags < 64; flags++) {
            if ((flags & 32) && !(flags & 16))
                continue;   /* rounding to the nearest without decimals: as without */
            options(f, &o, m, "mean", flags);
            pairs += check_matrix(f, &o, NULL, flags % 8 == 0 ? 2 : 1, flags % 3 == 0);
        }
        /* The other OWAs and the areas: the kernel's degrees, the reference's aggregation. */
        static const char *const owas[] = {"min", "max", "quantifier:2", "orness:0.3"};
        for (unsigned k = 0; k < 4; k++) {
            options(f, &o, m, owas[k], k * 13u + (unsigned)m);
            pairs += check_matrix(f, &o, NULL, 2, 0);
            options(f, &o, m, k % 2 ? "mean" : owas[k], k * 7u + 1);
            pairs += check_matrix(f, &o, &f->map, 1 + (int)(k % 2), 1);
        }
    }
    assert_true(pairs > 300000);
}

/* A measure that leaves [0,1] for sets far apart: the kernel hands such a pair back and the matrix
 * fails with the reference's message. */
static double wild(const fface_set *a, const fface_set *b)
{
    return fabs(a->p[0].x - b->p[0].x) > 40 ? 2.0 : fface_resemblance(a, b);
}

static void test_measure_out_of_range(void **state)
{
    fixture *f = *state;
    static const fface_measure m = {"wild", wild, 1, "test"};
    fface_simopts o;
    options(f, &o, 0, "mean", 0);
    o.measure = &m;
    rows c = {NEXPR, 0, calloc(NEXPR * NEXPR, sizeof(double)), NULL};
    fface_error err;
    assert_int_equal(fface_similarity_matrix(f->ptr, NEXPR, f->ptr, NEXPR, &o, NULL, 1, keep_row, &c, &err),
                     FFACE_EINVAL);
    assert_non_null(strstr(err.message, "measure wild gave 2 for FAP"));
    free(c.sim);
}

static void test_kernel_decisions(void **state)
{
    fixture *f = *state;
    fface_simopts o;
    double zz[FFACE_NFAPS + 1] = {0};
    simk_ctx k;
    options(f, &o, 0, "mean", 0);
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 1, 0), 0);
    assert_int_equal(k.mode, SIMK_MEAN);
    /* Never-used FAPs are not allowed; FAPs 1 and 2 never. */
    assert_false(k.allowed[0] & (1ull << 14));
    assert_false(k.allowed[0] & (1ull << 2));
    assert_true(k.allowed[0] & (1ull << 3));
    assert_true(k.allowed[0] & (1ull << 62));
    assert_true(k.allowed[1] == 0);   /* 64..68 are never-used */
    options(f, &o, 0, "mean", 4);    /* kept: FAPs 64..68 are bits 0..4 of the second word */
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 1, 0), 0);
    assert_true(k.allowed[1] == 0x1f && (k.allowed[0] & (1ull << 14)));
    options(f, &o, 0, "mean", 0);
    o.weighted = 1;
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 1, 0), 0);
    assert_int_equal(k.mode, SIMK_WMEAN);
    o.importance[31] = -1;   /* the reference reports it: the kernel leaves the aggregation to it */
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 1, 0), 0);
    assert_int_equal(k.mode, SIMK_GENERIC);
    options(f, &o, 0, "max", 0);
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 1, 0), 0);
    assert_int_equal(k.mode, SIMK_GENERIC);
    options(f, &o, 0, "mean", 0);
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 1, 1), 0);   /* areas */
    assert_int_equal(k.mode, SIMK_GENERIC);
    /* A failed absent-vs-absent degree matters only when neutral FAPs are compared. */
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 0, 0), 0);
    o.skip_neutral = 0;
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 0, 0), SIMK_REFERENCE);

    /* Views: sorted allowed FAPs are taken, anything else is not. */
    options(f, &o, 0, "mean", 0);
    assert_int_equal(simk_ctx_init(&k, &o, fface_resemblance, 1, zz, 1, 0), 0);
    fface_set s1, s2;
    fface_fuzzify(&f->fz, 31, 5, &s1);
    fface_fuzzify(&f->fz, 33, 10, &s2);
    simk_entry e[2] = {simk_entry_make(&s1, 5, 0.25, 0.5), simk_entry_make(&s2, 10, 0, 0)};
    assert_int_equal(e[0].n, 4);
    assert_true(e[0].lo == s1.p[0].x && e[0].hi == s1.p[3].x);
    int faps[2] = {31, 33}, rev[2] = {33, 31}, unused[2] = {31, 44};
    unsigned char neutral[2] = {0, 0};
    simk_view v, w;
    simk_view_init(&v, &k, e, faps, neutral, 2, 1);
    assert_true(v.ok);
    assert_true(v.present[0] == ((1ull << 31) | (1ull << 33)));
    assert_true(v.vs_nz[0] == 1ull << 31 && v.absent_nz[0] == 1ull << 31);
    assert_int_equal(v.slot[33], 1);
    simk_view_init(&w, &k, e, rev, neutral, 2, 1);
    assert_false(w.ok);
    simk_view_init(&w, &k, e, unused, neutral, 2, 1);
    assert_false(w.ok);
    simk_view_init(&w, &k, e, faps, neutral, 2, 0);
    assert_false(w.ok);
    double r;
    assert_int_equal(simk_similarity(&k, &v, &w, &r), SIMK_REFERENCE);
    /* v against itself: FAP 31 and 33 carried by both, each of degree 1 (the same set). */
    assert_int_equal(simk_similarity(&k, &v, &v, &r), 0);
    assert_true(r == 1.0);
    double val[FFACE_NFAPS];
    int fap[FFACE_NFAPS];
    size_t n, nz;
    assert_int_equal(simk_degrees(&k, &v, &v, val, fap, &n, &nz), 0);
    assert_int_equal(n, 2);
    assert_int_equal(nz, 2);
    assert_int_equal(fap[0], 31);
    assert_int_equal(fap[1], 33);
    assert_true(val[0] == 1.0 && val[1] == 1.0);
    assert_int_equal(simk_degrees(&k, &v, &w, val, fap, &n, &nz), SIMK_REFERENCE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_matrix_equals_reference, setup, teardown),
        cmocka_unit_test_setup_teardown(test_measure_out_of_range, setup, teardown),
        cmocka_unit_test_setup_teardown(test_kernel_decisions, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
