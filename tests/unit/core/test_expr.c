/* Unit tests of expressions (expr.c): entries kept sorted, crisp values and given sets, copies,
 * intensity scaling, warnings, conventions and the MPEG-4 fill (fill.c). SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "face/face_internal.h"
#include "fuzzyface/face.h"
#include "fuzzyface/similarity.h"

static void test_init_and_free(void **state)
{
    (void)state;
    fface_expr e;
    assert_int_equal(fface_expr_init(&e, "joy"), FFACE_OK);
    assert_string_equal(e.name, "joy");
    assert_null(e.source);
    assert_int_equal(e.n, 0);
    assert_null(fface_expr_get(&e, 31));
    fface_expr_free(&e);
    assert_null(e.name);
    fface_expr_free(&e);    /* freeing an emptied expression is harmless */
    fface_expr_free(NULL);
    assert_int_equal(fface_expr_init(&e, ""), FFACE_EINVAL);
    assert_int_equal(fface_expr_init(&e, NULL), FFACE_EINVAL);
    fface_expr_free(&e);
}

static void test_entries_stay_sorted_and_replace(void **state)
{
    (void)state;
    fface_expr e;
    fface_expr_init(&e, "x");
    const int order[] = {59, 3, 31, 68, 19, 31};
    const double value[] = {120, -45.5, 10, 7, 250, 20};
    for (int i = 0; i < 6; i++)
        assert_int_equal(fface_expr_set_crisp(&e, order[i], value[i]), FFACE_OK);
    assert_int_equal(e.n, 5);   /* 31 given twice: replaced */
    const int sorted[] = {3, 19, 31, 59, 68};
    for (size_t i = 0; i < e.n; i++)
        assert_int_equal(e.v[i].fap, sorted[i]);
    assert_close(fface_expr_get(&e, 31)->value, 20, 0);
    assert_close(fface_expr_get(&e, 3)->value, -45.5, 0);
    assert_int_equal(fface_expr_get(&e, 68)->kind, FFACE_VALUE_CRISP);
    /* Before fuzzification a crisp entry's set is the singleton at its value. */
    double lo, hi;
    fface_set_support(&fface_expr_get(&e, 59)->set, &lo, &hi);
    assert_close(lo, 120, 0);
    assert_close(hi, 120, 0);
    assert_null(fface_expr_get(&e, 4));
    assert_null(fface_expr_get(&e, 69));
    assert_int_equal(fface_expr_remove(&e, 19), FFACE_OK);
    assert_int_equal(fface_expr_remove(&e, 19), FFACE_ENOTFOUND);
    assert_int_equal(e.n, 4);
    assert_int_equal(e.v[1].fap, 31);
    fface_expr_free(&e);
}

static void test_crisp_errors(void **state)
{
    (void)state;
    fface_expr e;
    fface_expr_init(&e, "x");
    assert_int_equal(fface_expr_set_crisp(&e, 2, 1), FFACE_ERANGE);    /* FAP 2 is high-level */
    assert_int_equal(fface_expr_set_crisp(&e, 69, 1), FFACE_ERANGE);
    assert_int_equal(fface_expr_set_crisp(&e, 0, 1), FFACE_ERANGE);
    assert_int_equal(fface_expr_set_crisp(&e, 31, NAN), FFACE_EINVAL);
    assert_int_equal(fface_expr_set_crisp(&e, 31, INFINITY), FFACE_EINVAL);
    assert_int_equal(fface_expr_set_crisp(&e, 31, 1.5e6), FFACE_ERANGE);
    assert_int_equal(fface_expr_set_crisp(&e, 31, -1e6), FFACE_OK);    /* the bound itself is allowed */
    assert_int_equal(e.n, 1);
    fface_expr_free(&e);
}

static void test_given_sets(void **state)
{
    (void)state;
    fface_expr e;
    fface_set s;
    fface_expr_init(&e, "x");
    fface_set_trapezoid(&s, 10, 20, 44, 50, 1, NULL);
    assert_int_equal(fface_expr_set_set(&e, 31, &s), FFACE_OK);
    const fface_fapvalue *v = fface_expr_get(&e, 31);
    assert_int_equal(v->kind, FFACE_VALUE_SET);
    assert_close(v->value, 32, 0);          /* centre of the core [20, 44] */
    assert_true(fface_set_equal(&v->set, &s));
    fface_set bad = s;
    bad.p[1].x = 5;                         /* out of order */
    assert_int_equal(fface_expr_set_set(&e, 32, &bad), FFACE_EINVAL);
    bad.n = 0;
    assert_int_equal(fface_expr_set_set(&e, 32, &bad), FFACE_EINVAL);
    fface_set_trapezoid(&s, 0, 1, 2, 2e6, 1, NULL);
    assert_int_equal(fface_expr_set_set(&e, 32, &s), FFACE_ERANGE);
    assert_int_equal(fface_expr_set_set(&e, 1, &s), FFACE_ERANGE);
    assert_int_equal(e.n, 1);
    fface_expr_free(&e);
}

static void test_copy_is_deep(void **state)
{
    (void)state;
    fface_expr e, c;
    fface_expr_init(&e, "sadness");
    fface_expr_set_source(&e, "Ekman & Friesen (1978)");
    fface_expr_set_notes(&e, "1+4+15");
    fface_expr_set_crisp(&e, 31, 100);
    fface_expr_set_crisp(&e, 59, -90);
    assert_int_equal(fface_expr_copy(&c, &e), FFACE_OK);
    assert_string_equal(c.name, "sadness");
    assert_string_equal(c.source, "Ekman & Friesen (1978)");
    assert_ptr_not_equal(c.name, e.name);
    assert_ptr_not_equal(c.v, e.v);
    fface_expr_set_crisp(&c, 31, 5);
    fface_expr_set_name(&c, "other");
    assert_close(fface_expr_get(&e, 31)->value, 100, 0);
    assert_string_equal(e.name, "sadness");
    assert_int_equal(fface_expr_set_name(&c, ""), FFACE_EINVAL);
    assert_string_equal(c.name, "other");
    fface_expr_set_notes(&c, NULL);
    assert_null(c.notes);
    fface_expr_free(&c);
    /* An expression without FAPs or texts copies too. */
    fface_expr n, m;
    fface_expr_init(&n, "neutral");
    assert_int_equal(fface_expr_copy(&m, &n), FFACE_OK);
    assert_int_equal(m.n, 0);
    assert_null(m.v);
    fface_expr_free(&m);
    fface_expr_free(&n);
    fface_expr_free(&e);
}

static void test_scale(void **state)
{
    (void)state;
    fface_expr e;
    fface_set s;
    fface_expr_init(&e, "x");
    fface_expr_set_crisp(&e, 59, 120);
    fface_set_trapezoid(&s, 10, 20, 40, 50, 0.8, NULL);
    fface_expr_set_set(&e, 31, &s);
    assert_int_equal(fface_expr_scale(&e, 0.5), FFACE_OK);
    assert_close(fface_expr_get(&e, 59)->value, 60, 0);
    double a, b, c, d, h;
    assert_true(fface_set_as_trapezoid(&fface_expr_get(&e, 31)->set, &a, &b, &c, &d, &h));
    assert_close(a, 5, 0);
    assert_close(d, 25, 0);
    assert_close(h, 0.8, 0);
    assert_close(fface_expr_get(&e, 31)->value, 15, 0);
    /* A negative factor mirrors: (5, 10, 20, 25) * -2 = (-50, -40, -20, -10). */
    assert_int_equal(fface_expr_scale(&e, -2), FFACE_OK);
    assert_true(fface_set_as_trapezoid(&fface_expr_get(&e, 31)->set, &a, &b, &c, &d, &h));
    assert_close(a, -50, 0);
    assert_close(b, -40, 0);
    assert_close(c, -20, 0);
    assert_close(d, -10, 0);
    assert_close(fface_expr_get(&e, 59)->value, -120, 0);
    /* Failures leave e unchanged. */
    assert_int_equal(fface_expr_scale(&e, NAN), FFACE_EINVAL);
    assert_int_equal(fface_expr_scale(&e, 1e5), FFACE_EINVAL);   /* 120 * 1e5 > 1e6 */
    assert_close(fface_expr_get(&e, 59)->value, -120, 0);
    fface_expr_free(&e);
}

static void test_warnings(void **state)
{
    (void)state;
    fface_warnings w;
    fface_warnings_init(&w);
    for (int i = 0; i < 20; i++)
        assert_int_equal(fface_warnings_add(&w, FFACE_ENOTFOUND, "f.xml", i + 1, "AU%d missing", i), FFACE_OK);
    assert_int_equal(w.n, 20);
    assert_string_equal(w.item[19].message, "AU19 missing");
    assert_int_equal(w.item[19].line, 20);
    assert_string_equal(w.item[0].file, "f.xml");
    assert_int_equal(w.item[0].code, FFACE_ENOTFOUND);
    assert_int_equal(fface_warnings_add(NULL, 0, NULL, 0, "dropped"), FFACE_OK);
    fface_warnings_free(&w);
    assert_int_equal(w.n, 0);
    fface_warnings_free(NULL);
}

/* The pairs of the decoder's interpolation: inner k <-> outer k + 47, left <-> right = left + 1. */
static void test_fill_source(void **state)
{
    (void)state;
    assert_int_equal(fface_fill_source(4, FFACE_FILL_INNER), 51);
    assert_int_equal(fface_fill_source(13, FFACE_FILL_INNER), 60);
    assert_int_equal(fface_fill_source(51, FFACE_FILL_OUTER), 4);
    assert_int_equal(fface_fill_source(60, FFACE_FILL_OUTER), 13);
    assert_int_equal(fface_fill_source(51, FFACE_FILL_INNER), 0);   /* outer is not filled by INNER */
    assert_int_equal(fface_fill_source(7, FFACE_FILL_RIGHT), 6);
    assert_int_equal(fface_fill_source(6, FFACE_FILL_LEFT), 7);
    assert_int_equal(fface_fill_source(20, FFACE_FILL_RIGHT), 19);
    assert_int_equal(fface_fill_source(42, FFACE_FILL_RIGHT), 41);
    assert_int_equal(fface_fill_source(54, FFACE_FILL_RIGHT), 53);
    assert_int_equal(fface_fill_source(62, FFACE_FILL_RIGHT), 61);
    assert_int_equal(fface_fill_source(67, FFACE_FILL_LEFT), 68);
    assert_int_equal(fface_fill_source(6, FFACE_FILL_RIGHT), 0);    /* 6 is a left FAP */
    /* centre FAPs have no partner */
    assert_int_equal(fface_fill_source(5, FFACE_FILL_SIDES), 0);
    assert_int_equal(fface_fill_source(3, FFACE_FILL_SIDES | FFACE_FILL_LIPS), 0);
    assert_int_equal(fface_fill_source(18, FFACE_FILL_SIDES | FFACE_FILL_LIPS), 0);
    assert_int_equal(fface_fill_source(48, FFACE_FILL_SIDES | FFACE_FILL_LIPS), 0);
    assert_int_equal(fface_fill_source(63, FFACE_FILL_SIDES | FFACE_FILL_LIPS), 0);
    assert_int_equal(fface_fill_source(12, 0), 0);
    /* inner corner 7 is both a right FAP and an inner one: lips first in the table, sides otherwise */
    assert_int_equal(fface_fill_source(7, FFACE_FILL_INNER | FFACE_FILL_RIGHT), 54);
}

/* Sides first, then lips; zero sources and carried FAPs are left alone; sets are copied. */
static void test_fill_expr(void **state)
{
    (void)state;
    fface_expr e;
    fface_set s;
    size_t added = 99;
    assert_int_equal(fface_expr_init(&e, "left-outer"), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(&e, 53, 40), FFACE_OK);   /* stretch_l_cornerlip_o */
    assert_int_equal(fface_expr_set_crisp(&e, 59, 120), FFACE_OK);  /* raise_l_cornerlip_o */
    assert_int_equal(fface_expr_set_crisp(&e, 31, 50), FFACE_OK);   /* raise_l_i_eyebrow */
    assert_int_equal(fface_expr_set_crisp(&e, 55, 0), FFACE_OK);    /* written, but 0: fills nothing */
    assert_int_equal(fface_expr_set_crisp(&e, 12, -7.5), FFACE_OK); /* carried: never overwritten */
    assert_int_equal(fface_set_trapezoid(&s, 10, 20, 30, 40, 1, NULL), FFACE_OK);
    assert_int_equal(fface_expr_set_set(&e, 52, &s), FFACE_OK);     /* raise_b_midlip_o, a given set */
    assert_int_equal(fface_expr_fill(&e, FFACE_FILL_RIGHT | FFACE_FILL_INNER, &added), FFACE_OK);
    /* sides: 54 <- 53, 60 <- 59, 32 <- 31, 13 <- 12 (56 <- 55 is 0: not filled); lips: 5 <- 52
     * (the set), 6 <- 53, 7 <- 54 (filled by the sides); 12 and 13 are carried by then. */
    assert_int_equal(added, 7);
    assert_int_equal(e.n, 13);
    assert_close(fface_expr_get(&e, 54)->value, 40, 0);
    assert_close(fface_expr_get(&e, 60)->value, 120, 0);
    assert_close(fface_expr_get(&e, 32)->value, 50, 0);
    assert_null(fface_expr_get(&e, 56));
    assert_null(fface_expr_get(&e, 8));
    assert_close(fface_expr_get(&e, 6)->value, 40, 0);
    assert_close(fface_expr_get(&e, 7)->value, 40, 0);
    assert_close(fface_expr_get(&e, 12)->value, -7.5, 0);
    assert_close(fface_expr_get(&e, 13)->value, -7.5, 0);
    const fface_fapvalue *v5 = fface_expr_get(&e, 5);
    assert_int_equal(v5->kind, FFACE_VALUE_SET);
    assert_int_equal(v5->set.n, 4);
    assert_close(v5->set.p[0].x, 10, 0);
    assert_close(v5->set.p[3].x, 40, 0);
    assert_close(v5->value, 25, 0);
    /* Filling again adds nothing; flags 0 add nothing; NULL is refused. */
    assert_int_equal(fface_expr_fill(&e, FFACE_FILL_RIGHT | FFACE_FILL_INNER, &added), FFACE_OK);
    assert_int_equal(added, 0);
    assert_int_equal(fface_expr_fill(&e, 0, NULL), FFACE_OK);
    assert_int_equal(fface_expr_fill(NULL, FFACE_FILL_LIPS, &added), FFACE_EINVAL);
    /* OUTER and LEFT the other way: 53 and 59 exist, so only what inner-only FAPs give. */
    fface_expr_free(&e);
    assert_int_equal(fface_expr_init(&e, "right-inner"), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(&e, 9, -30), FFACE_OK);   /* lower_t_lip_rm */
    assert_int_equal(fface_expr_fill(&e, FFACE_FILL_LEFT | FFACE_FILL_OUTER, &added), FFACE_OK);
    assert_int_equal(added, 3);   /* 8 <- 9, then 55 <- 8 and 56 <- 9 */
    assert_close(fface_expr_get(&e, 8)->value, -30, 0);
    assert_close(fface_expr_get(&e, 55)->value, -30, 0);
    assert_close(fface_expr_get(&e, 56)->value, -30, 0);
    fface_expr_free(&e);
}

static fface_library *one_expr_library(const char *path, const int *faps, const double *values, size_t n)
{
    fface_library *lib = fface_library_alloc();
    fface_expr e;
    assert_non_null(lib);
    assert_int_equal(fface_expr_init(&e, "x"), FFACE_OK);
    for (size_t i = 0; i < n; i++)
        assert_int_equal(fface_expr_set_crisp(&e, faps[i], values[i]), FFACE_OK);
    assert_int_equal(fface_library_add(lib, &e), FFACE_OK);
    fface_expr_free(&e);
    lib->path = NULL;
    (void)path;
    return lib;
}

/* Conventions, the flags they call for in each mode, and the fill of a whole library. */
static void test_convention_and_flags(void **state)
{
    (void)state;
    char buf[64];
    const int fa[] = {53, 54, 4};
    const double va[] = {40, 40, 0};                 /* FAP 4 written as 0: not inner */
    const int fb[] = {6, 51};
    const double vb[] = {10, 5};
    fface_library *a = one_expr_library("a", fa, va, 3), *b = one_expr_library("b", fb, vb, 2);
    fface_convention ca, cb;
    assert_int_equal(fface_library_convention(a, &ca), FFACE_OK);
    assert_int_equal(fface_library_convention(b, &cb), FFACE_OK);
    assert_string_equal(fface_convention_format(&ca, buf, sizeof buf), "lips=outer sides=both");
    assert_string_equal(fface_convention_format(&cb, buf, sizeof buf), "lips=both sides=left");
    assert_int_equal(fface_fill_flags(&ca, &cb, FFACE_FILL_AUTO), FFACE_FILL_INNER);
    assert_int_equal(fface_fill_flags(&cb, &ca, FFACE_FILL_AUTO), FFACE_FILL_RIGHT);
    assert_int_equal(fface_fill_flags(&ca, &ca, FFACE_FILL_AUTO), 0);   /* same convention */
    assert_int_equal(fface_fill_flags(&ca, &cb, FFACE_FILL_ON), FFACE_FILL_LIPS);
    assert_int_equal(fface_fill_flags(&cb, &ca, FFACE_FILL_ON), FFACE_FILL_RIGHT | FFACE_FILL_LIPS);
    assert_int_equal(fface_fill_flags(&ca, &cb, FFACE_FILL_OFF), 0);
    /* the other two directions, by hand-made conventions: inner-only lips, right-only sides */
    fface_convention inner_right = {1u, 2u}, outer_left = {2u, 1u}, both = {3u, 3u};
    assert_int_equal(fface_fill_flags(&inner_right, &both, FFACE_FILL_AUTO), FFACE_FILL_OUTER | FFACE_FILL_LEFT);
    assert_int_equal(fface_fill_flags(&outer_left, &both, FFACE_FILL_AUTO), FFACE_FILL_INNER | FFACE_FILL_RIGHT);
    assert_int_equal(fface_fill_flags(&inner_right, &inner_right, FFACE_FILL_AUTO), 0);
    assert_int_equal(fface_fill_flags(NULL, &both, FFACE_FILL_ON), 0);
    assert_int_equal(fface_fill_flags(&both, NULL, FFACE_FILL_ON), 0);
    assert_string_equal(fface_convention_format(&inner_right, buf, sizeof buf), "lips=inner sides=right");
    char keep[4] = "abc";
    assert_ptr_equal(fface_convention_format(&both, keep, 0), keep);   /* no room: untouched */
    assert_string_equal(keep, "abc");
    assert_null(fface_convention_format(&both, NULL, 8));
    /* the sources of each direction */
    assert_int_equal(fface_fill_source(55, FFACE_FILL_OUTER), 55 - 47);
    assert_int_equal(fface_fill_source(31, FFACE_FILL_LEFT), 32);
    assert_int_equal(fface_fill_source(32, FFACE_FILL_LEFT), 0);     /* 32 is a right FAP */
    assert_int_equal(fface_fill_source(3, FFACE_FILL_SIDES), 0);     /* the jaw has no partner */
    size_t added = 0;
    assert_int_equal(fface_library_fill(a, FFACE_FILL_INNER, &added), FFACE_OK);
    assert_int_equal(added, 2);   /* 6 <- 53, 7 <- 54 (4 is carried, as 0) */
    assert_int_equal(fface_library_fill(b, FFACE_FILL_RIGHT, &added), FFACE_OK);
    assert_int_equal(added, 1);   /* 7 <- 6 */
    assert_int_equal(fface_library_convention(a, &ca), FFACE_OK);
    assert_string_equal(fface_convention_format(&ca, buf, sizeof buf), "lips=both sides=both");
    fface_convention none = {0, 0};
    assert_string_equal(fface_convention_format(&none, buf, sizeof buf), "lips=none sides=none");
    assert_int_equal(fface_library_convention(NULL, &ca), FFACE_EINVAL);
    assert_int_equal(fface_library_fill(NULL, 0, &added), FFACE_EINVAL);
    fface_fill_mode m = FFACE_FILL_OFF;
    assert_int_equal(fface_fill_mode_parse("on", &m), FFACE_OK);
    assert_int_equal(m, FFACE_FILL_ON);
    assert_int_equal(fface_fill_mode_parse("auto", &m), FFACE_OK);
    assert_int_equal(m, FFACE_FILL_AUTO);
    assert_int_equal(fface_fill_mode_parse("yes", &m), FFACE_EINVAL);
    assert_int_equal(fface_fill_mode_parse(NULL, &m), FFACE_EINVAL);
    assert_string_equal(fface_fill_mode_name(FFACE_FILL_OFF), "off");
    assert_string_equal(fface_fill_mode_name(FFACE_FILL_ON), "on");
    assert_string_equal(fface_fill_mode_name(FFACE_FILL_AUTO), "auto");
    fface_library_free(a);
    fface_library_free(b);
}

/* An outer-lip corner of 100 against an inner-lip one of 90, ranges of width 150 (core +-5, slopes
 * 10): as written no FAP overlaps (0); filled, FAP 6 and 53 each compare T(85,95,105,115) with
 * T(75,85,95,105), whose intersection is the triangle 85..105 of height 1 (area 10) and union
 * 20 + 20 - 10 = 30: resemblance 1/3 on both, mean 1/3. */
static void test_fill_similarity(void **state)
{
    (void)state;
    fface_expr a, b;
    fface_ranges r;
    fface_fuzzifier fz;
    fface_simopts o;
    double s = -1;
    fface_ranges_clear(&r);
    r.hi[6] = r.hi[53] = 150;
    fface_fuzzifier_init(&fz, &r, 15);
    fface_simopts_default(&o);
    o.fuzzifier = &fz;
    fface_sim_workspace *ws = fface_sim_workspace_alloc();
    assert_non_null(ws);
    assert_int_equal(fface_expr_init(&a, "outer"), FFACE_OK);
    assert_int_equal(fface_expr_init(&b, "inner"), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(&a, 53, 100), FFACE_OK);
    assert_int_equal(fface_expr_set_crisp(&b, 6, 90), FFACE_OK);
    assert_int_equal(fface_similarity(&a, &b, &o, ws, &s), FFACE_OK);
    assert_close(s, 0, 0);
    assert_int_equal(fface_expr_fill(&a, FFACE_FILL_INNER, NULL), FFACE_OK);
    assert_int_equal(fface_expr_fill(&b, FFACE_FILL_OUTER, NULL), FFACE_OK);
    assert_int_equal(fface_similarity(&a, &b, &o, ws, &s), FFACE_OK);
    assert_close(s, 1.0 / 3.0, 1e-12);
    fface_expr_free(&a);
    fface_expr_free(&b);
    fface_sim_workspace_free(ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_and_free),
        cmocka_unit_test(test_entries_stay_sorted_and_replace),
        cmocka_unit_test(test_crisp_errors),
        cmocka_unit_test(test_given_sets),
        cmocka_unit_test(test_copy_is_deep),
        cmocka_unit_test(test_scale),
        cmocka_unit_test(test_warnings),
        cmocka_unit_test(test_fill_source),
        cmocka_unit_test(test_fill_expr),
        cmocka_unit_test(test_convention_and_flags),
        cmocka_unit_test(test_fill_similarity),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
