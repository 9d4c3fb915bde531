/* Allocation-failure injection on the animation library (oom.h): documents (APML, FML-APML, BML)
 * read, spoken, timed, planned, realised, sampled, streamed and written back with their 1st, 2nd,
 * ... allocation failing; each step must give FFACE_OK or FFACE_ENOMEM and leak nothing. The
 * speech of each document is synthesised once (espeak-ng is slow) except in the case of the
 * synthesis itself, which speaks a short document.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "oom.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzzyface/anim/affect.h"
#include "fuzzyface/anim/apml.h"
#include "fuzzyface/anim/bml.h"
#include "fuzzyface/anim/fml.h"
#include "fuzzyface/anim/gaze.h"
#include "fuzzyface/anim/head.h"
#include "fuzzyface/anim/keyframes.h"
#include "fuzzyface/anim/lips.h"
#include "fuzzyface/anim/plan.h"
#include "fuzzyface/anim/speech.h"
#include "fuzzyface/anim/stream.h"
#include "fuzzyface/complex.h"
#include "fuzzyface/face.h"

static const char *const apml_files[] = {"masked.apml", "emphasis.apml", "fake.apml", "greeting.apml",
                                         "figure3-nods.apml", "inhibited.apml", "pauses.apml"};
#define NAPML (sizeof apml_files / sizeof apml_files[0])

static struct {
    fface_library *lib;
    fface_aulib *aus;
    fface_complex *ctx;
    fface_complex_opts copts;
    fface_apml_doc *apml[NAPML];
    fface_speech *apml_sp[NAPML];
    fface_speech *bml_sp[2], *fml_sp;
    fface_lips *lips;
} fx;

static const char *src(const char *relative)
{
    static char buf[8][4096];
    static int k;
    k = (k + 1) % 8;
    return fface_test_src(relative, buf[k], sizeof buf[k]);
}

static const char *example(const char *name)
{
    char rel[256];
    snprintf(rel, sizeof rel, "datasets/examples/%s", name);
    return src(rel);
}

static FILE *sink(void)
{
    FILE *fp = fopen("/dev/null", "w");
    assert_non_null(fp);
    return fp;
}

/* ---- reading -------------------------------------------------------------------------------- */

static int op_apml_load(void *ctx)
{
    (void)ctx;
    int rc = FFACE_OK;
    for (size_t i = 0; !rc && i < NAPML; i++) {
        fface_apml_doc *doc;
        rc = fface_apml_load(example(apml_files[i]), &doc, &oom_err);
        if (!rc)
            rc = fface_apml_check_library(doc, fx.lib, &oom_err);
        fface_apml_free(doc);
    }
    return rc;
}

static int op_data(void *ctx)
{
    (void)ctx;
    fface_affect_timing *t = NULL;
    fface_gaze_model *g = NULL;
    fface_head_lexicon *h = NULL;
    fface_bml_params *p = NULL;
    fface_lips *l = NULL;
    int rc = fface_affect_timing_load_bundled(&t, &oom_err);
    if (!rc)
        rc = fface_gaze_model_load_bundled(&g, &oom_err);
    if (!rc)
        rc = fface_head_lexicon_load_bundled(&h, &oom_err);
    if (!rc)
        rc = fface_bml_params_load_bundled(&p, &oom_err);
    if (!rc)
        rc = fface_lips_load(NULL, &l, &oom_err);
    fface_lips_free(l);
    fface_bml_params_free(p);
    fface_head_lexicon_free(h);
    fface_gaze_model_free(g);
    fface_affect_timing_free(t);
    return rc;
}

static int op_keytrack(void *ctx)
{
    (void)ctx;
    fface_keytrack *tr = fface_keytrack_alloc(3);
    if (!tr)
        return FFACE_ENOMEM;
    int rc = FFACE_OK;
    for (int i = 0; !rc && i < 20; i++) {
        fface_key k = {.t = i * 0.1, .owner = i / 4, .role = 0};
        double v[3] = {i, -i, i * 0.5};
        rc = fface_keytrack_add(tr, &k, v);
    }
    if (!rc)
        rc = fface_keytrack_remove(tr, 3);
    if (!rc)
        rc = fface_keytrack_prepare(tr);
    size_t cursor = 0;
    double out[3];
    if (!rc)
        rc = fface_keytrack_eval(tr, 0.55, &cursor, out);
    fface_keytrack_free(tr);
    return rc;
}

/* ---- speech --------------------------------------------------------------------------------- */

static const char short_apml[] = "<?xml version=\"1.0\"?>\n<apml><performative type=\"greet\">"
                                 "<theme affect=\"joy\">Hi<boundary type=\"LH\"/> you.</theme></performative></apml>\n";

static int op_speech(void *ctx)
{
    (void)ctx;
    fface_apml_doc *doc;
    oom_pause();
    assert_int_equal(fface_apml_read_memory(short_apml, strlen(short_apml), "short.apml", &doc, NULL), FFACE_OK);
    oom_resume();
    fface_speech *sp = NULL;
    int rc = fface_speech_synthesize(doc, NULL, &sp, &oom_err);
    if (!rc)
        rc = fface_speech_pad(sp, 3.0, NULL, NULL, &oom_err);
    fface_cf_list cfs = {0};
    if (!rc)
        rc = fface_speech_time(doc, sp, NULL, &cfs, &oom_err);
    fface_cf_list_clear(&cfs);
    fface_speech_free(sp);
    fface_apml_free(doc);
    return rc;
}

/* ---- APML: timing, planning, sampling, streaming, BML out --------------------------------- */

static int plan_doc(size_t i, int whole)
{
    fface_cf_list cfs = {0};
    int rc = fface_speech_time(fx.apml[i], fx.apml_sp[i], NULL, &cfs, &oom_err);
    fface_plan_opts po;
    fface_plan_opts_default(&po);
    po.library = fx.lib;
    po.complex = fx.ctx;
    po.complex_opts = fx.copts;
    fface_plan *plan = NULL;
    if (!rc)
        rc = fface_plan_compute(&cfs, &po, &plan, &oom_err);
    fface_fap_anim *anim = NULL, *mouth = NULL;
    if (!rc && whole) {
        anim = fface_fap_anim_alloc("plan", po.fps, plan->nframes);
        mouth = fface_fap_anim_alloc(NULL, po.fps, plan->nframes);
        rc = anim && mouth ? FFACE_OK : FFACE_ENOMEM;
        if (!rc)
            rc = fface_plan_sample(plan, anim, &oom_err);
        if (!rc)
            rc = fface_lips_apply(fx.lips, fx.apml_sp[i]->phonemes, fx.apml_sp[i]->nphonemes, mouth, &oom_err);
        if (!rc)
            rc = fface_plan_mix_lips_anim(anim, mouth, &oom_err);
    }
    FILE *fp = sink();
    fface_anim_source as = {.plan = plan, .lips = fx.lips, .phonemes = fx.apml_sp[i]->phonemes,
                            .nphonemes = fx.apml_sp[i]->nphonemes};
    if (!rc)
        rc = fface_anim_write_fap(&as, "stream", 7, fp, &oom_err);
    const char *heads[64], *faces[64];
    fface_bml_out o = {.id = "out", .speech = fx.apml[i], .duration = plan ? plan->duration : 0, .library = fx.lib,
                       .aus = fx.aus, .complex = fx.ctx, .complex_opts = &fx.copts};
    if (!rc && plan->head && plan->head->n <= 64) {
        o.head = plan->head->track;
        o.nhead = plan->head->n;
        for (size_t k = 0; k < o.nhead; k++)
            heads[k] = plan->head->move[k].movement;
        o.head_names = heads;
    }
    if (!rc && plan->gaze) {
        o.gaze = plan->gaze->iv;
        o.ngaze = plan->gaze->n;
    }
    if (!rc && plan->face && plan->face->n <= 64) {
        o.face = plan->face->track;
        o.face_used = plan->face->used;
        o.nface = plan->face->n;
        for (size_t k = 0; k < o.nface; k++)
            faces[k] = plan->face->show[k].name;
        o.face_names = faces;
    }
    if (!rc)
        rc = fface_bml_write(fp, &o, &oom_err);
    fclose(fp);
    fface_fap_anim_free(mouth);
    fface_fap_anim_free(anim);
    fface_plan_free(plan);
    fface_cf_list_clear(&cfs);
    return rc;
}

static int op_apml_masked(void *ctx)
{
    (void)ctx;
    return plan_doc(0, 1);
}

static int op_apml_others(void *ctx)
{
    (void)ctx;
    int rc = FFACE_OK;
    for (size_t i = 1; !rc && i < NAPML; i++)
        rc = plan_doc(i, 0);
    return rc;
}

/* ---- BML ------------------------------------------------------------------------------------ */

static const char *const bml_files[] = {"head-gaze-face.bml", "facs.bml"};

static int bml_doc(size_t i)
{
    fface_bml_doc *doc;
    int rc = fface_bml_load(example(bml_files[i]), &doc, &oom_err);
    if (rc)
        return rc;
    fface_bml_opts bo;
    fface_bml_opts_default(&bo);
    bo.library = fx.lib;
    bo.complex = fx.ctx;
    bo.complex_opts = fx.copts;
    bo.aus = fx.aus;
    fface_bml_realised *r = NULL;
    rc = fface_bml_realise(doc, doc->speech->nwords ? fx.bml_sp[i] : NULL, &bo, &r, &oom_err);
    fface_fap_anim *anim = NULL;
    if (!rc) {
        anim = fface_fap_anim_alloc("bml", r->fps, r->nframes);
        rc = anim ? fface_bml_sample(r, anim, &oom_err) : FFACE_ENOMEM;
    }
    FILE *fp = sink();
    fface_anim_source as = {.realised = r, .lips = fx.lips, .phonemes = fx.bml_sp[i] ? fx.bml_sp[i]->phonemes : NULL,
                            .nphonemes = fx.bml_sp[i] ? fx.bml_sp[i]->nphonemes : 0};
    if (!rc)
        rc = fface_anim_write_fap(&as, "bml", 5, fp, &oom_err);
    fface_bml_out o = {.id = "again", .speech = doc->speech, .duration = r ? r->duration : 0, .source = doc,
                       .realised = r, .library = fx.lib, .aus = fx.aus, .complex = fx.ctx, .complex_opts = &fx.copts};
    if (!rc)
        rc = fface_bml_write(fp, &o, &oom_err);
    fclose(fp);
    fface_fap_anim_free(anim);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
    return rc;
}

static int op_bml_head_gaze_face(void *ctx)
{
    (void)ctx;
    return bml_doc(0);
}

static int op_bml_facs(void *ctx)
{
    (void)ctx;
    return bml_doc(1);
}

/* ---- FML-APML ------------------------------------------------------------------------------- */

static int op_fml(void *ctx)
{
    (void)ctx;
    fface_fml_doc *doc;
    int rc = fface_fml_load(example("regulation.fml"), &doc, &oom_err);
    if (rc)
        return rc;
    rc = fface_fml_check_library(doc, fx.lib, "neutral", &oom_err);
    fface_cf_list cfs = {0};
    if (!rc)
        rc = fface_fml_time(doc, fx.fml_sp, NULL, &cfs, &oom_err);
    fface_plan_opts po;
    fface_plan_opts_default(&po);
    po.library = fx.lib;
    po.complex = fx.ctx;
    fface_plan *plan = NULL;
    if (!rc)
        rc = fface_plan_compute(&cfs, &po, &plan, &oom_err);
    fface_plan_free(plan);
    fface_cf_list_clear(&cfs);
    fface_fml_free(doc);
    return rc;
}


/* ---- BML out, libxml2's writer failing too --------------------------------------------------- */

struct bml_out {
    fface_cf_list cfs;
    fface_plan *plan;
    fface_bml_doc *doc;
    fface_bml_realised *r;
    const char *heads[64], *faces[64];
    fface_bml_out o;
};

static int out_plan_setup(void *ctx)
{
    struct bml_out *b = ctx;
    memset(b, 0, sizeof *b);
    int rc = fface_speech_time(fx.apml[0], fx.apml_sp[0], NULL, &b->cfs, NULL);
    fface_plan_opts po;
    fface_plan_opts_default(&po);
    po.library = fx.lib;
    po.complex = fx.ctx;
    if (!rc)
        rc = fface_plan_compute(&b->cfs, &po, &b->plan, NULL);
    if (rc)
        return rc;
    const fface_plan *plan = b->plan;
    b->o = (fface_bml_out){.id = "out", .speech = fx.apml[0], .duration = plan->duration, .library = fx.lib,
                           .aus = fx.aus, .complex = fx.ctx, .complex_opts = &fx.copts};
    if (plan->head && plan->head->n <= 64) {
        b->o.head = plan->head->track;
        b->o.nhead = plan->head->n;
        for (size_t k = 0; k < b->o.nhead; k++)
            b->heads[k] = plan->head->move[k].movement;
        b->o.head_names = b->heads;
    }
    if (plan->gaze) {
        b->o.gaze = plan->gaze->iv;
        b->o.ngaze = plan->gaze->n;
    }
    if (plan->face && plan->face->n <= 64) {
        b->o.face = plan->face->track;
        b->o.face_used = plan->face->used;
        b->o.nface = plan->face->n;
        for (size_t k = 0; k < b->o.nface; k++)
            b->faces[k] = plan->face->show[k].name;
        b->o.face_names = b->faces;
    }
    return FFACE_OK;
}

static int out_realised_setup(void *ctx)
{
    struct bml_out *b = ctx;
    memset(b, 0, sizeof *b);
    int rc = fface_bml_load(example(bml_files[0]), &b->doc, NULL);
    fface_bml_opts bo;
    fface_bml_opts_default(&bo);
    bo.library = fx.lib;
    bo.complex = fx.ctx;
    bo.aus = fx.aus;
    if (!rc)
        rc = fface_bml_realise(b->doc, fx.bml_sp[0], &bo, &b->r, NULL);
    if (rc)
        return rc;
    b->o = (fface_bml_out){.id = "again", .speech = b->doc->speech, .duration = b->r->duration, .source = b->doc,
                           .realised = b->r, .library = fx.lib, .aus = fx.aus, .complex = fx.ctx,
                           .complex_opts = &fx.copts};
    return FFACE_OK;
}

static void out_teardown(void *ctx)
{
    struct bml_out *b = ctx;
    fface_bml_realised_free(b->r);
    fface_bml_free(b->doc);
    fface_plan_free(b->plan);
    fface_cf_list_clear(&b->cfs);
}

static int op_bml_write(void *ctx)
{
    struct bml_out *b = ctx;
    FILE *fp = sink();
    int rc = fface_bml_write(fp, &b->o, &oom_err);
    fclose(fp);
    return rc;
}


/* ---- wav files ------------------------------------------------------------------------------ */

static char wav_path[256];

static int op_wav(void *ctx)
{
    (void)ctx;
    int rc = fface_speech_save_wav(fx.apml_sp[3], wav_path, &oom_err);
    fface_wav_writer *w = NULL;
    int rate;
    if (!rc)
        rc = fface_speech_sample_rate(&rate, &oom_err);
    if (!rc)
        rc = fface_wav_writer_open(wav_path, rate, &w, &oom_err);
    if (!rc)
        rc = fface_wav_writer_write(w, fx.apml_sp[3]->samples, fx.apml_sp[3]->nsamples, &oom_err);
    int crc = fface_wav_writer_close(w, &oom_err);
    return rc ? rc : crc;
}

/* ---- BML written, then read back (ff:keys) ---------------------------------------------------- */

struct readback {
    char *text;
    size_t len;
};

static int readback_setup(void *ctx)
{
    struct readback *b = ctx;
    struct bml_out o;
    int rc = out_realised_setup(&o);
    FILE *fp = rc ? NULL : open_memstream(&b->text, &b->len);
    if (!rc)
        rc = fp ? fface_bml_write(fp, &o.o, NULL) : FFACE_EIO;
    if (fp)
        fclose(fp);
    out_teardown(&o);
    return rc;
}

static void readback_teardown(void *ctx)
{
    struct readback *b = ctx;
    free(b->text);
    b->text = NULL;
}

static int op_bml_readback(void *ctx)
{
    struct readback *b = ctx;
    fface_bml_doc *doc;
    int rc = fface_bml_read_memory(b->text, b->len, "again.bml", &doc, &oom_err);
    if (rc)
        return rc;
    fface_bml_opts bo;
    fface_bml_opts_default(&bo);
    bo.library = fx.lib;
    bo.complex = fx.ctx;
    bo.aus = fx.aus;
    fface_bml_realised *r = NULL;
    rc = fface_bml_realise(doc, doc->speech->nwords ? fx.bml_sp[0] : NULL, &bo, &r, &oom_err);
    fface_bml_realised_free(r);
    fface_bml_free(doc);
    return rc;
}


/* ---- a speech of pauses only; streams a few frames at a time -------------------------------- */

static const char pauses_apml[] = "<?xml version=\"1.0\"?>\n<apml><performative type=\"inform\"><rheme>"
                                  "<pause sec=\"0.3\"/></rheme></performative></apml>\n";

static int op_silence(void *ctx)
{
    (void)ctx;
    fface_apml_doc *doc;
    oom_pause();
    assert_int_equal(fface_apml_read_memory(pauses_apml, strlen(pauses_apml), "pauses.apml", &doc, NULL), FFACE_OK);
    oom_resume();
    fface_speech *sp = NULL;
    int rc = fface_speech_synthesize(doc, NULL, &sp, &oom_err);
    if (!rc)
        rc = fface_bml_pad_speech(sp, 1.0, &oom_err);
    fface_speech_free(sp);
    fface_apml_free(doc);
    return rc;
}

static int op_stream(void *ctx)
{
    (void)ctx;
    fface_cf_list cfs = {0};
    int rc = fface_speech_time(fx.apml[3], fx.apml_sp[3], NULL, &cfs, &oom_err);
    fface_plan_opts po;
    fface_plan_opts_default(&po);
    po.library = fx.lib;
    fface_plan *plan = NULL;
    if (!rc)
        rc = fface_plan_compute(&cfs, &po, &plan, &oom_err);
    fface_anim_source as = {.plan = plan, .lips = fx.lips, .phonemes = fx.apml_sp[3]->phonemes,
                            .nphonemes = fx.apml_sp[3]->nphonemes};
    fface_anim_stream *st = NULL;
    if (!rc)
        rc = fface_anim_stream_open(&as, 16, &st, &oom_err);
    const fface_fap_frame *frames;
    size_t n = 1;
    while (!rc && n)
        rc = fface_anim_stream_next(st, &frames, &n, &oom_err);
    fface_anim_stream_free(st);
    fface_plan_free(plan);
    fface_cf_list_clear(&cfs);
    return rc;
}

#define CASE(fn) {#fn, NULL, op_##fn, NULL, 0}

static void test_reading(void **state)
{
    (void)state;
    static const oom_case cases[] = {CASE(apml_load), CASE(data), CASE(keytrack)};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        oom_run(&cases[i], NULL);
}

static void test_speech(void **state)
{
    (void)state;
    oom_run(&(oom_case)CASE(speech), NULL);
}

static void test_apml(void **state)
{
    (void)state;
    static const oom_case cases[] = {CASE(apml_masked), CASE(apml_others)};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        oom_run(&cases[i], NULL);
}

static void test_bml_fml(void **state)
{
    (void)state;
    static const oom_case cases[] = {CASE(bml_head_gaze_face), CASE(bml_facs), CASE(fml)};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        oom_run(&cases[i], NULL);
}

static void test_bml_write(void **state)
{
    (void)state;
    struct bml_out b;
    oom_run(&(oom_case){"bml_write_plan", out_plan_setup, op_bml_write, out_teardown, 1}, &b);
    oom_run(&(oom_case){"bml_write_realised", out_realised_setup, op_bml_write, out_teardown, 1}, &b);
    struct readback rb = {0};
    oom_run(&(oom_case){"bml_readback", readback_setup, op_bml_readback, readback_teardown, 0}, &rb);
}

static void test_wav(void **state)
{
    (void)state;
    oom_run(&(oom_case)CASE(wav), NULL);
    oom_run(&(oom_case)CASE(silence), NULL);
    oom_run(&(oom_case)CASE(stream), NULL);
}

static int fail_setup(const fface_error *err)
{
    print_error("%s:%ld: %s\n", err->file, err->line, err->message);
    return -1;
}

static int setup(void **state)
{
    (void)state;
    fface_error err;
    if (fface_library_load_bundled(&fx.lib, &err) || fface_aulib_load_bundled(&fx.aus, &err) ||
        fface_complex_load(fx.lib, NULL, &fx.ctx, &err) || fface_lips_load(NULL, &fx.lips, &err))
        return fail_setup(&err);
    fface_library_fuzzify(fx.lib, fface_complex_fuzzifier(fx.ctx));
    fface_complex_opts_default(&fx.copts);
    for (size_t i = 0; i < NAPML; i++)
        if (fface_apml_load(example(apml_files[i]), &fx.apml[i], &err) ||
            fface_speech_synthesize(fx.apml[i], NULL, &fx.apml_sp[i], &err))
            return fail_setup(&err);
    for (size_t i = 0; i < 2; i++) {
        fface_bml_doc *doc;
        if (fface_bml_load(example(bml_files[i]), &doc, &err))
            return fail_setup(&err);
        int rc = doc->speech->nwords ? fface_speech_synthesize(doc->speech, NULL, &fx.bml_sp[i], &err) : FFACE_OK;
        fface_bml_free(doc);
        if (rc)
            return fail_setup(&err);
    }
    fface_test_tmpfile("", 0, wav_path, sizeof wav_path);
    fface_fml_doc *doc;
    if (fface_fml_load(example("regulation.fml"), &doc, &err))
        return fail_setup(&err);
    int rc = fface_speech_synthesize(doc->speech, NULL, &fx.fml_sp, &err);
    fface_fml_free(doc);
    return rc ? fail_setup(&err) : 0;
}

static int teardown(void **state)
{
    (void)state;
    for (size_t i = 0; i < NAPML; i++) {
        fface_speech_free(fx.apml_sp[i]);
        fface_apml_free(fx.apml[i]);
    }
    fface_speech_free(fx.bml_sp[0]);
    fface_speech_free(fx.bml_sp[1]);
    fface_speech_free(fx.fml_sp);
    fface_lips_free(fx.lips);
    fface_complex_free(fx.ctx);
    fface_aulib_free(fx.aus);
    fface_library_free(fx.lib);
    fface_speech_shutdown();
    unlink(wav_path);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reading),
        cmocka_unit_test(test_speech),
        cmocka_unit_test(test_apml),
        cmocka_unit_test(test_bml_fml),
        cmocka_unit_test(test_bml_write),
        cmocka_unit_test(test_wav),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
