/* Tests of the animation made a window at a time (stream.c): for a plan with lips and for a BML
 * realisation, the frames of every window size and the .fap bytes fface_anim_write_fap writes are
 * those of the in-memory path (fface_plan_sample / fface_bml_sample, fface_lips_apply on cleared
 * frames, fface_plan_mix_lips_anim, fface_fap_anim_write); the frame counts and numbering; errors.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim_cf_helpers.h"
#include "fuzzyface/anim/stream.h"

typedef struct fixture {
    fface_library *lib;
    fface_lips *lips;
    fface_plan *plan;
    fface_phoneme ph[40];
    size_t nph;
} fixture;

/* A 7.3 s document (joy, an emphasis, sadness, agreement) and a phoneme sequence over it: a
 * vowel, a bilabial and a silence in turn, with a longer silence in the middle. */
static int setup(void **state)
{
    static fixture fx;
    fface_error err;
    if (fface_library_load_bundled(&fx.lib, &err) || fface_lips_load(NULL, &fx.lips, &err)) return -1;
    fface_cf_list l = cf_list_new(8, 7.3);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "announce", 0, 7.3);
    cf_add(&l, FFACE_CF_THEME, "", 0.2, 3);
    cf_add(&l, FFACE_CF_AFFECT, "joy", 0.2, 3);
    fface_cf *e = cf_add(&l, FFACE_CF_EMPHASIS, "Hstar", 1.5, 2);
    e->level = FFACE_CF_LEVEL_STRONG;
    e->accent = 1.6;
    cf_add(&l, FFACE_CF_RHEME, "", 3.1, 7);
    cf_add(&l, FFACE_CF_AFFECT, "sadness", 3.1, 7);
    cf_add(&l, FFACE_CF_PERFORMATIVE, "agree", 5.3, 6.3);
    fface_plan_opts o;
    fface_plan_opts_default(&o);
    o.library = fx.lib;
    int rc = fface_plan_compute(&l, &o, &fx.plan, &err);
    fface_cf_list_clear(&l);
    if (rc) return -1;
    static const char *const names[] = {"ɑː", "m", "_", "iː", "p", "oʊ", "_"};
    double t = 0;
    for (fx.nph = 0; fx.nph < 40; fx.nph++) {
        double d = fx.nph == 20 ? 0.9 : 0.16;
        fface_phoneme *p = &fx.ph[fx.nph];
        snprintf(p->name, sizeof p->name, "%s", names[fx.nph % 7]);
        p->start = t;
        p->end = t += d;
        p->word = (long)fx.nph / 3;
    }
    *state = &fx;
    return 0;
}

static int teardown(void **state)
{
    fixture *fx = *state;
    fface_plan_free(fx->plan);
    fface_lips_free(fx->lips);
    fface_library_free(fx->lib);
    return 0;
}

/* The in-memory path, as `fuzzyface animate` ran it before the stream. */
static fface_fap_anim *in_memory(const fixture *fx, int lips)
{
    fface_error err;
    fface_fap_anim *a = fface_fap_anim_alloc("doc.apml", fx->plan->fps, fx->plan->nframes);
    assert_int_equal(fface_plan_sample(fx->plan, a, &err), FFACE_OK);
    if (lips) {
        fface_fap_anim *m = fface_fap_anim_alloc(NULL, fx->plan->fps, fx->plan->nframes);
        assert_int_equal(fface_lips_apply(fx->lips, fx->ph, fx->nph, m, &err), FFACE_OK);
        assert_int_equal(fface_plan_mix_lips_anim(a, m, &err), FFACE_OK);
        fface_fap_anim_free(m);
    }
    return a;
}

/* The bytes write() puts in a memory stream (caller frees). */
static char *fap_bytes_anim(const fface_fap_anim *a, size_t *n)
{
    char *buf = NULL;
    FILE *fp = open_memstream(&buf, n);
    fface_error err;
    assert_int_equal(fface_fap_anim_write(a, fp, &err), FFACE_OK);
    fclose(fp);
    return buf;
}

static char *fap_bytes_stream(const fface_anim_source *src, size_t window, size_t *n)
{
    char *buf = NULL;
    FILE *fp = open_memstream(&buf, n);
    fface_error err;
    int rc = fface_anim_write_fap(src, "doc.apml", window, fp, &err);
    if (rc) fprintf(stderr, "%s\n", err.message);
    assert_int_equal(rc, FFACE_OK);
    fclose(fp);
    return buf;
}

static void test_plan_frames(void **state)
{
    fixture *fx = *state;
    fface_fap_anim *whole = in_memory(fx, 1);
    fface_anim_source src = {.plan = fx->plan, .lips = fx->lips, .phonemes = fx->ph, .nphonemes = fx->nph};
    const size_t windows[] = {1, 7, 100, 183, 1000};
    fface_error err;
    for (size_t k = 0; k < 5; k++) {
        fface_anim_stream *s;
        assert_int_equal(fface_anim_stream_open(&src, windows[k], &s, &err), FFACE_OK);
        assert_int_equal(fface_anim_stream_nframes(s), 183);   /* ceil(7.3 * 25) */
        assert_close(fface_anim_stream_fps(s), 25, 0);
        long seen = 0;
        const fface_fap_frame *f;
        size_t n;
        while (!fface_anim_stream_next(s, &f, &n, &err) && n) {
            assert_true(n <= windows[k]);
            for (size_t i = 0; i < n; i++) {
                assert_int_equal(f[i].number, seen);
                assert_true(fface_fap_frame_equal(&f[i], &whole->frames[seen++]));
            }
        }
        assert_int_equal(seen, 183);
        assert_int_equal(fface_anim_stream_next(s, &f, &n, &err), FFACE_OK);   /* stays at the end */
        assert_int_equal(n, 0);
        fface_anim_stream_free(s);
    }
    /* the head, the eyes, the face and the lips are all there, the jaw mixed (the larger) */
    assert_true(whole->frames[40].active[48] && whole->frames[40].active[23] && whole->frames[40].active[3]);
    fface_fap_anim_free(whole);
}

static void test_write_fap(void **state)
{
    fixture *fx = *state;
    for (int lips = 0; lips <= 1; lips++) {
        fface_fap_anim *whole = in_memory(fx, lips);
        size_t nw, ns;
        char *want = fap_bytes_anim(whole, &nw);
        fface_anim_source src = {.plan = fx->plan, .lips = lips ? fx->lips : NULL, .phonemes = fx->ph,
                                 .nphonemes = fx->nph};
        const size_t windows[] = {0, 1, 13, 250};
        for (size_t k = 0; k < 4; k++) {
            char *got = fap_bytes_stream(&src, windows[k], &ns);
            assert_int_equal(ns, nw);
            assert_memory_equal(got, want, nw);
            free(got);
        }
        assert_int_equal(strncmp(want, "2.1 doc.apml 25 183\n", 20), 0);
        free(want);
        fface_fap_anim_free(whole);
    }
}

#define BML "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"b\">"                                  \
            "<head id=\"h\" lexeme=\"NOD\" amount=\"0.5\" repetition=\"2\" start=\"1\" end=\"2.3\"/>"           \
            "<gaze id=\"g\" target=\"camera\" offsetDirection=\"LEFT\" offsetAngle=\"10\" start=\"0.2\" "    \
            "end=\"0.6\"/><faceLexeme id=\"l\" lexeme=\"joy\" amount=\"0.5\" start=\"0.5\" end=\"2.5\"/></bml>"

static void test_bml(void **state)
{
    fixture *fx = *state;
    fface_bml_doc *doc;
    fface_error err;
    assert_int_equal(fface_bml_read_memory(BML, strlen(BML), "b.bml", &doc, &err), FFACE_OK);
    fface_bml_opts o;
    fface_bml_opts_default(&o);
    o.library = fx->lib;
    fface_bml_realised *r;
    assert_int_equal(fface_bml_realise(doc, NULL, &o, &r, &err), FFACE_OK);
    fface_fap_anim *whole = fface_fap_anim_alloc("doc.apml", r->fps, r->nframes);
    assert_int_equal(fface_bml_sample(r, whole, &err), FFACE_OK);
    size_t nw, ns;
    char *want = fap_bytes_anim(whole, &nw);
    fface_anim_source src = {.realised = r};
    char *got = fap_bytes_stream(&src, 11, &ns);
    assert_int_equal(ns, nw);
    assert_memory_equal(got, want, nw);
    assert_true(r->nframes > 50);
    free(got);
    free(want);
    fface_fap_anim_free(whole);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
}

static void test_errors(void **state)
{
    fixture *fx = *state;
    fface_error err;
    fface_anim_stream *s = (fface_anim_stream *)1;
    fface_anim_source none = {0};
    assert_int_equal(fface_anim_stream_open(&none, 0, &s, &err), FFACE_EINVAL);
    assert_null(s);
    assert_int_equal(fface_anim_stream_open(NULL, 0, &s, &err), FFACE_EINVAL);
    fface_anim_source src = {.plan = fx->plan, .lips = fx->lips, .phonemes = NULL, .nphonemes = 3};
    assert_int_equal(fface_anim_stream_open(&src, 0, &s, &err), FFACE_EINVAL);
    src.phonemes = fx->ph;
    assert_int_equal(fface_anim_stream_open(&src, 1000001, &s, &err), FFACE_EINVAL);
    /* phonemes out of order: the lips' error */
    fface_phoneme back[2] = {fx->ph[3], fx->ph[1]};
    src = (fface_anim_source){.plan = fx->plan, .lips = fx->lips, .phonemes = back, .nphonemes = 2};
    assert_int_equal(fface_anim_stream_open(&src, 0, &s, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "starts before"));
    /* a rate the .fap writer refuses */
    fface_plan slow = *fx->plan;
    slow.fps = 0.0005;
    src = (fface_anim_source){.plan = &slow};
    assert_int_equal(fface_anim_stream_open(&src, 0, &s, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "fps"));
    /* NULL arguments, the NULL stream */
    src = (fface_anim_source){.plan = fx->plan};
    assert_int_equal(fface_anim_stream_open(&src, 0, &s, &err), FFACE_OK);
    const fface_fap_frame *f;
    size_t n;
    assert_int_equal(fface_anim_stream_next(s, NULL, &n, &err), FFACE_EINVAL);
    assert_int_equal(fface_anim_stream_next(s, &f, NULL, &err), FFACE_EINVAL);
    assert_int_equal(fface_anim_stream_next(NULL, &f, &n, &err), FFACE_EINVAL);
    fface_anim_stream_free(s);
    fface_anim_stream_free(NULL);
    assert_int_equal(fface_anim_stream_nframes(NULL), 0);
    assert_close(fface_anim_stream_fps(NULL), 0, 0);
    /* a stream that cannot be written */
    FILE *full = fopen("/dev/full", "w");
    if (full) {
        assert_int_equal(fface_anim_write_fap(&src, "x", 0, full, &err), FFACE_EIO);
        fclose(full);
    }
    assert_int_equal(fface_anim_write_fap(&none, "x", 0, stdout, &err), FFACE_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plan_frames),
        cmocka_unit_test(test_write_fap),
        cmocka_unit_test(test_bml),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("anim_stream", tests, setup, teardown);
}
