/* Unit tests of the face model (affect.c): the timing table and its errors, the attack / decay /
 * sustain / release keys of an expression computed by hand, the representative value of a fuzzy
 * FAP, coarticulation of close expressions (no return to neutral) and not of distant ones,
 * overlaps, SPC / TMP / OAC and APML intensity, complex affects through the complex module, and the errors.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "anim_cf_helpers.h"
#include "fuzzyface/anim/affect.h"

#define THEADER "expression,attack,decay,sustain,release,activation\n"
static const char TIMING[] = THEADER "*,0.3,0.2,0.8,0.4,0.6\nfast,0.1,0,1,0.1,0.9\n";

static fface_affect_timing *timing(void)
{
    fface_affect_timing *t;
    fface_error err;
    assert_int_equal(fface_affect_timing_parse(TIMING, strlen(TIMING), "t.csv", &t, &err), FFACE_OK);
    return t;
}

/* "a": FAP 31 crisp 100, FAP 59 a trapezoid of core [20, 40] (value 30), FAP 48 (head, not the
 * face's); "b": FAP 31 = 60, FAP 3 = 200; "fast": FAP 31 = 10. */
static fface_library *library(void)
{
    fface_library *lib = fface_library_alloc();
    fface_expr e;
    fface_set s;
    fface_expr_init(&e, "a");
    fface_expr_set_crisp(&e, 31, 100);
    fface_set_trapezoid(&s, 10, 20, 40, 50, 1, NULL);
    fface_expr_set_set(&e, 59, &s);
    fface_expr_set_crisp(&e, 48, 500);
    fface_library_add(lib, &e);
    fface_expr_free(&e);
    fface_expr_init(&e, "b");
    fface_expr_set_crisp(&e, 31, 60);
    fface_expr_set_crisp(&e, 3, 200);
    fface_library_add(lib, &e);
    fface_expr_free(&e);
    fface_expr_init(&e, "fast");
    fface_expr_set_crisp(&e, 31, 10);
    fface_library_add(lib, &e);
    fface_expr_free(&e);
    return lib;
}

static fface_affect_plan *face(const fface_cf_list *l, const fface_library *lib, const fface_affect_timing *t,
                             const fface_affect_opts *o)
{
    fface_affect_plan *p;
    fface_error err;
    int rc = fface_affect_plan_compute(l, lib, t, o, &p, &err);
    if (rc)
        fail_msg("%ld: %s", err.line, err.message);
    return p;
}

static double fap_at(const fface_affect_plan *p, int fap, double t)
{
    double v[FFACE_NFAPS + 1];
    assert_int_equal(fface_keytrack_eval(p->track, t, NULL, v), FFACE_OK);
    return v[fap];
}

static void test_timing_table(void **state)
{
    (void)state;
    fface_affect_timing *t;
    fface_error err;
    assert_int_equal(fface_affect_timing_load_bundled(&t, &err), FFACE_OK);
    const fface_affect_timing_row *r = fface_affect_timing_find(t, "surprise");
    assert_string_equal(r->expression, "surprise");
    assert_close(r->attack, 0.15, 0);
    assert_string_equal(fface_affect_timing_find(t, "complex:fake(joy)")->expression, "*");
    assert_string_equal(fface_affect_timing_find(t, NULL)->expression, "*");
    assert_null(fface_affect_timing_find(NULL, "joy"));
    fface_affect_timing_free(t);
    fface_affect_timing_free(NULL);
    char path[512];
    fface_test_tmpfile(TIMING, strlen(TIMING), path, sizeof path);
    assert_int_equal(fface_affect_timing_load(path, &t, &err), FFACE_OK);
    assert_close(fface_affect_timing_find(t, "fast")->activation, 0.9, 0);
    fface_affect_timing_free(t);
    remove(path);
    assert_int_equal(fface_affect_timing_load("/nonexistent/t.csv", &t, &err), FFACE_EIO);
    assert_null(t);
}

static void expect_error(const char *text, int code, long line, const char *fragment)
{
    fface_affect_timing *t = (fface_affect_timing *)1;
    fface_error err;
    fface_error_clear(&err);
    assert_int_equal(fface_affect_timing_parse(text, strlen(text), "bad.csv", &t, &err), code);
    assert_null(t);
    assert_int_equal(err.line, line);
    if (!strstr(err.message, fragment))
        fail_msg("'%s' not in '%s'", fragment, err.message);
}

static void test_timing_errors(void **state)
{
    (void)state;
    expect_error("", FFACE_EPARSE, 0, "expected the header");
    expect_error("expression,attack\n", FFACE_EPARSE, 1, "expected the header");
    expect_error(THEADER "*,0.3,0.2,0.8,0.4\n", FFACE_EPARSE, 2, "expected 6 fields");
    expect_error(THEADER ",0.3,0.2,0.8,0.4,0.5\n", FFACE_ERANGE, 2, "expression must have");
    expect_error(THEADER "*,fast,0.2,0.8,0.4,0.5\n", FFACE_EPARSE, 2, "attack");
    expect_error(THEADER "*,0.3,0.2,0.8,0.4,x\n", FFACE_EPARSE, 2, "activation");
    expect_error(THEADER "*,-0.1,0.2,0.8,0.4,0.5\n", FFACE_ERANGE, 2, "attack, decay and release");
    expect_error(THEADER "*,0.3,0.2,0.8,61,0.5\n", FFACE_ERANGE, 2, "attack, decay and release");
    expect_error(THEADER "*,0.3,0.2,0,0.4,0.5\n", FFACE_ERANGE, 2, "sustain level 0");
    expect_error(THEADER "*,0.3,0.2,1.2,0.4,0.5\n", FFACE_ERANGE, 2, "sustain level 1.2");
    expect_error(THEADER "*,0.3,0.2,0.8,0.4,2\n", FFACE_ERANGE, 2, "activation 2");
    expect_error(THEADER "*,0.3,0.2,0.8,0.4,0.5\n*,0.3,0.2,0.8,0.4,0.5\n", FFACE_EDUP, 3, "already given on line 2");
    expect_error(THEADER "joy,0.3,0.2,0.8,0.4,0.5\n", FFACE_EINVAL, 0, "no '*' row");
    char row[300] = THEADER;
    memset(row + strlen(row), 'x', 80);
    strcat(row, ",0.3,0.2,0.8,0.4,0.5\n");
    expect_error(row, FFACE_ERANGE, 2, "expression must have");
}

static void test_adsr_keys(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_affect_timing *t = timing();
    fface_cf_list l = cf_list_new(1, 10);
    cf_add(&l, FFACE_CF_AFFECT, "a", 1, 3);
    fface_affect_plan *p = face(&l, lib, t, NULL);
    assert_int_equal(p->n, 1);
    const fface_affect_show *s = &p->show[0];
    /* T0 = 1, Tattack = 1.3, Tdecay = 1.5, Tsustain = 3, Trelease = 3.4. */
    assert_close(s->start, 1, 0);
    assert_close(s->attack, 1.3, 1e-12);
    assert_close(s->decay, 1.5, 1e-12);
    assert_close(s->sustain, 3, 0);
    assert_close(s->release, 3.4, 1e-12);
    assert_int_equal(p->track->n, 5);
    assert_close(fap_at(p, 31, 1), 0, 0);
    assert_close(fap_at(p, 31, 1.3), 100, 1e-12);
    assert_close(fap_at(p, 31, 1.5), 80, 1e-12);
    assert_close(fap_at(p, 31, 2.2), 80, 1e-12);   /* the sustain holds */
    assert_close(fap_at(p, 31, 3.4), 0, 0);
    assert_close(fap_at(p, 59, 1.3), 30, 1e-12);   /* a fuzzy FAP shows its core centre */
    assert_true(p->used[31] && p->used[59]);
    assert_false(p->used[48] || p->used[3]);       /* the head FAP is the head model's */
    assert_true(fface_affect_fap_reserved(48) && fface_affect_fap_reserved(23) && !fface_affect_fap_reserved(31));
    fface_affect_plan_free(p);
    /* A span shorter than attack + decay: both shrink in proportion (0.25 / 0.5). */
    l.n = 0;
    cf_add(&l, FFACE_CF_AFFECT, "a", 1, 1.25);
    p = face(&l, lib, t, NULL);
    assert_close(p->show[0].attack, 1.15, 1e-12);
    assert_close(p->show[0].decay, 1.25, 1e-12);
    fface_affect_plan_free(p);
    fface_cf_list_clear(&l);
    fface_affect_timing_free(t);
    fface_library_free(lib);
}

static double min_between(const fface_affect_plan *p, int fap, double t0, double t1)
{
    double m = INFINITY;
    for (double t = t0; t <= t1; t += 0.005)
        m = fmin(m, fap_at(p, fap, t));
    return m;
}

static void test_coarticulation(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_affect_timing *t = timing();
    fface_cf_list l = cf_list_new(3, 12);
    cf_add(&l, FFACE_CF_AFFECT, "a", 1, 3);      /* releases until 3.4 */
    cf_add(&l, FFACE_CF_AFFECT, "b", 3.5, 5);    /* 0.1 s after: close */
    cf_add(&l, FFACE_CF_AFFECT, "a", 8, 9);      /* 3.1 s after b's release: distant */
    fface_affect_opts on, off;
    fface_affect_opts_default(&on);
    off = on;
    off.coarticulation = 0;
    fface_affect_plan *p = face(&l, lib, t, &off), *q = face(&l, lib, t, &on);
    assert_int_equal(p->track->n, 15);
    assert_int_equal(q->track->n, 13);
    assert_int_equal(q->deleted, 2);
    assert_true(q->show[0].joined_next && q->show[1].joined_prev);
    assert_false(q->show[1].joined_next || q->show[2].joined_prev);
    /* Without: back to neutral between them; with: FAP 31 stays up from a's sustain to b's attack. */
    assert_close(min_between(p, 31, 3, 3.8), 0, 0);
    assert_true(min_between(q, 31, 3, 3.8) > 40);
    /* The release of the first and the start of the second are exactly the keys that went. */
    for (size_t i = 0; i < q->track->n; i++) {
        const fface_key *k = &q->track->key[i];
        assert_false(k->owner == 0 && k->role == FFACE_KEY_REST && k->t > 2);
        assert_false(k->owner == 1 && k->role == FFACE_KEY_REST && k->t < 4);
    }
    assert_close(fap_at(q, 31, 9.4), 0, 0);
    fface_affect_plan_free(p);
    fface_affect_plan_free(q);
    /* The paper's gap (Tattack of b - Tsustain of a = 0.8 s): joined only past a 0.8 s threshold. */
    on.gap = FFACE_GAP_PAPER;
    q = face(&l, lib, t, &on);
    assert_int_equal(q->deleted, 0);
    fface_affect_plan_free(q);
    on.threshold = 0.81;
    q = face(&l, lib, t, &on);
    assert_int_equal(q->deleted, 2);
    fface_affect_plan_free(q);
    fface_cf_list_clear(&l);
    fface_affect_timing_free(t);
    fface_library_free(lib);
}

static void test_overlap_and_expressivity(void **state)
{
    (void)state;
    fface_library *lib = library();
    fface_affect_timing *t = timing();
    fface_cf_list l = cf_list_new(3, 12);
    cf_add(&l, FFACE_CF_AFFECT, "a", 0, 10);
    cf_add(&l, FFACE_CF_AFFECT, "b", 2, 4);
    cf_add(&l, FFACE_CF_AFFECT, "a", 2, 2);   /* left no time by nothing: an empty span */
    fface_affect_opts off;
    fface_affect_opts_default(&off);
    off.coarticulation = 0;
    fface_affect_plan *p = face(&l, lib, t, &off);
    assert_int_equal(p->n, 2);
    assert_int_equal(p->dropped_empty, 1);
    assert_close(p->show[0].sustain, 2, 0);   /* cut at b's start */
    assert_close(p->show[0].release, 2, 0);   /* and its release with it */
    fface_affect_plan_free(p);
    /* SPC scales FS1, TMP the phases, OAC drops. */
    l.n = 0;
    fface_cf *c = cf_add(&l, FFACE_CF_AFFECT, "a", 1, 3);
    c->expr.spc = 1;
    c->expr.tmp = 1;
    p = face(&l, lib, t, NULL);
    assert_close(fap_at(p, 31, p->show[0].attack), 150, 1e-9);
    assert_close(p->show[0].attack - 1, 0.15, 1e-12);
    assert_close(p->show[0].release - 3, 0.2, 1e-12);
    fface_affect_plan_free(p);
    /* APML's intensity multiplies the apex with SPC's factor: 100 x 1.5 x 0.5 */
    c->intensity = 0.5;
    p = face(&l, lib, t, NULL);
    assert_close(fap_at(p, 31, p->show[0].attack), 75, 1e-9);
    assert_close(p->show[0].amplitude, 0.75, 1e-12);
    fface_affect_plan_free(p);
    c->intensity = 1;
    c->expr.tmp = -1;
    p = face(&l, lib, t, NULL);
    assert_close(p->show[0].attack - 1, 0.45, 1e-12);
    fface_affect_plan_free(p);
    c->expr.oac = 0.3;   /* 0.6 < 1 - 0.3 */
    p = face(&l, lib, t, NULL);
    assert_int_equal(p->n, 0);
    assert_int_equal(p->dropped_oac, 1);
    fface_affect_plan_free(p);
    snprintf(c->type, sizeof c->type, "fast");   /* its own row: activation 0.9 */
    p = face(&l, lib, t, NULL);
    assert_int_equal(p->n, 1);
    assert_close(p->show[0].attack - 1, 0.1 * 1.5, 1e-12);
    fface_affect_plan_free(p);
    fface_cf_list_clear(&l);
    fface_affect_timing_free(t);
    fface_library_free(lib);
}

static void expect_plan_error(const fface_cf_list *l, const fface_library *lib, const fface_affect_timing *t,
                              const fface_affect_opts *o, int code, const char *fragment)
{
    fface_affect_plan *p = (fface_affect_plan *)1;
    fface_error err;
    fface_error_clear(&err);
    assert_int_equal(fface_affect_plan_compute(l, lib, t, o, &p, &err), code);
    assert_null(p);
    if (!strstr(err.message, fragment))
        fail_msg("'%s' not in '%s'", fragment, err.message);
}

static void test_complex_affects(void **state)
{
    (void)state;
    fface_library *lib;
    fface_error err;
    assert_int_equal(fface_library_load_bundled(&lib, &err), FFACE_OK);
    fface_complex *ctx;
    assert_int_equal(fface_complex_load(lib, NULL, &ctx, &err), FFACE_OK);
    fface_affect_timing *t = timing();
    fface_cf_list l = cf_list_new(4, 12);
    cf_add(&l, FFACE_CF_AFFECT, "complex:masked(disappointment, joy)", 1, 3);
    cf_add(&l, FFACE_CF_AFFECT, "complex:fake(joy)", 5, 6);
    cf_add(&l, FFACE_CF_AFFECT, "complex:inhibited(anger)", 8, 9);
    fface_affect_opts o;
    fface_affect_opts_default(&o);
    o.complex = ctx;
    fface_affect_plan *p = face(&l, lib, t, &o);
    assert_int_equal(p->n, 3);
    /* The apex of each equals the complex module's expression, FAP by FAP. */
    fface_complex_workspace *ws = fface_complex_workspace_alloc(ctx);
    fface_complex_result *res = fface_complex_result_alloc();
    const fface_expr *dis = fface_library_find(lib, "disappointment"), *joy = fface_library_find(lib, "joy"),
                     *anger = fface_library_find(lib, "anger");
    for (int k = 0; k < 3; k++) {
        int rc = k == 0   ? fface_complex_masked(ctx, dis, joy, &o.complex_opts, ws, res, &err)
                 : k == 1 ? fface_complex_fake(ctx, joy, &o.complex_opts, ws, res, &err)
                          : fface_complex_inhibited(ctx, anger, &o.complex_opts, ws, res, &err);
        assert_int_equal(rc, FFACE_OK);
        double v[FFACE_NFAPS + 1];
        fface_keytrack_eval(p->track, p->show[k].attack, NULL, v);
        size_t nonzero = 0;
        for (int f = 3; f <= FFACE_NFAPS; f++) {
            const fface_fapvalue *fv = fface_expr_get(&res->expr, f);
            double want = fv && !fface_affect_fap_reserved(f) ? fv->value : 0;
            assert_close(v[f], want, 1e-9);
            nonzero += want != 0;
        }
        assert_true(nonzero > 0);
    }
    fface_complex_result_free(res);
    fface_complex_workspace_free(ws);
    fface_affect_plan_free(p);
    /* Errors: the line of the function, the reason. */
    o.complex = NULL;
    expect_plan_error(&l, lib, t, &o, FFACE_EINVAL, "needs the complex module");
    o.complex = ctx;
    l.n = 0;
    cf_add(&l, FFACE_CF_AFFECT, "complex:masked(joy)", 1, 2);
    expect_plan_error(&l, lib, t, &o, FFACE_EPARSE, "is not complex:masked(A,B)");
    snprintf(l.items[0].type, sizeof l.items[0].type, "complex:qualified(joy)");
    expect_plan_error(&l, lib, t, &o, FFACE_EPARSE, "is not complex:masked(A,B)");
    snprintf(l.items[0].type, sizeof l.items[0].type, "complex:fake(joy) x");
    expect_plan_error(&l, lib, t, &o, FFACE_EPARSE, "is not complex");
    snprintf(l.items[0].type, sizeof l.items[0].type, "complex:fake(glee)");
    expect_plan_error(&l, lib, t, &o, FFACE_ENOTFOUND, "unknown expression 'glee'");
    snprintf(l.items[0].type, sizeof l.items[0].type, "complex:masked(joy,glee)");
    expect_plan_error(&l, lib, t, &o, FFACE_ENOTFOUND, "unknown expression 'glee'");
    cf_add(&l, FFACE_CF_AFFECT, "glee", 3, 4);
    l.items[0] = l.items[1];
    l.n = 1;
    fface_affect_plan *q;
    assert_int_equal(fface_affect_plan_compute(&l, lib, t, &o, &q, &err), FFACE_ENOTFOUND);
    assert_int_equal(err.line, 2);
    assert_int_equal(fface_affect_plan_compute(&l, NULL, t, &o, &q, &err), FFACE_ENOTFOUND);
    assert_non_null(strstr(err.message, "no expression library"));
    assert_int_equal(fface_affect_plan_compute(&l, lib, NULL, &o, &q, &err), FFACE_EINVAL);
    o.threshold = NAN;
    assert_int_equal(fface_affect_plan_compute(&l, lib, t, &o, &q, &err), FFACE_EINVAL);
    o.threshold = INFINITY;
    assert_int_equal(fface_affect_plan_compute(&l, lib, t, &o, &q, &err), FFACE_EINVAL);
    o.threshold = -0.5;
    assert_int_equal(fface_affect_plan_compute(&l, lib, t, &o, &q, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "face plan: NULL argument or bad threshold");
    o.threshold = 0;
    assert_int_equal(fface_affect_plan_compute(NULL, lib, t, &o, &q, &err), FFACE_EINVAL);
    assert_int_equal(fface_affect_plan_compute(&l, lib, t, &o, NULL, &err), FFACE_EINVAL);
    fface_cf *items = l.items;
    l.items = NULL;   /* items promised but absent */
    assert_int_equal(fface_affect_plan_compute(&l, lib, t, &o, &q, &err), FFACE_EINVAL);
    l.items = items;
    fface_affect_plan_free(NULL);
    fface_cf_list_clear(&l);
    fface_affect_timing_free(t);
    fface_complex_free(ctx);
    fface_library_free(lib);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_timing_table),   cmocka_unit_test(test_timing_errors),
        cmocka_unit_test(test_adsr_keys),      cmocka_unit_test(test_coarticulation),
        cmocka_unit_test(test_overlap_and_expressivity), cmocka_unit_test(test_complex_affects),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
