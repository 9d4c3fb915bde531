/* Similarity of two facial expressions (paper §5.1, MODEL.md §3): a measure per FAP, OWA over FAPs.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_SIMILARITY_H
#define FFACE_SIMILARITY_H

#include <stddef.h>
#include "fuzzyface/error.h"
#include "fuzzyface/face.h"
#include "fuzzyface/fuzzy.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fface_simopts {
    const fface_measure *measure;   /* NULL = resemblance; see also greta2007 below */
    int greta2007;                  /* 1 = the original asymmetric "membership of B's crisp value in A's set" */
    fface_owa owa;                  /* default mean */
    int skip_neutral;               /* 1 (default) = leave out FAPs that are 0 in both */
    int skip_unused;                /* 1 (default) = leave out the never-used FAPs of MODEL.md §3 */
    const fface_fuzzifier *fuzzifier; /* sets for FAPs an expression does not carry (value 0) */
} fface_simopts;

/* Defaults of MODEL.md §3 (resemblance, mean, both skips on); fuzzifier must still be set. */
void fface_simopts_default(fface_simopts *opts);

typedef struct fface_sim_workspace fface_sim_workspace;
fface_sim_workspace *fface_sim_workspace_alloc(void);
void fface_sim_workspace_free(fface_sim_workspace *ws);

/* Similarity of a and b in [0,1]. No allocation. */
int fface_similarity(const fface_expr *a, const fface_expr *b, const fface_simopts *opts,
                     fface_sim_workspace *ws, double *result);

#ifdef __cplusplus
}
#endif
#endif
