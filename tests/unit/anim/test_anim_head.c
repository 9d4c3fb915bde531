/* Unit tests of the head model (head.c): the lexicon reader and every one of its errors, the
 * coarticulation on two close and two distant movements (exactly which keys go), the paper's gap,
 * overlaps, emphasis timing, and each expressivity parameter in its documented direction.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "anim_cf_helpers.h"
#include "fuzzyface/anim/head.h"

#define HEADER "kind,type,movement,activation,duration,cycles,keys\n"

/* One movement "m" of 1 s: positions at 0.3 and 0.7; a composed "nod" of 0.5 s; a weak emphasis. */
static const char LEX[] = HEADER
    "performative,inform,m,0.7,1.0,1,0.3:1000:0:0 0.7:-500:0:0\n"
    "performative,agree,nod,0.8,0.5,2,0.15:7000:0:0 0.35:-2500:0:0\n"
    "performative,warn,low,0.4,1.0,1,0.3:500:0:0 0.7:400:0:0\n"
    "# a comment, and a blank line\n\n"
    "emphasis,weak,small,0.3,0.3,1,0.1:3000:0:0\n"
    "emphasis,*,big,0.9,0.4,1,0.12:8000:0:0 0.25:-1500:0:0\n"
    "affect,*,tilt,0.6,2.0,1,0.5:0:0:6000\n";

static fface_head_lexicon *lexicon(void)
{
    fface_head_lexicon *lex;
    fface_error err;
    assert_int_equal(fface_head_lexicon_parse(LEX, strlen(LEX), "lex.csv", &lex, &err), FFACE_OK);
    return lex;
}

static fface_head_plan *plan(const fface_cf_list *l, const fface_head_lexicon *lex, const fface_head_opts *o)
{
    fface_head_plan *p;
    fface_error err;
    assert_int_equal(fface_head_plan_compute(l, lex, o, &p, &err), FFACE_OK);
    return p;
}

static void test_default_lexicon(void **state)
{
    (void)state;
    fface_head_lexicon *lex;
    fface_error err;
    assert_int_equal(fface_head_lexicon_load_bundled(&lex, &err), FFACE_OK);
    assert_true(fface_head_lexicon_count(lex) >= 30);
    fface_cf_list l = cf_list_new(2, 2);
    fface_cf *c = cf_add(&l, FFACE_CF_PERFORMATIVE, "agree", 0, 1);
    const fface_head_entry *e = fface_head_lexicon_find(lex, c);
    assert_non_null(e);
    assert_string_equal(e->movement, "nod");
    assert_int_equal(e->cycles, 2);
    assert_close(e->pos[0].rv[0], 7000, 0);
    c = cf_add(&l, FFACE_CF_EMPHASIS, "Hstar", 0, 1);
    c->level = FFACE_CF_LEVEL_STRONG;
    e = fface_head_lexicon_find(lex, c);
    assert_non_null(e);
    assert_string_equal(e->type, "strong");
    snprintf(c->type, sizeof c->type, "x");
    c->kind = FFACE_CF_PAUSE;
    assert_null(fface_head_lexicon_find(lex, c));
    assert_null(fface_head_lexicon_entry(lex, fface_head_lexicon_count(lex)));
    fface_head_lexicon_free(lex);
    fface_head_lexicon_free(NULL);
    fface_cf_list_clear(&l);
}

static void test_find_wildcard(void **state)
{
    (void)state;
    fface_head_lexicon *lex = lexicon();
    assert_int_equal(fface_head_lexicon_count(lex), 6);
    assert_int_equal(fface_head_lexicon_entry(lex, 3)->line, 7);   /* comment and blank lines counted */
    fface_cf_list l = cf_list_new(3, 2);
    fface_cf *c = cf_add(&l, FFACE_CF_EMPHASIS, "", 0, 1);
    c->level = FFACE_CF_LEVEL_WEAK;
    assert_string_equal(fface_head_lexicon_find(lex, c)->movement, "small");
    c->level = FFACE_CF_LEVEL_STRONG;
    assert_string_equal(fface_head_lexicon_find(lex, c)->movement, "big");
    c = cf_add(&l, FFACE_CF_AFFECT, "joy", 0, 1);
    assert_string_equal(fface_head_lexicon_find(lex, c)->movement, "tilt");
    c = cf_add(&l, FFACE_CF_PERFORMATIVE, "greet", 0, 1);
    assert_null(fface_head_lexicon_find(lex, c));
    fface_head_lexicon_free(lex);
    fface_cf_list_clear(&l);
}

static void expect_error(const char *text, int code, long line, const char *fragment)
{
    fface_head_lexicon *lex = (fface_head_lexicon *)1;
    fface_error err;
    fface_error_clear(&err);
    assert_int_equal(fface_head_lexicon_parse(text, strlen(text), "bad.csv", &lex, &err), code);
    assert_null(lex);
    assert_int_equal(err.line, line);
    assert_string_equal(err.file, "bad.csv");
    if (!strstr(err.message, fragment))
        fail_msg("'%s' not in '%s'", fragment, err.message);
}

static void test_lexicon_errors(void **state)
{
    (void)state;
    expect_error("", FFACE_EPARSE, 0, "expected the header");
    expect_error("kind,type\n", FFACE_EPARSE, 1, "expected the header");
    expect_error(HEADER "performative,x,m,0.5,1\n", FFACE_EPARSE, 2, "expected 7 fields");
    expect_error(HEADER "gesture,x,m,0.5,1,1,0.5:0:0:0\n", FFACE_ENOTFOUND, 2, "unknown function kind");
    expect_error(HEADER "emphasis,Hstar,m,0.5,1,1,0.5:0:0:0\n", FFACE_ENOTFOUND, 2, "not a level");
    expect_error(HEADER "performative,,m,0.5,1,1,0.5:0:0:0\n", FFACE_ERANGE, 2, "type must have");
    expect_error(HEADER "performative,x,,0.5,1,1,0.5:0:0:0\n", FFACE_ERANGE, 2, "movement must have");
    expect_error(HEADER "performative,x,m,high,1,1,0.5:0:0:0\n", FFACE_EPARSE, 2, "activation");
    expect_error(HEADER "performative,x,m,1.5,1,1,0.5:0:0:0\n", FFACE_ERANGE, 2, "activation 1.5");
    expect_error(HEADER "performative,x,m,0.5,0,1,0.5:0:0:0\n", FFACE_ERANGE, 2, "duration 0");
    expect_error(HEADER "performative,x,m,0.5,61,1,0.5:0:0:0\n", FFACE_ERANGE, 2, "duration 61");
    expect_error(HEADER "performative,x,m,0.5,1,nan,0.5:0:0:0\n", FFACE_EPARSE, 2, "cycles");
    expect_error(HEADER "performative,x,m,0.5,1,1.5,0.5:0:0:0\n", FFACE_ERANGE, 2, "cycles 1.5");
    expect_error(HEADER "performative,x,m,0.5,1,21,0.5:0:0:0\n", FFACE_ERANGE, 2, "cycles 21");
    expect_error(HEADER "performative,x,m,0.5,1,1,0.5:0:0\n", FFACE_EPARSE, 2, "t:hrx:hry:hrz");
    expect_error(HEADER "performative,x,m,0.5,1,1,0.5:0:0:0:0\n", FFACE_EPARSE, 2, "t:hrx:hry:hrz");
    expect_error(HEADER "performative,x,m,0.5,1,1,0.5:0:inf:0\n", FFACE_EPARSE, 2, "t:hrx:hry:hrz");
    expect_error(HEADER "performative,x,m,0.5,1,1,x:0:0:0\n", FFACE_EPARSE, 2, "key 'x:0:0:0' is not t:hrx:hry:hrz");
    expect_error(HEADER "performative,x,m,0.5,1,1,0.5;0:0:0\n", FFACE_EPARSE, 2, "t:hrx:hry:hrz");
    expect_error(HEADER "performative,x,m,0.5,1,1,0.5:0:0:0x\n", FFACE_EPARSE, 2, "t:hrx:hry:hrz");
    expect_error(HEADER "performative,x,m,-0.5,1,1,0.5:0:0:0\n", FFACE_ERANGE, 2, "activation -0.5 outside [0, 1]");
    expect_error(HEADER "performative,x,m,0.5,1,0,0.5:0:0:0\n", FFACE_ERANGE, 2, "cycles 0 is not an integer");
    expect_error(HEADER "performative,x,m,0.5,1,1,0.5:0:100001:0\n", FFACE_ERANGE, 2, "rotation beyond");
    expect_error(HEADER "performative,x,m,0.5,1,1,1:0:0:0\n", FFACE_ERANGE, 2, "outside (0, duration");
    expect_error(HEADER "performative,x,m,0.5,1,1,0:0:0:0\n", FFACE_ERANGE, 2, "outside (0, duration");
    expect_error(HEADER "performative,x,m,0.5,1,1,0.5:0:0:0 0.5:1:0:0\n", FFACE_EINVAL, 2, "not increasing");
    expect_error(HEADER "performative,x,m,0.5,1,1,\n", FFACE_EINVAL, 2, "at least one key");
    expect_error(HEADER "performative,x,m,0.5,1,1,0.5:0:0:0\n\nperformative,x,n,0.5,1,1,0.5:0:0:0\n", FFACE_EDUP, 4,
                 "already given on line 2");
    char many[2048] = HEADER "performative,x,m,0.5,1,1,";
    for (int i = 1; i <= 17; i++)
        snprintf(many + strlen(many), sizeof many - strlen(many), "0.%02d:1:0:0 ", i);
    expect_error(many, FFACE_ERANGE, 2, "more than 16 keys");
    char type[200];
    memset(type, 'a', 99);
    type[99] = '\0';
    char row[400];
    snprintf(row, sizeof row, HEADER "performative,%s,m,0.5,1,1,0.5:0:0:0\n", type);
    expect_error(row, FFACE_ERANGE, 2, "type must have");
    char longline[1200];
    memset(longline, ' ', sizeof longline);
    memcpy(longline, HEADER, strlen(HEADER));
    longline[sizeof longline - 1] = '\0';
    expect_error(longline, FFACE_EPARSE, 2, "line longer than");
    const char nul[] = HEADER "performative,x\0,m";
    fface_head_lexicon *lex;
    fface_error err;
    assert_int_equal(fface_head_lexicon_parse(nul, sizeof nul - 1, NULL, &lex, &err), FFACE_EPARSE);
    assert_string_equal(err.file, "<memory>");
    assert_non_null(strstr(err.message, "NUL"));
    char many_fields[256] = HEADER "a";
    for (int i = 0; i < 20; i++)
        strcat(many_fields, ",a");
    expect_error(many_fields, FFACE_EPARSE, 2, "more than 16 fields");
    /* A file past the 4 MiB limit of the readers. */
    size_t big = (4u << 20) + 1;
    char *huge = malloc(big);
    memset(huge, '#', big);
    char path[512];
    fface_test_tmpfile(huge, big, path, sizeof path);
    free(huge);
    assert_int_equal(fface_head_lexicon_load(path, &lex, &err), FFACE_ERANGE);
    assert_null(lex);
    assert_non_null(strstr(err.message, "larger than"));
    remove(path);
    assert_int_equal(fface_head_lexicon_load("/nonexistent/lex.csv", &lex, &err), FFACE_EIO);
    assert_null(lex);
    assert_string_equal(err.file, "/nonexistent/lex.csv");
}

static void test_load_file(void **state)
{
    (void)state;
    char path[512];
    fface_test_tmpfile(LEX, strlen(LEX), path, sizeof path);
    fface_head_lexicon *lex;
    fface_error err;
    assert_int_equal(fface_head_lexicon_load(path, &lex, &err), FFACE_OK);
    assert_int_equal(fface_head_lexicon_count(lex), 6);
    fface_head_lexicon_free(lex);
    remove(path);
}

/* Key times of a plan's track, with their owners and roles. */
static int has_key(const fface_head_plan *p, double t, int owner, int role)
{
    for (size_t i = 0; i < p->track->n; i++)
        if (fabs(p->track->key[i].t - t) < 1e-12 && p->track->key[i].owner == owner && p->track->key[i].role == role)
            return 1;
    return 0;
}

static void test_coarticulation_deletes_exactly(void **state)
{
    (void)state;
    fface_head_lexicon *lex = lexicon();
    fface_cf_list l = cf_list_new(4, 10);
    /* A, B close (B starts 0.1 s after A's return to rest); C, D distant (1 s apart). */
    cf_add(&l, FFACE_CF_PERFORMATIVE, "inform", 0, 1);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "inform", 1.1, 2);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "inform", 5, 6);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "inform", 7, 8);
    fface_head_opts off, on;
    fface_head_opts_default(&on);
    off = on;
    off.coarticulation = 0;
    fface_head_plan *a = plan(&l, lex, &off), *b = plan(&l, lex, &on);
    assert_int_equal(a->n, 4);
    assert_int_equal(a->track->n, 16);
    assert_int_equal(a->deleted, 0);
    assert_int_equal(b->track->n, 14);
    assert_int_equal(b->deleted, 2);
    /* Exactly A's return to rest (T13 = 1.0) and B's start (T20 = 1.1) are gone. */
    assert_true(has_key(a, 1.0, 0, FFACE_KEY_REST) && has_key(a, 1.1, 1, FFACE_KEY_REST));
    assert_false(has_key(b, 1.0, 0, FFACE_KEY_REST) || has_key(b, 1.1, 1, FFACE_KEY_REST));
    for (size_t i = 0; i < a->track->n; i++) {
        const fface_key *k = &a->track->key[i];
        if (fabs(k->t - 1.0) < 1e-12 || fabs(k->t - 1.1) < 1e-12)
            continue;
        assert_true(has_key(b, k->t, k->owner, k->role));
    }
    assert_true(b->move[0].joined_next && b->move[1].joined_prev);
    assert_false(b->move[1].joined_next || b->move[2].joined_prev || b->move[2].joined_next || b->move[3].joined_prev);
    /* Between A and B the head no longer returns to rest: at 1.05 the curve is between -500 and 1000. */
    double v[3];
    size_t cur = 0;
    fface_keytrack_eval(a->track, 1.05, &cur, v);
    assert_close(v[0], 0, 0);
    cur = 0;
    fface_keytrack_eval(b->track, 1.05, &cur, v);
    assert_true(v[0] > -500 && v[0] < 1000 && fabs(v[0]) > 50);
    fface_head_plan_free(a);
    fface_head_plan_free(b);
    /* The paper's TD = T21 - T12 = 1.4 - 0.7 = 0.7 s: no join at 0.2 s, a join at 0.8 s. */
    on.gap = FFACE_GAP_PAPER;
    b = plan(&l, lex, &on);
    assert_int_equal(b->deleted, 0);
    fface_head_plan_free(b);
    on.threshold = 0.8;
    b = plan(&l, lex, &on);
    assert_int_equal(b->deleted, 2);
    assert_true(b->move[0].joined_next);
    fface_head_plan_free(b);
    fface_head_lexicon_free(lex);
    fface_cf_list_clear(&l);
}

static double peak(const fface_head_plan *p, int axis)
{
    double m = 0, v[3];
    size_t cur = 0;
    for (double t = 0; t < 10; t += 0.001) {
        fface_keytrack_eval(p->track, t, &cur, v);
        if (fabs(v[axis]) > m)
            m = fabs(v[axis]);
    }
    return m;
}

/* |slope after - slope before| at key i (per second), by one-sided differences. */
static double slope_jump(const fface_keytrack *tr, size_t i)
{
    const double h = 1e-7, t = tr->key[i].t;
    double a[3], b[3], c[3];
    fface_keytrack_eval(tr, t - h, NULL, a);
    fface_keytrack_eval(tr, t, NULL, b);
    fface_keytrack_eval(tr, t + h, NULL, c);
    return fabs((c[0] - b[0]) / h - (b[0] - a[0]) / h);
}

/* One agree nod at 1 s with the given expressivity change. */
static fface_head_plan *nod_with(const fface_head_lexicon *lex, const char *expressivity)
{
    fface_cf_list l = cf_list_new(1, 10);
    fface_cf *c = cf_add(&l, FFACE_CF_PERFORMATIVE, "agree", 1, 2);
    fface_error err;
    assert_int_equal(fface_expressivity_parse(expressivity, &c->expr, &err), FFACE_OK);
    fface_head_plan *p = plan(&l, lex, NULL);
    fface_cf_list_clear(&l);
    return p;
}

static void test_expressivity_spc_tmp_rep(void **state)
{
    (void)state;
    fface_head_lexicon *lex = lexicon();
    fface_head_plan *lo = nod_with(lex, "SPC=-1"), *mid = nod_with(lex, ""), *hi = nod_with(lex, "SPC=1");
    /* The keys scale exactly; the sampled peak grows with SPC. */
    assert_close(mid->track->v[3], 7000, 0);
    assert_close(hi->track->v[3], 10500, 1e-9);
    assert_close(lo->track->v[3], 3500, 1e-9);
    assert_true(peak(lo, 0) < peak(mid, 0) && peak(mid, 0) < peak(hi, 0));
    assert_close(peak(hi, 0) / peak(mid, 0), 1.5, 1e-9);
    fface_head_plan_free(lo);
    fface_head_plan_free(hi);
    /* TMP: 2 cycles of 0.5 s last 1 s; x1.5 at TMP = -1, x0.5 at TMP = 1. */
    fface_head_plan *slow = nod_with(lex, "TMP=-1"), *fast = nod_with(lex, "TMP=1");
    assert_close(mid->move[0].end - mid->move[0].start, 1.0, 1e-12);
    assert_close(slow->move[0].end - slow->move[0].start, 1.5, 1e-12);
    assert_close(fast->move[0].end - fast->move[0].start, 0.5, 1e-12);
    fface_head_plan_free(slow);
    fface_head_plan_free(fast);
    /* REP: 2 cycles become 4 at REP = 1 (8 positions), 1 at REP = -1. */
    fface_head_plan *more = nod_with(lex, "REP=1"), *less = nod_with(lex, "REP=-1");
    assert_int_equal(mid->move[0].cycles, 2);
    assert_int_equal(mid->track->n, 2 + 4);
    assert_int_equal(more->move[0].cycles, 4);
    assert_int_equal(more->track->n, 2 + 8);
    assert_int_equal(less->track->n, 2 + 2);
    fface_head_plan_free(more);
    fface_head_plan_free(less);
    fface_head_plan_free(mid);
    fface_head_lexicon_free(lex);
}

/* APML's intensity multiplies the rotations as SPC's factor does, and the two compose: the agree
 * nod's 7000 becomes 17500 at intensity 2.5, 26250 with SPC = 1 as well, 0 at intensity 0. */
static void test_intensity(void **state)
{
    (void)state;
    fface_head_lexicon *lex = lexicon();
    const double intensities[4] = {2.5, 2.5, 0, 1};
    const char *spc[4] = {"", "SPC=1", "", ""};
    const double want[4] = {17500, 26250, 0, 7000};
    for (int k = 0; k < 4; k++) {
        fface_cf_list l = cf_list_new(1, 10);
        fface_cf *c = cf_add(&l, FFACE_CF_PERFORMATIVE, "agree", 1, 2);
        c->intensity = intensities[k];
        fface_error err;
        assert_int_equal(fface_expressivity_parse(spc[k], &c->expr, &err), FFACE_OK);
        fface_head_plan *p = plan(&l, lex, NULL);
        assert_close(p->track->v[3], want[k], 1e-9);
        assert_close(p->move[0].amplitude, want[k] / 7000, 1e-12);
        fface_head_plan_free(p);
        fface_cf_list_clear(&l);
    }
    fface_head_lexicon_free(lex);
}

static void test_expressivity_pwr_fld_oac(void **state)
{
    (void)state;
    fface_head_lexicon *lex = lexicon();
    fface_head_plan *mid = nod_with(lex, ""), *strong = nod_with(lex, "PWR=1"), *sharp = nod_with(lex, "FLD=-1");
    /* PWR = 1: each position overshoots by 20 %, then a settle key returns to it; tension 1. */
    assert_int_equal(strong->track->n, 2 + 8);
    assert_close(strong->track->v[3], 7000 * 1.2, 1e-9);
    assert_int_equal(strong->track->key[2].role, FFACE_KEY_SETTLE);
    assert_close(strong->track->v[6], 7000, 0);
    assert_close(strong->track->key[2].t - strong->track->key[1].t, 0.25 * 0.2, 1e-12);
    assert_close(strong->track->key[1].tcb.tension, 1, 0);
    assert_true(peak(strong, 0) > 1.19 * peak(mid, 0));
    /* FLD = -1: continuity -1, the slopes into and out of a position differ (a corner); at FLD = 0 the
     * curve is smooth (equal slopes, Kochanek-Bartels with c = 0 is C1). */
    assert_close(slope_jump(mid->track, 2), 0, 1);   /* slopes are ~5e4 per second */
    assert_true(slope_jump(sharp->track, 2) > 10000);
    fface_head_plan_free(mid);
    fface_head_plan_free(strong);
    fface_head_plan_free(sharp);
    /* FLD > 0 widens the coarticulation threshold: gap 0.3 s joins at FLD = 1 (0.4 s), not at 0. */
    fface_cf_list l = cf_list_new(2, 10);
    fface_cf *a = cf_add(&l, FFACE_CF_PERFORMATIVE, "inform", 0, 1);
    fface_cf *b = cf_add(&l, FFACE_CF_PERFORMATIVE, "inform", 1.3, 2);
    fface_head_plan *p = plan(&l, lex, NULL);
    assert_int_equal(p->deleted, 0);
    fface_head_plan_free(p);
    a->expr.fld = b->expr.fld = 1;
    p = plan(&l, lex, NULL);
    assert_int_equal(p->deleted, 2);
    fface_head_plan_free(p);
    /* OAC: warn (activation 0.4) is dropped at OAC 0.5 and kept at OAC 0.6. */
    l.n = 0;
    a = cf_add(&l, FFACE_CF_PERFORMATIVE, "warn", 0, 1);
    p = plan(&l, lex, NULL);
    assert_int_equal(p->n, 0);
    assert_int_equal(p->dropped_oac, 1);
    assert_int_equal(p->track->n, 0);
    fface_head_plan_free(p);
    a->expr.oac = 0.6;
    p = plan(&l, lex, NULL);
    assert_int_equal(p->n, 1);
    assert_string_equal(p->move[0].movement, "low");
    fface_head_plan_free(p);
    fface_cf_list_clear(&l);
    fface_head_lexicon_free(lex);
}

static void test_overlap_and_emphasis(void **state)
{
    (void)state;
    fface_head_lexicon *lex = lexicon();
    fface_cf_list l = cf_list_new(4, 10);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "inform", 0, 3);        /* 0.7, ends at 1 */
    fface_cf *e = cf_add(&l, FFACE_CF_EMPHASIS, "Hstar", 0.4, 0.8);
    e->level = FFACE_CF_LEVEL_STRONG;                         /* big, 0.9: replaces it */
    e->accent = 0.6;
    cf_add(&l, FFACE_CF_AFFECT, "joy", 4, 5);                 /* tilt 0.6, 4..6 */
    cf_add(&l, FFACE_CF_PERFORMATIVE, "inform", 5, 6);        /* 0.7 > 0.6: replaces the tilt */
    fface_head_plan *p = plan(&l, lex, NULL);
    assert_int_equal(p->n, 2);
    assert_int_equal(p->dropped_overlap, 2);
    assert_string_equal(p->move[0].movement, "big");
    assert_int_equal(p->move[0].cf, 1);
    assert_int_equal(p->move[0].line, 2);
    /* The emphasis' first position (0.12 s into the movement) falls on the accent. */
    assert_close(p->move[0].first, 0.6, 1e-12);
    assert_close(p->move[0].start, 0.48, 1e-12);
    assert_string_equal(p->move[1].movement, "m");
    assert_close(p->move[1].start, 5, 0);
    fface_head_plan_free(p);
    fface_head_plan *q;
    fface_error err;
    fface_head_opts o;
    fface_head_opts_default(&o);
    o.threshold = -1;
    assert_int_equal(fface_head_plan_compute(&l, lex, &o, &q, &err), FFACE_EINVAL);
    assert_int_equal(fface_head_plan_compute(NULL, lex, NULL, &q, &err), FFACE_EINVAL);
    assert_int_equal(fface_head_plan_compute(&l, NULL, NULL, &q, &err), FFACE_EINVAL);
    assert_int_equal(fface_head_plan_compute(&l, lex, NULL, NULL, &err), FFACE_EINVAL);
    o.threshold = NAN;
    assert_int_equal(fface_head_plan_compute(&l, lex, &o, &q, &err), FFACE_EINVAL);
    o.threshold = INFINITY;
    assert_int_equal(fface_head_plan_compute(&l, lex, &o, &q, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "head plan: NULL argument or bad threshold");
    fface_cf *items = l.items;
    l.items = NULL;   /* items promised but absent */
    assert_int_equal(fface_head_plan_compute(&l, lex, NULL, &q, &err), FFACE_EINVAL);
    l.items = items;
    assert_int_equal(fface_head_lexicon_count(NULL), 0);
    assert_null(fface_head_lexicon_entry(NULL, 0));
    assert_null(fface_head_lexicon_entry(lex, fface_head_lexicon_count(lex)));
    assert_non_null(fface_head_lexicon_entry(lex, 0));
    assert_null(fface_head_lexicon_find(NULL, &l.items[0]));
    assert_null(fface_head_lexicon_find(lex, NULL));
    fface_head_plan_free(NULL);
    fface_cf_list_clear(&l);
    fface_head_lexicon_free(lex);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_lexicon),
        cmocka_unit_test(test_find_wildcard),
        cmocka_unit_test(test_lexicon_errors),
        cmocka_unit_test(test_load_file),
        cmocka_unit_test(test_coarticulation_deletes_exactly),
        cmocka_unit_test(test_expressivity_spc_tmp_rep),
        cmocka_unit_test(test_intensity),
        cmocka_unit_test(test_expressivity_pwr_fld_oac),
        cmocka_unit_test(test_overlap_and_emphasis),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
