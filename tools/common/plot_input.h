/* `fuzzyface plot`: the options of the command and the inputs of each plot kind, loaded once and
 * written as a gnuplot script as often as needed (the run, and the script kept after a failure).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TOOLS_PLOT_INPUT_H
#define FFACE_TOOLS_PLOT_INPUT_H

#include <stdbool.h>
#include <stdio.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include "fuzzyface/face.h"
#include "fuzzyface/similarity.h"
#include "fuzzyface/fap.h"
#include "fuzzyface/plot.h"
#include "fuzzyface/rules.h"
#include "common/analysis_json.h"

/* What the command line says. */
typedef struct plot_args {
    const char *kind;            /* membership, heatmap, rules, fap, areas */
    const char *output;          /* -o */
    bool script_only;
    fface_plot_terminal terminal;
    int terminal_given;
    int width, height;           /* 0 = the plot kind's default */
    const char *title;
    int faps[FFACE_NFAPS];
    size_t nfaps;                /* 0 = the default FAPs of the kind */
    const char *ranges;          /* NULL = library */
    double divisor;
    const char *measure, *owa;
    double lo, hi;
    bool no_cluster;
    size_t samples;
    size_t top;                  /* analysis: expressions drawn; 0 = 4 */
    char **args;                 /* positional arguments after the kind */
    int nargs;
} plot_args;

void plot_args_default(plot_args *pa);
int plot_kind_known(const char *kind);

/* Parse "31,32,48-50" into faps (ascending, no repeats). 0 on a malformed list. */
int plot_parse_faps(const char *text, int *faps, size_t *n);

#define PLOT_MAX_FAP_FILES 8   /* .fap files compared in one figure (before / after...) */

typedef enum { PLOT_MEMBERSHIP, PLOT_HEATMAP, PLOT_RULES, PLOT_FAP, PLOT_AREAS, PLOT_ANALYSIS } plot_kind;

/* Everything one kind needs to write its script. */
typedef struct plot_input {
    plot_kind kind;
    const char *path;                /* the input file, named in errors */
    char title[512];                 /* derived title, used when --title is not given */
    /* membership */
    fface_library *lib;
    const fface_expr *a, *b;
    fface_fuzzifier fz;
    fface_simopts sim;           /* the default profile's similarity options on fz */
    const int *faps;
    size_t nfaps;
    /* heatmap */
    gsl_matrix *m;
    char **row_labels, **col_labels;   /* nrow_labels / ncol_labels of them (freed) */
    size_t nrow_labels, ncol_labels;
    gsl_permutation *rows, *cols;
    fface_cluster_merge *row_tree;      /* the rows' dendrogram (NULL with --no-cluster) */
    double lo, hi;
    char value_label[256];
    /* fap: one animation per file, nfaps curves of each */
    fface_fap_anim *anim[PLOT_MAX_FAP_FILES];
    double *points[PLOT_MAX_FAP_FILES];
    size_t nanim;
    fface_plot_series *series;
    size_t nseries;
    char **series_labels;
    /* rules */
    fface_engine *engine;
    size_t samples;
    /* areas */
    fface_plot_area *areas;
    size_t nareas;
    char *felt, *fake;
    char **area_names;
    /* analysis: the document, the drawn expressions' curves (x = in->analysis->time) and episodes */
    aj_doc *analysis;
    double *ys;                      /* nseries * n_frames */
    fface_plot_interval *intervals;
    size_t nintervals;
    char **interval_labels;
} plot_input;

/* Load the input the positional arguments name. CLI_OK, CLI_FAIL (message printed) or CLI_USAGE.
 * On failure *in holds nothing to free. */
int plot_input_load(const plot_args *pa, plot_input *in);

/* Write the script for in with opts (opts->title NULL: the derived title). */
int plot_input_write(const plot_input *in, FILE *fp, const fface_plot_opts *opts, fface_error *err);

void plot_input_free(plot_input *in);

#endif
