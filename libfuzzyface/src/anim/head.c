/* The head model (head.h): the lexicon reader, the planning of movements from communicative
 * functions with expressivity, and the coarticulation of §4.2.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/head.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/csv.h"
#include "base/base.h"
#include "fuzzyface/data.h"

#define LEXICON_HEADER "kind,type,movement,activation,duration,cycles,keys"

struct fface_head_lexicon {
    size_t n, cap;
    fface_head_entry *entry;
};

static const char *const level_names[] = {"none", "weak", "medium", "strong"};

/* ---- The lexicon reader ---- */

static int parse_kind(const char *s, fface_cf_kind *kind)
{
    for (int k = FFACE_CF_TURN; k <= FFACE_CF_PAUSE; k++)
        if (strcmp(s, fface_cf_kind_name((fface_cf_kind)k)) == 0) {
            *kind = (fface_cf_kind)k;
            return 1;
        }
    return 0;
}

static int is_level(const char *s)
{
    for (size_t i = 0; i < sizeof level_names / sizeof *level_names; i++)
        if (strcmp(s, level_names[i]) == 0)
            return 1;
    return 0;
}

/* One key "t:hrx:hry:hrz". */
static int parse_pos(const base_csv *r, const char *tok, fface_head_pos *p, fface_error *err)
{
    double x[4];
    const char *s = tok;
    for (int i = 0; i < 4; i++) {
        char *end;
        x[i] = strtod(s, &end);
        if (end == s || !isfinite(x[i]) || (i < 3 ? *end != ':' : *end != '\0'))
            return fface_error_set(err, FFACE_EPARSE, r->name, r->line, 0,
                                   "key '%.40s' is not t:hrx:hry:hrz (four finite numbers)", tok);
        s = end + 1;
    }
    p->t = x[0];
    for (int i = 0; i < 3; i++) {
        if (fabs(x[i + 1]) > FFACE_HEAD_ROT_MAX)
            return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "key '%.40s': rotation beyond +-%g",
                                   tok, FFACE_HEAD_ROT_MAX);
        p->rv[i] = x[i + 1];
    }
    return FFACE_OK;
}

static int parse_keys(const base_csv *r, const char *field, fface_head_entry *e, fface_error *err)
{
    char buf[BASE_CSV_LINE_MAX + 1];
    snprintf(buf, sizeof buf, "%s", field);
    e->npos = 0;
    for (char *save = NULL, *tok = strtok_r(buf, " \t", &save); tok; tok = strtok_r(NULL, " \t", &save)) {
        if (e->npos == FFACE_HEAD_MAX_KEYS)
            return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "more than %d keys", FFACE_HEAD_MAX_KEYS);
        fface_head_pos *p = &e->pos[e->npos];
        int rc = parse_pos(r, tok, p, err);
        if (rc)
            return rc;
        if (!(p->t > 0 && p->t < e->duration))
            return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0,
                                   "key time %g outside (0, duration %g)", p->t, e->duration);
        if (e->npos && p->t <= e->pos[e->npos - 1].t)
            return fface_error_set(err, FFACE_EINVAL, r->name, r->line, 0, "key times not increasing (%g after %g)",
                                   p->t, e->pos[e->npos - 1].t);
        e->npos++;
    }
    if (e->npos == 0)
        return fface_error_set(err, FFACE_EINVAL, r->name, r->line, 0, "a movement needs at least one key");
    return FFACE_OK;
}

static int copy_name(const base_csv *r, const char *s, char *dst, size_t n, const char *what, fface_error *err)
{
    if (*s == '\0' || strlen(s) >= n)
        return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "%s must have 1 to %zu characters", what,
                               n - 1);
    memcpy(dst, s, strlen(s) + 1);
    return FFACE_OK;
}

static int parse_entry(const base_csv *r, fface_head_entry *e, fface_error *err)
{
    memset(e, 0, sizeof *e);
    e->line = r->line;
    if (r->nfields != 7)
        return fface_error_set(err, FFACE_EPARSE, r->name, r->line, 0, "expected 7 fields (" LEXICON_HEADER "), got %d",
                               r->nfields);
    if (!parse_kind(r->field[0], &e->kind))
        return fface_error_set(err, FFACE_ENOTFOUND, r->name, r->line, 0, "unknown function kind '%.40s'", r->field[0]);
    int rc = copy_name(r, r->field[1], e->type, sizeof e->type, "type", err);
    if (!rc && e->kind == FFACE_CF_EMPHASIS && strcmp(e->type, "*") != 0 && !is_level(e->type))
        rc = fface_error_set(err, FFACE_ENOTFOUND, r->name, r->line, 0,
                             "emphasis type '%s' is not a level (none, weak, medium, strong, *)", e->type);
    if (!rc)
        rc = copy_name(r, r->field[2], e->movement, sizeof e->movement, "movement", err);
    double cycles = 0;
    if (!rc)
        rc = base_csv_number(r, 3, "activation", &e->activation, err);
    if (!rc)
        rc = base_csv_number(r, 4, "duration", &e->duration, err);
    if (!rc)
        rc = base_csv_number(r, 5, "cycles", &cycles, err);
    if (rc)
        return rc;
    if (e->activation < 0 || e->activation > 1)
        return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "activation %g outside [0, 1]", e->activation);
    if (!(e->duration > 0 && e->duration <= FFACE_HEAD_DURATION_MAX))
        return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "duration %g outside (0, %g] s", e->duration,
                               FFACE_HEAD_DURATION_MAX);
    if (cycles != floor(cycles) || cycles < 1 || cycles > FFACE_HEAD_MAX_CYCLES)
        return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "cycles %g is not an integer in 1..%d", cycles,
                               FFACE_HEAD_MAX_CYCLES);
    e->cycles = (int)cycles;
    return parse_keys(r, r->field[6], e, err);
}

static int add_entry(fface_head_lexicon *lex, const fface_head_entry *e, const char *name, fface_error *err)
{
    for (size_t i = 0; i < lex->n; i++)
        if (lex->entry[i].kind == e->kind && strcmp(lex->entry[i].type, e->type) == 0)
            return fface_error_set(err, FFACE_EDUP, name, e->line, 0, "%s '%s' already given on line %ld",
                                   fface_cf_kind_name(e->kind), e->type, lex->entry[i].line);
    if (BASE_GROW(lex->entry, lex->cap, lex->n))
        return fface_error_set(err, FFACE_ENOMEM, name, e->line, 0, "out of memory");
    lex->entry[lex->n++] = *e;
    return FFACE_OK;
}

static int read_lexicon(base_csv *r, fface_head_lexicon *lex, fface_error *err)
{
    int got, rc = base_csv_header(r, LEXICON_HEADER, err);
    if (rc)
        return rc;
    fface_head_entry e;
    while (!(rc = base_csv_next(r, &got, err)) && got) {
        if ((rc = parse_entry(r, &e, err)) || (rc = add_entry(lex, &e, r->name, err)))
            return rc;
    }
    return rc;
}

int fface_head_lexicon_parse(const char *data, size_t len, const char *name, fface_head_lexicon **out,
                             fface_error *err)
{
    *out = NULL;
    fface_head_lexicon *lex = calloc(1, sizeof *lex);
    if (!lex)
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    base_csv *r = malloc(sizeof *r);
    if (!r) {
        free(lex);
        return fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    }
    base_csv_init(r, data, len, name);
    int rc = read_lexicon(r, lex, err);
    free(r);
    return BASE_HAND_OVER(rc, out, lex, fface_head_lexicon_free);
}

BASE_DEFINE_LOAD(fface_head_lexicon_load, fface_head_lexicon, fface_head_lexicon_parse, BASE_CSV_FILE_MAX)

BASE_DEFINE_LOAD_BUNDLED(fface_head_lexicon_load_bundled, fface_head_lexicon, fface_head_lexicon_load,
                         "datasets/anim/head_lexicon.csv")

void fface_head_lexicon_free(fface_head_lexicon *lex)
{
    if (lex)
        BASE_FREE(lex->entry, lex);
}

size_t fface_head_lexicon_count(const fface_head_lexicon *lex)
{
    return lex ? lex->n : 0;
}

const fface_head_entry *fface_head_lexicon_entry(const fface_head_lexicon *lex, size_t i)
{
    return lex && i < lex->n ? &lex->entry[i] : NULL;
}

const fface_head_entry *fface_head_lexicon_find(const fface_head_lexicon *lex, const fface_cf *cf)
{
    if (!lex || !cf)
        return NULL;
    const char *type = cf->type;
    if (cf->kind == FFACE_CF_EMPHASIS)
        type = (unsigned)cf->level < 4 ? level_names[cf->level] : "none";
    const fface_head_entry *any = NULL;
    for (size_t i = 0; i < lex->n; i++) {
        const fface_head_entry *e = &lex->entry[i];
        if (e->kind != cf->kind)
            continue;
        if (strcmp(e->type, type) == 0)
            return e;
        if (strcmp(e->type, "*") == 0)
            any = e;
    }
    return any;
}

/* ---- Planning ---- */

void fface_head_opts_default(fface_head_opts *opts)
{
    opts->coarticulation = 1;
    opts->threshold = 0.2;
    opts->gap = FFACE_GAP_REST;
}

/* A candidate movement with what is needed to make its keys. */
typedef struct candidate {
    fface_head_move move;
    const fface_head_entry *entry;
    fface_expressivity expr;
} candidate;

static void candidate_init(candidate *c, const fface_cf *cf, size_t index, const fface_head_entry *e)
{
    memset(c, 0, sizeof *c);
    c->entry = e;
    c->expr = cf->expr;
    fface_head_move *m = &c->move;
    snprintf(m->movement, sizeof m->movement, "%s", e->movement);
    m->cf = index;
    m->line = cf->line;
    m->activation = e->activation;
    m->cycles = fface_expressivity_repetitions(&cf->expr, e->cycles);
    if (m->cycles > FFACE_HEAD_MAX_CYCLES)
        m->cycles = FFACE_HEAD_MAX_CYCLES;
    m->amplitude = fface_expressivity_amplitude(&cf->expr) * cf->intensity;
    m->speed = fface_expressivity_duration(&cf->expr);
    double lead = cf->kind == FFACE_CF_EMPHASIS ? e->pos[0].t * m->speed : 0;
    double anchor = cf->kind == FFACE_CF_EMPHASIS ? cf->accent : cf->start;
    m->start = anchor - lead < 0 ? 0 : anchor - lead;
    m->end = m->start + m->cycles * e->duration * m->speed;
    m->first = m->start + e->pos[0].t * m->speed;
    m->last = m->start + ((m->cycles - 1) * e->duration + e->pos[e->npos - 1].t) * m->speed;
}

/* Keep one movement at a time: sorted by start, an overlap keeps the higher activation. */
static size_t select_moves(candidate *c, size_t n, size_t *dropped)
{
    size_t kept = 0;
    for (size_t i = 0; i < n; i++) {
        if (kept && c[i].move.start < c[kept - 1].move.end) {
            (*dropped)++;
            if (c[i].move.activation > c[kept - 1].move.activation)
                c[kept - 1] = c[i];
            continue;
        }
        c[kept++] = c[i];
    }
    return kept;
}

static int cmp_start(const void *a, const void *b)
{
    const candidate *x = a, *y = b;
    if (x->move.start != y->move.start)
        return x->move.start < y->move.start ? -1 : 1;
    return x->move.cf < y->move.cf ? -1 : x->move.cf > y->move.cf;
}

static double gap_between(const fface_head_move *a, const fface_head_move *b, fface_gap_kind kind)
{
    return kind == FFACE_GAP_PAPER ? b->first - a->last : b->start - a->end;
}

static void mark_joins(candidate *c, size_t n, const fface_head_opts *o, size_t *deleted)
{
    if (!o->coarticulation)
        return;
    for (size_t i = 0; i + 1 < n; i++) {
        double f1 = fface_expressivity_fluidity(&c[i].expr), f2 = fface_expressivity_fluidity(&c[i + 1].expr);
        double threshold = o->threshold * (f1 > f2 ? f1 : f2);
        if (gap_between(&c[i].move, &c[i + 1].move, o->gap) < threshold) {
            c[i].move.joined_next = c[i + 1].move.joined_prev = 1;
            *deleted += 2;
        }
    }
}

static int add_key(fface_keytrack *tr, double t, const fface_tcb *tcb, int owner, int role, const double *rv)
{
    fface_key k = {.t = t, .tcb = *tcb, .owner = owner, .role = role};
    return fface_keytrack_add(tr, &k, rv);
}

/* The keys of one movement: rest, the positions of every cycle (with overshoot and settle keys for
 * PWR > 0), rest; the rest keys of a join are left out. */
static int emit_move(fface_keytrack *tr, const candidate *c, int owner)
{
    static const double rest[3] = {0, 0, 0};
    const fface_head_move *m = &c->move;
    const fface_head_entry *e = c->entry;
    fface_tcb tcb = fface_expressivity_tcb(&c->expr);
    double over = fface_expressivity_overshoot(&c->expr);
    int rc = m->joined_prev ? 0 : add_key(tr, m->start, &tcb, owner, FFACE_KEY_REST, rest);
    for (int cyc = 0; !rc && cyc < m->cycles; cyc++)
        for (size_t k = 0; !rc && k < e->npos; k++) {
            double t = m->start + (cyc * e->duration + e->pos[k].t) * m->speed;
            double next_off = k + 1 < e->npos ? e->pos[k + 1].t : e->duration + (cyc + 1 < m->cycles ? e->pos[0].t : 0);
            double next = m->start + (cyc * e->duration + next_off) * m->speed;
            double rv[3], peak[3];
            for (int a = 0; a < 3; a++) {
                rv[a] = e->pos[k].rv[a] * m->amplitude;
                peak[a] = rv[a] * (1 + over);
            }
            rc = add_key(tr, t, &tcb, owner, FFACE_KEY_TARGET, over > 0 ? peak : rv);
            if (!rc && over > 0)   /* settle on the target a quarter of the way to the next key */
                rc = add_key(tr, t + 0.25 * (next - t), &tcb, owner, FFACE_KEY_SETTLE, rv);
        }
    if (!rc && !m->joined_next)
        rc = add_key(tr, m->end, &tcb, owner, FFACE_KEY_REST, rest);
    return rc;
}

static int plan_alloc(fface_head_plan **out, size_t n)
{
    fface_head_plan *p = calloc(1, sizeof *p);
    if (!p)
        return FFACE_ENOMEM;
    p->move = calloc(n ? n : 1, sizeof *p->move);
    p->track = fface_keytrack_alloc(3);
    if (!p->move || !p->track) {
        fface_head_plan_free(p);
        return FFACE_ENOMEM;
    }
    *out = p;
    return FFACE_OK;
}

static int build(fface_head_plan *p, candidate *c, size_t n, const fface_head_opts *o)
{
    qsort(c, n, sizeof *c, cmp_start);
    n = select_moves(c, n, &p->dropped_overlap);
    mark_joins(c, n, o, &p->deleted);
    for (size_t i = 0; i < n; i++) {
        int rc = emit_move(p->track, &c[i], (int)i);
        if (rc)
            return rc;
        p->move[i] = c[i].move;
    }
    p->n = n;
    return fface_keytrack_prepare(p->track);
}

int fface_head_plan_compute(const fface_cf_list *list, const fface_head_lexicon *lex, const fface_head_opts *opts,
                            fface_head_plan **out, fface_error *err)
{
    fface_head_opts def;
    if (!opts) {
        fface_head_opts_default(&def);
        opts = &def;
    }
    if (!list || !lex || !out || (list->n && !list->items) || !(opts->threshold >= 0) || !isfinite(opts->threshold))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "head plan: NULL argument or bad threshold");
    *out = NULL;
    candidate *c = malloc((list->n ? list->n : 1) * sizeof *c);
    fface_head_plan *p = NULL;
    if (!c || plan_alloc(&p, list->n)) {
        free(c);
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    }
    size_t nc = 0;
    for (size_t i = 0; i < list->n; i++) {
        const fface_head_entry *e = fface_head_lexicon_find(lex, &list->items[i]);
        if (!e)
            continue;
        if (!fface_expressivity_active(&list->items[i].expr, e->activation)) {
            p->dropped_oac++;
            continue;
        }
        candidate_init(&c[nc++], &list->items[i], i, e);
    }
    int rc = build(p, c, nc, opts);
    free(c);
    if (rc) {
        fface_head_plan_free(p);
        return fface_error_set(err, rc, NULL, 0, 0, "head plan: %s", fface_strerror(rc));
    }
    *out = p;
    return FFACE_OK;
}

void fface_head_plan_free(fface_head_plan *plan)
{
    if (!plan)
        return;
    free(plan->move);
    fface_keytrack_free(plan->track);
    free(plan);
}
