/* Plots as gnuplot scripts: membership functions, similarity heatmaps (with a hierarchical
 * clustering of rows and columns), curves over time (FAP tracks), the terms of a rule base, and
 * the per-area sources of a complex expression drawn on a face diagram.
 * SPDX-License-Identifier: GPL-3.0-or-later
 *
 * Every writer emits one self-contained gnuplot (>= 5.0) script to a FILE*: the data go into
 * inline datablocks (`$name << EOD`), so the script needs no other file. The library never runs
 * gnuplot; the `fuzzyface plot` tool does. Scripts are deterministic (same input, same bytes), so
 * they can be compared as golden files. */
#ifndef FFACE_PLOT_H
#define FFACE_PLOT_H
#include "fuzzyface/export.h"

#include <stddef.h>
#include <stdio.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include "fuzzyface/error.h"
#include "fuzzyface/fap.h"
#include "fuzzyface/face.h"
#include "fuzzyface/fuzzy.h"
#include "fuzzyface/rules.h"
#include "fuzzyface/similarity.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Options shared by every plot kind ---- */
typedef enum {
    FFACE_PLOT_TERM_NONE = 0,   /* no `set terminal` line: the caller's terminal is used */
    FFACE_PLOT_TERM_PNG,        /* pngcairo */
    FFACE_PLOT_TERM_SVG,        /* svg */
    FFACE_PLOT_TERM_PDF         /* pdfcairo */
} fface_plot_terminal;

typedef struct fface_plot_opts {
    fface_plot_terminal terminal;
    int width, height;          /* pixels (PDF: 100 px per inch); 0 = the plot kind's default */
    const char *output;         /* `set output` target; NULL = no such line (gnuplot writes stdout) */
    const char *title;          /* overall title; NULL = a title derived from the data */
} fface_plot_opts;

/* No terminal, default size, no output, derived title. */
FFACE_API void fface_plot_opts_default(fface_plot_opts *opts);

/* The terminal implied by a file name's extension (.png, .svg, .pdf, case-insensitive).
 * FFACE_EUNSUPPORTED (message in err) for any other or no extension. */
FFACE_API int fface_plot_terminal_from_path(const char *path, fface_plot_terminal *terminal, fface_error *err);

/* ---- Membership functions ----
 * One panel per FAP: the fuzzy set of expression a and, when b is not NULL, of b on the same axes,
 * with the overlap min(mu_a, mu_b) shaded: the area M(A ∩ B) that the M-measure of resemblance
 * divides by M(A ∪ B). Each panel's title gives the FAP and S(A, B) (fface_resemblance).
 * faps: the FAPs to draw (nfaps of them, each 1..68), or NULL/0 for every FAP either expression
 * carries. Each panel shows the sets the similarity module compares: a given set as is, a crisp
 * value fuzzified by fz, and for a FAP an expression does not carry the fuzzified value 0. With
 * fz NULL, crisp values use their stored set (fface_library_fuzzify) and every drawn FAP must be
 * carried by both. Errors: FFACE_EINVAL (no FAP to draw, FAP out of 1..68, an uncarried FAP or an
 * unfuzzified crisp value without fz, more than 64 panels), FFACE_EIO. */
FFACE_API int fface_plot_membership(FILE *fp, const fface_plot_opts *opts, const fface_expr *a,
                          const fface_expr *b, const int *faps, size_t nfaps,
                          const fface_fuzzifier *fz, fface_error *err);

/* The polyline that draws set s exactly, with the pointwise min against t when t is not NULL:
 * rows (x, mu_s(x), mu_t(x), min) over the merged breakpoints of both sets plus the crossings of
 * their edges, vertical edges as two rows at the same x and a singleton's spike as its own row.
 * Writes up to cap rows into x/ms/mt/mn (mt/mn may be NULL when t is NULL) and returns the number
 * of rows the full polyline has (so a call with cap 0 sizes the buffers); never more than
 * FFACE_PLOT_MAX_ROWS. */
#define FFACE_PLOT_MAX_ROWS (6 * 2 * FFACE_SET_MAX_POINTS + 4)
FFACE_API size_t fface_plot_set_rows(const fface_set *s, const fface_set *t, double *x, double *ms, double *mt,
                           double *mn, size_t cap);

/* What a heatmap shows. */
typedef struct fface_plot_heatmap_data {
    const gsl_matrix *m;                     /* nr×nc values */
    const char *const *row_labels;           /* nr labels */
    const char *const *col_labels;           /* nc labels */
    const gsl_permutation *rows, *cols;      /* display orders (top row = rows[0]); NULL = as given */
    const fface_cluster_merge *row_tree;        /* NULL, or the nr-1 merges whose leaf order is rows:
                                                drawn as a dendrogram left of the row labels */
    double lo, hi;                           /* colour bar range, lo < hi (0 and 1 for similarities) */
    const char *value_label;                 /* colour bar title; NULL = none */
} fface_plot_heatmap_data;

/* Heatmap with row and column labels and a colour bar; cell values printed in the cells when the
 * matrix has at most 20 rows and columns. Errors: FFACE_EINVAL (empty matrix, a NULL label,
 * lo >= hi, an order of the wrong size or not a permutation, a non-finite value, a tree whose
 * cluster numbers are out of range), FFACE_ENOMEM, FFACE_EIO. */
FFACE_API int fface_plot_heatmap(FILE *fp, const fface_plot_opts *opts, const fface_plot_heatmap_data *h,
                       fface_error *err);

/* ---- Labelled matrices from CSV ----
 * The CSV `fuzzyface similarity` writes: a header row of column names after a corner cell, then
 * one row per item, its name first; fields may be quoted as in RFC 4180 ("joy, broad", "" for a
 * quote); LF or CRLF; blank lines ignored; at most FFACE_PLOT_MAX_MATRIX rows and columns. */
#define FFACE_PLOT_MAX_MATRIX 2000

typedef struct fface_plot_matrix {
    gsl_matrix *m;                 /* nrow_labels x ncol_labels */
    char **row_labels, **col_labels;
    size_t nrow_labels, ncol_labels;
} fface_plot_matrix;

/* Read a matrix; name labels errors (NULL: "<stream>"). On success *out is the caller's, to free
 * with fface_plot_matrix_free; on failure NULL. Errors (with name:line): FFACE_EPARSE (empty file,
 * no column name, an empty name, a row of the wrong width, a value that is not a finite number,
 * an unterminated quote, a NUL byte, no data row), FFACE_ERANGE (too many rows or columns),
 * FFACE_EIO, FFACE_ENOMEM. */
FFACE_API int fface_plot_matrix_read_csv(FILE *fp, const char *name, fface_plot_matrix **out, fface_error *err);
/* The same from a file (FFACE_EIO when it cannot be opened). */
FFACE_API int fface_plot_matrix_load(const char *path, fface_plot_matrix **out, fface_error *err);
FFACE_API void fface_plot_matrix_free(fface_plot_matrix *m);   /* NULL is a no-op */

/* Writing the same CSV, row by row (so that a matrix too large to hold can be streamed):
 * _header writes the corner cell (empty) and the n column names; _row one row, its name then the
 * n values with `decimals` digits after the point (fface_similarity_format; NaN as printf spells
 * it), or in their exact form (fface_number_format) when decimals < 0. Names with a comma, a quote
 * or a line break are quoted as RFC 4180 says ("joy, broad", "" for a quote); a NULL name is
 * empty. Lines end in LF. What fface_plot_matrix_read_csv reads back: the same labels, and the
 * same values when decimals < 0. FFACE_OK, or FFACE_EIO when a write fails. */
/* One CSV field as RFC 4180 writes it, the one writer of the library and the tools: s as it is,
 * or, when it holds a comma, a quote, a CR or an LF, between double quotes with each quote
 * doubled ("joy, broad" -> "\"joy, broad\"", a"b -> "\"a\"\"b\""). NULL writes nothing (an empty
 * field). No separator, no line end. Write errors are left in ferror(fp) for the caller. */
FFACE_API void fface_plot_csv_field(FILE *fp, const char *s);
FFACE_API int fface_plot_matrix_write_header(FILE *fp, const char *const *cols, size_t n, fface_error *err);
FFACE_API int fface_plot_matrix_write_row(FILE *fp, const char *name, const double *v, size_t n, int decimals,
                                          fface_error *err);
/* The whole of m: the header, then each row. Errors as above, or FFACE_EINVAL for a NULL m. */
FFACE_API int fface_plot_matrix_write_csv(FILE *fp, const fface_plot_matrix *m, int decimals, fface_error *err);

/* ---- Curves ---- */
typedef struct fface_plot_series {
    const char *label;          /* legend entry */
    size_t n;
    const double *x, *y;        /* n points, x non-decreasing */
} fface_plot_series;

/* Line plot of n series on shared axes with the given axis labels (NULL = none).
 * Errors: FFACE_EINVAL (no series, an empty series, NaN, x decreasing, NULL label), FFACE_EIO. */
FFACE_API int fface_plot_curves(FILE *fp, const fface_plot_opts *opts, const fface_plot_series *series,
                      size_t n, const char *xlabel, const char *ylabel, fface_error *err);

/* ---- Similarity over time (fuzzyface analyze) ----
 * Curves over time on a 0..1 axis, where a NaN y is a gap (a missing frame: the line breaks), with
 * shaded, labelled intervals (episodes) and a dashed horizontal threshold line (NaN: none). */
typedef struct fface_plot_interval {
    double from, to;            /* from <= to, finite */
    const char *label;          /* drawn at the top of the interval; may be NULL */
    size_t series;              /* the colour: that of series[series] (>= n: grey) */
} fface_plot_interval;

/* Errors: FFACE_EINVAL (no series, an empty series, a NULL label, x not finite or decreasing, y
 * neither NaN nor finite, a bad interval), FFACE_EIO. */
FFACE_API int fface_plot_timeline(FILE *fp, const fface_plot_opts *opts, const fface_plot_series *series, size_t n,
                                  const fface_plot_interval *iv, size_t niv, double threshold, fface_error *err);

/* ---- Rule bases ----
 * One panel per variable (inputs, then outputs, in file order) with every term over the
 * variable's range (or, without one, the hull of the terms' parameters): sampled at `samples`
 * even points (>= 2; 0 = 201) plus each parameter and its two close neighbours, so corners and
 * vertical edges come out sharp. A Takagi-Sugeno Constant term is drawn as a stem at its value;
 * a Linear term (a function of the inputs, not of x) is only named in the legend.
 * Errors: FFACE_EINVAL (NULL engine, no variable, samples == 1), FFACE_ENOMEM, FFACE_EIO. */
FFACE_API int fface_plot_rules(FILE *fp, const fface_plot_opts *opts, const fface_engine *e, size_t samples,
                     fface_error *err);

/* ---- Areas of a complex expression (paper, Figure 5) ---- */
typedef enum {
    FFACE_PLOT_SOURCE_NEUTRAL = 0,
    FFACE_PLOT_SOURCE_FELT,
    FFACE_PLOT_SOURCE_FAKE
} fface_plot_source;

typedef struct fface_plot_area {
    const char *name;           /* "brows", "upper_eyelids", "eyes", "lower_eyelids", "nose",
                                   "cheeks", "upper_lip", "lower_lip" */
    fface_plot_source source;
    double felt, fake;          /* the degrees that decided it (NaN = unknown: not printed) */
} fface_plot_area;

/* Parse "felt", "fake", "neutral" (case-insensitive). FFACE_EINVAL otherwise. */
FFACE_API int fface_plot_source_parse(const char *text, fface_plot_source *source, fface_error *err);

/* A face diagram: each area an ellipse at its place on the face (paired areas on both sides),
 * filled by its source (felt blue, fake red, neutral grey, as the circles of the paper's
 * Figure 5), a legend naming the felt and fake expressions (either may be NULL), and a table of
 * the areas with their degrees. Errors: FFACE_ENOTFOUND (an area name not in the list above),
 * FFACE_EDUP (an area twice), FFACE_EINVAL (n == 0), FFACE_EIO. */
FFACE_API int fface_plot_areas(FILE *fp, const fface_plot_opts *opts, const fface_plot_area *areas, size_t n,
                     const char *felt_name, const char *fake_name, fface_error *err);

#ifdef __cplusplus
}
#endif
#endif
