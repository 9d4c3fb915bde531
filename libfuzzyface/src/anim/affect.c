/* The affect layer (affect.h, the paper's face model): the timing table reader, affects resolved to
 * expressions (library or complex module), their attack / decay / sustain / release keyframes and the
 * coarticulation of consecutive expressions.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/affect.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/csv.h"
#include "base/base.h"
#include "fuzzyface/data.h"

#define TIMING_HEADER "expression,attack,decay,sustain,release,activation"
#define PHASE_MAX 60.0
#define DIM (FFACE_NFAPS + 1)

struct fface_affect_timing {
    size_t n, cap;
    fface_affect_timing_row *row;
    const fface_affect_timing_row *any;
};

/* ---- The timing table ---- */

static int in_range(double x, double lo, double hi, int open_lo)
{
    return (open_lo ? x > lo : x >= lo) && x <= hi;
}

static int timing_row(const base_csv *r, fface_affect_timing_row *row, fface_error *err)
{
    memset(row, 0, sizeof *row);
    row->line = r->line;
    if (r->nfields != 6)
        return fface_error_set(err, FFACE_EPARSE, r->name, r->line, 0, "expected 6 fields (" TIMING_HEADER "), got %d",
                               r->nfields);
    if (r->field[0][0] == '\0' || strlen(r->field[0]) >= sizeof row->expression)
        return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "expression must have 1 to %zu characters",
                               sizeof row->expression - 1);
    snprintf(row->expression, sizeof row->expression, "%s", r->field[0]);
    static const char *const names[] = {"attack", "decay", "sustain", "release", "activation"};
    double *slots[] = {&row->attack, &row->decay, &row->sustain, &row->release, &row->activation};
    for (int i = 0; i < 5; i++) {
        int rc = base_csv_number(r, i + 1, names[i], slots[i], err);
        if (rc)
            return rc;
    }
    if (!in_range(row->attack, 0, PHASE_MAX, 0) || !in_range(row->decay, 0, PHASE_MAX, 0) ||
        !in_range(row->release, 0, PHASE_MAX, 0))
        return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "attack, decay and release must lie in [0, %g] s",
                               PHASE_MAX);
    if (!in_range(row->sustain, 0, 1, 1))
        return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "sustain level %g outside (0, 1]", row->sustain);
    if (!in_range(row->activation, 0, 1, 0))
        return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "activation %g outside [0, 1]", row->activation);
    return FFACE_OK;
}

static int timing_add(fface_affect_timing *t, const fface_affect_timing_row *row, const char *name, fface_error *err)
{
    for (size_t i = 0; i < t->n; i++)
        if (strcmp(t->row[i].expression, row->expression) == 0)
            return fface_error_set(err, FFACE_EDUP, name, row->line, 0, "'%s' already given on line %ld",
                                   row->expression, t->row[i].line);
    if (BASE_GROW(t->row, t->cap, t->n))
        return fface_error_set(err, FFACE_ENOMEM, name, row->line, 0, "out of memory");
    t->row[t->n++] = *row;
    return FFACE_OK;
}

static int read_timing(base_csv *r, fface_affect_timing *t, fface_error *err)
{
    int got, rc = base_csv_header(r, TIMING_HEADER, err);
    if (rc)
        return rc;
    fface_affect_timing_row row;
    while (!(rc = base_csv_next(r, &got, err)) && got)
        if ((rc = timing_row(r, &row, err)) || (rc = timing_add(t, &row, r->name, err)))
            return rc;
    if (rc)
        return rc;
    for (size_t i = 0; i < t->n; i++)
        if (strcmp(t->row[i].expression, "*") == 0)
            t->any = &t->row[i];
    if (!t->any)
        return fface_error_set(err, FFACE_EINVAL, r->name, 0, 0, "no '*' row (the timing of other expressions)");
    return FFACE_OK;
}

int fface_affect_timing_parse(const char *data, size_t len, const char *name, fface_affect_timing **out,
                            fface_error *err)
{
    *out = NULL;
    fface_affect_timing *t = calloc(1, sizeof *t);
    base_csv *r = malloc(sizeof *r);
    if (!t || !r) {
        BASE_FREE(t, r);
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    }
    base_csv_init(r, data, len, name);
    int rc = read_timing(r, t, err);
    free(r);
    return BASE_HAND_OVER(rc, out, t, fface_affect_timing_free);
}

BASE_DEFINE_LOAD(fface_affect_timing_load, fface_affect_timing, fface_affect_timing_parse, BASE_CSV_FILE_MAX)

BASE_DEFINE_LOAD_BUNDLED(fface_affect_timing_load_bundled, fface_affect_timing, fface_affect_timing_load,
                         "datasets/anim/face_timing.csv")

void fface_affect_timing_free(fface_affect_timing *t)
{
    if (t)
        BASE_FREE(t->row, t);
}

const fface_affect_timing_row *fface_affect_timing_find(const fface_affect_timing *t, const char *expression)
{
    if (!t)
        return NULL;
    for (size_t i = 0; expression && i < t->n; i++)
        if (strcmp(t->row[i].expression, expression) == 0)
            return &t->row[i];
    return t->any;
}

/* ---- Expressions of affects ---- */

void fface_affect_opts_default(fface_affect_opts *opts)
{
    memset(opts, 0, sizeof *opts);
    opts->coarticulation = 1;
    opts->threshold = 0.5;
    opts->gap = FFACE_GAP_REST;
    fface_complex_opts_default(&opts->complex_opts);
}

int fface_affect_fap_reserved(int fap)
{
    return (fap >= 23 && fap <= 26) || (fap >= 48 && fap <= 50);
}

/* Copy the name between s and the first of `stops` into buf, blanks trimmed; the stop found or 0. */
static char take_name(const char **s, const char *stops, char *buf, size_t n)
{
    const char *p = *s;
    while (*p == ' ')
        p++;
    size_t len = strcspn(p, stops);
    char stop = p[len];
    while (len && p[len - 1] == ' ')
        len--;
    if (len == 0 || len >= n)
        return 0;
    memcpy(buf, p, len);
    buf[len] = '\0';
    *s = p + strcspn(p, stops) + (stop ? 1 : 0);
    return stop;
}

typedef struct complex_affect {
    fface_complex_type type;
    char a[64], b[64];
} complex_affect;

/* "masked(A,B)", "fake(E)", "inhibited(E)" after the "complex:" prefix. */
static int parse_complex(const char *s, complex_affect *c)
{
    memset(c, 0, sizeof *c);
    char word[16];
    if (take_name(&s, "(", word, sizeof word) != '(' || fface_complex_type_parse(word, &c->type) ||
        (c->type != FFACE_COMPLEX_MASKED && c->type != FFACE_COMPLEX_FAKE && c->type != FFACE_COMPLEX_INHIBITED))
        return FFACE_EPARSE;
    char stop = take_name(&s, c->type == FFACE_COMPLEX_MASKED ? ",)" : ")", c->a, sizeof c->a);
    if (c->type == FFACE_COMPLEX_MASKED && (stop != ',' || take_name(&s, ")", c->b, sizeof c->b) != ')'))
        return FFACE_EPARSE;
    if (c->type != FFACE_COMPLEX_MASKED && stop != ')')
        return FFACE_EPARSE;
    while (*s == ' ')
        s++;
    return *s ? FFACE_EPARSE : FFACE_OK;
}

typedef struct resolver {
    const fface_library *lib;
    const fface_affect_opts *opts;
    fface_complex_workspace *ws;
    fface_complex_result *res;
} resolver;

static int find_expr(const resolver *rs, const fface_cf *cf, const char *name, const fface_expr **e,
                     fface_error *err)
{
    *e = rs->lib ? fface_library_find(rs->lib, name) : NULL;
    if (!*e)
        return fface_error_set(err, FFACE_ENOTFOUND, NULL, cf->line, 0, "unknown expression '%s'%s", name,
                               rs->lib ? "" : " (no expression library)");
    return FFACE_OK;
}

static int complex_expr(resolver *rs, const fface_cf *cf, const fface_expr **out, fface_error *err)
{
    complex_affect c;
    if (parse_complex(cf->type + strlen("complex:"), &c))
        return fface_error_set(err, FFACE_EPARSE, NULL, cf->line, 0,
                               "affect '%s' is not complex:masked(A,B), complex:fake(E) or complex:inhibited(E)", cf->type);
    if (!rs->opts->complex)
        return fface_error_set(err, FFACE_EINVAL, NULL, cf->line, 0, "affect '%s' needs the complex module", cf->type);
    const fface_expr *a, *b = NULL;
    int rc = find_expr(rs, cf, c.a, &a, err);
    if (!rc && c.type == FFACE_COMPLEX_MASKED)
        rc = find_expr(rs, cf, c.b, &b, err);
    if (rc)
        return rc;
    if (!rs->ws && !(rs->ws = fface_complex_workspace_alloc(rs->opts->complex)))
        return fface_error_set(err, FFACE_ENOMEM, NULL, cf->line, 0, "out of memory");
    const fface_complex *ctx = rs->opts->complex;
    const fface_complex_opts *co = &rs->opts->complex_opts;
    rc = c.type == FFACE_COMPLEX_MASKED ? fface_complex_masked(ctx, a, b, co, rs->ws, rs->res, err)
         : c.type == FFACE_COMPLEX_FAKE ? fface_complex_fake(ctx, a, co, rs->ws, rs->res, err)
                                        : fface_complex_inhibited(ctx, a, co, rs->ws, rs->res, err);
    if (rc) {
        if (err)
            err->line = cf->line;
        return rc;
    }
    *out = &rs->res->expr;
    return FFACE_OK;
}

/* The apex values (FS1 before SPC) of an affect, FAP-indexed. */
static int apex_of(resolver *rs, const fface_cf *cf, double apex[DIM], fface_error *err)
{
    const fface_expr *e;
    int rc = strncmp(cf->type, "complex:", 8) == 0 ? complex_expr(rs, cf, &e, err) : find_expr(rs, cf, cf->type, &e, err);
    if (rc)
        return rc;
    memset(apex, 0, DIM * sizeof *apex);
    for (size_t i = 0; i < e->n; i++)
        if (e->v[i].fap >= 1 && e->v[i].fap <= FFACE_NFAPS && !fface_affect_fap_reserved(e->v[i].fap))
            apex[e->v[i].fap] = e->v[i].value;
    return FFACE_OK;
}

/* ---- Planning ---- */

typedef struct shown {
    fface_affect_show show;
    fface_expressivity expr;
    double level;                       /* sustain level FS2 / FS1 */
    const fface_affect_timing_row *row;
    double apex[DIM];
} shown;

/* Times of one expression over [s, e]: attack and decay shrink to fit, release follows e. */
static void place(shown *x, const fface_affect_timing_row *row, double s, double e)
{
    fface_affect_show *sh = &x->show;
    double k = fface_expressivity_duration(&x->expr);
    double a = row->attack * k, d = row->decay * k;
    if (a + d > e - s) {
        double f = a + d > 0 ? (e - s) / (a + d) : 0;
        a *= f;
        d *= f;
    }
    sh->start = s;
    sh->attack = s + a;
    sh->decay = sh->attack + d;
    sh->sustain = e > sh->decay ? e : sh->decay;
    sh->release = sh->sustain + row->release * k;
}

static double face_gap(const fface_affect_show *a, const fface_affect_show *b, fface_gap_kind kind)
{
    return kind == FFACE_GAP_PAPER ? b->attack - a->sustain : b->start - a->release;
}

static void coarticulate(shown *x, size_t n, const fface_affect_opts *o, size_t *deleted)
{
    for (size_t i = 0; i + 1 < n; i++) {
        fface_affect_show *a = &x[i].show, *b = &x[i + 1].show;
        double f1 = fface_expressivity_fluidity(&x[i].expr), f2 = fface_expressivity_fluidity(&x[i + 1].expr);
        if (o->coarticulation && face_gap(a, b, o->gap) < o->threshold * (f1 > f2 ? f1 : f2)) {
            a->joined_next = b->joined_prev = 1;
            *deleted += 2;
        } else if (a->release > b->start) {
            a->release = b->start;   /* no coarticulation: the release is cut at the next start */
        }
    }
}

static int emit(fface_keytrack *tr, const shown *x, int owner)
{
    static const double neutral[DIM];
    const fface_affect_show *s = &x->show;
    double fs1[DIM], fs2[DIM];
    for (int f = 0; f < DIM; f++) {
        fs1[f] = x->apex[f] * s->amplitude;
        fs2[f] = fs1[f] * x->level;
    }
    fface_key k = {.tcb = fface_expressivity_tcb(&x->expr), .owner = owner, .role = FFACE_KEY_REST};
    int rc = 0;
    if (!s->joined_prev) {
        k.t = s->start;
        rc = fface_keytrack_add(tr, &k, neutral);
    }
    k.role = FFACE_KEY_TARGET;
    const double times[3] = {s->attack, s->decay, s->sustain};
    const double *shapes[3] = {fs1, fs2, fs2};
    for (int i = 0; !rc && i < 3; i++) {
        k.t = times[i];
        rc = fface_keytrack_add(tr, &k, shapes[i]);
    }
    if (!rc && !s->joined_next) {
        k.t = s->release;
        k.role = FFACE_KEY_REST;
        rc = fface_keytrack_add(tr, &k, neutral);
    }
    return rc;
}

/* Resolve and place every affect; x receives the kept ones in time order. */
static int collect(const fface_cf_list *list, resolver *rs, const fface_affect_timing *timing, shown *x, size_t *nx,
                   fface_affect_plan *p, fface_error *err)
{
    size_t n = 0;
    for (size_t i = 0; i < list->n; i++) {
        const fface_cf *cf = &list->items[i];
        if (cf->kind != FFACE_CF_AFFECT)
            continue;
        if (!(cf->end > cf->start)) {   /* nothing to show, and it must not cut the one before */
            p->dropped_empty++;
            continue;
        }
        const fface_affect_timing_row *row = fface_affect_timing_find(timing, cf->type);
        if (!fface_expressivity_active(&cf->expr, row->activation)) {
            p->dropped_oac++;
            continue;
        }
        shown *s = &x[n];
        memset(s, 0, sizeof *s);
        int rc = apex_of(rs, cf, s->apex, err);
        if (rc)
            return rc;
        s->expr = cf->expr;
        s->level = row->sustain;
        snprintf(s->show.name, sizeof s->show.name, "%s", cf->type);
        s->show.cf = i;
        s->show.line = cf->line;
        s->show.activation = row->activation;
        s->show.amplitude = fface_expressivity_amplitude(&cf->expr) * cf->intensity;
        s->row = row;
        n++;
    }
    /* A later expression replaces the current one: each ends at the next one's start (of two that
     * start together, the later in the list stays). */
    size_t kept = 0;
    for (size_t i = 0; i < n; i++) {
        const fface_cf *cf = &list->items[x[i].show.cf];
        double end = i + 1 < n ? fmin(cf->end, list->items[x[i + 1].show.cf].start) : cf->end;
        if (!(end > cf->start)) {
            p->dropped_empty++;
            continue;
        }
        place(&x[i], x[i].row, cf->start, end);
        if (kept != i)
            x[kept] = x[i];
        kept++;
    }
    *nx = kept;
    return FFACE_OK;
}

static int plan_alloc(fface_affect_plan **out, size_t n)
{
    fface_affect_plan *p = calloc(1, sizeof *p);
    if (!p)
        return FFACE_ENOMEM;
    p->show = calloc(n ? n : 1, sizeof *p->show);
    p->track = fface_keytrack_alloc(DIM);
    if (!p->show || !p->track) {
        fface_affect_plan_free(p);
        return FFACE_ENOMEM;
    }
    *out = p;
    return FFACE_OK;
}

static int build(fface_affect_plan *p, shown *x, size_t n, const fface_affect_opts *o)
{
    coarticulate(x, n, o, &p->deleted);
    for (size_t i = 0; i < n; i++) {
        int rc = emit(p->track, &x[i], (int)i);
        if (rc)
            return rc;
        p->show[i] = x[i].show;
        for (int f = 1; f < DIM; f++)
            if (x[i].apex[f] != 0)
                p->used[f] = 1;
    }
    p->n = n;
    return fface_keytrack_prepare(p->track);
}

int fface_affect_plan_compute(const fface_cf_list *list, const fface_library *lib, const fface_affect_timing *timing,
                            const fface_affect_opts *opts, fface_affect_plan **out, fface_error *err)
{
    fface_affect_opts def;
    if (!opts) {
        fface_affect_opts_default(&def);
        opts = &def;
    }
    if (!list || !timing || !out || (list->n && !list->items) || !(opts->threshold >= 0) || !isfinite(opts->threshold))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "face plan: NULL argument or bad threshold");
    *out = NULL;
    fface_affect_plan *p = NULL;
    shown *x = malloc((list->n ? list->n : 1) * sizeof *x);
    resolver rs = {.lib = lib, .opts = opts, .res = fface_complex_result_alloc()};
    int rc = !x || !rs.res || plan_alloc(&p, list->n) ? fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory")
                                                     : FFACE_OK;
    size_t n = 0;
    if (!rc)
        rc = collect(list, &rs, timing, x, &n, p, err);
    if (!rc && (rc = build(p, x, n, opts)))
        fface_error_set(err, rc, NULL, 0, 0, "face plan: %s", fface_strerror(rc));
    free(x);
    fface_complex_workspace_free(rs.ws);
    fface_complex_result_free(rs.res);
    return BASE_HAND_OVER(rc, out, p, fface_affect_plan_free);
}

void fface_affect_plan_free(fface_affect_plan *plan)
{
    if (!plan)
        return;
    free(plan->show);
    fface_keytrack_free(plan->track);
    free(plan);
}
