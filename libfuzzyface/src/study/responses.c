/* Responses of a perception study read back: the CSV files jsPsych writes (RFC 4180: every field
 * quoted, quotes doubled, line breaks inside quoted fields, CRLF), checked against the study they
 * claim to come from; tallies over participants and the confidence intervals of the results.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/study.h"
#include "base/xml.h"
#include "base/base.h"

#include <errno.h>
#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_FIELDS 256
#define MAX_FIELD 65536     /* a jsPsych field holds a trial's HTML: large, but bounded */
#define MAX_FILE (64L << 20)

/* ---- CSV records ---- */

typedef struct csv {
    const char *p, *end;
    long line;              /* of the next character */
    char *buf;              /* the fields of the current record, NUL-separated */
    size_t cap;
    size_t nf;
    size_t off[MAX_FIELDS];
    const char *name;
    fface_error *err;
} csv;

/* Append ch to the record buffer at *len. */
static int push_char(csv *c, size_t *len, char ch)
{
    if (*len + 1 >= c->cap) {
        size_t cap = c->cap ? 2 * c->cap : 1024;
        char *grown = realloc(c->buf, cap);
        if (!grown)
            return fface_error_set(c->err, FFACE_ENOMEM, c->name, c->line, 0, "out of memory");
        c->buf = grown;
        c->cap = cap;
    }
    c->buf[(*len)++] = ch;
    return FFACE_OK;
}

/* Read one record; 1 when one was read, 0 at the end, < 0 (minus an FFACE code) on error.
 * *line is the line the record starts on. */
static int csv_next(csv *c, long *line)
{
    while (c->p < c->end && (*c->p == '\r' || *c->p == '\n')) {   /* blank lines between records */
        if (*c->p == '\n')
            c->line++;
        c->p++;
    }
    if (c->p >= c->end)
        return 0;
    *line = c->line;
    size_t len = 0, start = 0;
    c->nf = 0;
    int rc = FFACE_OK;
    for (;;) {
        if (c->nf == MAX_FIELDS)
            return -fface_error_set(c->err, FFACE_EPARSE, c->name, *line, 0, "more than %d fields", MAX_FIELDS);
        c->off[c->nf++] = start = len;
        if (c->p < c->end && *c->p == '"') {
            c->p++;
            for (;;) {
                if (c->p >= c->end)
                    return -fface_error_set(c->err, FFACE_EPARSE, c->name, *line, 0, "a quoted field is not closed");
                if (*c->p == '"' && c->p + 1 < c->end && c->p[1] == '"')
                    c->p++;
                else if (*c->p == '"')
                    break;
                if (*c->p == '\n')
                    c->line++;
                if ((rc = push_char(c, &len, *c->p++)))
                    return -rc;
            }
            c->p++;
            if (c->p < c->end && *c->p != ',' && *c->p != '\r' && *c->p != '\n')
                return -fface_error_set(c->err, FFACE_EPARSE, c->name, c->line, 0, "text after a closing quote");
        } else {
            while (c->p < c->end && *c->p != ',' && *c->p != '\r' && *c->p != '\n') {
                if (*c->p == '"')
                    return -fface_error_set(c->err, FFACE_EPARSE, c->name, c->line, 0, "a quote inside an unquoted field");
                if ((rc = push_char(c, &len, *c->p++)))
                    return -rc;
            }
        }
        if (len - start > MAX_FIELD)
            return -fface_error_set(c->err, FFACE_EPARSE, c->name, *line, 0, "a field longer than %d bytes", MAX_FIELD);
        if ((rc = push_char(c, &len, '\0')))
            return -rc;
        if (c->p < c->end && *c->p == ',') {
            c->p++;
            continue;
        }
        break;
    }
    if (c->p < c->end && *c->p == '\r')
        c->p++;
    if (c->p < c->end && *c->p == '\n') {
        c->p++;
        c->line++;
    }
    return 1;
}

static const char *field(const csv *c, long col)
{
    return col >= 0 && (size_t)col < c->nf ? c->buf + c->off[col] : "";
}

/* ---- a participant's file ---- */

enum { COL_STUDY, COL_PARTICIPANT, COL_ORDER, COL_TRIAL, COL_ANSWER, COL_CONFIDENCE, COL_RT, NCOLS };
static const char *const col_names[NCOLS] = {"ff_study", "ff_participant", "ff_order", "ff_trial",
                                             "ff_answer", "ff_confidence", "rt"};

void fface_study_responses_free(fface_study_responses *r)
{
    if (r)
        BASE_FREE(r->path, r->answers, r);
}

static int find_columns(csv *c, long col[NCOLS], long line)
{
    for (int k = 0; k < NCOLS; k++) {
        col[k] = -1;
        for (size_t i = 0; i < c->nf; i++)
            if (strcmp(field(c, (long)i), col_names[k]) == 0)
                col[k] = (long)i;
        if (col[k] < 0 && k < COL_CONFIDENCE)
            return fface_error_set(c->err, FFACE_EPARSE, c->name, line, 0,
                                   "no column '%s': not the data of a fuzzyface study", col_names[k]);
    }
    return FFACE_OK;
}

static double number_or_nan(const char *s)
{
    double v;
    return *s && !base_xml_number(s, &v) ? v : NAN;
}

typedef struct reading {
    const fface_study *study;
    fface_study_responses *r;
    csv *c;
    long col[NCOLS];
    size_t seen;            /* trials read */
} reading;

/* The first trial row fixes the participant and the order. */
static int first_row(reading *g, long line)
{
    csv *c = g->c;
    const char *participant = field(c, g->col[COL_PARTICIPANT]), *order = field(c, g->col[COL_ORDER]);
    char *end;
    errno = 0;
    unsigned long k = strtoul(order, &end, 10);
    if (!*order || *end || errno || k >= g->study->n_orders)
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0, "order '%s' is not one of the study's 0..%zu", order,
                               g->study->n_orders - 1);
    if (strlen(participant) >= FFACE_STUDY_NAME_MAX || !*participant)
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0, "participant id empty or too long");
    g->r->order = k;
    snprintf(g->r->participant, sizeof g->r->participant, "%s", participant);
    return FFACE_OK;
}

/* The trial shown in position i of the participant's sequence. */
static size_t expected_trial(const reading *g, size_t i)
{
    const fface_study *s = g->study;
    return i < s->n_practice ? i : s->orders[g->r->order * fface_study_main_trials(s) + (i - s->n_practice)];
}

static int trial_row(reading *g, long line)
{
    csv *c = g->c;
    const fface_study *s = g->study;
    const char *fp = field(c, g->col[COL_STUDY]), *trial = field(c, g->col[COL_TRIAL]);
    if (strcmp(fp, s->fingerprint) != 0)
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0,
                               "a response of another study (ff_study '%.20s', study '%s' is %s)", fp, s->name, s->fingerprint);
    int rc = g->seen == 0 ? first_row(g, line) : FFACE_OK;
    if (rc)
        return rc;
    if (strcmp(field(c, g->col[COL_PARTICIPANT]), g->r->participant) != 0)
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0, "participant '%.40s' in a file of participant '%s'",
                               field(c, g->col[COL_PARTICIPANT]), g->r->participant);
    char order[32];
    snprintf(order, sizeof order, "%zu", g->r->order);
    if (strcmp(field(c, g->col[COL_ORDER]), order) != 0)
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0, "order '%.20s' in a file of order %zu",
                               field(c, g->col[COL_ORDER]), g->r->order);
    if (g->seen == s->n_trials)
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0, "trial '%.60s' after the last trial of the study", trial);
    const fface_study_trial *t = &s->trials[expected_trial(g, g->seen)];
    if (strcmp(trial, t->id) != 0)
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0,
                               "trial '%.60s' where order %zu shows '%s' (position %zu): the order was changed", trial,
                               g->r->order, t->id, g->seen + 1);
    const char *answer = field(c, g->col[COL_ANSWER]);
    if (!fface_study_answer_valid(s, t, answer))
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0, "answer '%.40s' is not one a %s trial gives", answer,
                               fface_task_name(t->task));
    fface_study_answer *a = &g->r->answers[g->seen++];
    a->trial = (size_t)(t - s->trials);
    snprintf(a->answer, sizeof a->answer, "%s", answer);
    a->confidence = number_or_nan(field(c, g->col[COL_CONFIDENCE]));
    a->rt = number_or_nan(field(c, g->col[COL_RT]));
    a->line = line;
    if (t->task == FFACE_TASK_FELTFAKE && !t->attention && !(a->confidence >= 1 && a->confidence <= FFACE_STUDY_SCALE_POINTS))
        return fface_error_set(c->err, FFACE_EINVAL, c->name, line, 0, "confidence '%.20s' outside 1..%d",
                               field(c, g->col[COL_CONFIDENCE]), FFACE_STUDY_SCALE_POINTS);
    if (t->attention && strcmp(answer, t->expected) != 0)
        g->r->failed_checks++;
    return FFACE_OK;
}

static int read_all(reading *g)
{
    csv *c = g->c;
    long line = 0;
    int got = csv_next(c, &line);
    if (got <= 0)
        return got < 0 ? -got : fface_error_set(c->err, FFACE_EPARSE, c->name, 1, 0, "empty file");
    int rc = find_columns(c, g->col, line);
    while (!rc && (got = csv_next(c, &line)) > 0)
        if (*field(c, g->col[COL_TRIAL]))
            rc = trial_row(g, line);
    if (!rc && got < 0)
        rc = -got;
    if (!rc && g->seen < g->study->n_trials)
        rc = fface_error_set(c->err, FFACE_EINVAL, c->name, c->line, 0,
                             "the file ends after %zu of the study's %zu trials (an unfinished session)", g->seen,
                             g->study->n_trials);
    return rc;
}

int fface_study_responses_load_memory(const fface_study *study, const char *data, size_t len, const char *name,
                                      fface_study_responses **out, fface_error *err)
{
    if (!study || !data || !out)
        return fface_error_set(err, FFACE_EINVAL, name, 0, 0, "fface_study_responses_load_memory: NULL argument");
    *out = NULL;
    name = name ? name : "<memory>";
    fface_error local;
    fface_study_responses *r = calloc(1, sizeof *r);
    if (r && !(r->path = base_strdup(name))) {
        free(r);
        r = NULL;
    }
    if (r && !(r->answers = calloc(study->n_trials, sizeof *r->answers))) {
        fface_study_responses_free(r);
        r = NULL;
    }
    if (!r)
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    csv c = {data, data + len, 1, NULL, 0, 0, {0}, name, err ? err : &local};
    reading g = {study, r, &c, {0}, 0};
    int rc = read_all(&g);
    free(c.buf);
    if (rc) {
        fface_study_responses_free(r);
        return rc;
    }
    r->n = g.seen;
    *out = r;
    return FFACE_OK;
}

int fface_study_responses_load(const fface_study *study, const char *path, fface_study_responses **out,
                               fface_error *err)
{
    if (!path || !out)
        return fface_error_set(err, FFACE_EINVAL, path, 0, 0, "fface_study_responses_load: NULL argument");
    *out = NULL;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return fface_error_set(err, FFACE_EIO, path, 0, 0, "cannot open: %s", strerror(errno));
    char *data = NULL;
    size_t len = 0, cap = 0;
    int rc = FFACE_OK;
    for (;;) {
        if (len + 65536 > cap) {
            cap = cap ? 2 * cap : 131072;
            char *grown = cap > (size_t)MAX_FILE ? NULL : realloc(data, cap);
            if (!grown) {
                rc = fface_error_set(err, cap > (size_t)MAX_FILE ? FFACE_ERANGE : FFACE_ENOMEM, path, 0, 0,
                                     cap > (size_t)MAX_FILE ? "larger than 64 MB" : "out of memory");
                break;
            }
            data = grown;
        }
        size_t got = fread(data + len, 1, cap - len, fp);
        len += got;
        if (got == 0)
            break;
    }
    if (!rc && ferror(fp))
        rc = fface_error_set(err, FFACE_EIO, path, 0, 0, "cannot read: %s", strerror(errno));
    fclose(fp);
    if (!rc)
        rc = fface_study_responses_load_memory(study, data ? data : "", len, path, out, err);
    free(data);
    return rc;
}

/* ---- tallies ---- */

static int same_target(const fface_study_trial *a, const fface_study_trial *b)
{
    return a->task == b->task && strcmp(a->stimulus, b->stimulus) == 0 && strcmp(a->stimulus_b, b->stimulus_b) == 0 &&
           strcmp(a->expected, b->expected) == 0;
}

fface_study_tally *fface_study_tally_alloc(const fface_study *s)
{
    fface_study_tally *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    t->study = s;
    t->targets = calloc(s->n_trials ? s->n_trials : 1, sizeof *t->targets);
    t->target_of = malloc((s->n_trials ? s->n_trials : 1) * sizeof *t->target_of);
    if (!t->targets || !t->target_of) {
        fface_study_tally_free(t);
        return NULL;
    }
    for (size_t i = 0; i < s->n_trials; i++) {
        const fface_study_trial *tr = &s->trials[i];
        t->target_of[i] = (size_t)-1;
        if (tr->block < 0 || tr->attention)
            continue;
        size_t k = 0;
        while (k < t->n_targets && !same_target(t->targets[k].trial, tr))
            k++;
        if (k == t->n_targets) {
            t->targets[k].task = tr->task;
            t->targets[k].trial = tr;
            t->n_targets++;
        }
        t->target_of[i] = k;
    }
    return t;
}

void fface_study_tally_free(fface_study_tally *t)
{
    if (t)
        BASE_FREE(t->targets, t->target_of, t);
}

int fface_study_tally_add(fface_study_tally *t, const fface_study_responses *r, size_t max_failed)
{
    if (r->failed_checks > max_failed) {
        t->dropped++;
        return 1;
    }
    t->participants++;
    for (size_t i = 0; i < r->n; i++) {
        const fface_study_answer *a = &r->answers[i];
        size_t k = t->target_of[a->trial];
        if (k == (size_t)-1)
            continue;
        fface_study_target *g = &t->targets[k];
        g->n++;
        if (g->task == FFACE_TASK_LABEL) {
            g->label_count[fface_study_label_index(t->study, a->answer)]++;
        } else if (g->task == FFACE_TASK_FELTFAKE) {
            g->correct += strcmp(a->answer, g->trial->expected) == 0;
            g->sum += a->confidence;
            g->sumsq += a->confidence * a->confidence;
        } else {
            double v = strtod(a->answer, NULL);
            g->sum += v;
            g->sumsq += v * v;
        }
    }
    return 0;
}

int fface_study_binomial_ci(size_t k, size_t n, double level, double *lo, double *hi)
{
    if (n == 0 || k > n || !(level > 0 && level < 1))
        return FFACE_EINVAL;
    double alpha = 1 - level;
    *lo = k == 0 ? 0.0 : gsl_cdf_beta_Pinv(alpha / 2, (double)k, (double)(n - k + 1));
    *hi = k == n ? 1.0 : gsl_cdf_beta_Qinv(alpha / 2, (double)(k + 1), (double)(n - k));
    return FFACE_OK;
}

int fface_study_mean_ci(size_t n, double mean, double sd, double level, double *lo, double *hi)
{
    if (n < 2 || !(level > 0 && level < 1))
        return FFACE_EINVAL;
    double h = gsl_cdf_tdist_Qinv((1 - level) / 2, (double)(n - 1)) * sd / sqrt((double)n);
    *lo = mean - h;
    *hi = mean + h;
    return FFACE_OK;
}
