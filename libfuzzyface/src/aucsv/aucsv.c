/* Readers of face-tracker CSV files (OpenFace 2.x, py-feat, plain): the header decides what each
 * column is, then every row is checked cell by cell and stored on the 0..1 scale. The format rules
 * are in fuzzyface/aucsv.h. SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/aucsv.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "aucsv/csvrow.h"
#include "base/text.h"
#include "fuzzyface/number.h"
#include "base/base.h"

/* A line of 64 KiB holds at most this many cells (one byte and a comma each). */
#define MAX_CELLS (BASE_LINE_MAX / 2 + 1)

typedef enum {
    COL_IGNORED = 0,
    COL_FRAME,
    COL_TIME,
    COL_CONFIDENCE,
    COL_SUCCESS,
    COL_FACE_ID,
    COL_INTENSITY,
    COL_PRESENCE
} column_role;

enum { ROLE_SINGLE_COUNT = COL_FACE_ID + 1 };   /* roles held by one column at most */

typedef struct column {
    column_role role;
    int au_index;           /* COL_INTENSITY: index into series->au[]; COL_PRESENCE: AU number */
} column;

typedef struct reader {
    base_linereader lr;
    const char *label;
    const fface_aucsv_opts *opts;
    fface_au_series *s;
    size_t ncols;
    column *col;
    fface_csvcell *cells;
    long single[ROLE_SINGLE_COUNT];   /* 0-based column of each single role, -1 if absent */
    size_t cap;                        /* frames allocated */
    long kept;                         /* rows kept so far (frame number when there is no column) */
    fface_error *err;
} reader;

const char *fface_aucsv_format_name(fface_aucsv_format format)
{
    static const char *const names[] = {"auto", "openface", "pyfeat", "plain"};
    return (unsigned)format < sizeof names / sizeof names[0] ? names[format] : NULL;
}

int fface_aucsv_format_parse(const char *name, fface_aucsv_format *format)
{
    for (int f = FFACE_AUCSV_AUTO; f <= FFACE_AUCSV_PLAIN; f++)
        if (name && strcmp(name, fface_aucsv_format_name((fface_aucsv_format)f)) == 0) {
            *format = (fface_aucsv_format)f;
            return FFACE_OK;
        }
    return FFACE_ENOTFOUND;
}

void fface_aucsv_opts_default(fface_aucsv_opts *opts)
{
    opts->format = FFACE_AUCSV_AUTO;
    opts->min_confidence = FFACE_AUCSV_MIN_CONFIDENCE;
    opts->fps = 0;
    opts->face_id = 0;
}

void fface_au_series_free(fface_au_series *s)
{
    if (s)
        BASE_FREE(s->frame, s->time, s->status, s->intensity, s);
}

long fface_au_series_column(const fface_au_series *s, int au)
{
    for (size_t j = 0; s && j < s->n_aus; j++)
        if (s->au[j] == au)
            return (long)j;
    return -1;
}

/* ---- header ---- */

/* "AU" + 1 or 2 digits + suffix (exactly): the AU number, or 0 (for AU0 and AU00 too; two digits
 * never exceed FFACE_AU_MAX). */
_Static_assert(FFACE_AU_MAX >= 99, "two-digit AU numbers must all be valid");
static int au_number(const fface_csvcell *c, const char *suffix)
{
    size_t slen = strlen(suffix);
    if (c->len < 3 + slen || c->len > 4 + slen || memcmp(c->text, "AU", 2) != 0 ||
        memcmp(c->text + c->len - slen, suffix, slen) != 0)
        return 0;
    int n = 0;
    for (size_t i = 2; i < c->len - slen; i++) {
        if (!isdigit((unsigned char)c->text[i]))
            return 0;
        n = n * 10 + (c->text[i] - '0');
    }
    return n;
}

static fface_aucsv_format detect_format(const fface_csvcell *cells, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (au_number(&cells[i], "_r"))
            return FFACE_AUCSV_OPENFACE;
    for (size_t i = 0; i < n; i++)
        if (fface_csv_cell_is(&cells[i], "FaceScore") || fface_csv_cell_is(&cells[i], "FaceRectX"))
            return FFACE_AUCSV_PYFEAT;
    return FFACE_AUCSV_PLAIN;
}

/* The single-column role of a header cell in a format (COL_IGNORED if none). */
static column_role named_role(const fface_csvcell *c, fface_aucsv_format f)
{
    static const struct {
        const char *name;
        column_role role;
        unsigned formats;   /* bit per fface_aucsv_format */
    } table[] = {
        {"frame", COL_FRAME, 1u << FFACE_AUCSV_OPENFACE | 1u << FFACE_AUCSV_PYFEAT | 1u << FFACE_AUCSV_PLAIN},
        {"timestamp", COL_TIME, 1u << FFACE_AUCSV_OPENFACE},
        {"approx_time", COL_TIME, 1u << FFACE_AUCSV_PYFEAT},
        {"time", COL_TIME, 1u << FFACE_AUCSV_PLAIN},
        {"confidence", COL_CONFIDENCE, 1u << FFACE_AUCSV_OPENFACE | 1u << FFACE_AUCSV_PLAIN},
        {"FaceScore", COL_CONFIDENCE, 1u << FFACE_AUCSV_PYFEAT},
        {"success", COL_SUCCESS, 1u << FFACE_AUCSV_OPENFACE | 1u << FFACE_AUCSV_PLAIN},
        {"face_id", COL_FACE_ID, 1u << FFACE_AUCSV_OPENFACE},
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if ((table[i].formats >> f & 1u) && fface_csv_cell_is(c, table[i].name))
            return table[i].role;
    return COL_IGNORED;
}

/* The column of cell i of the current row (0 past its end). */
static long cell_column(const reader *r, size_t i)
{
    return i < r->ncols ? (long)r->cells[i].column : 0;
}

/* An error at cell i of the current line (a macro, so the compiler checks the format). */
#define cell_error(r, code, i, ...) \
    fface_error_set((r)->err, (code), (r)->label, (r)->lr.line, cell_column((r), (i)), __VA_ARGS__)

/* The header cell's name, for messages (cut to fit). */
static const char *cell_name(const fface_csvcell *c, char *buf, size_t n)
{
    size_t len = c->len < n - 1 ? c->len : n - 1;
    memcpy(buf, c->text, len);
    buf[len] = '\0';
    return buf;
}

/* Give column i an intensity role for AU au, keeping s->au[] increasing (the columns are remapped
 * once the header is read). */
static int add_intensity(reader *r, size_t i, int au)
{
    fface_au_series *s = r->s;
    char name[64];
    if (fface_au_series_column(s, au) >= 0)
        return cell_error(r, FFACE_EDUP, i, "AU %d is given by two columns (the second: %s)", au,
                          cell_name(&r->cells[i], name, sizeof name));
    s->au[s->n_aus++] = au;
    r->col[i].role = COL_INTENSITY;
    r->col[i].au_index = au;   /* the AU number until remap_intensities */
    return FFACE_OK;
}

static int classify_column(reader *r, size_t i, unsigned char *presence_seen)
{
    const fface_csvcell *c = &r->cells[i];
    fface_aucsv_format f = r->s->format;
    char name[64];
    int au = au_number(c, f == FFACE_AUCSV_OPENFACE ? "_r" : "");
    if (au)
        return add_intensity(r, i, au);
    if (f == FFACE_AUCSV_OPENFACE && (au = au_number(c, "_c")) != 0) {
        if (presence_seen[au])
            return cell_error(r, FFACE_EDUP, i, "column %s is given twice", cell_name(c, name, sizeof name));
        presence_seen[au] = 1;
        r->col[i].role = COL_PRESENCE;
        r->col[i].au_index = au;
        return FFACE_OK;
    }
    column_role role = named_role(c, f);
    if (role == COL_IGNORED)
        return FFACE_OK;
    if (r->single[role] >= 0)
        return cell_error(r, FFACE_EDUP, i, "column %s is given twice", cell_name(c, name, sizeof name));
    r->single[role] = (long)i;
    r->col[i].role = role;
    return FFACE_OK;
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

static void remap_intensities(reader *r)
{
    fface_au_series *s = r->s;
    qsort(s->au, s->n_aus, sizeof s->au[0], cmp_int);
    for (size_t i = 0; i < r->ncols; i++)
        if (r->col[i].role == COL_INTENSITY)
            r->col[i].au_index = (int)fface_au_series_column(s, r->col[i].au_index);
}

/* What the format needs besides AU columns. */
static int check_required(reader *r)
{
    fface_au_series *s = r->s;
    if (s->n_aus == 0)
        return fface_error_set(r->err, FFACE_ENOTFOUND, r->label, r->lr.line, 0,
                               "no action-unit column (%s): not an OpenFace, py-feat or plain AU file",
                               s->format == FFACE_AUCSV_OPENFACE ? "AUnn_r" : "AUnn_r, or AUnn");
    if (r->single[COL_TIME] < 0 && !(r->opts->fps > 0)) {
        if (s->format == FFACE_AUCSV_PLAIN)
            return fface_error_set(r->err, FFACE_ENOTFOUND, r->label, r->lr.line, 0,
                                   "no `time` column (plain AU files need frame,time,AUnn...)");
        return fface_error_set(r->err, FFACE_ENOTFOUND, r->label, r->lr.line, 0,
                               "no time column (%s): give the video's frame rate (fps)",
                               s->format == FFACE_AUCSV_OPENFACE ? "timestamp" : "approx_time");
    }
    if (s->format == FFACE_AUCSV_PLAIN && r->single[COL_FRAME] < 0)
        return fface_error_set(r->err, FFACE_ENOTFOUND, r->label, r->lr.line, 0,
                               "no `frame` column (plain AU files need frame,time,AUnn...)");
    return FFACE_OK;
}

static void strip_bom(base_linereader *lr)
{
    if (lr->len >= 3 && memcmp(lr->buf, "\xEF\xBB\xBF", 3) == 0) {
        memmove(lr->buf, lr->buf + 3, lr->len - 2);
        lr->len -= 3;
    }
}

/* Read lines until one is not blank: 1, 0 at end of file, or an error code. */
static int next_nonblank(reader *r)
{
    int rc;
    while ((rc = base_lr_next(&r->lr, r->err)) == 1) {
        size_t i = 0;
        while (r->lr.buf[i] == ' ' || r->lr.buf[i] == '\t')
            i++;
        if (r->lr.buf[i] != '\0')
            return 1;
    }
    return rc;
}

static int read_header(reader *r)
{
    int rc = next_nonblank(r);
    if (rc != 1)
        return rc ? rc : fface_error_set(r->err, FFACE_EPARSE, r->label, 1, 0, "empty file: expected a header row");
    strip_bom(&r->lr);
    size_t bad = 0;
    size_t n = fface_csv_split(r->lr.buf, r->cells, MAX_CELLS, &bad);
    if (n == (size_t)-1)
        return fface_error_set(r->err, FFACE_EPARSE, r->label, r->lr.line, (long)bad, "malformed quoted header cell");
    r->ncols = n;
    if (!(r->col = calloc(n, sizeof *r->col)))
        return fface_error_set(r->err, FFACE_ENOMEM, r->label, 0, 0, "out of memory");
    fface_au_series *s = r->s;
    s->format = r->opts->format != FFACE_AUCSV_AUTO ? r->opts->format : detect_format(r->cells, n);
    s->scale = s->format == FFACE_AUCSV_OPENFACE ? 5.0 : 1.0;
    unsigned char presence_seen[FFACE_AU_MAX + 1] = {0};
    for (size_t i = 0; i < n; i++)
        if ((rc = classify_column(r, i, presence_seen)) != FFACE_OK)
            return rc;
    remap_intensities(r);
    return check_required(r);
}

/* ---- rows ---- */

static int grow(reader *r)
{
    fface_au_series *s = r->s;
    if (s->n_frames < r->cap)
        return FFACE_OK;
    size_t cap = r->cap ? r->cap * 2 : 256;
    long *frame = realloc(s->frame, cap * sizeof *frame);
    if (frame)
        s->frame = frame;
    double *time = realloc(s->time, cap * sizeof *time);
    if (time)
        s->time = time;
    unsigned char *status = realloc(s->status, cap);
    if (status)
        s->status = status;
    double *in = s->n_aus ? realloc(s->intensity, cap * s->n_aus * sizeof *in) : NULL;
    if (in)
        s->intensity = in;
    if (!frame || !time || !status || !in)
        return fface_error_set(r->err, FFACE_ENOMEM, r->label, r->lr.line, 0, "out of memory");
    r->cap = cap;
    return FFACE_OK;
}

static int is_nan_text(const fface_csvcell *c)
{
    return c->len == 3 && tolower((unsigned char)c->text[0]) == 'n' && tolower((unsigned char)c->text[1]) == 'a' &&
           tolower((unsigned char)c->text[2]) == 'n';
}

/* A finite number in [lo, hi] from cell i; `what` names it in errors. */
static int cell_number(const reader *r, size_t i, const char *what, double lo, double hi, double *out)
{
    const fface_csvcell *c = &r->cells[i];
    char text[48];
    if (c->len == 0)
        return cell_error(r, FFACE_EPARSE, i, "%s: empty cell", what);
    if (is_nan_text(c))
        return cell_error(r, FFACE_EPARSE, i, "%s: NaN in a frame that is not missing", what);
    if (!base_parse_number(c->text, c->len, out))
        return cell_error(r, FFACE_EPARSE, i, "%s: not a number: \"%s\"", what, cell_name(c, text, sizeof text));
    if (*out < lo || *out > hi)
        return cell_error(r, FFACE_ERANGE, i, "%s: %s is outside %g..%g", what, cell_name(c, text, sizeof text),
                          lo, hi);
    return FFACE_OK;
}

/* An integer-valued number from cell i. */
static int cell_integer(const reader *r, size_t i, const char *what, long *out)
{
    double v;
    int rc = cell_number(r, i, what, -1e15, 1e15, &v);
    if (rc != FFACE_OK)
        return rc;
    if (v != floor(v))
        return cell_error(r, FFACE_EPARSE, i, "%s: not a whole number", what);
    *out = (long)v;
    return FFACE_OK;
}

/* Cells of a missing frame carry nothing: empty, NaN or a number within range are all accepted. */
static int missing_cell(const reader *r, size_t i, const char *what, double hi)
{
    const fface_csvcell *c = &r->cells[i];
    double v;
    if (c->len == 0 || is_nan_text(c))
        return FFACE_OK;
    return cell_number(r, i, what, 0, hi, &v);
}

static int au_cell(reader *r, size_t i, int missing, double *row)
{
    const column *col = &r->col[i];
    fface_au_series *s = r->s;
    char what[48];
    if (col->role == COL_INTENSITY) {
        snprintf(what, sizeof what, "AU%02d intensity", s->au[col->au_index]);
        if (missing)
            return missing_cell(r, i, what, s->scale);
        double v;
        int rc = cell_number(r, i, what, 0, s->scale, &v);
        row[col->au_index] = v / s->scale;
        return rc;
    }
    snprintf(what, sizeof what, "AU%02d presence", col->au_index);
    if (missing)
        return missing_cell(r, i, what, 1);
    double v;
    int rc = cell_number(r, i, what, 0, 1, &v);
    if (rc == FFACE_OK && v != 0 && v != 1)
        return cell_error(r, FFACE_ERANGE, i, "%s: must be 0 or 1", what);
    return rc;
}

/* The status of the row from its success and confidence cells. */
static int row_status(reader *r, unsigned char *status)
{
    *status = FFACE_AU_FRAME_OK;
    long is = r->single[COL_SUCCESS], ic = r->single[COL_CONFIDENCE];
    double v;
    int rc;
    if (is >= 0) {
        if ((rc = cell_number(r, (size_t)is, "success", 0, 1, &v)) != FFACE_OK)
            return rc;
        if (v != 0 && v != 1)
            return cell_error(r, FFACE_ERANGE, (size_t)is, "success: must be 0 or 1");
        if (v == 0)
            *status = FFACE_AU_FRAME_FAILED;
    }
    if (ic >= 0) {
        const fface_csvcell *c = &r->cells[ic];
        if (r->s->format == FFACE_AUCSV_PYFEAT && (c->len == 0 || is_nan_text(c))) {
            *status = FFACE_AU_FRAME_NO_FACE;
            return FFACE_OK;
        }
        if ((rc = cell_number(r, (size_t)ic, r->s->format == FFACE_AUCSV_PYFEAT ? "FaceScore" : "confidence", 0,
                              1, &v)) != FFACE_OK)
            return rc;
        if (*status == FFACE_AU_FRAME_OK && v < r->opts->min_confidence)
            *status = FFACE_AU_FRAME_LOW_CONFIDENCE;
    }
    return FFACE_OK;
}

/* Frame number and time, checked to increase. */
static int row_clock(reader *r, long *frame, double *time)
{
    fface_au_series *s = r->s;
    long iframe = r->single[COL_FRAME], itime = r->single[COL_TIME];
    int rc;
    *frame = r->kept;
    if (iframe >= 0 && (rc = cell_integer(r, (size_t)iframe, "frame", frame)) != FFACE_OK)
        return rc;
    if (itime >= 0) {
        if ((rc = cell_number(r, (size_t)itime, "time", -1e9, 1e9, time)) != FFACE_OK)
            return rc;
    } else {
        *time = (double)*frame / r->opts->fps;
        if (!(fabs(*time) <= 1e9))
            return cell_error(r, FFACE_ERANGE, iframe >= 0 ? (size_t)iframe : 0,
                              "frame %ld at %g fps is beyond 1e9 s", *frame, r->opts->fps);
    }
    size_t n = s->n_frames;
    if (n > 0 && *frame <= s->frame[n - 1])
        return cell_error(r, FFACE_ERANGE, iframe >= 0 ? (size_t)iframe : 0,
                          "frame %ld does not follow frame %ld", *frame, s->frame[n - 1]);
    if (n > 0 && !(*time > s->time[n - 1]))
        return cell_error(r, FFACE_ERANGE, itime >= 0 ? (size_t)itime : 0,
                          "time %.17g s does not follow %.17g s", *time, s->time[n - 1]);
    return FFACE_OK;
}

/* 1 when the row belongs to another face (skipped), 0 when it is ours, or an error code (< 0 never:
 * errors are the positive status codes, returned through *rc). */
static int other_face(reader *r, int *rc)
{
    long iface = r->single[COL_FACE_ID], id = 0;
    *rc = FFACE_OK;
    if (iface < 0)
        return 0;
    if ((*rc = cell_integer(r, (size_t)iface, "face_id", &id)) != FFACE_OK)
        return 0;
    return id != r->opts->face_id;
}

static int read_row(reader *r)
{
    fface_au_series *s = r->s;
    size_t bad = 0;
    size_t n = fface_csv_split(r->lr.buf, r->cells, r->ncols, &bad);
    if (n == (size_t)-1)
        return fface_error_set(r->err, FFACE_EPARSE, r->label, r->lr.line, (long)bad, "malformed quoted cell");
    if (n != r->ncols)
        return fface_error_set(r->err, FFACE_EPARSE, r->label, r->lr.line, 0,
                               "%zu cells where the header has %zu%s", n, r->ncols,
                               n < r->ncols ? " (truncated row?)" : "");
    int rc;
    if (other_face(r, &rc) || rc != FFACE_OK)
        return rc;
    if ((rc = grow(r)) != FFACE_OK)
        return rc;
    size_t t = s->n_frames;
    unsigned char status;
    if ((rc = row_status(r, &status)) != FFACE_OK || (rc = row_clock(r, &s->frame[t], &s->time[t])) != FFACE_OK)
        return rc;
    double *row = s->intensity + t * s->n_aus;
    for (size_t i = 0; i < r->ncols; i++)
        if ((r->col[i].role == COL_INTENSITY || r->col[i].role == COL_PRESENCE) &&
            (rc = au_cell(r, i, status != FFACE_AU_FRAME_OK, row)) != FFACE_OK)
            return rc;
    if (status != FFACE_AU_FRAME_OK) {
        for (size_t j = 0; j < s->n_aus; j++)
            row[j] = NAN;
        s->n_missing++;
    }
    s->status[t] = status;
    s->n_frames++;
    r->kept++;
    return FFACE_OK;
}

/* Frames per second the times show: frames advanced over time elapsed, first to last frame (frame
 * numbers count skipped frames; OpenFace rounds its timestamps to 1 ms, which a per-step estimate
 * would turn into a bias: 0.067 s steps read as 14.93 fps for a 15 fps video). */
static void measure_fps(reader *r)
{
    fface_au_series *s = r->s;
    size_t n = s->n_frames;
    if (r->opts->fps > 0)
        s->fps = r->opts->fps;
    else
        s->fps = n < 2 ? 0 : (double)(s->frame[n - 1] - s->frame[0]) / (s->time[n - 1] - s->time[0]);
}

static int read_all(reader *r)
{
    int rc = read_header(r);
    if (rc != FFACE_OK)
        return rc;
    while ((rc = next_nonblank(r)) == 1)
        if ((rc = read_row(r)) != FFACE_OK)
            return rc;
    if (rc == 0)
        measure_fps(r);
    return rc;
}

int fface_aucsv_read(FILE *fp, const char *label, const fface_aucsv_opts *opts, fface_au_series **out,
                     fface_error *err)
{
    fface_error_clear(err);
    if (out)
        *out = NULL;
    label = label ? label : "<stream>";
    if (!fp || !opts || !out || !(opts->min_confidence >= 0 && opts->min_confidence <= 1) ||
        !(opts->fps >= 0 && opts->fps <= 1e6) || (unsigned)opts->format > FFACE_AUCSV_PLAIN)
        return fface_error_set(err, FFACE_EINVAL, label, 0, 0,
                               "invalid arguments (confidence threshold in 0..1, fps >= 0)");
    reader r = {.label = label, .opts = opts, .err = err};
    for (int k = 0; k < ROLE_SINGLE_COUNT; k++)
        r.single[k] = -1;
    base_lr_init(&r.lr, fp, label);
    r.s = calloc(1, sizeof *r.s);
    r.cells = malloc(MAX_CELLS * sizeof *r.cells);
    int rc = r.s && r.cells ? read_all(&r) : fface_error_set(err, FFACE_ENOMEM, label, 0, 0, "out of memory");
    base_lr_free(&r.lr);
    BASE_FREE(r.cells, r.col);
    return BASE_HAND_OVER(rc, out, r.s, fface_au_series_free);
}

int fface_aucsv_load(const char *path, const fface_aucsv_opts *opts, fface_au_series **out, fface_error *err)
{
    if (out)
        *out = NULL;
    FILE *fp = path ? fopen(path, "rb") : NULL;
    if (!fp)
        return fface_error_set(err, FFACE_EIO, path, 0, 0, "cannot open the file");
    int rc = fface_aucsv_read(fp, path, opts, out, err);
    fclose(fp);
    return rc;
}

/* ---- writing the plain format ---- */

int fface_au_series_write_plain(const fface_au_series *s, FILE *fp, fface_error *err)
{
    if (!s || !fp)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "invalid arguments");
    fputs("frame,time,success", fp);
    for (size_t j = 0; j < s->n_aus; j++)
        fprintf(fp, ",AU%02d", s->au[j]);
    fputc('\n', fp);
    char num[40];
    for (size_t t = 0; t < s->n_frames; t++) {
        fface_number_format(s->time[t], 0, num, sizeof num);
        int ok = s->status[t] == FFACE_AU_FRAME_OK;
        fprintf(fp, "%ld,%s,%d", s->frame[t], num, ok);
        for (size_t j = 0; j < s->n_aus; j++) {
            fputc(',', fp);
            if (ok) {
                fface_number_format(s->intensity[t * s->n_aus + j], 0, num, sizeof num);
                fputs(num, fp);
            }
        }
        fputc('\n', fp);
    }
    if (ferror(fp) || fflush(fp) != 0)
        return fface_error_set(err, FFACE_EIO, NULL, 0, 0, "write error");
    return FFACE_OK;
}
