/* Streaming reader and writer of .fap text files (MPEG-4 FAP animation, version 2.1).
 *
 * Layout: a header `2.1 NAME FPS NFRAMES`, then per frame a mask line of 68 (standard, Xface) or
 * 69 (Greta 2.0) flags, and a values line: the frame number, then the values of the set flags in
 * FAP order (FAP 1 takes 4 integer tokens, FAP 2 takes 6, every other FAP one number; Greta's 69th
 * flag is a slot past FAP 68 whose value is read and dropped). Blank lines and lines starting with
 * `#` are skipped. Every error names file:line (and the column of a bad token).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/fap.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/text.h"
#include "base/base.h"
#include "fuzzyface/number.h"

#define NTOKENS_MAX 160  /* more than any valid line holds (1 + 4 + 6 + 66 + 1); the count goes on */
#define NVISEME 4
#define NEXPRESSION 6

struct fface_fap_reader {
    FILE *fp;
    int own_fp;
    char *label;
    base_linereader lr;
    fface_fap_header header;
    long header_line;
    long frames_read;
    long last_number;
    int failed;              /* a sticky error: every later call returns it */
    fface_error saved;
};

/* Record an error in the reader (so it stays failed) and in err. */
static int fail(fface_fap_reader *r, fface_error *err, int code, long line, long column,
                const char *msg)
{
    fface_error_set(&r->saved, code, r->label, line, column, "%s", msg);
    r->failed = 1;
    if (err)
        *err = r->saved;
    return code;
}

/* Propagate an error the line reader put in r->saved. */
static int fail_saved(fface_fap_reader *r, fface_error *err, int code)
{
    r->failed = 1;
    if (err)
        *err = r->saved;
    return code;
}

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/* Next line that is neither blank nor a `#` comment: 1, 0 at end of file, or an error code. */
static int next_significant(fface_fap_reader *r, fface_error *err)
{
    for (;;) {
        int rc = base_lr_next(&r->lr, &r->saved);
        if (rc != 1)
            return rc == 0 ? 0 : fail_saved(r, err, rc);
        const char *s = r->lr.buf;
        /* The same separators as base_tokenize: a significant line has at least one token. */
        while (is_space(*s))
            s++;
        if (*s != '\0' && *s != '#')
            return 1;
    }
}

/* ---- header ---- */

/* The last token that ends at or before offset end of s (len 0 when there is none after from). */
static base_token token_before(const char *s, size_t from, size_t end)
{
    while (end > from && is_space(s[end - 1]))
        end--;
    size_t at = end;
    while (at > from && !is_space(s[at - 1]))
        at--;
    return (base_token){at, end - at};
}

/* Store NAME, the text between the version and FPS with its inner spacing kept (a path). */
static int set_name(fface_fap_reader *r, const char *s, size_t from, size_t to, fface_error *err)
{
    while (from < to && is_space(s[from]))
        from++;
    while (to > from && is_space(s[to - 1]))
        to--;
    r->header.name = malloc(to - from + 1);
    if (!r->header.name)
        return fail(r, err, FFACE_ENOMEM, r->lr.line, 0, "out of memory");
    memcpy(r->header.name, s + from, to - from);
    r->header.name[to - from] = '\0';
    return FFACE_OK;
}

/* `2.1 NAME FPS NFRAMES`: FPS and NFRAMES are found from the end, since NAME may hold spaces. */
static int parse_header(fface_fap_reader *r, fface_error *err)
{
    int rc = next_significant(r, err);
    if (rc == 0)
        return fail(r, err, FFACE_EPARSE, r->lr.line + 1, 0,
                    "empty file: no `2.1 NAME FPS NFRAMES` header");
    if (rc != 1)
        return rc;
    const char *s = r->lr.buf;
    long line = r->lr.line;
    base_token version;
    base_tokenize(s, &version, 1);
    if (version.len != 3 || strncmp(s + version.at, "2.1", 3) != 0)
        return fail(r, err, FFACE_EPARSE, line, (long)version.at + 1,
                    "not a .fap file: the header must be `2.1 NAME FPS NFRAMES`");
    size_t after = version.at + version.len;
    base_token count = token_before(s, after, r->lr.len);
    base_token fps = token_before(s, after, count.at);
    if (count.len == 0 || fps.len == 0)
        return fail(r, err, FFACE_EPARSE, line, 0,
                    "header must be `2.1 NAME FPS NFRAMES` (FPS or NFRAMES missing)");
    double v;
    if (!base_parse_number(s + fps.at, fps.len, &v) || !fface_fap_fps_valid(v))
        return fail(r, err, FFACE_EPARSE, line, (long)fps.at + 1,
                    "frame rate (FPS, next to last header field) must be a number in [0.001, 1000]");
    long nf;
    if (!base_parse_integer(s + count.at, count.len, &nf) || nf < 0)
        return fail(r, err, FFACE_EPARSE, line, (long)count.at + 1,
                    "frame count (NFRAMES, last header field) must be an integer >= 0");
    if ((rc = set_name(r, s, after, fps.at, err)) != FFACE_OK)
        return rc;
    r->header.fps = v;
    r->header.nframes = nf;
    r->header_line = line;
    return FFACE_OK;
}

int fface_fap_reader_open_stream(FILE *fp, const char *name, fface_fap_reader **out,
                                 fface_error *err)
{
    *out = NULL;
    fface_fap_reader *r = calloc(1, sizeof *r);
    if (r)
        r->label = base_strdup(name ? name : "<stream>");
    if (!r || !r->label) {
        free(r);
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    }
    r->fp = fp;
    r->last_number = -1;
    base_lr_init(&r->lr, fp, r->label);
    int rc = parse_header(r, err);
    return BASE_HAND_OVER(rc, out, r, fface_fap_reader_close);
}

int fface_fap_reader_open(const char *path, fface_fap_reader **out, fface_error *err)
{
    *out = NULL;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return fface_error_set(err, FFACE_EIO, path, 0, 0, "cannot open: %s", strerror(errno));
    int rc = fface_fap_reader_open_stream(fp, path, out, err);
    if (rc != FFACE_OK) {
        fclose(fp);
        return rc;
    }
    (*out)->own_fp = 1;
    return FFACE_OK;
}

const fface_fap_header *fface_fap_reader_header(const fface_fap_reader *reader)
{
    return &reader->header;
}

long fface_fap_reader_line(const fface_fap_reader *reader)
{
    return reader->lr.line;
}

void fface_fap_reader_close(fface_fap_reader *reader)
{
    if (!reader)
        return;
    if (reader->own_fp)
        fclose(reader->fp);
    base_lr_free(&reader->lr);
    BASE_FREE(reader->header.name, reader->label, reader);
}

/* ---- frames ---- */

/* Parse a mask line into frame->active; returns the number of value tokens it calls for. */
static int parse_mask(fface_fap_reader *r, fface_fap_frame *frame, int *nvalues, int *extra,
                      fface_error *err)
{
    const char *s = r->lr.buf;
    base_token tok[NTOKENS_MAX];
    size_t n = base_tokenize(s, tok, NTOKENS_MAX);
    char msg[160];
    if (n != FFACE_NFAPS && n != FFACE_NFAPS + 1) {
        snprintf(msg, sizeof msg, "mask line has %zu flags, expected 68 (or 69 as Greta writes)", n);
        return fail(r, err, FFACE_EPARSE, r->lr.line, 0, msg);
    }
    if (r->header.nflags != 0 && (int)n != r->header.nflags) {
        snprintf(msg, sizeof msg, "mask line has %zu flags, the earlier masks have %d", n,
                 r->header.nflags);
        return fail(r, err, FFACE_EPARSE, r->lr.line, 0, msg);
    }
    int need = 1; /* the frame number */
    for (size_t k = 0; k < n; k++) {
        const char *t = s + tok[k].at;
        if (tok[k].len != 1 || (t[0] != '0' && t[0] != '1')) {
            snprintf(msg, sizeof msg, "mask flag %zu is '%.*s', expected 0 or 1", k + 1,
                     (int)(tok[k].len > 20 ? 20 : tok[k].len), t);
            return fail(r, err, FFACE_EPARSE, r->lr.line, (long)tok[k].at + 1, msg);
        }
        int set = t[0] == '1';
        int fap = (int)k + 1;
        if (fap <= FFACE_NFAPS)
            frame->active[fap] = (unsigned char)set;
        else
            *extra = set;
        if (set)
            need += fap == FFACE_FAP_VISEME ? NVISEME : fap == FFACE_FAP_EXPRESSION ? NEXPRESSION : 1;
    }
    r->header.nflags = (int)n;
    *nvalues = need;
    return FFACE_OK;
}

static int bad_token(fface_fap_reader *r, fface_error *err, const base_token *t, const char *what)
{
    char msg[200];
    const char *s = r->lr.buf + t->at;
    snprintf(msg, sizeof msg, "%s, found '%.*s'", what, (int)(t->len > 24 ? 24 : t->len), s);
    return fail(r, err, FFACE_EPARSE, r->lr.line, (long)t->at + 1, msg);
}

/* Read n integer tokens into out (the viseme and expression groups). */
static int parse_ints(fface_fap_reader *r, const base_token *tok, int n, int *out,
                      const char *what, fface_error *err)
{
    for (int i = 0; i < n; i++) {
        long v;
        if (!base_parse_integer(r->lr.buf + tok[i].at, tok[i].len, &v) || v < -2147483647L ||
            v > 2147483647L)
            return bad_token(r, err, &tok[i], what);
        out[i] = (int)v;
    }
    return FFACE_OK;
}

static int parse_frame_number(fface_fap_reader *r, const base_token *t, fface_fap_frame *frame,
                              fface_error *err)
{
    long number;
    if (!base_parse_integer(r->lr.buf + t->at, t->len, &number) || number < 0)
        return bad_token(r, err, t, "the values line must start with the frame number (an integer >= 0)");
    if (number <= r->last_number) {
        char msg[160];
        snprintf(msg, sizeof msg, "frame number %ld does not follow frame %ld (numbers must increase)",
                 number, r->last_number);
        return fail(r, err, FFACE_EPARSE, r->lr.line, (long)t->at + 1, msg);
    }
    frame->number = number;
    return FFACE_OK;
}

static int parse_values(fface_fap_reader *r, fface_fap_frame *frame, int nvalues, int extra,
                        fface_error *err)
{
    base_token tok[NTOKENS_MAX];
    size_t n = base_tokenize(r->lr.buf, tok, NTOKENS_MAX);
    if (n != (size_t)nvalues) {
        char msg[240];
        snprintf(msg, sizeof msg, "too %s values: the mask calls for %d after the frame number, "
                 "the line has %zu%s", n < (size_t)nvalues ? "few" : "many", nvalues - 1, n - 1,
                 !r->lr.newline && n < (size_t)nvalues ? " (truncated file?)" : "");
        return fail(r, err, FFACE_EPARSE, r->lr.line, 0, msg);
    }
    int rc = parse_frame_number(r, &tok[0], frame, err);
    size_t i = 1;
    for (int fap = 1; rc == FFACE_OK && fap <= FFACE_NFAPS; fap++) {
        if (!frame->active[fap])
            continue;
        if (fap == FFACE_FAP_VISEME) {
            rc = parse_ints(r, &tok[i], NVISEME, &frame->viseme.select1,
                            "viseme (FAP 1) tokens must be integers", err);
            i += NVISEME;
        } else if (fap == FFACE_FAP_EXPRESSION) {
            rc = parse_ints(r, &tok[i], NEXPRESSION, &frame->expression.select1,
                            "expression (FAP 2) tokens must be integers", err);
            i += NEXPRESSION;
        } else if (!base_parse_number(r->lr.buf + tok[i].at, tok[i].len, &frame->value[fap])) {
            char what[80];
            snprintf(what, sizeof what, "value of FAP %d must be a finite number", fap);
            rc = bad_token(r, err, &tok[i], what);
        } else {
            i++;
        }
    }
    double ignored;
    if (rc == FFACE_OK && extra && !base_parse_number(r->lr.buf + tok[i].at, tok[i].len, &ignored))
        rc = bad_token(r, err, &tok[i], "value of the 69th mask slot must be a finite number");
    return rc;
}

/* The viseme and expression fields are laid out as consecutive ints, read through their first
 * member; check the assumption at compile time. */
_Static_assert(sizeof(fface_fap_viseme) == NVISEME * sizeof(int), "viseme layout");
_Static_assert(sizeof(fface_fap_expression) == NEXPRESSION * sizeof(int), "expression layout");

static int at_end(fface_fap_reader *r, int *got, fface_error *err)
{
    if (r->frames_read != r->header.nframes) {
        char msg[200];
        snprintf(msg, sizeof msg, "the header announces %ld frames, the file has %ld%s",
                 r->header.nframes, r->frames_read,
                 r->frames_read < r->header.nframes ? " (truncated file?)" : "");
        return fail(r, err, FFACE_EPARSE, r->header_line, 0, msg);
    }
    *got = 0;
    return FFACE_OK;
}

int fface_fap_reader_next(fface_fap_reader *reader, fface_fap_frame *frame, int *got,
                          fface_error *err)
{
    fface_fap_reader *r = reader;
    *got = 0;
    if (r->failed) {
        if (err)
            *err = r->saved;
        return r->saved.code;
    }
    int rc = next_significant(r, err);
    if (rc == 0)
        return at_end(r, got, err);
    if (rc != 1)
        return rc;
    if (r->frames_read == r->header.nframes) {
        char msg[120];
        snprintf(msg, sizeof msg, "more frames than the %ld the header announces", r->header.nframes);
        return fail(r, err, FFACE_EPARSE, r->lr.line, 0, msg);
    }
    fface_fap_frame_clear(frame);
    int nvalues = 0, extra = 0;
    if ((rc = parse_mask(r, frame, &nvalues, &extra, err)) != FFACE_OK)
        return rc;
    long mask_line = r->lr.line;
    rc = next_significant(r, err);
    if (rc == 0)
        return fail(r, err, FFACE_EPARSE, mask_line, 0,
                    "end of file after a mask line: its values line is missing (truncated file?)");
    if (rc != 1)
        return rc;
    if ((rc = parse_values(r, frame, nvalues, extra, err)) != FFACE_OK)
        return rc;
    r->last_number = frame->number;
    r->frames_read++;
    *got = 1;
    return FFACE_OK;
}

/* ---- writer ---- */

struct fface_fap_writer {
    FILE *fp;
    long announced, written;
    long last_number;
    int failed;
};

static int write_failed(fface_fap_writer *w, fface_error *err)
{
    w->failed = 1;
    return fface_error_set(err, FFACE_EIO, NULL, 0, 0, "cannot write the .fap stream");
}

int fface_fap_writer_open(FILE *fp, const char *name, double fps, long nframes,
                          fface_fap_writer **out, fface_error *err)
{
    *out = NULL;
    if (!name)
        name = "";
    if (!fp || !fface_fap_fps_valid(fps) || nframes < 0)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "a .fap stream needs fps in [0.001, 1000] and a frame count >= 0");
    if (strpbrk(name, "\r\n"))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "a .fap name cannot hold a line break");
    fface_fap_writer *w = calloc(1, sizeof *w);
    if (!w)
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    w->fp = fp;
    w->announced = nframes;
    w->last_number = -1;
    char rate[40];
    fface_number_format(fps, 0, rate, sizeof rate);
    /* An empty name gives `2.1 FPS NFRAMES`, which the reader takes back as an empty name. */
    if (fprintf(fp, "2.1 %s%s%s %ld\n", name, *name ? " " : "", rate, nframes) < 0) {
        free(w);
        return fface_error_set(err, FFACE_EIO, NULL, 0, 0, "cannot write the .fap header");
    }
    *out = w;
    return FFACE_OK;
}

/* Check every value of an active FAP rounds to an int before anything of the frame is written. */
static int check_frame(const fface_fap_writer *w, const fface_fap_frame *f, fface_error *err)
{
    if (w->written >= w->announced)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "more frames than the %ld announced in the header", w->announced);
    if (f->number < 0 || f->number <= w->last_number)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "frame number %ld must be >= 0 and above the previous one (%ld)",
                               f->number, w->last_number);
    for (int k = FFACE_FAP_EXPRESSION + 1; k <= FFACE_NFAPS; k++)
        if (f->active[k] && !(fabs(f->value[k]) < 2147483647.0))
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                                   "frame %ld: FAP %d value %g is not finite or not an int",
                                   f->number, k, f->value[k]);
    return FFACE_OK;
}

static int write_ints(FILE *fp, const int *v, int n)
{
    for (int i = 0; i < n; i++)
        if (fprintf(fp, " %d", v[i]) < 0)
            return -1;
    return 0;
}

int fface_fap_writer_frame(fface_fap_writer *writer, const fface_fap_frame *frame,
                           fface_error *err)
{
    fface_fap_writer *w = writer;
    int rc = check_frame(w, frame, err);
    if (rc != FFACE_OK)
        return rc;
    int bad = 0;
    for (int k = 1; k <= FFACE_NFAPS; k++)
        bad |= fputs(k == 1 ? (frame->active[k] ? "1" : "0") : (frame->active[k] ? " 1" : " 0"), w->fp) < 0;
    bad |= fprintf(w->fp, "\n%ld", frame->number) < 0;
    for (int k = 1; k <= FFACE_NFAPS && !bad; k++) {
        if (!frame->active[k])
            continue;
        if (k == FFACE_FAP_VISEME)
            bad |= write_ints(w->fp, &frame->viseme.select1, NVISEME);
        else if (k == FFACE_FAP_EXPRESSION)
            bad |= write_ints(w->fp, &frame->expression.select1, NEXPRESSION);
        else
            bad |= fprintf(w->fp, " %ld", lround(frame->value[k])) < 0;
    }
    bad |= fputc('\n', w->fp) == EOF;
    if (bad)
        return write_failed(w, err);
    w->last_number = frame->number;
    w->written++;
    return FFACE_OK;
}

int fface_fap_writer_close(fface_fap_writer *writer, fface_error *err)
{
    if (!writer)
        return FFACE_OK;
    int rc = FFACE_OK;
    if (fflush(writer->fp) != 0 || ferror(writer->fp) || writer->failed)
        rc = fface_error_set(err, FFACE_EIO, NULL, 0, 0, "cannot write the .fap stream");
    else if (writer->written != writer->announced)
        rc = fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                             "the header announces %ld frames but %ld were written",
                             writer->announced, writer->written);
    free(writer);
    return rc;
}
