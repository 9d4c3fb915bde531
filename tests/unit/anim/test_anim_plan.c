/* Unit tests of the behaviour plan (plan.c): a document planned with the bundled data and sampled
 * into FAP frames (which FAPs, how many frames), reproducibility by seed, the head-gaze validity of
 * every LookAt frame, the eyes countering the head, coarticulation and per-model switches,
 * expressivity through the whole plan, the mouth rule of fface_plan_mix_lips, and the errors.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "anim_cf_helpers.h"
#include "fuzzyface/anim/plan.h"

typedef struct fixture {
    fface_library *lib;
    fface_head_lexicon *lex;
    fface_gaze_model *gaze;
    fface_affect_timing *timing;
} fixture;

static int setup(void **state)
{
    static fixture fx;
    fface_error err;
    if (fface_library_load_bundled(&fx.lib, &err) || fface_head_lexicon_load_bundled(&fx.lex, &err) ||
        fface_gaze_model_load_bundled(&fx.gaze, &err) || fface_affect_timing_load_bundled(&fx.timing, &err))
        return -1;
    *state = &fx;
    return 0;
}

static int teardown(void **state)
{
    fixture *fx = *state;
    fface_library_free(fx->lib);
    fface_head_lexicon_free(fx->lex);
    fface_gaze_model_free(fx->gaze);
    fface_affect_timing_free(fx->timing);
    return 0;
}

/* A 7.3 s document: announce with a joyful theme, an emphasis, a sad rheme with an agreement. */
static fface_cf_list document(void)
{
    fface_cf_list l = cf_list_new(8, 7.3);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "announce", 0, 7.3);
    cf_add(&l, FFACE_CF_THEME, "", 0.2, 3);
    cf_add(&l, FFACE_CF_AFFECT, "joy", 0.2, 3);
    fface_cf *e = cf_add(&l, FFACE_CF_EMPHASIS, "Hstar", 1.5, 2);
    e->level = FFACE_CF_LEVEL_STRONG;
    e->accent = 1.6;
    cf_add(&l, FFACE_CF_RHEME, "", 3.1, 7);
    cf_add(&l, FFACE_CF_AFFECT, "sadness", 3.1, 7);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "agree", 5.3, 6.3);   /* after the sad look-down (3.1 .. 5.1) */
    return l;
}

static void opts_of(const fixture *fx, fface_plan_opts *o)
{
    fface_plan_opts_default(o);
    o->library = fx->lib;
    o->lexicon = fx->lex;
    o->gaze_model = fx->gaze;
    o->timing = fx->timing;
}

static fface_fap_anim *sample(const fface_cf_list *l, const fface_plan_opts *o, fface_plan **keep)
{
    fface_plan *p;
    fface_error err;
    int rc = fface_plan_compute(l, o, &p, &err);
    if (rc)
        fail_msg("%ld: %s", err.line, err.message);
    fface_fap_anim *a = fface_fap_anim_alloc("t", p->fps, p->nframes);
    assert_int_equal(fface_plan_sample(p, a, &err), FFACE_OK);
    if (keep)
        *keep = p;
    else
        fface_plan_free(p);
    return a;
}

static void test_frames_and_faps(void **state)
{
    fixture *fx = *state;
    fface_cf_list l = document();
    fface_plan_opts o;
    opts_of(fx, &o);
    fface_plan *p;
    fface_fap_anim *a = sample(&l, &o, &p);
    assert_int_equal(p->nframes, 183);   /* ceil(7.3 * 25) */
    assert_int_equal(a->nframes, 183);
    assert_true(p->head->n >= 2 && p->gaze->n >= 2 && p->face->n == 2);
    const fface_expr *joy = fface_library_find(fx->lib, "joy");
    for (long n = 0; n < a->nframes; n++) {
        const fface_fap_frame *f = &a->frames[n];
        for (int k = 23; k <= 26; k++)
            assert_true(f->active[k]);
        for (int k = 48; k <= 50; k++)
            assert_true(f->active[k]);
        for (size_t i = 0; i < joy->n; i++)
            assert_int_equal(f->active[joy->v[i].fap], !fface_affect_fap_reserved(joy->v[i].fap));
        for (int k = 1; k <= FFACE_NFAPS; k++)
            if (!((k >= 23 && k <= 26) || (k >= 48 && k <= 50)))
                assert_int_equal(f->active[k], p->face->used[k]);
    }
    /* Joy's apex (crisp value of its first FAP) at its Tattack frame, within the interpolation. */
    long apex = lround(p->face->show[0].attack * 25);
    const fface_fapvalue *v0 = &joy->v[0];
    if (!fface_affect_fap_reserved(v0->fap))
        assert_true(fabs(a->frames[apex].value[v0->fap]) > 0.5 * fabs(v0->value));
    fface_fap_anim_free(a);
    fface_plan_free(p);
    assert_int_equal(fface_plan_frames(7.3, 25), 183);
    assert_int_equal(fface_plan_frames(4, 25), 100);
    assert_int_equal(fface_plan_frames(0.12, 25), 3);   /* 3.0000000000000004 is 3 */
    assert_int_equal(fface_plan_frames(0, 25), 0);
    fface_cf_list_clear(&l);
}

static int same_anim(const fface_fap_anim *a, const fface_fap_anim *b, int from, int to)
{
    for (long n = 0; n < a->nframes; n++)
        for (int k = from; k <= to; k++)
            if (a->frames[n].value[k] != b->frames[n].value[k])
                return 0;
    return 1;
}

static void test_seed(void **state)
{
    fixture *fx = *state;
    fface_cf_list l = document();
    l.duration = 60;   /* long enough for several gaze changes */
    fface_plan_opts o;
    opts_of(fx, &o);
    o.seed = 5;
    fface_fap_anim *a = sample(&l, &o, NULL), *b = sample(&l, &o, NULL);
    o.seed = 6;
    fface_fap_anim *c = sample(&l, &o, NULL);
    for (long n = 0; n < a->nframes; n++)
        assert_true(fface_fap_frame_equal(&a->frames[n], &b->frames[n]));
    assert_false(same_anim(a, c, 23, 26));   /* another gaze */
    fface_fap_anim_free(a);
    fface_fap_anim_free(b);
    fface_fap_anim_free(c);
    fface_cf_list_clear(&l);
}

static void test_head_gaze_valid(void **state)
{
    fixture *fx = *state;
    fface_cf_list l = document();
    l.items[5].expr.spc = 1;   /* sadness looks down 18000 deep: beyond thx */
    fface_plan_opts o;
    opts_of(fx, &o);
    size_t corrected_total = 0, lookat_frames = 0;
    for (unsigned long seed = 1; seed <= 6; seed++) {
        o.seed = seed;
        fface_plan *p;
        fface_fap_anim *a = sample(&l, &o, &p);
        corrected_total += p->corrected;
        assert_close(p->th[0], 17000, 0);
        assert_close(p->th[1], 9000, 0);
        size_t cur = 0;
        for (long n = 0; n < a->nframes; n++) {
            const fface_fap_frame *f = &a->frames[n];
            const fface_gaze_interval *iv = &p->gaze->iv[fface_gaze_plan_find(p->gaze, n / 25.0, &cur)];
            if (iv->state == FFACE_GAZE_LOOKAT) {
                lookat_frames++;
                assert_true(fabs(f->value[48]) <= 17000 && fabs(f->value[49]) <= 9000 && fabs(f->value[50]) <= 17000);
                assert_close(f->value[23], -f->value[49], 0);
                assert_close(f->value[24], -f->value[49], 0);
                assert_close(f->value[25], -f->value[48], 0);
                assert_close(f->value[26], -f->value[48], 0);
            } else {
                assert_close(f->value[23], iv->yaw, 0);
                assert_close(f->value[25], iv->pitch, 0);
            }
        }
        fface_fap_anim_free(a);
        fface_plan_free(p);
    }
    assert_true(corrected_total > 0);   /* the sadness look-down met a LookAt in some of the runs */
    assert_true(lookat_frames > 300);
    /* Without the correction some LookAt frame is invalid for those seeds. */
    o.consistency = 0;
    size_t invalid = 0;
    for (unsigned long seed = 1; seed <= 6; seed++) {
        o.seed = seed;
        fface_plan *p;
        fface_fap_anim *a = sample(&l, &o, &p);
        size_t cur = 0;
        for (long n = 0; n < a->nframes; n++)
            if (p->gaze->iv[fface_gaze_plan_find(p->gaze, n / 25.0, &cur)].state == FFACE_GAZE_LOOKAT &&
                fabs(a->frames[n].value[48]) > 17000)
                invalid++;
        assert_int_equal(p->corrected, 0);
        fface_fap_anim_free(a);
        fface_plan_free(p);
    }
    assert_true(invalid > 0);
    fface_cf_list_clear(&l);
}

static double peak(const fface_fap_anim *a, int fap)
{
    double m = 0;
    for (long n = 0; n < a->nframes; n++)
        m = fmax(m, fabs(a->frames[n].value[fap]));
    return m;
}

static void test_switches_and_expressivity(void **state)
{
    fixture *fx = *state;
    fface_cf_list l = cf_list_new(3, 4);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "agree", 0.5, 1.5);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "agree", 1.6, 2.6);
    fface_plan_opts o;
    opts_of(fx, &o);
    o.consistency = 0;
    fface_plan *p;
    fface_fap_anim *on = sample(&l, &o, &p);
    assert_int_equal(p->head->deleted, 2);
    fface_plan_free(p);
    o.coarticulation = 0;
    fface_fap_anim *off = sample(&l, &o, &p);
    assert_int_equal(p->head->deleted, 0);
    fface_plan_free(p);
    /* Figure 3: without coarticulation FAP 48 is back at rest between the nods, with it it is not. */
    assert_close(off->frames[38].value[48], 0, 0);
    assert_true(fabs(on->frames[38].value[48]) > 100);
    fface_fap_anim_free(on);
    fface_fap_anim_free(off);
    /* SPC: the nod's peak FAP 48 grows; TMP: the movement ends sooner. */
    o.coarticulation = 1;
    l.n = 1;
    l.items[0].expr.spc = 1;
    fface_fap_anim *big = sample(&l, &o, NULL);
    l.items[0].expr.spc = -1;
    fface_fap_anim *small = sample(&l, &o, NULL);
    assert_true(peak(big, 48) > 2.5 * peak(small, 48));
    fface_fap_anim_free(big);
    fface_fap_anim_free(small);
    l.items[0].expr.spc = 0;
    l.items[0].expr.tmp = 1;
    fface_fap_anim_free(sample(&l, &o, &p));
    assert_close(p->head->move[0].end - p->head->move[0].start, 0.5, 1e-12);
    fface_plan_free(p);
    /* Per-model switches. */
    o.head = 0;
    fface_fap_anim *a = sample(&l, &o, &p);
    assert_null(p->head);
    assert_false(a->frames[10].active[48]);
    assert_true(a->frames[10].active[23]);
    assert_close(a->frames[10].value[23], p->gaze->iv[0].state == FFACE_GAZE_LOOKAT ? 0 : p->gaze->iv[0].yaw, 0);
    fface_fap_anim_free(a);
    fface_plan_free(p);
    o.head = 1;
    o.gaze = 0;
    a = sample(&l, &o, &p);
    assert_null(p->gaze);
    assert_false(a->frames[10].active[23]);
    assert_true(a->frames[10].active[48]);
    fface_fap_anim_free(a);
    fface_plan_free(p);
    o.face = 0;
    l.n = 0;
    cf_add(&l, FFACE_CF_AFFECT, "joy", 0.5, 2);
    a = sample(&l, &o, &p);
    assert_null(p->face);
    assert_int_equal(fface_fap_frame_count_active(&a->frames[20]), 3);
    fface_fap_anim_free(a);
    fface_plan_free(p);
    fface_cf_list_clear(&l);
}

static void test_mix_lips(void **state)
{
    (void)state;
    fface_fap_frame face, lips;
    fface_fap_frame_clear(&face);
    fface_fap_frame_clear(&lips);
    face.value[59] = 30, face.active[59] = 1;
    face.value[3] = 100, face.active[3] = 1;
    face.value[31] = 70, face.active[31] = 1;
    lips.value[59] = -10, lips.active[59] = 1;
    lips.value[3] = 150, lips.active[3] = 1;
    lips.value[4] = -25, lips.active[4] = 1;
    lips.value[52] = 0, lips.active[52] = 1;
    fface_plan_mix_lips(&face, &lips);
    assert_close(face.value[59], 20, 0);    /* added */
    assert_close(face.value[3], 150, 0);    /* the larger jaw opening */
    assert_close(face.value[4], -25, 0);    /* lips only */
    assert_true(face.active[4] && face.active[52]);
    assert_close(face.value[31], 70, 0);    /* untouched */
    assert_int_equal(fface_fap_frame_count_active(&face), 5);
    lips.value[3] = 40;
    fface_plan_mix_lips(&face, &lips);
    assert_close(face.value[3], 150, 0);
    /* Whole animations. */
    fface_fap_anim *a = fface_fap_anim_alloc("a", 25, 3), *b = fface_fap_anim_alloc("b", 25, 3),
                   *c = fface_fap_anim_alloc("c", 25, 4);
    a->frames[1].value[59] = 5, a->frames[1].active[59] = 1;
    b->frames[1] = lips;
    fface_error err;
    assert_int_equal(fface_plan_mix_lips_anim(a, b, &err), FFACE_OK);
    assert_close(a->frames[1].value[59], -5, 0);
    assert_close(a->frames[1].value[3], 40, 0);
    assert_int_equal(fface_fap_frame_count_active(&a->frames[0]), 0);
    assert_int_equal(fface_plan_mix_lips_anim(a, c, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_mix_lips_anim(NULL, b, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_mix_lips_anim(a, NULL, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "mix lips: the animations must have as many frames");
    fface_fap_anim_free(a);
    fface_fap_anim_free(b);
    fface_fap_anim_free(c);
}

/* Windows of every size, sampled in turn with one cursor, are the whole sampling, exactly; a
 * window on its own with a fresh cursor too. */
static void test_sample_frames(void **state)
{
    fixture *fx = *state;
    fface_cf_list l = document();
    fface_plan_opts o;
    opts_of(fx, &o);
    fface_plan *p;
    fface_fap_anim *whole = sample(&l, &o, &p);
    assert_int_equal(whole->nframes, 183);   /* ceil(7.3 * 25) */
    fface_error err;
    const size_t windows[] = {1, 7, 50, 183, 400};
    fface_fap_frame *w = calloc(400, sizeof *w);
    for (size_t k = 0; k < sizeof windows / sizeof *windows; k++) {
        fface_plan_cursor cur = {0, 0, 0};
        for (long first = 0; first < whole->nframes; first += (long)windows[k]) {
            size_t n = (size_t)(whole->nframes - first) < windows[k] ? (size_t)(whole->nframes - first) : windows[k];
            for (size_t i = 0; i < n; i++) {
                fface_fap_frame_clear(&w[i]);
                w[i].number = first + (long)i;
            }
            assert_int_equal(fface_plan_sample_frames(p, &cur, w, n, &err), FFACE_OK);
            for (size_t i = 0; i < n; i++) assert_true(fface_fap_frame_equal(&w[i], &whole->frames[first + (long)i]));
        }
    }
    /* frames 120..129 alone, a fresh cursor: the same */
    fface_plan_cursor fresh = {0, 0, 0};
    for (size_t i = 0; i < 10; i++) {
        fface_fap_frame_clear(&w[i]);
        w[i].number = 120 + (long)i;
    }
    assert_int_equal(fface_plan_sample_frames(p, &fresh, w, 10, &err), FFACE_OK);
    for (size_t i = 0; i < 10; i++) assert_true(fface_fap_frame_equal(&w[i], &whole->frames[120 + i]));
    assert_true(w[0].active[48] && w[0].active[23] && !w[0].active[3]);
    /* errors: a frame outside the plan (nothing written), NULL arguments; 0 frames is fine */
    fface_fap_frame_clear(&w[0]);
    fface_fap_frame_clear(&w[1]);
    w[0].number = 5;
    w[1].number = 183;
    assert_int_equal(fface_plan_sample_frames(p, &fresh, w, 2, &err), FFACE_EINVAL);
    assert_false(w[0].active[48]);
    w[1].number = -1;
    assert_int_equal(fface_plan_sample_frames(p, &fresh, w, 2, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_sample_frames(NULL, &fresh, w, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_sample_frames(p, NULL, w, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_sample_frames(p, &fresh, NULL, 1, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_sample_frames(p, &fresh, NULL, 0, &err), FFACE_OK);
    free(w);
    fface_fap_anim_free(whole);
    fface_plan_free(p);
    fface_cf_list_clear(&l);
}

static void test_errors(void **state)
{
    fixture *fx = *state;
    fface_cf_list l = document();
    fface_plan_opts o;
    opts_of(fx, &o);
    fface_plan *p = (fface_plan *)1;
    fface_error err;
    o.fps = 0;
    assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_EINVAL);
    assert_null(p);
    o.fps = 25;
    o.head_threshold = -1;
    assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_EINVAL);
    o.head_threshold = 0.2;
    o.thy = NAN;
    assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_EINVAL);
    o.thy = 0;
    assert_int_equal(fface_plan_compute(NULL, &o, &p, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_compute(&l, &o, NULL, &err), FFACE_EINVAL);
    l.duration = 1e9;
    assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_EINVAL);
    l.duration = 7.3;
    snprintf(l.items[5].type, sizeof l.items[5].type, "glee");
    assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_ENOTFOUND);
    assert_int_equal(err.line, 6);
    assert_null(p);
    snprintf(l.items[5].type, sizeof l.items[5].type, "sadness");
    /* The bundled data when none is given; a mismatched animation. */
    fface_plan_opts d;
    fface_plan_opts_default(&d);
    d.library = fx->lib;
    assert_int_equal(fface_plan_compute(&l, &d, &p, &err), FFACE_OK);
    fface_fap_anim *a = fface_fap_anim_alloc("x", 25, p->nframes - 1);
    assert_int_equal(fface_plan_sample(p, a, &err), FFACE_EINVAL);
    fface_fap_anim_free(a);
    a = fface_fap_anim_alloc("x", 30, p->nframes);
    assert_int_equal(fface_plan_sample(p, a, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_sample(p, NULL, &err), FFACE_EINVAL);
    assert_int_equal(fface_plan_sample(NULL, a, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "plan sample: the animation must have 0 frames at 0 fps");
    fface_fap_anim_free(a);
    fface_plan_free(p);
    /* the remaining bounds: fps above the maximum, negative and infinite durations, every threshold,
     * items promised but absent */
    o.fps = 1e9;
    assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_EINVAL);
    o.fps = 25;
    const double durations[] = {-1, INFINITY, NAN};
    for (int i = 0; i < 3; i++) {
        l.duration = durations[i];
        assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_EINVAL);
        assert_non_null(strstr(err.message, "is negative or too long"));
    }
    l.duration = 7.3;
    double *th[] = {&o.face_threshold, &o.thx, &o.thz};
    for (int i = 0; i < 3; i++) {
        double keep = *th[i];
        *th[i] = INFINITY;
        assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_EINVAL);
        assert_string_equal(err.message, "plan: thresholds must be finite and >= 0");
        *th[i] = keep;
    }
    fface_cf *items = l.items;
    l.items = NULL;
    assert_int_equal(fface_plan_compute(&l, &o, &p, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "plan: no function list");
    l.items = items;
    /* the consistency pass alone loads the gaze model it needs; explicit thresholds are kept */
    fface_plan_opts_default(&d);
    d.library = fx->lib;
    d.gaze = 0;
    d.thx = 1000;
    d.thy = 2000;
    d.thz = 3000;
    assert_int_equal(fface_plan_compute(&l, &d, &p, &err), FFACE_OK);
    assert_null(p->gaze);
    assert_close(p->th[0], 1000, 0);
    assert_close(p->th[1], 2000, 0);
    assert_close(p->th[2], 3000, 0);
    fface_plan_free(p);
    fface_plan_free(NULL);
    fface_cf_list_clear(&l);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_frames_and_faps),  cmocka_unit_test(test_seed),
        cmocka_unit_test(test_head_gaze_valid),  cmocka_unit_test(test_switches_and_expressivity),
        cmocka_unit_test(test_mix_lips),         cmocka_unit_test(test_errors),
        cmocka_unit_test(test_sample_frames),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
