/* The gaze model (gaze.h): the reader of the network file, the resolution of its wildcard rows into
 * a full conditional probability table, and the seeded drawing of LookAt / LookAway runs and regions.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/gaze.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/csv.h"
#include "base/base.h"
#include "fuzzyface/data.h"

#define PARAM_HEADER "name,value"
#define CPT_HEADER "role,turn,info,emphasis,previous,p_lookat,p_lookaway"
#define REGION_HEADER "kind,type,region"
#define NPARENTS 5
#define NCOMBOS (2 * 3 * 3 * 2 * 2)
#define MAX_REGION_ROWS 256
#define SUM_TOLERANCE 1e-9
#define PI 3.14159265358979323846

static const char *const region_names[FFACE_GAZE_NREGIONS] = {"up",   "up-right",  "right", "down-right",
                                                              "down", "down-left", "left",  "up-left"};

/* The values of each parent, in the order of fface_gaze_context's fields, as written in the file. */
static const char *const parent_values[NPARENTS][3] = {
    {"listener", "speaker", NULL}, {"none", "take", "give"}, {"none", "theme", "rheme"},
    {"no", "yes", NULL},           {"lookaway", "lookat", NULL}};
static const int parent_count[NPARENTS] = {2, 3, 3, 2, 2};
static const char *const parent_names[NPARENTS] = {"role", "turn", "info", "emphasis", "previous"};

typedef struct cpt_row {
    int v[NPARENTS];   /* value index, -1 = '*' */
    double p;          /* P(LookAt) */
    long line;
} cpt_row;

typedef struct region_row {
    fface_cf_kind kind;
    char type[64];
    int region;
    long line;
} region_row;

struct fface_gaze_model {
    fface_gaze_params params;
    double p[NCOMBOS];
    long line[NCOMBOS];
    size_t nregions;
    region_row regions[MAX_REGION_ROWS];
};

const char *fface_gaze_region_name(int region)
{
    return region >= 0 && region < FFACE_GAZE_NREGIONS ? region_names[region] : NULL;
}

const char *fface_gaze_state_name(int state)
{
    return state == FFACE_GAZE_LOOKAT ? "lookat" : state == FFACE_GAZE_LOOKAWAY ? "lookaway" : "?";
}

int fface_gaze_region_parse(const char *name)
{
    for (int r = 0; r < FFACE_GAZE_NREGIONS; r++)
        if (name && strcmp(name, region_names[r]) == 0)
            return r;
    return -1;
}

/* ---- The reader ---- */

typedef struct reader {
    base_csv csv;
    fface_gaze_model *m;
    int section;            /* 0 none, 1 parameters, 2 cpt, 3 regions */
    int need_header;
    int seen_section[4];
    long param_line[11];
    size_t ncpt;
    cpt_row cpt[NCOMBOS * 4];
} reader;

static const struct {
    const char *name;
    size_t offset;
} param_fields[] = {
    {"lookat_min", offsetof(fface_gaze_params, lookat_min)},
    {"lookat_max", offsetof(fface_gaze_params, lookat_max)},
    {"lookaway_min", offsetof(fface_gaze_params, lookaway_min)},
    {"lookaway_max", offsetof(fface_gaze_params, lookaway_max)},
    {"region_min", offsetof(fface_gaze_params, region_min)},
    {"region_max", offsetof(fface_gaze_params, region_max)},
    {"amplitude_min", offsetof(fface_gaze_params, amplitude_min)},
    {"amplitude_max", offsetof(fface_gaze_params, amplitude_max)},
    {"thx", offsetof(fface_gaze_params, thx)},
    {"thy", offsetof(fface_gaze_params, thy)},
    {"thz", offsetof(fface_gaze_params, thz)},
};
enum { NPARAMS = sizeof param_fields / sizeof param_fields[0] };

static int param_row(reader *r, fface_error *err)
{
    const base_csv *c = &r->csv;
    if (c->nfields != 2)
        return fface_error_set(err, FFACE_EPARSE, c->name, c->line, 0, "expected 2 fields (" PARAM_HEADER ")");
    for (int i = 0; i < NPARAMS; i++) {
        if (strcmp(c->field[0], param_fields[i].name) != 0)
            continue;
        if (r->param_line[i])
            return fface_error_set(err, FFACE_EDUP, c->name, c->line, 0, "%s already given on line %ld",
                                   param_fields[i].name, r->param_line[i]);
        double x;
        int rc = base_csv_number(c, 1, param_fields[i].name, &x, err);
        if (rc)
            return rc;
        if (!(x > 0))
            return fface_error_set(err, FFACE_ERANGE, c->name, c->line, 0, "%s must be > 0", param_fields[i].name);
        *(double *)((char *)&r->m->params + param_fields[i].offset) = x;
        r->param_line[i] = c->line;
        return FFACE_OK;
    }
    return fface_error_set(err, FFACE_ENOTFOUND, c->name, c->line, 0, "unknown parameter '%.40s'", c->field[0]);
}

static int parent_value(const base_csv *c, int parent, int *v, fface_error *err)
{
    const char *s = c->field[parent];
    if (strcmp(s, "*") == 0) {
        *v = -1;
        return FFACE_OK;
    }
    for (int k = 0; k < parent_count[parent]; k++)
        if (strcmp(s, parent_values[parent][k]) == 0) {
            *v = k;
            return FFACE_OK;
        }
    return fface_error_set(err, FFACE_ENOTFOUND, c->name, c->line, 0, "unknown %s '%.40s'", parent_names[parent], s);
}

static int cpt_row_read(reader *r, fface_error *err)
{
    const base_csv *c = &r->csv;
    if (c->nfields != 7)
        return fface_error_set(err, FFACE_EPARSE, c->name, c->line, 0, "expected 7 fields (" CPT_HEADER ")");
    if (r->ncpt == sizeof r->cpt / sizeof r->cpt[0])
        return fface_error_set(err, FFACE_ERANGE, c->name, c->line, 0, "more than %zu rows",
                               sizeof r->cpt / sizeof r->cpt[0]);
    cpt_row row = {.line = c->line};
    double q;
    for (int k = 0; k < NPARENTS; k++) {
        int rc = parent_value(c, k, &row.v[k], err);
        if (rc)
            return rc;
    }
    int rc = base_csv_number(c, 5, "p_lookat", &row.p, err);
    if (!rc)
        rc = base_csv_number(c, 6, "p_lookaway", &q, err);
    if (rc)
        return rc;
    if (row.p < 0 || row.p > 1 || q < 0 || q > 1)
        return fface_error_set(err, FFACE_ERANGE, c->name, c->line, 0, "probabilities must lie in [0, 1]");
    if (fabs(row.p + q - 1) > SUM_TOLERANCE)
        return fface_error_set(err, FFACE_EINVAL, c->name, c->line, 0, "row sums to %.17g, not 1", row.p + q);
    for (size_t i = 0; i < r->ncpt; i++)
        if (memcmp(r->cpt[i].v, row.v, sizeof row.v) == 0)
            return fface_error_set(err, FFACE_EDUP, c->name, c->line, 0, "the same parents as line %ld",
                                   r->cpt[i].line);
    r->cpt[r->ncpt++] = row;
    return FFACE_OK;
}

static int parse_kind(const char *s, fface_cf_kind *kind)
{
    for (int k = FFACE_CF_TURN; k <= FFACE_CF_PAUSE; k++)
        if (strcmp(s, fface_cf_kind_name((fface_cf_kind)k)) == 0) {
            *kind = (fface_cf_kind)k;
            return 1;
        }
    return 0;
}

static int region_row_read(reader *r, fface_error *err)
{
    const base_csv *c = &r->csv;
    fface_gaze_model *m = r->m;
    if (c->nfields != 3)
        return fface_error_set(err, FFACE_EPARSE, c->name, c->line, 0, "expected 3 fields (" REGION_HEADER ")");
    if (m->nregions == MAX_REGION_ROWS)
        return fface_error_set(err, FFACE_ERANGE, c->name, c->line, 0, "more than %d rows", MAX_REGION_ROWS);
    region_row *row = &m->regions[m->nregions];
    row->line = c->line;
    if (!parse_kind(c->field[0], &row->kind))
        return fface_error_set(err, FFACE_ENOTFOUND, c->name, c->line, 0, "unknown function kind '%.40s'", c->field[0]);
    if (c->field[1][0] == '\0' || strlen(c->field[1]) >= sizeof row->type)
        return fface_error_set(err, FFACE_ERANGE, c->name, c->line, 0, "type must have 1 to %zu characters",
                               sizeof row->type - 1);
    snprintf(row->type, sizeof row->type, "%s", c->field[1]);
    row->region = fface_gaze_region_parse(c->field[2]);
    if (row->region < 0)
        return fface_error_set(err, FFACE_ENOTFOUND, c->name, c->line, 0, "unknown region '%.40s' (up, up-right, "
                               "right, down-right, down, down-left, left, up-left)", c->field[2]);
    for (size_t i = 0; i < m->nregions; i++)
        if (m->regions[i].kind == row->kind && strcmp(m->regions[i].type, row->type) == 0)
            return fface_error_set(err, FFACE_EDUP, c->name, c->line, 0, "%s '%s' already given on line %ld",
                                   c->field[0], row->type, m->regions[i].line);
    m->nregions++;
    return FFACE_OK;
}

static int section_line(reader *r, fface_error *err)
{
    static const char *const names[] = {NULL, "[parameters]", "[cpt]", "[regions]"};
    const base_csv *c = &r->csv;
    for (int s = 1; s <= 3; s++) {
        if (c->nfields != 1 || strcmp(c->field[0], names[s]) != 0)
            continue;
        if (r->seen_section[s])
            return fface_error_set(err, FFACE_EDUP, c->name, c->line, 0, "section %s given twice", names[s]);
        r->seen_section[s] = 1;
        r->section = s;
        r->need_header = 1;
        return FFACE_OK;
    }
    return fface_error_set(err, FFACE_EPARSE, c->name, c->line, 0, "unknown section '%.40s' (expected [parameters], "
                           "[cpt] or [regions])", c->field[0]);
}

static int data_line(reader *r, fface_error *err)
{
    static const char *const headers[] = {NULL, PARAM_HEADER, CPT_HEADER, REGION_HEADER};
    const base_csv *c = &r->csv;
    if (r->section == 0)
        return fface_error_set(err, FFACE_EPARSE, c->name, c->line, 0, "a row before any section");
    if (r->need_header) {
        if (!base_csv_is(c, headers[r->section]))
            return fface_error_set(err, FFACE_EPARSE, c->name, c->line, 0, "expected the header '%s'",
                                   headers[r->section]);
        r->need_header = 0;
        return FFACE_OK;
    }
    return r->section == 1 ? param_row(r, err) : r->section == 2 ? cpt_row_read(r, err) : region_row_read(r, err);
}

/* ---- Checks after the whole file is read ---- */

static size_t combo_index(const int v[NPARENTS])
{
    size_t i = 0;
    for (int k = 0; k < NPARENTS; k++)
        i = i * (size_t)parent_count[k] + (size_t)v[k];
    return i;
}

static void combo_values(size_t i, int v[NPARENTS])
{
    for (int k = NPARENTS - 1; k >= 0; k--) {
        v[k] = (int)(i % (size_t)parent_count[k]);
        i /= (size_t)parent_count[k];
    }
}

static int matches(const cpt_row *row, const int v[NPARENTS])
{
    for (int k = 0; k < NPARENTS; k++)
        if (row->v[k] != -1 && row->v[k] != v[k])
            return 0;
    return 1;
}

static void combo_text(const int v[NPARENTS], char *buf, size_t n)
{
    snprintf(buf, n, "%s,%s,%s,%s,%s", parent_values[0][v[0]], parent_values[1][v[1]], parent_values[2][v[2]],
             parent_values[3][v[3]], parent_values[4][v[4]]);
}

/* Every combination of parents gets the probability of the first row that matches it; a row that
 * is the first match of nothing is an error (it is shadowed by the rows above it). */
static int resolve_cpt(reader *r, fface_error *err)
{
    unsigned char used[sizeof r->cpt / sizeof r->cpt[0]] = {0};
    for (size_t i = 0; i < NCOMBOS; i++) {
        int v[NPARENTS];
        combo_values(i, v);
        size_t j = 0;
        while (j < r->ncpt && !matches(&r->cpt[j], v))
            j++;
        if (j == r->ncpt) {
            char text[96];
            combo_text(v, text, sizeof text);
            return fface_error_set(err, FFACE_EINVAL, r->csv.name, 0, 0, "no [cpt] row matches %s", text);
        }
        used[j] = 1;
        r->m->p[i] = r->cpt[j].p;
        r->m->line[i] = r->cpt[j].line;
    }
    for (size_t j = 0; j < r->ncpt; j++)
        if (!used[j])
            return fface_error_set(err, FFACE_EINVAL, r->csv.name, r->cpt[j].line, 0,
                                   "row never used: the rows above it match everything it matches");
    return FFACE_OK;
}

static int check_params(reader *r, fface_error *err)
{
    for (int i = 0; i < NPARAMS; i++)
        if (!r->param_line[i])
            return fface_error_set(err, FFACE_EINVAL, r->csv.name, 0, 0, "parameter %s missing", param_fields[i].name);
    const fface_gaze_params *p = &r->m->params;
    const double pairs[4][2] = {{p->lookat_min, p->lookat_max}, {p->lookaway_min, p->lookaway_max},
                                {p->region_min, p->region_max}, {p->amplitude_min, p->amplitude_max}};
    for (int i = 0; i < 4; i++)
        if (pairs[i][0] > pairs[i][1])
            return fface_error_set(err, FFACE_ERANGE, r->csv.name, r->param_line[2 * i + 1], 0, "%s < %s",
                                   param_fields[2 * i + 1].name, param_fields[2 * i].name);
    return FFACE_OK;
}

static int read_model(reader *r, fface_error *err)
{
    int got, rc;
    while (!(rc = base_csv_next(&r->csv, &got, err)) && got) {
        const char *f0 = r->csv.field[0];
        rc = f0[0] == '[' ? section_line(r, err) : data_line(r, err);
        if (rc)
            return rc;
    }
    if (rc)
        return rc;
    static const char *const names[] = {NULL, "[parameters]", "[cpt]", "[regions]"};
    for (int s = 1; s <= 3; s++)
        if (!r->seen_section[s])
            return fface_error_set(err, FFACE_EPARSE, r->csv.name, 0, 0, "section %s missing", names[s]);
    if ((rc = check_params(r, err)))
        return rc;
    return resolve_cpt(r, err);
}

int fface_gaze_model_parse(const char *data, size_t len, const char *name, fface_gaze_model **out,
                           fface_error *err)
{
    *out = NULL;
    reader *r = calloc(1, sizeof *r);
    fface_gaze_model *m = calloc(1, sizeof *m);
    if (!r || !m) {
        BASE_FREE(r, m);
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    }
    base_csv_init(&r->csv, data, len, name);
    r->m = m;
    int rc = read_model(r, err);
    free(r);
    return BASE_HAND_OVER(rc, out, m, free);
}

BASE_DEFINE_LOAD(fface_gaze_model_load, fface_gaze_model, fface_gaze_model_parse, BASE_CSV_FILE_MAX)

BASE_DEFINE_LOAD_BUNDLED(fface_gaze_model_load_bundled, fface_gaze_model, fface_gaze_model_load,
                         "datasets/anim/gaze_bn.csv")

void fface_gaze_model_free(fface_gaze_model *m)
{
    free(m);
}

const fface_gaze_params *fface_gaze_model_params(const fface_gaze_model *m)
{
    return m ? &m->params : NULL;
}

static long context_index(const fface_gaze_context *ctx)
{
    int v[NPARENTS] = {ctx->speaker, ctx->turn, ctx->info, ctx->emphasis, ctx->previous};
    for (int k = 0; k < NPARENTS; k++)
        if (v[k] < 0 || v[k] >= parent_count[k])
            return -1;
    return (long)combo_index(v);
}

double fface_gaze_model_p_lookat(const fface_gaze_model *m, const fface_gaze_context *ctx)
{
    long i = m && ctx ? context_index(ctx) : -1;
    return i < 0 ? -1 : m->p[i];
}

long fface_gaze_model_cpt_line(const fface_gaze_model *m, const fface_gaze_context *ctx)
{
    long i = m && ctx ? context_index(ctx) : -1;
    return i < 0 ? 0 : m->line[i];
}

int fface_gaze_model_region(const fface_gaze_model *m, const fface_cf *cf)
{
    if (!m || !cf)
        return -1;
    int any = -1;
    for (size_t i = 0; i < m->nregions; i++) {
        const region_row *row = &m->regions[i];
        if (row->kind != cf->kind)
            continue;
        if (strcmp(row->type, cf->type) == 0)
            return row->region;
        if (strcmp(row->type, "*") == 0)
            any = row->region;
    }
    return any;
}

/* ---- Drawing the plan ---- */

typedef struct drawer {
    const fface_cf_list *list;
    const fface_gaze_model *m;
    gsl_rng *rng;
    fface_gaze_plan *plan;
    size_t cap;
} drawer;

static int contains(const fface_cf *cf, double t)
{
    return cf->start <= t && (t < cf->end || (cf->start == cf->end && t == cf->start));
}

/* The observed parents at time t. The innermost theme / rheme wins (the list is sorted outer first). */
static fface_gaze_context context_at(const drawer *d, double t, int previous)
{
    fface_gaze_context ctx = {.speaker = d->list->speaker ? 1 : 0, .previous = previous};
    for (size_t i = 0; i < d->list->n; i++) {
        const fface_cf *cf = &d->list->items[i];
        if (cf->start > t)
            break;
        if (!contains(cf, t))
            continue;
        if (cf->kind == FFACE_CF_TURN)
            ctx.turn = strcmp(cf->type, "give") == 0 ? FFACE_TURN_GIVE : FFACE_TURN_TAKE;
        else if (cf->kind == FFACE_CF_THEME)
            ctx.info = FFACE_INFO_THEME;
        else if (cf->kind == FFACE_CF_RHEME)
            ctx.info = FFACE_INFO_RHEME;
        else if (cf->kind == FFACE_CF_EMPHASIS)
            ctx.emphasis = 1;
    }
    return ctx;
}

/* The region asked for at time t by the innermost active function that asks for one, or -1. */
static int asked_region(const drawer *d, double t, long *cf_index)
{
    int region = -1;
    for (size_t i = 0; i < d->list->n; i++) {
        const fface_cf *cf = &d->list->items[i];
        if (cf->start > t)
            break;
        int r = contains(cf, t) ? fface_gaze_model_region(d->m, cf) : -1;
        if (r >= 0) {
            region = r;
            *cf_index = (long)i;
        }
    }
    return region;
}

static int push(drawer *d, const fface_gaze_interval *iv)
{
    fface_gaze_plan *p = d->plan;
    if (BASE_GROW(p->iv, d->cap, p->n))
        return FFACE_ENOMEM;
    p->iv[p->n++] = *iv;
    return FFACE_OK;
}

static double uniform(gsl_rng *rng, double lo, double hi)
{
    return lo + (hi - lo) * gsl_rng_uniform(rng);
}

/* A look-away run [t0, t1): consecutive region holds. */
static int emit_lookaway(drawer *d, double t0, double t1)
{
    const fface_gaze_params *p = &d->m->params;
    int previous = -1;
    for (double t = t0; t < t1;) {
        fface_gaze_interval iv = {.start = t, .state = FFACE_GAZE_LOOKAWAY, .cf = -1};
        double hold = uniform(d->rng, p->region_min, p->region_max);
        iv.end = t + hold < t1 ? t + hold : t1;
        iv.region = asked_region(d, t, &iv.cf);
        if (iv.region < 0) {   /* one of the 7 regions other than the one just held */
            int k = (int)gsl_rng_uniform_int(d->rng, previous < 0 ? FFACE_GAZE_NREGIONS : FFACE_GAZE_NREGIONS - 1);
            iv.region = previous >= 0 && k >= previous ? k + 1 : k;
        }
        double angle = (iv.region + uniform(d->rng, -0.5, 0.5)) * (PI / 4);
        double amp = uniform(d->rng, p->amplitude_min, p->amplitude_max);
        iv.yaw = -amp * sin(angle);     /* FAP 23/24 are positive to the left: the agent's right is negative */
        iv.pitch = -amp * cos(angle);   /* FAP 25/26 are positive down: up is negative */
        int rc = push(d, &iv);
        if (rc)
            return rc;
        previous = iv.region;
        t = iv.end;
    }
    return FFACE_OK;
}

static int emit_run(drawer *d, int state, double t0, double t1)
{
    if (state == FFACE_GAZE_LOOKAWAY)
        return emit_lookaway(d, t0, t1);
    fface_gaze_interval iv = {.start = t0, .end = t1, .state = FFACE_GAZE_LOOKAT, .region = -1, .cf = -1};
    return push(d, &iv);
}

static int draw_runs(drawer *d)
{
    const fface_gaze_params *p = &d->m->params;
    double duration = d->list->duration, run_start = 0, t = 0;
    int state = FFACE_GAZE_LOOKAT;
    while (t < duration) {
        double lo = state ? p->lookat_min : p->lookaway_min, hi = state ? p->lookat_max : p->lookaway_max;
        double piece = uniform(d->rng, lo, hi), room = hi - (t - run_start);
        if (piece > room)
            piece = room;
        double end = t + piece;
        if (end >= duration)
            return emit_run(d, state, run_start, duration);
        int next = !state;   /* a run at its maximum must change */
        if (piece < room) {
            fface_gaze_context ctx = context_at(d, end, state);
            next = gsl_rng_uniform(d->rng) < fface_gaze_model_p_lookat(d->m, &ctx);
        }
        if (next != state) {
            int rc = emit_run(d, state, run_start, end);
            if (rc)
                return rc;
            run_start = end;
            state = next;
        }
        t = end;
    }
    return FFACE_OK;
}

int fface_gaze_plan_compute(const fface_cf_list *list, const fface_gaze_model *m, unsigned long seed,
                            fface_gaze_plan **out, fface_error *err)
{
    if (!list || !m || !out || (list->n && !list->items) || !(list->duration >= 0) || !isfinite(list->duration))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "gaze plan: NULL argument or bad duration");
    *out = NULL;
    drawer d = {.list = list, .m = m};
    d.plan = calloc(1, sizeof *d.plan);
    d.rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!d.plan || !d.rng) {
        free(d.plan);
        gsl_rng_free(d.rng);
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    }
    gsl_rng_set(d.rng, seed);
    d.plan->seed = seed;
    int rc = draw_runs(&d);
    gsl_rng_free(d.rng);
    if (rc) {
        fface_gaze_plan_free(d.plan);
        return fface_error_set(err, rc, NULL, 0, 0, "gaze plan: %s", fface_strerror(rc));
    }
    *out = d.plan;
    return FFACE_OK;
}

void fface_gaze_plan_free(fface_gaze_plan *plan)
{
    if (plan)
        BASE_FREE(plan->iv, plan);
}

long fface_gaze_plan_find(const fface_gaze_plan *plan, double t, size_t *cursor)
{
    if (!plan || plan->n == 0)
        return -1;
    size_t i = cursor && *cursor < plan->n ? *cursor : 0;
    if (plan->iv[i].start > t)
        i = 0;
    while (i + 1 < plan->n && plan->iv[i].end <= t)
        i++;
    if (cursor)
        *cursor = i;
    return (long)i;
}
