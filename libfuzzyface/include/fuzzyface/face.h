/* Facial expressions (a fuzzy set or a crisp value per FAP), facial areas, FAP ranges and
 * expression libraries (our XML format; import of Greta's facelibrary/aulibrary).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_FACE_H
#define FFACE_FACE_H

#include <stddef.h>
#include <stdio.h>
#include "fuzzyface/error.h"
#include "fuzzyface/fap.h"
#include "fuzzyface/fuzzy.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- FAP ranges and fuzzification (MODEL.md §2) ---- */
typedef struct fface_ranges {
    double lo[FFACE_NFAPS + 1], hi[FFACE_NFAPS + 1];   /* indexed by FAP number */
} fface_ranges;

/* Turns a crisp apex value of FAP k into a trapezoid: core x ± w/(2·divisor), slopes w/divisor,
 * w = hi_k - lo_k; w = 0 gives core [x-1, x+1], support [x-2, x+2]. */
typedef struct fface_fuzzifier {
    fface_ranges ranges;
    double divisor;          /* default 15 */
} fface_fuzzifier;

void fface_fuzzify(const fface_fuzzifier *fz, int fap, double x, fface_set *out);

/* ---- Expressions ---- */
typedef enum { FFACE_VALUE_CRISP = 1, FFACE_VALUE_SET = 2 } fface_value_kind;

typedef struct fface_fapvalue {
    int fap;                  /* 1..68 */
    fface_value_kind kind;    /* as written in the library */
    double value;             /* crisp apex value (for a given set: the centre of its core) */
    fface_set set;            /* the given set, or the fuzzified crisp value (after fface_library_fuzzify) */
} fface_fapvalue;

typedef struct fface_expr {
    char *name;
    char *source;             /* provenance; may be NULL */
    char *notes;              /* may be NULL */
    size_t n;                 /* entries, sorted by FAP number, no duplicates */
    fface_fapvalue *v;
} fface_expr;

/* ... the face module adds: init/free/copy, set/get a FAP, intensity scaling ... */

/* ---- Facial areas (MODEL.md §1), loaded from datasets/areas.xml ---- */
#define FFACE_MAX_AREAS 16

typedef struct fface_areamap {
    char name[64];                         /* "masking", "superposition" */
    int n_areas;
    char area_name[FFACE_MAX_AREAS][32];   /* "brows", "upper_eyelids", ... (F1..Fn) */
    int area_of_fap[FFACE_NFAPS + 1];      /* 0-based area index, -1 = in no area */
} fface_areamap;

/* ---- Libraries ---- */
typedef struct fface_library {
    char *path;               /* where it was loaded from (for error messages); may be NULL */
    size_t n, cap;
    fface_expr *expr;
} fface_library;

#ifdef __cplusplus
}
#endif
#endif
