/* BML 1.0 blocks: a face, head and gaze realiser (docs/animate-input.md, "BML 1.0").
 *
 *   BML file --fface_bml_load--> behaviours with sync constraints, and the speech as an APML
 *   document (fface_speech_synthesize speaks it) --fface_bml_realise (speech word times)--> sync
 *   times resolved, one keyframe track per behaviour --fface_bml_sample--> FAP frames
 *
 * Behaviours realised: <speech> (its <text> with <sync> points: a sync point is the start of the
 * word after it), <faceLexeme> (lexemes of datasets/bml/lexemes.csv: BML's 17 core lexemes as FACS
 * action units through an AU library (au.h), others as expressions; expression names of the
 * library and complex:masked(A,B) / fake(E) / inhibited(E)), <faceFacs> of the core extensions
 * (FFACE_BML_EXT_NS; au, side, amount, through the AU library), <head> (NOD, SHAKE, TILT, TILT_LEFT,
 * TILT_RIGHT of datasets/bml/head.csv, amount, repetition), <gaze> (target, offsetDirection,
 * offsetAngle, influence), and our extension <ff:faceFap> (FAP targets) in the namespace
 * FFACE_BML_FF_NS. Sync attributes are seconds or "id:sync" with an optional +/- offset.
 * Behaviours of BML 1.0 we do not realise (gesture, pointing, posture, locomotion...) and
 * elements of other namespaces are skipped with one warning each.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_ANIM_BML_H
#define FFACE_ANIM_BML_H

#include "fuzzyface/export.h"

#include <stddef.h>
#include <stdio.h>

#include "fuzzyface/anim/apml.h"
#include "fuzzyface/anim/gaze.h"
#include "fuzzyface/anim/keyframes.h"
#include "fuzzyface/anim/speech.h"
#include "fuzzyface/complex.h"
#include "fuzzyface/error.h"
#include "fuzzyface/face.h"
#include "fuzzyface/fap.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FFACE_BML_NS "http://www.bml-initiative.org/bml/bml-1.0"
#define FFACE_BML_EXT_NS "http://www.bml-initiative.org/bml/coreextensions-1.0"   /* faceFacs */
#define FFACE_BML_FF_NS "urn:fuzzyface:bml:1.0"   /* our extension: ff:faceFap, ff:keys... */
#define FFACE_BML_NAME 64

typedef enum fface_bml_kind {
    FFACE_BML_SPEECH,
    FFACE_BML_FACELEXEME,
    FFACE_BML_FACEFACS,
    FFACE_BML_FACEFAP,     /* ff:faceFap, our extension */
    FFACE_BML_HEAD,
    FFACE_BML_GAZE
} fface_bml_kind;

/* "speech", "faceLexeme", "faceFacs", "ff:faceFap", "head", "gaze". */
FFACE_API const char *fface_bml_kind_name(fface_bml_kind kind);

/* The sync points. Face behaviours use start, attackPeak (the READY slot), relax, end; gaze start,
 * ready, relax, end; head all seven; speech start and end. */
enum { FFACE_BML_START, FFACE_BML_READY, FFACE_BML_STROKE_START, FFACE_BML_STROKE, FFACE_BML_STROKE_END,
       FFACE_BML_RELAX, FFACE_BML_END, FFACE_BML_NSYNC };
/* The attribute name of a sync slot for a kind ("attackPeak" for READY of a face behaviour); NULL
 * when the kind has no such sync point. */
FFACE_API const char *fface_bml_sync_name(fface_bml_kind kind, int slot);

typedef struct fface_bml_sync {
    int set;
    char ref[2 * FFACE_BML_NAME];   /* "speech1:happy"; "" for seconds */
    double offset;
} fface_bml_sync;

/* Exact keyframes of our extension (ff:keys), as a track holds them. */
typedef struct fface_bml_key {
    double t;
    fface_tcb tcb;
    int role;
    double *v;                       /* dim values (head: FAP 48, 49, 50; face: the ff:faps) */
} fface_bml_key;

typedef struct fface_bml_behaviour {
    fface_bml_kind kind;
    char id[FFACE_BML_NAME];
    long line;
    char lexeme[FFACE_BML_NAME];     /* faceLexeme lexeme, head lexeme */
    double amount;                   /* faceLexeme, faceFacs, head (default 1, 1, 0.5) */
    int repetition;                  /* head, >= 1 (default 1) */
    int au;                          /* faceFacs */
    char side[8];                    /* faceFacs: BOTH, LEFT, RIGHT */
    char target[FFACE_BML_NAME];     /* gaze */
    char influence[16];              /* gaze: EYES (default) or HEAD, NECK, SHOULDER, WAIST, WHOLE */
    char direction[16];              /* gaze offsetDirection ("" none) */
    double angle;                    /* gaze offsetAngle, degrees */
    int exact_eyes;                  /* gaze: ff:yaw and ff:pitch given */
    double yaw, pitch;               /* gaze: eye rotation (FAP 23/24, 25/26 units) */
    size_t nfaps;                    /* ff:faceFap targets, or the FAPs of ff:keys */
    int fap[FFACE_NFAPS];
    double value[FFACE_NFAPS];
    char track[FFACE_BML_NAME];      /* ff:track: behaviours of one track share their keys */
    size_t nkeys;                    /* ff:keys (head, ff:faceFap) */
    fface_bml_key *keys;
    fface_bml_sync sync[FFACE_BML_NSYNC];
    double t[FFACE_BML_NSYNC];       /* seconds, set by fface_bml_realise */
    int covered;                     /* set by fface_bml_realise: a face behaviour without ff:keys whose
                                        ff:track (given, not its id) is that of face behaviours with
                                        ff:keys: those keys realise it (fface_bml_write writes the
                                        faceFacs of an expression so), it makes no track of its own */
} fface_bml_behaviour;

/* A sync point inside the speech text: before word `word` (nwords: after the last). */
typedef struct fface_bml_point {
    char id[FFACE_BML_NAME];
    size_t word;
    long line;
} fface_bml_point;

typedef struct fface_bml_warning {
    long line;
    char message[256];
} fface_bml_warning;

typedef struct fface_bml_doc {
    char *name;
    char id[FFACE_BML_NAME];         /* the block's id */
    fface_apml_doc *speech;          /* the words (and our ff:pause, ff:boundary, ff:emphasis marks
                                        as tags); never NULL, no words without a <speech> */
    char speech_id[FFACE_BML_NAME];  /* "" without a speech */
    long speech_line;
    fface_bml_point *points;
    size_t npoints;
    fface_bml_behaviour *items;      /* realised behaviours, speech excluded, in document order */
    size_t n;
    double duration;                 /* ff:duration of the block, -1 when absent */
    fface_bml_warning *warnings;
    size_t nwarnings, warnings_cap_;
} fface_bml_doc;

/* Read a BML block from memory (name labels the messages; NULL: "<memory>"). *out is the caller's
 * (fface_bml_free). Errors with file:line: FFACE_EPARSE (not well-formed, an entity declaration, a
 * malformed time, number or ff:keys), FFACE_ESCHEMA (the root is not <bml> of the BML 1.0
 * namespace, a required attribute missing), FFACE_ENOTFOUND (an unknown behaviour of the BML
 * namespace, an unknown head lexeme, offsetDirection or influence), FFACE_EDUP (an id twice),
 * FFACE_ERANGE (a value out of range, a name too long), FFACE_EUNSUPPORTED (a second <speech>, a
 * speech start that is not seconds), FFACE_ENOMEM. Lexemes are checked by fface_bml_realise. */
FFACE_API int fface_bml_read_memory(const char *data, size_t len, const char *name, fface_bml_doc **out, fface_error *err);
FFACE_API int fface_bml_load(const char *path, fface_bml_doc **out, fface_error *err);
FFACE_API void fface_bml_free(fface_bml_doc *doc);
/* 1 when the first element of data is <bml> (any prefix), for format detection. */
FFACE_API int fface_bml_sniff(const char *data, size_t len);

/* The realiser's parameters (datasets/bml/realiser.csv, head.csv, lexemes.csv). */
typedef struct fface_bml_params fface_bml_params;
/* The bundled files. FFACE_EIO, and the parse errors of the files (file:line). */
FFACE_API int fface_bml_params_load_bundled(fface_bml_params **out, fface_error *err);
FFACE_API void fface_bml_params_free(fface_bml_params *p);

typedef struct fface_bml_opts {
    double fps;                         /* default 25 */
    const fface_library *library;       /* expressions of lexemes; required */
    const fface_complex *complex;       /* complex lexemes; NULL: they are an error */
    fface_complex_opts complex_opts;
    const fface_bml_params *params;     /* NULL: the bundled ones, loaded for the call */
    const fface_aulib *aus;             /* the AU library of faceFacs and of lexemes made of AUs; NULL:
                                           the bundled datasets/aus.xml, loaded when the block has one */
} fface_bml_opts;
FFACE_API void fface_bml_opts_default(fface_bml_opts *opts);

/* The realisation: per behaviour a keyframe track (head dim 3, face FFACE_NFAPS + 1, FAP-indexed);
 * gaze behaviours hold the eyes. Head tracks and face tracks are summed when sampled, except the
 * face tracks of the AU layer (faceFacs, lexemes made of AUs), which combine by the AU rule: per
 * FAP the largest positive value of those tracks plus the most negative one (au.h), added to the
 * sum of the other face tracks. */
typedef struct fface_bml_realised {
    double duration;                 /* seconds: ff:duration, else the latest of the speech and the
                                        behaviours' ends */
    long nframes;
    double fps;
    size_t ntracks;
    fface_keytrack **tracks;         /* head and face tracks */
    int *track_is_face;              /* 0 head, 1 face, 2 face of the AU layer */
    unsigned char used[FFACE_NFAPS + 1];  /* face FAPs some face track moves */
    size_t ngaze;
    const fface_bml_behaviour **gaze;/* into the document (which must outlive this) */
    long *behaviour_track;           /* per behaviour of the document: its track, -1 none */
} fface_bml_realised;

/* Resolve every sync constraint of doc against its speech sp (sp NULL only when doc has no
 * speech), fill each behaviour's t[], and build the tracks. A reference to an id that is not a
 * behaviour or to a sync point the behaviour does not have: FFACE_ENOTFOUND naming it; a cycle of
 * references: FFACE_EINVAL naming the behaviours in it; sync times out of their order (a negative
 * duration) or before 0: FFACE_EINVAL; a lexeme neither in lexemes.csv nor in the library:
 * FFACE_ENOTFOUND; an AU of a faceFacs or of a lexeme that the AU library lacks: FFACE_ENOTFOUND
 * naming the AU and the library (a lexeme of lexemes.csv whose AUs do not parse: FFACE_EPARSE
 * with lexemes.csv:line); the errors of fface_aulib_load_bundled when opts->aus is NULL. The apex
 * of a faceFacs is its AU at intensity 1 on its side (fface_au_combine), of an AU lexeme its AUs
 * combined, each times amount. *out is the caller's (fface_bml_realised_free). */
FFACE_API int fface_bml_realise(fface_bml_doc *doc, const fface_speech *sp, const fface_bml_opts *opts, fface_bml_realised **out,
                      fface_error *err);
FFACE_API void fface_bml_realised_free(fface_bml_realised *r);

/* Write the realisation into anim (r->nframes frames at r->fps): FAP 48-50 the sum of the head
 * tracks, the face FAPs of `used` the sum of the face tracks, and the eyes (23-26): during a gaze
 * behaviour [start, end) its eye rotation (EYES: the whole offset; otherwise the part the head does
 * not take), else countering the head so they stay on the interlocutor. FFACE_EINVAL for a
 * mismatched animation. */
FFACE_API int fface_bml_sample(const fface_bml_realised *r, fface_fap_anim *anim, fface_error *err);

/* fface_bml_sample for the n frames frames[0..n) only, a window of the animation: frame i samples
 * time frames[i].number / r->fps and gets exactly what fface_bml_sample gives that frame number.
 * cursors: r->ntracks entries (the caller's workspace), zeroed before the first window and kept
 * from one window to the next (any values give the same frames; kept ones make each frame cost
 * O(tracks)). FFACE_EINVAL (NULL r, NULL cursors with tracks, NULL frames with n > 0, a frame
 * number outside 0..r->nframes-1; nothing written then). */
FFACE_API int fface_bml_sample_frames(const fface_bml_realised *r, size_t *cursors, fface_fap_frame *frames, size_t n,
                                      fface_error *err);

/* Lengthen sp with silence to `duration` seconds (nothing when it is already as long), so the wav
 * lasts as long as a block whose behaviours end after the speech: fface_speech_pad with the samples
 * in memory (a streamed speech pads through its sink with fface_speech_pad). FFACE_ENOMEM,
 * FFACE_EINVAL. */
FFACE_API int fface_bml_pad_speech(fface_speech *sp, double duration, fface_error *err);

/* ---- BML out ---- */

/* What the planners decided, for fface_bml_write: either the plan of an APML / FML-APML document
 * (speech, head, gaze, face set) or a BML realisation (source and realised set). Tracks are
 * written with their exact keys (ff:keys), one element per run of keys of one owner; LookAway
 * intervals as <gaze>. */
typedef struct fface_bml_out {
    const char *id;                      /* the block's id (NULL: "fuzzyface") */
    const fface_apml_doc *speech;        /* words and tags (NULL: no speech) */
    double duration;
    const fface_keytrack *head;          /* dim 3 (NULL: none) */
    const char *const *head_names;       /* per owner: the movement (nod, shake, tilt...; nhead) */
    size_t nhead;
    const fface_gaze_interval *gaze;     /* intervals (LookAt ones are not written) */
    size_t ngaze;
    const fface_keytrack *face;          /* FAP-indexed, dim FFACE_NFAPS + 1 (NULL: none) */
    const unsigned char *face_used;      /* FAPs the face moves */
    const char *const *face_names;       /* per owner: the expression shown */
    size_t nface;
    /* BML-in realisations: extra standalone tracks, each its own element (NULL / 0: none). */
    const fface_bml_doc *source;
    const fface_bml_realised *realised;
    /* The face said in standard BML too (all may be NULL: faceLexeme and ff:faceFap only). */
    const fface_library *library;        /* the expressions shown, for their AUs (fface_expr.aus) */
    const fface_aulib *aus;              /* the FAPs each AU moves: where a complex one's AUs belong */
    const fface_complex *complex;        /* the area sources of complex expressions */
    const fface_complex_opts *complex_opts; /* as they were computed with (NULL: the defaults) */
} fface_bml_out;

/* Write a BML 1.0 block to fp: <speech> with a sync point before every word ("w0", "w1"...) and
 * our ff:pause / ff:boundary / ff:emphasis marks; <head>, <gaze> and <ff:faceFap> with absolute
 * sync times, standard attributes for other realisers, and ff:keys with the exact keyframes, so
 * that fuzzyface reads back the same animation. The face of a plan: an expression of o->library
 * written as AUs as one <ext:faceFacs> per AU (au, side, amount = intensity x the run's peak)
 * beside an <ff:faceFap> with the keys; a complex one as <ff:faceFap> with the keys and, when
 * o->complex and o->aus are given, one <ext:faceFacs> per AU of the felt and of the fake
 * expression whose strongest FAP lies in an area shown from that expression; another expression
 * as <faceLexeme>. The faceFacs share the ff:track of the keys (fface_bml_behaviour.covered).
 * FFACE_EIO when a write fails, FFACE_ENOMEM, the complex module's errors. */
FFACE_API int fface_bml_write(FILE *fp, const fface_bml_out *o, fface_error *err);

#ifdef __cplusplus
}
#endif
#endif
