/* The behaviour plan (plan.h): runs the head, gaze and face models on a document, applies the
 * head-gaze consistency and samples the tracks into FAP frames.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/plan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define FPS_MAX 1000.0

void fface_plan_opts_default(fface_plan_opts *opts)
{
    memset(opts, 0, sizeof *opts);
    opts->fps = 25;
    opts->seed = 1;
    fface_complex_opts_default(&opts->complex_opts);
    opts->coarticulation = 1;
    opts->head_threshold = 0.2;
    opts->face_threshold = 0.5;
    opts->gap = FFACE_GAP_REST;
    opts->head = opts->gaze = opts->face = opts->consistency = 1;
}

long fface_plan_frames(double duration, double fps)
{
    double x = duration * fps, r = round(x);
    return (long)(fabs(x - r) < 1e-9 ? r : ceil(x));
}

void fface_plan_free(fface_plan *plan)
{
    if (!plan)
        return;
    fface_head_plan_free(plan->head);
    fface_gaze_plan_free(plan->gaze);
    fface_affect_plan_free(plan->face);
    free(plan);
}

/* The data an option left NULL: the bundled files, loaded for this call and freed after. */
typedef struct loaded {
    fface_head_lexicon *lexicon;
    fface_gaze_model *gaze;
    fface_affect_timing *timing;
} loaded;

static int load_missing(const fface_plan_opts *o, loaded *l, fface_error *err)
{
    int rc = FFACE_OK;
    if (o->head && !o->lexicon)
        rc = fface_head_lexicon_load_bundled(&l->lexicon, err);
    if (!rc && (o->gaze || o->consistency) && !o->gaze_model)
        rc = fface_gaze_model_load_bundled(&l->gaze, err);
    if (!rc && o->face && !o->timing)
        rc = fface_affect_timing_load_bundled(&l->timing, err);
    return rc;
}

static void loaded_free(loaded *l)
{
    fface_head_lexicon_free(l->lexicon);
    fface_gaze_model_free(l->gaze);
    fface_affect_timing_free(l->timing);
}

static int check_opts(const fface_cf_list *list, const fface_plan_opts *o, fface_error *err)
{
    if (!list || (list->n && !list->items))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "plan: no function list");
    if (!(o->fps > 0 && o->fps <= FPS_MAX))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "plan: fps %g outside (0, %g]", o->fps, FPS_MAX);
    if (!(list->duration >= 0) || !isfinite(list->duration) ||
        fface_plan_frames(list->duration, o->fps) > FFACE_FAP_RESAMPLE_MAX)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "plan: duration %g s is negative or too long",
                               list->duration);
    const double th[] = {o->head_threshold, o->face_threshold, o->thx, o->thy, o->thz};
    for (size_t i = 0; i < sizeof th / sizeof *th; i++)
        if (!(th[i] >= 0) || !isfinite(th[i]))
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "plan: thresholds must be finite and >= 0");
    return FFACE_OK;
}

static int run_models(const fface_cf_list *list, const fface_plan_opts *o, const loaded *l, fface_plan *p,
                      fface_error *err)
{
    const fface_gaze_model *gm = o->gaze_model ? o->gaze_model : l->gaze;
    int rc = FFACE_OK;
    if (o->head) {
        fface_head_opts ho = {.coarticulation = o->coarticulation, .threshold = o->head_threshold, .gap = o->gap};
        rc = fface_head_plan_compute(list, o->lexicon ? o->lexicon : l->lexicon, &ho, &p->head, err);
    }
    if (!rc && o->gaze)
        rc = fface_gaze_plan_compute(list, gm, o->seed, &p->gaze, err);
    if (!rc && o->face) {
        fface_affect_opts fo = {.coarticulation = o->coarticulation, .threshold = o->face_threshold, .gap = o->gap,
                              .complex = o->complex, .complex_opts = o->complex_opts};
        rc = fface_affect_plan_compute(list, o->library, o->timing ? o->timing : l->timing, &fo, &p->face, err);
    }
    if (gm) {
        const fface_gaze_params *gp = fface_gaze_model_params(gm);
        p->th[0] = o->thx > 0 ? o->thx : gp->thx;
        p->th[1] = o->thy > 0 ? o->thy : gp->thy;
        p->th[2] = o->thz > 0 ? o->thz : gp->thz;
    }
    if (!rc && o->consistency && p->head && p->gaze)
        rc = fface_consistency_apply(p->head, p->gaze, p->fps, p->th, &p->corrected, &p->passes, err);
    return rc;
}

int fface_plan_compute(const fface_cf_list *list, const fface_plan_opts *opts, fface_plan **out, fface_error *err)
{
    fface_plan_opts def;
    if (!opts) {
        fface_plan_opts_default(&def);
        opts = &def;
    }
    if (!out)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "plan: NULL output");
    *out = NULL;
    int rc = check_opts(list, opts, err);
    if (rc)
        return rc;
    fface_plan *p = calloc(1, sizeof *p);
    if (!p)
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    p->duration = list->duration;
    p->fps = opts->fps;
    p->nframes = fface_plan_frames(list->duration, opts->fps);
    p->seed = opts->seed;
    loaded l = {0};
    rc = load_missing(opts, &l, err);
    if (!rc)
        rc = run_models(list, opts, &l, p, err);
    loaded_free(&l);
    if (rc) {
        fface_plan_free(p);
        return rc;
    }
    *out = p;
    return FFACE_OK;
}

static void set(fface_fap_frame *f, int fap, double v)
{
    f->value[fap] = v;
    f->active[fap] = 1;
}

/* One frame at time t: the head, the eyes, the face. */
static void sample_frame(const fface_plan *plan, fface_plan_cursor *cur, double t, fface_fap_frame *f)
{
    double face[FFACE_NFAPS + 1], head[3] = {0, 0, 0};
    if (plan->head) {
        fface_keytrack_eval(plan->head->track, t, &cur->head, head);
        set(f, 48, head[0]);
        set(f, 49, head[1]);
        set(f, 50, head[2]);
    }
    long g = plan->gaze ? fface_gaze_plan_find(plan->gaze, t, &cur->gaze) : -1;
    if (g >= 0) {
        const fface_gaze_interval *iv = &plan->gaze->iv[g];
        int at = iv->state == FFACE_GAZE_LOOKAT;
        double yaw = at ? -head[1] : iv->yaw, pitch = at ? -head[0] : iv->pitch;
        set(f, 23, yaw);
        set(f, 24, yaw);
        set(f, 25, pitch);
        set(f, 26, pitch);
    }
    if (plan->face) {
        fface_keytrack_eval(plan->face->track, t, &cur->face, face);
        for (int k = 1; k <= FFACE_NFAPS; k++)
            if (plan->face->used[k])
                set(f, k, face[k]);
    }
}

int fface_plan_sample_frames(const fface_plan *plan, fface_plan_cursor *cursor, fface_fap_frame *frames, size_t n,
                             fface_error *err)
{
    if (!plan || !cursor || (n && !frames))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "plan sample: no plan, cursor or frames");
    for (size_t i = 0; i < n; i++)
        if (frames[i].number < 0 || frames[i].number >= plan->nframes)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "plan sample: frame %ld is not in 0..%ld",
                                   frames[i].number, plan->nframes - 1);
    for (size_t i = 0; i < n; i++)
        sample_frame(plan, cursor, (double)frames[i].number / plan->fps, &frames[i]);
    return FFACE_OK;
}

int fface_plan_sample(const fface_plan *plan, fface_fap_anim *anim, fface_error *err)
{
    if (!plan || !anim || anim->nframes != plan->nframes || anim->header.fps != plan->fps)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "plan sample: the animation must have %ld frames at %g fps",
                               plan ? plan->nframes : 0, plan ? plan->fps : 0);
    fface_plan_cursor cur = {0, 0, 0};
    for (long n = 0; n < anim->nframes; n++)
        sample_frame(plan, &cur, (double)n / plan->fps, &anim->frames[n]);
    return FFACE_OK;
}

void fface_plan_mix_lips(fface_fap_frame *dst, const fface_fap_frame *lips)
{
    for (int k = FFACE_FAP_FIRST; k <= FFACE_NFAPS; k++) {
        if (!lips->active[k])
            continue;
        double v = lips->value[k];
        if (dst->active[k])
            v = k == 3 ? fmax(dst->value[k], v) : dst->value[k] + v;
        set(dst, k, v);
    }
}

int fface_plan_mix_lips_anim(fface_fap_anim *dst, const fface_fap_anim *lips, fface_error *err)
{
    if (!dst || !lips || dst->nframes != lips->nframes)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "mix lips: the animations must have as many frames");
    for (long n = 0; n < dst->nframes; n++)
        fface_plan_mix_lips(&dst->frames[n], &lips->frames[n]);
    return FFACE_OK;
}
