/* The pair kernel of similarity matrices (internal to the similarity module; never installed).
 * SPDX-License-Identifier: GPL-3.0-or-later
 *
 * Every expression of a matrix gets a compact view once: bit masks of the FAPs it carries (FAP k is
 * bit k % 64 of word k / 64), a FAP -> entry table, and per entry its set with the degrees against
 * the absent FAP (the fuzzified 0) computed once. A pair is then a few mask operations: the FAPs
 * compared are the union of the two expressions' non-neutral FAPs (or every allowed FAP), a FAP
 * carried by one side only takes its precomputed degree, a FAP carried by both the measure. For the
 * OWA mean (plain or weighted) only the non-zero degrees are kept: a 0 adds exactly nothing to a
 * mean, and in the weighted mean the zeros are the smallest values, aggregated last, where each adds
 * (q - q') * 0 = 0. So only those are sorted.
 *
 * The results are those of the reference path of similarity.c (fface_similarity on the same pair)
 * bit for bit: the same measure calls on the same sets, the same sums in the same order. A pair the
 * kernel does not handle (an expression whose entries are unsorted or repeat a FAP, a measure
 * outside [0,1], a total importance that is not finite) comes back as SIMK_REFERENCE and the caller
 * computes it the reference way, which also reports the error. */
#ifndef FFACE_SIMILARITY_KERNEL_H
#define FFACE_SIMILARITY_KERNEL_H

#include <stddef.h>
#include <stdint.h>

#include "fuzzyface/similarity.h"

#define SIMK_WORDS 2          /* FAP numbers 0..FFACE_NFAPS in two 64-bit words */
#define SIMK_REFERENCE 1      /* status: compute this pair by the reference path */
/* The weighted OWA sorts up to this many values stably (insertion), more with GSL's heapsort
 * (fuzzy/owa.c, sort_into): the kernel's weighted mean, which must order ties as the OWA does,
 * takes pairs of at most this many FAPs compared. */
#define SIMK_OWA_STABLE_MAX 32

/* One FAP an expression carries. A set of up to SIMK_POINTS breakpoints (a fuzzified crisp value
 * has 4) is copied in, so that a pair reads two small entries instead of two fface_sets (a row block
 * of a matrix then stays in the first-level cache); the measure gets it back as an fface_set with
 * the same n and points. */
#define SIMK_POINTS 4
typedef struct simk_entry {
    double vs_absent;         /* degree of this entry as A against the absent FAP as B */
    double absent_vs;         /* and of the absent FAP as A against this entry as B */
    double lo, hi;            /* bounds of the support */
    double value;             /* crisp value (a given set's core centre) */
    const fface_set *set;     /* its set (given, or its crisp value fuzzified) */
    unsigned n;               /* set->n; when <= SIMK_POINTS, its points are in p */
    fface_point p[SIMK_POINTS];
} simk_entry;

/* The entry of a FAP carried with the set s (which must outlive it). */
simk_entry simk_entry_make(const fface_set *s, double value, double vs_absent, double absent_vs);

/* An expression's view. */
typedef struct simk_view {
    uint64_t present[SIMK_WORDS];    /* FAPs carried */
    uint64_t active[SIMK_WORDS];     /* carried and not neutral (not a crisp 0) */
    uint64_t vs_nz[SIMK_WORDS];      /* carried with vs_absent != 0 */
    uint64_t absent_nz[SIMK_WORDS];  /* carried with absent_vs != 0 */
    const simk_entry *e;             /* the entries, slot[k] the one of FAP k */
    int ok;                          /* 0: every pair with it goes the reference way */
    unsigned char slot[FFACE_NFAPS + 1];
} simk_view;

/* How pairs are aggregated. */
typedef enum simk_mode {
    SIMK_GENERIC,   /* the caller aggregates all the degrees (simk_degrees) */
    SIMK_MEAN,      /* the plain OWA mean, by simk_similarity */
    SIMK_WMEAN      /* the weighted OWA mean (importances), by simk_similarity */
} simk_mode;

/* What all pairs of a matrix share. */
typedef struct simk_ctx {
    fface_measure_fn fn;             /* the measure (unused by greta2007) */
    int greta2007;
    int zero_when_apart;             /* fn is 0 when the supports are apart: not called then */
    int skip_neutral, one_fap_shortcut;
    int truncate_decimals, round_nearest;
    simk_mode mode;
    uint64_t allowed[SIMK_WORDS];    /* FAPs 3..68 minus the never-used ones (if skipped) */
    uint64_t zz_nz[SIMK_WORDS];      /* allowed FAPs whose absent-vs-absent degree is non-zero */
    double zz[FFACE_NFAPS + 1];      /* absent vs absent, by FAP (compared when both lack it) */
    double importance[FFACE_NFAPS + 1];
} simk_ctx;

/* Set up k for opts, with the measure fn (zero_when_apart as similarity.c decides it), the degrees
 * zz[k] of the absent FAP against itself for every allowed k (zz_ok = 0 if one of them failed) and
 * whether per-area values are wanted (then the caller aggregates: SIMK_GENERIC). Returns 0, or
 * SIMK_REFERENCE when the kernel cannot take any pair (then no view is needed). */
int simk_ctx_init(simk_ctx *k, const fface_simopts *opts, fface_measure_fn fn, int zero_when_apart,
                  const double zz[FFACE_NFAPS + 1], int zz_ok, int with_areas);

/* The view of the n entries e[] of one expression, of FAPs fap[] (neutral[i]: a crisp 0), usable = 0
 * when one entry lacks its precomputed degrees. The view is not ok when the FAPs are not strictly
 * increasing within FFACE_FAP_FIRST..FFACE_NFAPS or not allowed by k. e must outlive v. */
void simk_view_init(simk_view *v, const simk_ctx *k, const simk_entry *e, const int *fap, const unsigned char *neutral,
                    size_t n, int usable);

/* The degrees of the FAPs compared for a and b, FAPs increasing, into val[] and fap[] (FFACE_NFAPS
 * slots each), their number in *n, how many are non-neutral in either expression in *nonzero.
 * 0, or SIMK_REFERENCE (a view not ok, a measure outside [0,1]). */
int simk_degrees(const simk_ctx *k, const simk_view *a, const simk_view *b, double *val, int *fap, size_t *n,
                 size_t *nonzero);

/* The similarity of a and b into *result for the modes SIMK_MEAN and SIMK_WMEAN (shortcut, OWA,
 * clamping and rounding as fface_similarity). 0, or SIMK_REFERENCE (also for a weighted pair of
 * more than SIMK_OWA_STABLE_MAX FAPs compared: simk_degrees and the OWA then). */
int simk_similarity(const simk_ctx *k, const simk_view *a, const simk_view *b, double *result);

#endif
