/* From analysis back to synthesis: an episode as a library expression (fuzzy sets spanning its
 * frames) and the analysed faces as a FAP animation. SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/analysis.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/base.h"

/* Per FAP over the episode's frames: least and largest value (0 where a frame lacks the FAP), the
 * apex value, and whether any frame carries it. */
typedef struct fap_span {
    double lo[FFACE_NFAPS + 1], hi[FFACE_NFAPS + 1], apex[FFACE_NFAPS + 1];
    unsigned char carried[FFACE_NFAPS + 1];
    size_t frames;
} fap_span;

static void span_add(fap_span *sp, const fface_expr *e, int is_apex)
{
    double v[FFACE_NFAPS + 1] = {0};
    for (size_t i = 0; i < e->n; i++) {
        v[e->v[i].fap] = e->v[i].value;
        sp->carried[e->v[i].fap] = 1;
    }
    for (int k = 1; k <= FFACE_NFAPS; k++) {
        sp->lo[k] = sp->frames ? fmin(sp->lo[k], v[k]) : v[k];
        sp->hi[k] = sp->frames ? fmax(sp->hi[k], v[k]) : v[k];
        if (is_apex)
            sp->apex[k] = v[k];
    }
    sp->frames++;
}

static int span_to_expr(const fap_span *sp, fface_expr *out, fface_error *err)
{
    for (int k = 1; k <= FFACE_NFAPS; k++) {
        if (!sp->carried[k])
            continue;
        int rc;
        if (sp->lo[k] == sp->hi[k]) {
            rc = fface_expr_set_crisp(out, k, sp->apex[k]);
        } else {
            fface_set set;
            rc = fface_set_triangle(&set, sp->lo[k], sp->apex[k], sp->hi[k], 1.0, err);
            if (rc == FFACE_OK)
                rc = fface_expr_set_set(out, k, &set);
        }
        if (rc != FFACE_OK)
            return fface_error_set(err, rc, NULL, 0, 0, "episode expression: FAP %d: %s", k, fface_strerror(rc));
    }
    return FFACE_OK;
}

int fface_analysis_episode_expr(const fface_analysis *a, const fface_au_series *s, const fface_episode *e,
                                const char *name, fface_analysis_frame_fn fn, void *user, fface_expr *out,
                                fface_error *err)
{
    if (!a || !s || !e || !fn || !out || e->offset >= s->n_frames || e->onset > e->offset)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "episode expression: invalid arguments");
    int rc = fface_expr_init(out, name);
    if (rc != FFACE_OK)
        return fface_error_set(err, rc, NULL, 0, 0, "episode expression: %s",
                               rc == FFACE_EINVAL ? "a name is needed" : "out of memory");
    fface_expr frame;
    fap_span *sp = calloc(1, sizeof *sp);
    rc = sp ? fface_expr_init(&frame, "frame") : FFACE_ENOMEM;
    if (rc != FFACE_OK) {
        free(sp);
        fface_expr_free(out);
        return fface_error_set(err, rc, NULL, 0, 0, "out of memory");
    }
    for (size_t t = e->onset; rc == FFACE_OK && t <= e->offset; t++)
        if (s->status[t] == FFACE_AU_FRAME_OK && (rc = fn(t, &frame, user, err)) == FFACE_OK)
            span_add(sp, &frame, t == e->apex);
    if (rc == FFACE_OK)
        rc = span_to_expr(sp, out, err);
    fface_expr_free(&frame);
    free(sp);
    if (rc != FFACE_OK)
        fface_expr_free(out);
    return rc;
}

int fface_analysis_animation(const fface_au_series *s, const char *name, fface_analysis_frame_fn fn, void *user,
                             fface_fap_anim **out, fface_error *err)
{
    if (out)
        *out = NULL;
    if (!s || !fn || !out || !(s->fps > 0))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "animation: invalid arguments (the series needs a frame rate)");
    fface_fap_anim *anim = fface_fap_anim_alloc(name, s->fps, (long)s->n_frames);
    fface_expr e;
    int rc = anim ? fface_expr_init(&e, "frame") : FFACE_ENOMEM;
    if (rc != FFACE_OK) {
        fface_fap_anim_free(anim);
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    }
    for (size_t t = 0; rc == FFACE_OK && t < s->n_frames; t++) {
        fface_fap_frame *f = &anim->frames[t];
        f->number = s->frame[t] - s->frame[0];
        if (s->status[t] != FFACE_AU_FRAME_OK || (rc = fn(t, &e, user, err)) != FFACE_OK)
            continue;
        for (size_t i = 0; i < e.n; i++) {
            f->value[e.v[i].fap] = round(e.v[i].value);
            f->active[e.v[i].fap] = 1;
        }
    }
    fface_expr_free(&e);
    return BASE_HAND_OVER(rc, out, anim, fface_fap_anim_free);
}
