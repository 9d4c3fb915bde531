/* Unit tests of the gaze model (gaze.c): the network file and every error of its reader, the
 * first-match resolution of the table, the seeded plans (same seed same plan, another seed another
 * one), the duration bounds of runs and region holds, deterministic networks, asked regions, the
 * eye directions inside their sectors.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "anim_cf_helpers.h"
#include "fuzzyface/anim/gaze.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define PARAMS                                                                                                 \
    "[parameters]\nname,value\nlookat_min,1\nlookat_max,3\nlookaway_min,0.5\nlookaway_max,1.5\n"              \
    "region_min,0.2\nregion_max,0.6\namplitude_min,8000\namplitude_max,20000\nthx,17000\nthy,9000\nthz,17000\n"
#define CPT_HEADER "[cpt]\nrole,turn,info,emphasis,previous,p_lookat,p_lookaway\n"
#define REGIONS "[regions]\nkind,type,region\naffect,sadness,down\nmeta-cognitive,*,up-left\n"

static fface_gaze_model *model_of(const char *text)
{
    fface_gaze_model *m;
    fface_error err;
    int rc = fface_gaze_model_parse(text, strlen(text), "g.csv", &m, &err);
    if (rc)
        fail_msg("%s:%ld: %s", err.file, err.line, err.message);
    return m;
}

/* Every combination P(LookAt) = p. */
static fface_gaze_model *constant_model(const char *p, const char *q)
{
    char text[2048];
    snprintf(text, sizeof text, PARAMS CPT_HEADER "*,*,*,*,*,%s,%s\n" REGIONS, p, q);
    return model_of(text);
}

static void test_default_model(void **state)
{
    (void)state;
    fface_gaze_model *m;
    fface_error err;
    assert_int_equal(fface_gaze_model_load_bundled(&m, &err), FFACE_OK);
    const fface_gaze_params *p = fface_gaze_model_params(m);
    assert_close(p->thx, 17000, 0);
    assert_close(p->thy, 9000, 0);
    assert_close(p->lookat_min, 1.0, 0);
    assert_close(p->lookaway_max, 2.0, 0);
    fface_gaze_context c = {.speaker = 1, .turn = FFACE_TURN_GIVE, .info = FFACE_INFO_THEME, .emphasis = 1,
                            .previous = FFACE_GAZE_LOOKAWAY};
    assert_close(fface_gaze_model_p_lookat(m, &c), 0.9, 0);          /* giving the turn comes first */
    c.turn = FFACE_TURN_NONE;
    assert_close(fface_gaze_model_p_lookat(m, &c), 0.8, 0);          /* then emphasis */
    c.emphasis = 0;
    assert_close(fface_gaze_model_p_lookat(m, &c), 0.4, 0);          /* theme, after a look-away */
    c.info = FFACE_INFO_RHEME;
    assert_close(fface_gaze_model_p_lookat(m, &c), 0.75, 0);
    c.speaker = 0;
    c.previous = FFACE_GAZE_LOOKAT;
    assert_close(fface_gaze_model_p_lookat(m, &c), 0.8, 0);          /* a listener */
    assert_true(fface_gaze_model_cpt_line(m, &c) > 20);
    c.info = 3;
    assert_close(fface_gaze_model_p_lookat(m, &c), -1, 0);
    assert_int_equal(fface_gaze_model_cpt_line(m, &c), 0);
    fface_cf_list l = cf_list_new(2, 1);
    fface_cf *cf = cf_add(&l, FFACE_CF_METACOGNITIVE, "thinking", 0, 1);
    assert_int_equal(fface_gaze_model_region(m, cf), fface_gaze_region_parse("up-left"));
    cf = cf_add(&l, FFACE_CF_AFFECT, "joy", 0, 1);
    assert_int_equal(fface_gaze_model_region(m, cf), -1);
    /* no model, context or function */
    assert_close(fface_gaze_model_p_lookat(NULL, &c), -1, 0);
    assert_close(fface_gaze_model_p_lookat(m, NULL), -1, 0);
    assert_int_equal(fface_gaze_model_cpt_line(NULL, &c), 0);
    assert_int_equal(fface_gaze_model_cpt_line(m, NULL), 0);
    assert_int_equal(fface_gaze_model_region(NULL, cf), -1);
    assert_int_equal(fface_gaze_model_region(m, NULL), -1);
    assert_int_equal(fface_gaze_plan_find(NULL, 0, NULL), -1);
    fface_cf_list_clear(&l);
    fface_gaze_model_free(m);
    fface_gaze_model_free(NULL);
}

static void test_regions(void **state)
{
    (void)state;
    for (int r = 0; r < FFACE_GAZE_NREGIONS; r++)
        assert_int_equal(fface_gaze_region_parse(fface_gaze_region_name(r)), r);
    assert_string_equal(fface_gaze_region_name(3), "down-right");
    assert_string_equal(fface_gaze_state_name(FFACE_GAZE_LOOKAT), "lookat");
    assert_string_equal(fface_gaze_state_name(FFACE_GAZE_LOOKAWAY), "lookaway");
    assert_string_equal(fface_gaze_state_name(2), "?");
    assert_null(fface_gaze_region_name(8));
    assert_null(fface_gaze_region_name(-1));
    assert_int_equal(fface_gaze_region_parse("sideways"), -1);
    assert_int_equal(fface_gaze_region_parse(NULL), -1);
    fface_gaze_model *m = constant_model("0.5", "0.5");
    fface_cf_list l = cf_list_new(1, 1);
    fface_cf *cf = cf_add(&l, FFACE_CF_METACOGNITIVE, "planning", 0, 1);   /* the kind's '*' row */
    assert_int_equal(fface_gaze_model_region(m, cf), 7);
    fface_cf_list_clear(&l);
    fface_gaze_model_free(m);
}

static void expect_error(const char *text, int code, long line, const char *fragment)
{
    fface_gaze_model *m = (fface_gaze_model *)1;
    fface_error err;
    fface_error_clear(&err);
    assert_int_equal(fface_gaze_model_parse(text, strlen(text), "bad.csv", &m, &err), code);
    assert_null(m);
    assert_int_equal(err.line, line);
    if (!strstr(err.message, fragment))
        fail_msg("'%s' not in '%s'", fragment, err.message);
}

static void test_model_errors(void **state)
{
    (void)state;
    const char *ok_cpt = CPT_HEADER "*,*,*,*,*,0.5,0.5\n";
    char t[4096];
    expect_error("name,value\n", FFACE_EPARSE, 1, "before any section");
    expect_error("[shapes]\n", FFACE_EPARSE, 1, "unknown section");
    expect_error("[cpt]\nrole,turn\n", FFACE_EPARSE, 2, "expected the header");
    expect_error(PARAMS "[parameters]\n", FFACE_EDUP, 14, "given twice");
    expect_error("[parameters]\nname,value\nlookat_min\n", FFACE_EPARSE, 3, "expected 2 fields");
    expect_error("[parameters]\nname,value\nspeed,1\n", FFACE_ENOTFOUND, 3, "unknown parameter");
    expect_error("[parameters]\nname,value\nthx,x\n", FFACE_EPARSE, 3, "thx");
    expect_error("[parameters]\nname,value\nthx,0\n", FFACE_ERANGE, 3, "must be > 0");
    expect_error("[parameters]\nname,value\nthx,1\nthx,2\n", FFACE_EDUP, 4, "already given on line 3");
    expect_error(CPT_HEADER "*,*,*,*\n", FFACE_EPARSE, 3, "expected 7 fields");
    expect_error(CPT_HEADER "robot,*,*,*,*,0.5,0.5\n", FFACE_ENOTFOUND, 3, "unknown role");
    expect_error(CPT_HEADER "*,keep,*,*,*,0.5,0.5\n", FFACE_ENOTFOUND, 3, "unknown turn");
    expect_error(CPT_HEADER "*,*,*,*,look,0.5,0.5\n", FFACE_ENOTFOUND, 3, "unknown previous");
    expect_error(CPT_HEADER "*,*,*,*,*,half,0.5\n", FFACE_EPARSE, 3, "p_lookat");
    expect_error(CPT_HEADER "*,*,*,*,*,0.5,-\n", FFACE_EPARSE, 3, "p_lookaway");
    expect_error(CPT_HEADER "*,*,*,*,*,1.5,-0.5\n", FFACE_ERANGE, 3, "[0, 1]");
    expect_error(CPT_HEADER "*,*,*,*,*,-0.5,1.5\n", FFACE_ERANGE, 3, "probabilities must lie in [0, 1]");
    expect_error(CPT_HEADER "*,*,*,*,*,0.5,1.5\n", FFACE_ERANGE, 3, "[0, 1]");
    expect_error(CPT_HEADER "*,*,*,*,*,0.5,-0.5\n", FFACE_ERANGE, 3, "[0, 1]");
    expect_error(CPT_HEADER "*,*,*,*,*,0.5,0.6\n", FFACE_EINVAL, 3, "sums to 1.1");
    expect_error(CPT_HEADER "speaker,*,*,*,*,0.5,0.5\nspeaker,*,*,*,*,0.4,0.6\n", FFACE_EDUP, 4, "as line 3");
    expect_error("[regions]\nkind,type,region\naffect,sadness\n", FFACE_EPARSE, 3, "expected 3 fields");
    expect_error("[regions]\nkind,type,region\ngesture,x,up\n", FFACE_ENOTFOUND, 3, "unknown function kind");
    expect_error("[regions]\nkind,type,region\naffect,,up\n", FFACE_ERANGE, 3, "type must have");
    expect_error("[regions]\nkind,type,region\naffect,x,behind\n", FFACE_ENOTFOUND, 3, "unknown region");
    expect_error("[regions]\nkind,type,region\naffect,x,up\naffect,x,down\n", FFACE_EDUP, 4, "already given");
    /* Whole-file checks. */
    snprintf(t, sizeof t, "%s%s", PARAMS, ok_cpt);
    expect_error(t, FFACE_EPARSE, 0, "section [regions] missing");
    snprintf(t, sizeof t, "[parameters]\nname,value\nthx,1\n%s%s", ok_cpt, REGIONS);
    expect_error(t, FFACE_EINVAL, 0, "parameter lookat_min missing");
    snprintf(t, sizeof t, "[parameters]\nname,value\nlookat_min,1\nlookat_max,0.5\nlookaway_min,0.5\n"
             "lookaway_max,1.5\nregion_min,0.2\nregion_max,0.6\namplitude_min,8000\namplitude_max,20000\n"
             "thx,17000\nthy,9000\nthz,17000\n%s%s", ok_cpt, REGIONS);
    expect_error(t, FFACE_ERANGE, 4, "lookat_max < lookat_min");
    expect_error(PARAMS CPT_HEADER "speaker,*,*,*,*,0.5,0.5\n" REGIONS, FFACE_EINVAL, 0,
                 "no [cpt] row matches listener,none,none,no,lookaway");
    expect_error(PARAMS CPT_HEADER "*,*,*,*,*,0.5,0.5\nspeaker,*,*,*,*,0.4,0.6\n" REGIONS, FFACE_EINVAL, 17,
                 "row never used");
    char rows[8192] = "[regions]\nkind,type,region\n";
    for (int i = 0; i < 257; i++)
        snprintf(rows + strlen(rows), sizeof rows - strlen(rows), "affect,e%d,up\n", i);
    expect_error(rows, FFACE_ERANGE, 259, "more than 256 rows");
    /* 289 distinct rows: one more than the reader holds. */
    static char cpt[32768];
    snprintf(cpt, sizeof cpt, CPT_HEADER);
    static const char *const roles[] = {"*", "speaker", "listener"}, *const turns[] = {"*", "take", "give", "none"},
                             *const prevs[] = {"*", "lookat", "lookaway"};
    int rows_written = 0;
    for (int r = 0; r < 3 && rows_written < 289; r++)
        for (int tu = 0; tu < 4 && rows_written < 289; tu++)
            for (int in = 0; in < 4 && rows_written < 289; in++)
                for (int em = 0; em < 3 && rows_written < 289; em++)
                    for (int pv = 0; pv < 3 && rows_written < 289; pv++, rows_written++) {
                        static const char *const infos[] = {"*", "theme", "rheme", "none"}, *const emphs[] = {"*", "yes", "no"};
                        snprintf(cpt + strlen(cpt), sizeof cpt - strlen(cpt), "%s,%s,%s,%s,%s,0.5,0.5\n", roles[r],
                                 turns[tu], infos[in], emphs[em], prevs[pv]);
                    }
    expect_error(cpt, FFACE_ERANGE, 291, "more than 288 rows");
    fface_gaze_model *m;
    fface_error err;
    assert_int_equal(fface_gaze_model_load("/nonexistent/g.csv", &m, &err), FFACE_EIO);
    assert_null(m);
}

static int same_plan(const fface_gaze_plan *a, const fface_gaze_plan *b)
{
    return a->n == b->n && memcmp(a->iv, b->iv, a->n * sizeof *a->iv) == 0;
}

static fface_gaze_plan *gaze(const fface_cf_list *l, const fface_gaze_model *m, unsigned long seed)
{
    fface_gaze_plan *p;
    fface_error err;
    assert_int_equal(fface_gaze_plan_compute(l, m, seed, &p, &err), FFACE_OK);
    return p;
}

/* Runs: maximal sequences of intervals of one state; checks the tiling on the way. */
static void check_runs(const fface_gaze_plan *p, const fface_gaze_params *g, double duration)
{
    assert_true(p->n > 0);
    assert_close(p->iv[0].start, 0, 0);
    assert_close(p->iv[p->n - 1].end, duration, 0);
    assert_int_equal(p->iv[0].state, FFACE_GAZE_LOOKAT);
    size_t i = 0;
    while (i < p->n) {
        size_t j = i;
        while (j + 1 < p->n && p->iv[j + 1].state == p->iv[i].state)
            j++;
        int at = p->iv[i].state == FFACE_GAZE_LOOKAT;
        if (at)
            assert_int_equal(j, i);   /* a LookAt run is one interval */
        double len = p->iv[j].end - p->iv[i].start;
        double lo = at ? g->lookat_min : g->lookaway_min, hi = at ? g->lookat_max : g->lookaway_max;
        if (j + 1 < p->n)
            assert_true(len >= lo - 1e-9 && len <= hi + 1e-9);
        else
            assert_true(len <= hi + 1e-9);
        for (size_t k = i; k <= j; k++) {
            const fface_gaze_interval *iv = &p->iv[k];
            if (k + 1 < p->n)
                assert_close(iv->end, p->iv[k + 1].start, 0);
            if (at) {
                assert_int_equal(iv->region, -1);
                continue;
            }
            assert_true(iv->region >= 0 && iv->region < 8);
            if (k < j)   /* a hold, unless the run ended it */
                assert_true(iv->end - iv->start >= g->region_min - 1e-9 && iv->end - iv->start <= g->region_max + 1e-9);
            if (k > i && iv->cf < 0)
                assert_int_not_equal(iv->region, p->iv[k - 1].region);
            /* Direction in the region's sector: clockwise angle from up, 45 degrees a region. */
            double angle = atan2(-iv->yaw, -iv->pitch), centre = iv->region * M_PI / 4;
            double d = remainder(angle - centre, 2 * M_PI);
            assert_true(fabs(d) <= M_PI / 8 + 1e-9);
            double amp = hypot(iv->yaw, iv->pitch);
            assert_true(amp >= g->amplitude_min - 1e-6 && amp <= g->amplitude_max + 1e-6);
        }
        i = j + 1;
    }
}

static void test_seeded_plans(void **state)
{
    (void)state;
    fface_gaze_model *m;
    fface_error err;
    assert_int_equal(fface_gaze_model_load_bundled(&m, &err), FFACE_OK);
    fface_cf_list l = cf_list_new(8, 120);
    cf_add(&l, FFACE_CF_THEME, "", 0, 40);
    cf_add(&l, FFACE_CF_EMPHASIS, "Hstar", 10, 12);
    cf_add(&l, FFACE_CF_RHEME, "", 40, 90);
    cf_add(&l, FFACE_CF_TURN, "give", 90, 120);
    fface_gaze_plan *a = gaze(&l, m, 42), *b = gaze(&l, m, 42), *c = gaze(&l, m, 43);
    assert_true(same_plan(a, b));
    assert_false(same_plan(a, c));
    assert_int_equal(a->seed, 42);
    check_runs(a, fface_gaze_model_params(m), 120);
    check_runs(c, fface_gaze_model_params(m), 120);
    /* The lookup of a time. */
    size_t cur = 0;
    for (size_t i = 0; i < a->n; i++) {
        double mid = (a->iv[i].start + a->iv[i].end) / 2;
        assert_int_equal(fface_gaze_plan_find(a, mid, &cur), (long)i);
        assert_int_equal(fface_gaze_plan_find(a, mid, NULL), (long)i);
    }
    assert_int_equal(fface_gaze_plan_find(a, 1e9, &cur), (long)a->n - 1);
    assert_int_equal(fface_gaze_plan_find(a, -1, &cur), 0);
    fface_gaze_plan empty = {0};
    assert_int_equal(fface_gaze_plan_find(&empty, 0, NULL), -1);
    fface_gaze_plan_free(a);
    fface_gaze_plan_free(b);
    fface_gaze_plan_free(c);
    fface_cf_list_clear(&l);
    fface_gaze_model_free(m);
}

/* Seconds of LookAt in a plan. */
static double lookat_time(const fface_gaze_plan *p)
{
    double s = 0;
    for (size_t i = 0; i < p->n; i++)
        if (p->iv[i].state == FFACE_GAZE_LOOKAT)
            s += p->iv[i].end - p->iv[i].start;
    return s;
}

static void test_network_drives_the_plan(void **state)
{
    (void)state;
    fface_cf_list l = cf_list_new(2, 200);
    /* P(LookAt) = 1: LookAt runs last their maximum (3 s), each look-away one piece. */
    fface_gaze_model *m = constant_model("1", "0");
    fface_gaze_plan *p = gaze(&l, m, 7);
    check_runs(p, fface_gaze_model_params(m), 200);
    for (size_t i = 0; i + 1 < p->n; i++)
        if (p->iv[i].state == FFACE_GAZE_LOOKAT)
            assert_close(p->iv[i].end - p->iv[i].start, 3, 1e-9);
    fface_gaze_plan_free(p);
    fface_gaze_model_free(m);
    /* P(LookAt) = 0: look-away runs last their maximum (1.5 s). */
    m = constant_model("0", "1");
    p = gaze(&l, m, 7);
    check_runs(p, fface_gaze_model_params(m), 200);
    size_t i = 0;
    while (i < p->n) {
        size_t j = i;
        while (j + 1 < p->n && p->iv[j + 1].state == p->iv[i].state)
            j++;
        if (p->iv[i].state == FFACE_GAZE_LOOKAWAY && j + 1 < p->n)
            assert_close(p->iv[j].end - p->iv[i].start, 1.5, 1e-9);
        i = j + 1;
    }
    fface_gaze_plan_free(p);
    fface_gaze_model_free(m);
    /* The default network: a speaker looks at the listener more in a rheme than in a theme, and a
     * listener more than a speaker in a theme (the shares differ by far more than the draws' noise
     * over 1000 s: about 0.6 of the time against 0.45). */
    assert_int_equal(fface_gaze_model_load_bundled(&m, NULL), FFACE_OK);
    fface_cf_list theme = cf_list_new(1, 1000), rheme = cf_list_new(1, 1000);
    cf_add(&theme, FFACE_CF_THEME, "", 0, 1000);
    cf_add(&rheme, FFACE_CF_RHEME, "", 0, 1000);
    fface_gaze_plan *pt = gaze(&theme, m, 3), *pr = gaze(&rheme, m, 3);
    theme.speaker = 0;
    fface_gaze_plan *pl = gaze(&theme, m, 3);
    assert_true(lookat_time(pr) > lookat_time(pt) + 50);
    assert_true(lookat_time(pl) > lookat_time(pt) + 50);
    fface_gaze_plan_free(pt);
    fface_gaze_plan_free(pr);
    fface_gaze_plan_free(pl);
    fface_cf_list_clear(&theme);
    fface_cf_list_clear(&rheme);
    fface_gaze_model_free(m);
    fface_cf_list_clear(&l);
}

static void test_asked_regions(void **state)
{
    (void)state;
    fface_gaze_model *m = constant_model("0.3", "0.7");
    fface_cf_list l = cf_list_new(2, 60);
    cf_add(&l, FFACE_CF_AFFECT, "sadness", 0, 30);
    fface_gaze_plan *p = gaze(&l, m, 11);
    size_t away = 0;
    for (size_t i = 0; i < p->n; i++) {
        const fface_gaze_interval *iv = &p->iv[i];
        if (iv->state != FFACE_GAZE_LOOKAWAY)
            continue;
        if (iv->start < 30) {
            assert_int_equal(iv->region, 4);   /* down */
            assert_int_equal(iv->cf, 0);
            away++;
        } else {
            assert_int_equal(iv->cf, -1);
        }
    }
    assert_true(away >= 3);
    fface_gaze_plan_free(p);
    /* Errors and the empty document. */
    fface_error err;
    assert_int_equal(fface_gaze_plan_compute(NULL, m, 1, &p, &err), FFACE_EINVAL);
    l.duration = NAN;
    assert_int_equal(fface_gaze_plan_compute(&l, m, 1, &p, &err), FFACE_EINVAL);
    l.duration = INFINITY;
    assert_int_equal(fface_gaze_plan_compute(&l, m, 1, &p, &err), FFACE_EINVAL);
    l.duration = -1;
    assert_int_equal(fface_gaze_plan_compute(&l, m, 1, &p, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "gaze plan: NULL argument or bad duration");
    l.duration = 0;
    assert_int_equal(fface_gaze_plan_compute(&l, NULL, 1, &p, &err), FFACE_EINVAL);
    assert_int_equal(fface_gaze_plan_compute(&l, m, 1, NULL, &err), FFACE_EINVAL);
    fface_cf *items = l.items;
    size_t nitems = l.n;
    l.n = 1;
    l.items = NULL;   /* items promised but absent */
    assert_int_equal(fface_gaze_plan_compute(&l, m, 1, &p, &err), FFACE_EINVAL);
    l.items = items;
    l.n = nitems;
    p = gaze(&l, m, 1);
    assert_int_equal(p->n, 0);
    fface_gaze_plan_free(p);
    fface_gaze_plan_free(NULL);
    fface_cf_list_clear(&l);
    fface_gaze_model_free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_model), cmocka_unit_test(test_regions),
        cmocka_unit_test(test_model_errors),  cmocka_unit_test(test_seeded_plans),
        cmocka_unit_test(test_network_drives_the_plan), cmocka_unit_test(test_asked_regions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
