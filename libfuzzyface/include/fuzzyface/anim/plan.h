/* The behaviour plan: the head, gaze and face models of a document run together, the head-gaze
 * consistency of §4.3.1 applied, and the result sampled into FAP frames.
 *
 *   fface_cf_list + fface_plan_opts --fface_plan_compute--> fface_plan (keyframe tracks, gaze
 *   intervals, expressions; plain structs, for a timeline) --fface_plan_sample--> fface_fap_anim
 *
 * What a sampled frame holds: FAP 48/49/50 (head), 23-26 (eyes), and every FAP an expression of the
 * face plan moves, in every frame; nothing else. The lips module's FAPs come afterwards, combined
 * on the mouth by fface_plan_mix_lips (the rule is documented there and in
 * docs/animate-behaviour.md).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_ANIM_PLAN_H
#define FFACE_ANIM_PLAN_H
#include "fuzzyface/export.h"

#include <stddef.h>

#include "fuzzyface/anim/cf.h"
#include "fuzzyface/anim/affect.h"
#include "fuzzyface/anim/gaze.h"
#include "fuzzyface/anim/head.h"
#include "fuzzyface/complex.h"
#include "fuzzyface/error.h"
#include "fuzzyface/face.h"
#include "fuzzyface/fap.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fface_plan_opts {
    double fps;                         /* frames per second, default 25 */
    unsigned long seed;                 /* gaze random numbers, default 1 */
    const fface_library *library;       /* expressions of affects; NULL: an affect is an error */
    const fface_complex *complex;       /* complex affects; NULL: they are an error */
    fface_complex_opts complex_opts;    /* default fface_complex_opts_default */
    const fface_head_lexicon *lexicon;  /* NULL: the bundled one, loaded for the call */
    const fface_gaze_model *gaze_model; /* NULL: the bundled one */
    const fface_affect_timing *timing;    /* NULL: the bundled one */
    int coarticulation;                 /* 1 (default): head and face coarticulate; 0: neither */
    double head_threshold;              /* seconds, default 0.2 (MODEL.md §7) */
    double face_threshold;              /* seconds, default 0.5 */
    fface_gap_kind gap;                 /* how gaps are measured, default FFACE_GAP_REST */
    int head, gaze, face;               /* 1 (default): plan this model; 0: leave its FAPs out */
    int consistency;                    /* 1 (default): the head-gaze correction (needs head and gaze) */
    double thx, thy, thz;               /* head thresholds while looking at; 0 (default): the gaze
                                           model's (17000, 9000, 17000 in the bundled file) */
} fface_plan_opts;

FFACE_API void fface_plan_opts_default(fface_plan_opts *opts);

typedef struct fface_plan {
    double duration;          /* seconds, the list's */
    double fps;
    long nframes;             /* ceil(duration * fps) */
    unsigned long seed;
    double th[3];             /* thresholds used by the consistency */
    fface_head_plan *head;    /* NULL when the head model is off */
    fface_gaze_plan *gaze;    /* NULL when the gaze model is off */
    fface_affect_plan *face;    /* NULL when the face model is off */
    size_t corrected;         /* head key changes made by the consistency */
    size_t passes;            /* passes of the consistency over the gaze intervals */
} fface_plan;

/* Plan a document. opts NULL: the defaults. *out is the caller's (fface_plan_free). Errors: those
 * of the data loaders (bundled files), of fface_affect_plan_compute (unknown expressions, complex
 * affects: err->line is the APML line), FFACE_EINVAL (NULL list, fps not in (0, 1000], a negative
 * threshold, a duration that is negative or not finite or longer than FFACE_FAP_RESAMPLE_MAX
 * frames), FFACE_ENOMEM. */
FFACE_API int fface_plan_compute(const fface_cf_list *list, const fface_plan_opts *opts, fface_plan **out, fface_error *err);
FFACE_API void fface_plan_free(fface_plan *plan);

/* ceil(duration * fps) (a product within 1e-9 of an integer counts as that integer). */
FFACE_API long fface_plan_frames(double duration, double fps);

/* Write the plan into anim, which must have plan->nframes frames at plan->fps (fface_fap_anim_alloc):
 * frame n samples time n / fps. Only the FAPs listed at the top of this file are set (active); the
 * others are left as they are. During LookAt the eyes counter the head (FAP 23 = 24 = -FAP 49,
 * FAP 25 = 26 = -FAP 48) so they stay on the interlocutor; during LookAway they take the interval's
 * direction. FFACE_EINVAL for a mismatched animation. */
FFACE_API int fface_plan_sample(const fface_plan *plan, fface_fap_anim *anim, fface_error *err);

/* Where a sampling a window at a time is in the plan's tracks and gaze intervals: start it at
 * {0, 0, 0} (any value gives the same frames; a cursor kept from the frames before makes each
 * frame cost O(1)). */
typedef struct fface_plan_cursor {
    size_t head, gaze, face;
} fface_plan_cursor;

/* fface_plan_sample for the n frames frames[0..n) only, a window of the animation: frame i samples
 * time frames[i].number / plan->fps and gets exactly the FAPs and values fface_plan_sample gives
 * frame number frames[i].number (the others left as they are), so windows sampled in turn with one
 * cursor make the same animation in memory bounded by the window. FFACE_EINVAL (NULL plan or
 * cursor, NULL frames with n > 0, a frame number outside 0..nframes-1; nothing written then). */
FFACE_API int fface_plan_sample_frames(const fface_plan *plan, fface_plan_cursor *cursor, fface_fap_frame *frames,
                                       size_t n, fface_error *err);

/* Combine a frame of the lips module into a frame of the plan, on the mouth: every FAP active in
 * lips is made active in dst; where dst already holds a value of the face model the two
 * displacements are added (an expression's mouth shape displaced by speech), except FAP 3
 * (open_jaw), which takes the larger of the two (the jaw is not opened twice). */
FFACE_API void fface_plan_mix_lips(fface_fap_frame *dst, const fface_fap_frame *lips);
/* The same for every frame of two animations of the same number of frames (e.g. the lips module's
 * fface_lips_apply run on a cleared animation of plan->nframes frames). FFACE_EINVAL when the frame
 * counts differ (dst unchanged). */
FFACE_API int fface_plan_mix_lips_anim(fface_fap_anim *dst, const fface_fap_anim *lips, fface_error *err);

/* The head-gaze consistency (§4.3.1): for every frame of every LookAt interval of gaze, the head
 * position sampled from head->track must satisfy |FAP 48| <= th[0], |FAP 49| <= th[1],
 * |FAP 50| <= th[2]; where it does not, the values on the offending axis of the two keys around
 * the frame are moved toward the rest position and the track is prepared again, until every frame
 * is valid (keys that stay too far after 32 moves are put at rest). Passes repeat until one changes
 * nothing. *changes (may be NULL) counts key changes, *passes (may be NULL) the passes.
 * FFACE_EINVAL (NULL, fps <= 0, a threshold <= 0), FFACE_ENOMEM. */
FFACE_API int fface_consistency_apply(fface_head_plan *head, const fface_gaze_plan *gaze, double fps, const double th[3],
                            size_t *changes, size_t *passes, fface_error *err);

#ifdef __cplusplus
}
#endif
#endif
