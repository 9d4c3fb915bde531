/* The BML realiser (bml.h): the parameter files, sync references resolved (with cycle detection),
 * open sync points placed along each kind's default profile, one keyframe track per behaviour (or
 * per ff:track), and the sampling into FAP frames.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/bml.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "anim_xml.h"
#include "base/csv.h"
#include "fuzzyface/anim/affect.h"
#include "fuzzyface/anim/plan.h"
#include "fuzzyface/data.h"
#include "base/base.h"

#define DIM (FFACE_NFAPS + 1)
#define MAX_HEAD_KEYS 8
#define MAX_LEXEMES 128
#define MAX_LEXEME_AUS 8
#define MAX_CHAIN 1000    /* behaviours in one chain of references */
#define SQRT1_2 0.70710678118654752440
#define PI 3.14159265358979323846

/* ==== Parameters ==== */

typedef struct head_lexeme {
    char name[32];
    int axis;                     /* 0, 1, 2: FAP 48, 49, 50 */
    double amplitude;
    int hold;
    size_t nkeys;
    double frac[MAX_HEAD_KEYS], factor[MAX_HEAD_KEYS];
} head_lexeme;

typedef struct face_lexeme {
    char name[FFACE_BML_NAME];
    int is_expression;
    char value[FFACE_BML_NAME];
} face_lexeme;

struct fface_bml_params {
    double head_prepare, head_cycle, face_attack, face_release, face_duration, gaze_shift, gaze_duration,
        gaze_head_share;
    size_t nhead, nface;
    head_lexeme head[16];
    face_lexeme face[MAX_LEXEMES];
};

static int load_csv(const char *relative, char **data, size_t *len, char *path, size_t n, fface_error *err)
{
    if (fface_data_path(relative, path, n)) return fface_error_set(err, FFACE_ERANGE, relative, 0, 0, "data path too long");
    return base_csv_slurp(path, data, len, err);
}

static int read_realiser(fface_bml_params *p, base_csv *r, fface_error *err)
{
    static const struct { const char *name; size_t off; double lo, hi; } names[] = {
        {"head_prepare", offsetof(fface_bml_params, head_prepare), 0, 10},
        {"head_cycle", offsetof(fface_bml_params, head_cycle), 0.05, 10},
        {"face_attack", offsetof(fface_bml_params, face_attack), 0, 10},
        {"face_release", offsetof(fface_bml_params, face_release), 0, 10},
        {"face_duration", offsetof(fface_bml_params, face_duration), 0.01, 60},
        {"gaze_shift", offsetof(fface_bml_params, gaze_shift), 0, 10},
        {"gaze_duration", offsetof(fface_bml_params, gaze_duration), 0.01, 60},
        {"gaze_head_share", offsetof(fface_bml_params, gaze_head_share), 0, 1}};
    enum { N = sizeof names / sizeof *names };
    int seen[N] = {0}, got, rc = base_csv_header(r, "name,value", err);
    while (!rc && !(rc = base_csv_next(r, &got, err)) && got) {
        size_t i = 0;
        while (i < N && (r->nfields < 1 || strcmp(r->field[0], names[i].name))) i++;
        double x;
        if (r->nfields != 2 || i == N)
            return fface_error_set(err, FFACE_EPARSE, r->name, r->line, 0, "expected a known name and a value");
        if ((rc = base_csv_number(r, 1, names[i].name, &x, err))) return rc;
        if (x < names[i].lo || x > names[i].hi || seen[i]++)
            return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "%s: %g outside [%g, %g] or given twice",
                                   names[i].name, x, names[i].lo, names[i].hi);
        *(double *)((char *)p + names[i].off) = x;
    }
    for (size_t i = 0; !rc && i < N; i++)
        if (!seen[i]) rc = fface_error_set(err, FFACE_EINVAL, r->name, 0, 0, "no %s", names[i].name);
    if (!rc && p->face_attack + p->face_release > p->face_duration)
        rc = fface_error_set(err, FFACE_EINVAL, r->name, 0, 0, "face_attack + face_release exceed face_duration");
    if (!rc && 2 * p->gaze_shift > p->gaze_duration)
        rc = fface_error_set(err, FFACE_EINVAL, r->name, 0, 0, "2 gaze_shift exceed gaze_duration");
    return rc;
}

static int head_keys(head_lexeme *h, const base_csv *r, fface_error *err)
{
    char buf[BASE_CSV_LINE_MAX + 1];
    snprintf(buf, sizeof buf, "%s", r->field[4]);
    char *save = NULL;
    double last = 0;
    for (char *tok = strtok_r(buf, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
        double f, k;
        char tail;
        if (h->nkeys >= MAX_HEAD_KEYS || sscanf(tok, "%lf:%lf%c", &f, &k, &tail) != 2 || !(f > last) || f > 1 ||
            fabs(k) > 1)
            return fface_error_set(err, FFACE_EPARSE, r->name, r->line, 0,
                                   "keys: '%s' is not fraction:factor (fractions increasing in (0, 1], |factor| <= 1, "
                                   "at most %d)", tok, MAX_HEAD_KEYS);
        last = f;
        h->frac[h->nkeys] = f;
        h->factor[h->nkeys++] = k;
    }
    if (!h->hold && h->nkeys == 0)
        return fface_error_set(err, FFACE_EINVAL, r->name, r->line, 0, "a movement that is not held needs keys");
    return FFACE_OK;
}

static int read_head(fface_bml_params *p, base_csv *r, fface_error *err)
{
    int got, rc = base_csv_header(r, "lexeme,fap,amplitude,hold,keys", err);
    while (!rc && !(rc = base_csv_next(r, &got, err)) && got) {
        double fap, hold;
        head_lexeme *h = &p->head[p->nhead];
        memset(h, 0, sizeof *h);
        if (r->nfields != 5 || p->nhead >= sizeof p->head / sizeof *p->head || strlen(r->field[0]) >= sizeof h->name)
            return fface_error_set(err, FFACE_EPARSE, r->name, r->line, 0, "expected 5 fields (at most 16 rows)");
        snprintf(h->name, sizeof h->name, "%s", r->field[0]);
        if ((rc = base_csv_number(r, 1, "fap", &fap, err)) || (rc = base_csv_number(r, 2, "amplitude", &h->amplitude, err)) ||
            (rc = base_csv_number(r, 3, "hold", &hold, err)))
            return rc;
        if ((fap != 48 && fap != 49 && fap != 50) || fabs(h->amplitude) > 100000 || (hold != 0 && hold != 1))
            return fface_error_set(err, FFACE_ERANGE, r->name, r->line, 0, "fap 48, 49 or 50; |amplitude| <= 100000; hold 0 or 1");
        h->axis = (int)fap - 48;
        h->hold = (int)hold;
        if ((rc = head_keys(h, r, err))) return rc;
        p->nhead++;
    }
    return rc;
}

/* The activations of a lexeme made of AUs ("1L 2L": AU1 and AU2 on the left, intensity 1) into
 * acts (may be NULL: only checked); -1 when a token is not an AU number with an optional L or R. */
static int lexeme_aus(const face_lexeme *f, fface_au_act acts[MAX_LEXEME_AUS], size_t *n)
{
    char buf[FFACE_BML_NAME], *save = NULL;
    size_t k = 0;
    snprintf(buf, sizeof buf, "%s", f->value);
    for (char *tok = strtok_r(buf, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
        char *end;
        long au = strtol(tok, &end, 10);
        fface_side side = *end == 'L' ? FFACE_SIDE_LEFT : *end == 'R' ? FFACE_SIDE_RIGHT : FFACE_SIDE_BOTH;
        if (!isdigit((unsigned char)tok[0]) || au < 1 || au > 99 || (*end && (end[1] || side == FFACE_SIDE_BOTH)) ||
            k >= MAX_LEXEME_AUS)
            return -1;
        if (acts) {
            snprintf(acts[k].name, sizeof acts[k].name, "AU%ld", au);
            acts[k].intensity = 1;
            acts[k].side = side;
        }
        k++;
    }
    if (n) *n = k;
    return k ? 0 : -1;
}

static int read_lexemes(fface_bml_params *p, base_csv *r, fface_error *err)
{
    int got, rc = base_csv_header(r, "lexeme,kind,value", err);
    while (!rc && !(rc = base_csv_next(r, &got, err)) && got) {
        face_lexeme *f = &p->face[p->nface];
        if (r->nfields != 3 || p->nface >= MAX_LEXEMES || strlen(r->field[0]) >= sizeof f->name ||
            strlen(r->field[2]) >= sizeof f->value || (strcmp(r->field[1], "aus") && strcmp(r->field[1], "expression")))
            return fface_error_set(err, FFACE_EPARSE, r->name, r->line, 0,
                                   "expected lexeme,kind (aus or expression),value (at most %d rows)", MAX_LEXEMES);
        snprintf(f->name, sizeof f->name, "%s", r->field[0]);
        snprintf(f->value, sizeof f->value, "%s", r->field[2]);
        f->is_expression = !strcmp(r->field[1], "expression");
        if (!f->is_expression && lexeme_aus(f, NULL, NULL))
            return fface_error_set(err, FFACE_EPARSE, r->name, r->line, 0,
                                   "lexeme %s: '%s' is not AUs separated by blanks (FACS numbers 1..99, L or R "
                                   "for one side, at most %d)", f->name, f->value, MAX_LEXEME_AUS);
        p->nface++;
    }
    return rc;
}

int fface_bml_params_load_bundled(fface_bml_params **out, fface_error *err)
{
    *out = NULL;
    fface_bml_params *p = calloc(1, sizeof *p);
    base_csv *r = malloc(sizeof *r);
    int rc = p && r ? FFACE_OK : fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    static const char *const files[] = {"datasets/bml/realiser.csv", "datasets/bml/head.csv", "datasets/bml/lexemes.csv"};
    int (*const readers[])(fface_bml_params *, base_csv *, fface_error *) = {read_realiser, read_head, read_lexemes};
    for (int i = 0; i < 3 && !rc; i++) {
        char *data, path[4096];
        size_t len;
        if ((rc = load_csv(files[i], &data, &len, path, sizeof path, err))) break;
        base_csv_init(r, data, len, path);
        rc = readers[i](p, r, err);
        free(data);
    }
    free(r);
    return BASE_HAND_OVER(rc, out, p, free);
}

void fface_bml_params_free(fface_bml_params *p) { free(p); }

void fface_bml_opts_default(fface_bml_opts *opts)
{
    memset(opts, 0, sizeof *opts);
    opts->fps = 25;
    fface_complex_opts_default(&opts->complex_opts);
}

/* ==== Sync resolution ==== */

typedef struct resolver {
    fface_bml_doc *d;
    const fface_speech *sp;
    const fface_bml_params *p;
    unsigned char *state;                   /* per behaviour: 0 new, 1 resolving, 2 done */
    unsigned char slot_state[FFACE_BML_NSYNC]; /* of the behaviour being resolved, for self references */
    size_t *stack;                          /* behaviours being resolved, for the cycle message */
    size_t depth;
    fface_error *err;
} resolver;

static double speech_end(const fface_speech *sp) { return sp && sp->nwords ? sp->word_end[sp->nwords - 1] : 0; }

static long find_behaviour(const fface_bml_doc *d, const char *id)
{
    for (size_t i = 0; i < d->n; i++)
        if (!strcmp(d->items[i].id, id)) return (long)i;
    return -1;
}

static int slot_of(fface_bml_kind kind, const char *name)
{
    for (int s = 0; s < FFACE_BML_NSYNC; s++) {
        const char *n = fface_bml_sync_name(kind, s);
        if (n && !strcmp(n, name)) return s;
    }
    return -1;
}

static int speech_time(resolver *rs, const fface_bml_behaviour *from, const char *attr, const char *sync, double *t)
{
    const fface_bml_doc *d = rs->d;
    if (!strcmp(sync, "start")) {
        *t = 0;
        return FFACE_OK;
    }
    if (!strcmp(sync, "end")) {
        *t = speech_end(rs->sp);
        return FFACE_OK;
    }
    for (size_t i = 0; i < d->npoints; i++)
        if (!strcmp(d->points[i].id, sync)) {
            size_t w = d->points[i].word;
            *t = rs->sp && w < rs->sp->nwords ? rs->sp->word_start[w] : speech_end(rs->sp);
            return FFACE_OK;
        }
    return fface_error_set(rs->err, FFACE_ENOTFOUND, d->name, from->line, 0,
                           "<%s id=\"%s\"> %s: speech '%s' has no sync point '%s'", fface_bml_kind_name(from->kind),
                           from->id, attr, d->speech_id, sync);
}

static int resolve_behaviour(resolver *rs, size_t i);
static int resolve_slot(resolver *rs, size_t i, int s);

/* The time a reference of behaviour i's sync slot s names. */
static int ref_time(resolver *rs, size_t i, int s, double *t)
{
    fface_bml_behaviour *b = &rs->d->items[i];
    const fface_bml_sync *y = &b->sync[s];
    const char *attr = fface_bml_sync_name(b->kind, s);
    char id[2 * FFACE_BML_NAME], sync[2 * FFACE_BML_NAME];
    if (!y->ref[0]) {
        *t = y->offset;
        return FFACE_OK;
    }
    fface__ref_split(y->ref, id, sync, sizeof id);   /* the reader accepted it: it splits */
    int rc;
    if (rs->d->speech_id[0] && !strcmp(id, rs->d->speech_id)) {
        rc = speech_time(rs, b, attr, sync, t);
    } else {
        long j = find_behaviour(rs->d, id);
        if (j < 0)
            return fface_error_set(rs->err, FFACE_ENOTFOUND, rs->d->name, b->line, 0,
                                   "<%s id=\"%s\"> %s '%s': no behaviour '%s' in this block (or one fuzzyface skips)",
                                   fface_bml_kind_name(b->kind), b->id, attr, y->ref, id);
        fface_bml_behaviour *c = &rs->d->items[j];
        int s2 = slot_of(c->kind, sync);
        if (s2 < 0)
            return fface_error_set(rs->err, FFACE_ENOTFOUND, rs->d->name, b->line, 0,
                                   "<%s id=\"%s\"> %s '%s': a %s has no sync point '%s'", fface_bml_kind_name(b->kind),
                                   b->id, attr, y->ref, fface_bml_kind_name(c->kind), sync);
        if ((size_t)j == i) {   /* its own sync point: it must be constrained itself */
            if (!b->sync[s2].set)
                return fface_error_set(rs->err, FFACE_EINVAL, rs->d->name, b->line, 0,
                                       "<%s id=\"%s\"> %s '%s' refers to its own sync point '%s', which nothing constrains",
                                       fface_bml_kind_name(b->kind), b->id, attr, y->ref, sync);
            rc = resolve_slot(rs, i, s2);
            *t = b->t[s2];
        } else {
            rc = resolve_behaviour(rs, (size_t)j);
            *t = c->t[s2];
        }
    }
    if (!rc) *t += y->offset;
    return rc;
}

static int resolve_slot(resolver *rs, size_t i, int s)
{
    fface_bml_behaviour *b = &rs->d->items[i];
    if (rs->slot_state[s] == 2) return FFACE_OK;
    if (rs->slot_state[s] == 1)
        return fface_error_set(rs->err, FFACE_EINVAL, rs->d->name, b->line, 0,
                               "<%s id=\"%s\"> circular sync references among its own sync points (at %s)",
                               fface_bml_kind_name(b->kind), b->id, fface_bml_sync_name(b->kind, s));
    rs->slot_state[s] = 1;
    int rc = ref_time(rs, i, s, &b->t[s]);
    rs->slot_state[s] = 2;
    return rc;
}

/* Default profile of a kind: seconds of each sync point from start, and which slots it has. */
static void profile(const fface_bml_behaviour *b, const fface_bml_params *p, double c[FFACE_BML_NSYNC])
{
    memset(c, 0, FFACE_BML_NSYNC * sizeof *c);
    if (b->kind == FFACE_BML_HEAD) {
        double cyc = p->head_cycle * b->repetition;
        c[FFACE_BML_READY] = c[FFACE_BML_STROKE_START] = p->head_prepare;
        c[FFACE_BML_STROKE] = p->head_prepare + cyc / 2;
        c[FFACE_BML_STROKE_END] = c[FFACE_BML_RELAX] = p->head_prepare + cyc;
        c[FFACE_BML_END] = 2 * p->head_prepare + cyc;
    } else if (b->kind == FFACE_BML_GAZE) {
        c[FFACE_BML_READY] = p->gaze_shift;
        c[FFACE_BML_RELAX] = p->gaze_duration - p->gaze_shift;
        c[FFACE_BML_END] = p->gaze_duration;
    } else {
        c[FFACE_BML_READY] = p->face_attack;
        c[FFACE_BML_RELAX] = p->face_duration - p->face_release;
        c[FFACE_BML_END] = p->face_duration;
    }
}

/* Open sync points along the profile: between two constrained ones in proportion, before the
 * first or after the last at the profile's distances (an open start never before 0). */
static void fill_open(fface_bml_behaviour *b, const double c[FFACE_BML_NSYNC], unsigned char anchor[FFACE_BML_NSYNC])
{
    int slots[FFACE_BML_NSYNC], n = 0;
    for (int s = 0; s < FFACE_BML_NSYNC; s++)
        if (fface_bml_sync_name(b->kind, s)) slots[n++] = s;
    for (int pass = 0; pass < 2; pass++) {
        for (int k = 0; k < n; k++) {
            int s = slots[k], lo = -1, hi = -1;
            if (anchor[s]) continue;
            for (int q = k - 1; q >= 0 && lo < 0; q--) if (anchor[slots[q]]) lo = slots[q];
            for (int q = k + 1; q < n && hi < 0; q++) if (anchor[slots[q]]) hi = slots[q];
            if (lo >= 0 && hi >= 0)
                b->t[s] = c[hi] > c[lo] ? b->t[lo] + (c[s] - c[lo]) * (b->t[hi] - b->t[lo]) / (c[hi] - c[lo]) : b->t[lo];
            else if (lo >= 0) b->t[s] = b->t[lo] + c[s] - c[lo];
            else if (hi >= 0) b->t[s] = b->t[hi] - (c[hi] - c[s]);
            else b->t[s] = c[s];
        }
        if (pass == 0 && !anchor[FFACE_BML_START] && b->t[FFACE_BML_START] < 0) {
            b->t[FFACE_BML_START] = 0;   /* an open start the profile puts before 0: at 0, then again */
            anchor[FFACE_BML_START] = 1;
            continue;
        }
        break;
    }
}

/* Sync points in their order: the constrained ones first (so the message names what the document
 * wrote), then all. */
static int check_order(resolver *rs, const fface_bml_behaviour *b, const unsigned char *anchor, int all)
{
    int prev = -1;
    for (int s = 0; s < FFACE_BML_NSYNC; s++) {
        if (!fface_bml_sync_name(b->kind, s) || (!all && !anchor[s])) continue;
        if (b->t[s] < 0 || !isfinite(b->t[s]))
            return fface_error_set(rs->err, FFACE_EINVAL, rs->d->name, b->line, 0, "<%s id=\"%s\"> %s is at %g s, before 0",
                                   fface_bml_kind_name(b->kind), b->id, fface_bml_sync_name(b->kind, s), b->t[s]);
        if (prev >= 0 && b->t[s] < b->t[prev])
            return fface_error_set(rs->err, FFACE_EINVAL, rs->d->name, b->line, 0,
                                   "<%s id=\"%s\"> %s (%g s) comes before %s (%g s): a negative duration",
                                   fface_bml_kind_name(b->kind), b->id, fface_bml_sync_name(b->kind, s), b->t[s],
                                   fface_bml_sync_name(b->kind, prev), b->t[prev]);
        prev = s;
    }
    return FFACE_OK;
}

static int cycle_error(resolver *rs, size_t i)
{
    char chain[400] = "";
    size_t k = 0;
    while (k < rs->depth && rs->stack[k] != i) k++;
    for (size_t q = k; q < rs->depth; q++) {
        size_t len = strlen(chain);
        snprintf(chain + len, sizeof chain - len, "%s -> ", rs->d->items[rs->stack[q]].id);
    }
    size_t len = strlen(chain);
    snprintf(chain + len, sizeof chain - len, "%s", rs->d->items[i].id);
    const fface_bml_behaviour *b = &rs->d->items[rs->stack[rs->depth - 1]];
    return fface_error_set(rs->err, FFACE_EINVAL, rs->d->name, b->line, 0, "circular sync references: %s", chain);
}

static int resolve_behaviour(resolver *rs, size_t i)
{
    if (rs->state[i] == 2) return FFACE_OK;
    if (rs->state[i] == 1) return cycle_error(rs, i);
    fface_bml_behaviour *b = &rs->d->items[i];
    if (rs->depth >= MAX_CHAIN)   /* the recursion is as deep as the chain: bound the stack */
        return fface_error_set(rs->err, FFACE_ERANGE, rs->d->name, b->line, 0,
                               "<%s id=\"%s\">: a chain of more than %d sync references", fface_bml_kind_name(b->kind),
                               b->id, MAX_CHAIN);
    rs->state[i] = 1;
    rs->stack[rs->depth++] = i;
    unsigned char saved[FFACE_BML_NSYNC], anchor[FFACE_BML_NSYNC] = {0};
    memcpy(saved, rs->slot_state, sizeof saved);
    memset(rs->slot_state, 0, sizeof rs->slot_state);
    int rc = FFACE_OK;
    for (int s = 0; s < FFACE_BML_NSYNC && !rc; s++)
        if (b->sync[s].set && fface_bml_sync_name(b->kind, s)) {
            rc = resolve_slot(rs, i, s);
            anchor[s] = 1;
        }
    memcpy(rs->slot_state, saved, sizeof saved);
    if (!rc) {
        double c[FFACE_BML_NSYNC];
        profile(b, rs->p, c);
        unsigned char constrained[FFACE_BML_NSYNC];
        memcpy(constrained, anchor, sizeof constrained);
        fill_open(b, c, anchor);
        rc = check_order(rs, b, constrained, 0);
        if (!rc) rc = check_order(rs, b, constrained, 1);
    }
    rs->depth--;
    rs->state[i] = 2;
    return rc;
}

/* ==== Tracks ==== */

typedef struct builder {
    fface_bml_realised *r;
    const fface_bml_doc *d;
    const fface_bml_opts *o;
    const fface_bml_params *p;
    fface_complex_workspace *ws;
    fface_complex_result *res;
    const fface_aulib *aus;        /* opts->aus, or own_aus once a block needs it */
    fface_aulib *own_aus;
    fface_error *err;
} builder;

static int add_track(builder *bd, fface_keytrack *tr, int is_face, size_t behaviour)
{
    fface_bml_realised *r = bd->r;
    fface_keytrack **t = realloc(r->tracks, (r->ntracks + 1) * sizeof *t);
    int *f = t ? realloc(r->track_is_face, (r->ntracks + 1) * sizeof *f) : NULL;
    if (t) r->tracks = t;
    if (f) r->track_is_face = f;
    if (!t || !f) {
        fface_keytrack_free(tr);
        return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    }
    if (bd->r->behaviour_track[behaviour] < 0) bd->r->behaviour_track[behaviour] = (long)r->ntracks;
    r->tracks[r->ntracks] = tr;
    r->track_is_face[r->ntracks++] = is_face;
    return FFACE_OK;
}

static int key(fface_keytrack *tr, double t, int role, const double *v)
{
    fface_key k = {.t = t, .role = role, .owner = 0};
    return fface_keytrack_add(tr, &k, v);
}

/* A plateau over behaviour b: rest at start, v from ready to relax, rest again at end. */
static int plateau_keys(fface_keytrack *tr, const fface_bml_behaviour *b, const double *rest, const double *v)
{
    int rc = key(tr, b->t[FFACE_BML_START], FFACE_KEY_REST, rest);
    if (!rc) rc = key(tr, b->t[FFACE_BML_READY], FFACE_KEY_TARGET, v);
    if (!rc) rc = key(tr, b->t[FFACE_BML_RELAX], FFACE_KEY_TARGET, v);
    return rc ? rc : key(tr, b->t[FFACE_BML_END], FFACE_KEY_REST, rest);
}

static const head_lexeme *find_head(const fface_bml_params *p, const char *name)
{
    for (size_t i = 0; i < p->nhead; i++)
        if (!strcmp(p->head[i].name, name)) return &p->head[i];
    return NULL;
}

/* A head movement of head.csv: rest at start, the cycles (or the held position) between ready and
 * relax, rest at end. */
static int head_track(builder *bd, const fface_bml_behaviour *b)
{
    const head_lexeme *h = find_head(bd->p, b->lexeme);
    if (!h)
        return fface_error_set(bd->err, FFACE_ENOTFOUND, bd->d->name, b->line, 0, "<head id=\"%s\"> lexeme '%s' is not in head.csv",
                               b->id, b->lexeme);
    fface_keytrack *tr = fface_keytrack_alloc(3);
    if (!tr) return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    double v[3] = {0, 0, 0}, a = h->amplitude * b->amount;
    double t0 = b->t[FFACE_BML_READY], t1 = b->t[FFACE_BML_RELAX];
    int rc = key(tr, b->t[FFACE_BML_START], FFACE_KEY_REST, v);
    if (h->hold) {
        v[h->axis] = a;
        if (!rc) rc = key(tr, t0, FFACE_KEY_TARGET, v);
        if (!rc) rc = key(tr, t1, FFACE_KEY_TARGET, v);
    } else {
        double cyc = (t1 - t0) / b->repetition;
        for (int c = 0; c < b->repetition && !rc; c++)
            for (size_t k = 0; k < h->nkeys && !rc; k++) {
                v[h->axis] = a * h->factor[k];
                rc = key(tr, t0 + (c + h->frac[k]) * cyc, FFACE_KEY_TARGET, v);
            }
    }
    v[h->axis] = 0;
    if (!rc) rc = key(tr, b->t[FFACE_BML_END], FFACE_KEY_REST, v);
    if (rc) {
        fface_keytrack_free(tr);
        return fface_error_set(bd->err, rc, bd->d->name, b->line, 0, "<head id=\"%s\"> keys: %s", b->id, fface_strerror(rc));
    }
    return add_track(bd, tr, 0, (size_t)(b - bd->d->items));
}

/* Apex values of an expression of the library or a complex affect, FAP-indexed. */
static int apex_of(builder *bd, const fface_bml_behaviour *b, const char *name, double apex[DIM])
{
    const fface_library *lib = bd->o->library;
    const fface_expr *e = NULL;
    fface_apml_affect_kind kind;
    char x[64], y[64], norm[64];
    fface_error perr;
    int rc = FFACE_OK;
    if (!strncmp(name, "complex:", 8)) {
        if ((rc = fface_apml_affect_parse(name, &kind, x, y, norm, &perr)))
            return fface_error_set(bd->err, rc, bd->d->name, b->line, 0, "<faceLexeme id=\"%s\"> %s", b->id, perr.message);
        const fface_expr *ex = fface_library_find(lib, x), *ey = kind == FFACE_APML_AFFECT_MASKED ? fface_library_find(lib, y) : NULL;
        if (!ex || (kind == FFACE_APML_AFFECT_MASKED && !ey))
            return fface_error_set(bd->err, FFACE_ENOTFOUND, bd->d->name, b->line, 0,
                                   "<faceLexeme id=\"%s\"> lexeme '%s': no expression '%s' in the library", b->id, name,
                                   ex ? y : x);
        if (!bd->o->complex)
            return fface_error_set(bd->err, FFACE_EINVAL, bd->d->name, b->line, 0, "lexeme '%s' needs the complex module", name);
        if (!bd->ws && !(bd->ws = fface_complex_workspace_alloc(bd->o->complex)))
            return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
        const fface_complex_opts *co = &bd->o->complex_opts;
        rc = kind == FFACE_APML_AFFECT_MASKED ? fface_complex_masked(bd->o->complex, ex, ey, co, bd->ws, bd->res, bd->err)
             : kind == FFACE_APML_AFFECT_FAKE ? fface_complex_fake(bd->o->complex, ex, co, bd->ws, bd->res, bd->err)
                                              : fface_complex_inhibited(bd->o->complex, ex, co, bd->ws, bd->res, bd->err);
        if (rc) return rc;
        e = &bd->res->expr;
    } else if (!(e = fface_library_find(lib, name))) {
        return fface_error_set(bd->err, FFACE_ENOTFOUND, bd->d->name, b->line, 0,
                               "<faceLexeme id=\"%s\"> lexeme '%s' is neither in lexemes.csv nor an expression of the library %s",
                               b->id, name, lib->name ? lib->name : "");
    }
    memset(apex, 0, DIM * sizeof *apex);
    for (size_t i = 0; i < e->n; i++)
        if (e->v[i].fap >= 1 && e->v[i].fap <= FFACE_NFAPS && !fface_affect_fap_reserved(e->v[i].fap))
            apex[e->v[i].fap] = e->v[i].value;
    return FFACE_OK;
}

static const face_lexeme *find_lexeme(const fface_bml_params *p, const char *name)
{
    for (size_t i = 0; i < p->nface; i++)
        if (!strcmp(p->face[i].name, name)) return &p->face[i];
    return NULL;
}

/* A face behaviour: rest at start, apex x amount at attackPeak and relax, rest at end. */
static int face_shape_track(builder *bd, const fface_bml_behaviour *b, const double apex[DIM], int au_layer)
{
    fface_keytrack *tr = fface_keytrack_alloc(DIM);
    if (!tr) return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    static const double rest[DIM];
    double v[DIM];
    for (int f = 0; f < DIM; f++) {
        v[f] = apex[f] * b->amount;
        if (apex[f] != 0) bd->r->used[f] = 1;
    }
    int rc = plateau_keys(tr, b, rest, v);
    if (rc) {
        fface_keytrack_free(tr);
        return fface_error_set(bd->err, rc, bd->d->name, b->line, 0, "<%s id=\"%s\"> keys: %s", fface_bml_kind_name(b->kind),
                               b->id, fface_strerror(rc));
    }
    return add_track(bd, tr, au_layer ? 2 : 1, (size_t)(b - bd->d->items));
}

/* The apex of AU activations (the AU library's values, combined by the AU rule), FAP-indexed; the
 * eyes and head FAPs an AU may move are the gaze's and the head's. An AU the library lacks is an
 * error naming it. */
static int aus_apex(builder *bd, const fface_bml_behaviour *b, const fface_au_act *acts, size_t n, const char *what,
                    double apex[DIM])
{
    if (!bd->aus) {
        int rc = fface_aulib_load_bundled(&bd->own_aus, bd->err);
        if (rc) return rc;
        bd->aus = bd->own_aus;
    }
    size_t bad = 0;
    int rc = fface_au_combine(bd->aus, acts, n, NULL, apex, &bad);
    if (rc == FFACE_ENOTFOUND)
        return fface_error_set(bd->err, rc, bd->d->name, b->line, 0, "<%s id=\"%s\"> %s: %s is not in the AU library %s",
                               fface_bml_kind_name(b->kind), b->id, what, acts[bad].name, fface_aulib_name(bd->aus));
    if (rc) return fface_error_set(bd->err, rc, bd->d->name, b->line, 0, "<%s id=\"%s\"> %s: %s", fface_bml_kind_name(b->kind),
                                   b->id, what, fface_strerror(rc));
    apex[0] = 0;
    for (int f = 1; f < DIM; f++)
        if (fface_affect_fap_reserved(f)) apex[f] = 0;
    return FFACE_OK;
}

static int face_track(builder *bd, const fface_bml_behaviour *b)
{
    double apex[DIM] = {0};
    int rc = FFACE_OK;
    if (b->kind == FFACE_BML_FACEFACS) {
        fface_au_act act = {.intensity = 1};
        snprintf(act.name, sizeof act.name, "AU%d", b->au);
        if (fface_side_parse(b->side, &act.side)) act.side = FFACE_SIDE_BOTH;   /* the reader checked it */
        rc = aus_apex(bd, b, &act, 1, "au", apex);
        return rc ? rc : face_shape_track(bd, b, apex, 1);
    }
    if (b->kind == FFACE_BML_FACEFAP) {
        for (size_t i = 0; i < b->nfaps; i++)
            if (!fface_affect_fap_reserved(b->fap[i])) apex[b->fap[i]] = b->value[i];
        return face_shape_track(bd, b, apex, 0);
    }
    const face_lexeme *l = find_lexeme(bd->p, b->lexeme);
    if (l && !l->is_expression) {
        fface_au_act acts[MAX_LEXEME_AUS];
        size_t n = 0;
        char what[2 * FFACE_BML_NAME + 32];
        lexeme_aus(l, acts, &n);   /* checked when lexemes.csv was read */
        snprintf(what, sizeof what, "lexeme %s (AUs %s)", l->name, l->value);
        rc = aus_apex(bd, b, acts, n, what, apex);
        return rc ? rc : face_shape_track(bd, b, apex, 1);
    }
    rc = apex_of(bd, b, l ? l->value : b->lexeme, apex);
    return rc ? rc : face_shape_track(bd, b, apex, 0);
}

/* Behaviours with ff:keys that share an ff:track name (and a body part) make one track: their
 * keys in time order (element order among equal times). */
typedef struct keyref {
    const fface_bml_behaviour *b;
    size_t k, order;
} keyref;

static int cmp_keyref(const void *pa, const void *pb)
{
    const keyref *a = pa, *b = pb;
    double ta = a->b->keys[a->k].t, tb = b->b->keys[b->k].t;
    if (ta != tb) return ta < tb ? -1 : 1;
    return a->order < b->order ? -1 : a->order > b->order;
}

static int is_face_kind(fface_bml_kind k) { return k != FFACE_BML_HEAD && k != FFACE_BML_GAZE; }

static int exact_track(builder *bd, size_t first, unsigned char *done)
{
    const fface_bml_doc *d = bd->d;
    const fface_bml_behaviour *b0 = &d->items[first];
    int face = is_face_kind(b0->kind);
    size_t total = 0;
    for (size_t i = first; i < d->n; i++) {
        const fface_bml_behaviour *b = &d->items[i];
        if (b->nkeys && is_face_kind(b->kind) == face && !strcmp(b->track, b0->track)) total += b->nkeys;
    }
    keyref *refs = malloc(total * sizeof *refs);
    fface_keytrack *tr = fface_keytrack_alloc(face ? DIM : 3);
    if (!refs || !tr) {
        free(refs);
        fface_keytrack_free(tr);
        return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    }
    size_t n = 0;
    for (size_t i = first; i < d->n; i++) {
        const fface_bml_behaviour *b = &d->items[i];
        if (!b->nkeys || is_face_kind(b->kind) != face || strcmp(b->track, b0->track)) continue;
        done[i] = 1;
        if (bd->r->behaviour_track[i] < 0) bd->r->behaviour_track[i] = (long)bd->r->ntracks;
        for (size_t k = 0; k < b->nkeys; k++, n++) refs[n] = (keyref){.b = b, .k = k, .order = n};
        for (size_t c = 0; face && c < b->nfaps; c++)
            if (!fface_affect_fap_reserved(b->fap[c])) bd->r->used[b->fap[c]] = 1;
    }
    qsort(refs, n, sizeof *refs, cmp_keyref);
    int rc = FFACE_OK;
    for (size_t q = 0; q < n && !rc; q++) {
        const fface_bml_behaviour *b = refs[q].b;
        const fface_bml_key *k = &b->keys[refs[q].k];
        double v[DIM] = {0};
        if (face)
            for (size_t c = 0; c < b->nfaps; c++) v[b->fap[c]] = k->v[c];
        else
            memcpy(v, k->v, 3 * sizeof *v);
        fface_key key = {.t = k->t, .tcb = k->tcb, .role = k->role, .owner = 0};
        rc = fface_keytrack_add(tr, &key, v);
    }
    free(refs);
    if (rc) {
        fface_keytrack_free(tr);
        return fface_error_set(bd->err, rc, d->name, b0->line, 0, "ff:keys of track '%s': %s", b0->track, fface_strerror(rc));
    }
    return add_track(bd, tr, face, first);
}

/* The eye rotation of a gaze without ff:yaw / ff:pitch: offsetAngle degrees toward offsetDirection
 * (LEFT: yaw +, DOWN: pitch +, the FAP signs), 1e-5 rad units. */
static void gaze_offset(const fface_bml_behaviour *b, double *yaw, double *pitch)
{
    static const struct { const char *name; double yaw, pitch; } dirs[] = {
        {"RIGHT", -1, 0}, {"LEFT", 1, 0}, {"UP", 0, -1}, {"DOWN", 0, 1},
        {"UPRIGHT", -SQRT1_2, -SQRT1_2}, {"UPLEFT", SQRT1_2, -SQRT1_2},
        {"DOWNLEFT", SQRT1_2, SQRT1_2}, {"DOWNRIGHT", -SQRT1_2, SQRT1_2}};
    *yaw = *pitch = 0;
    double a = b->angle * PI / 180 * 1e5;
    for (size_t i = 0; i < sizeof dirs / sizeof *dirs; i++)
        if (!strcmp(b->direction, dirs[i].name)) {
            *yaw = a * dirs[i].yaw;
            *pitch = a * dirs[i].pitch;
        }
}

/* The head's part of a gaze that may move it: rest, the share at ready, held to relax, rest. */
static int gaze_head_track(builder *bd, fface_bml_behaviour *b, double yaw, double pitch)
{
    double s = bd->p->gaze_head_share;
    fface_keytrack *tr = fface_keytrack_alloc(3);
    if (!tr) return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    double rest[3] = {0, 0, 0}, v[3] = {s * pitch, s * yaw, 0};
    int rc = plateau_keys(tr, b, rest, v);
    if (rc) {
        fface_keytrack_free(tr);
        return fface_error_set(bd->err, rc, bd->d->name, b->line, 0, "<gaze id=\"%s\"> keys", b->id);
    }
    return add_track(bd, tr, 0, (size_t)(b - bd->d->items));
}

static int gaze_of(builder *bd, fface_bml_doc *d, fface_bml_behaviour *b)
{
    static const char *const interlocutor[] = {"camera", "CAMERA", "interlocutor", "user", "listener", NULL};
    int known = 0;
    for (size_t i = 0; interlocutor[i]; i++) known |= !strcmp(b->target, interlocutor[i]);
    if (!known && fface__warn((void **)&d->warnings, &d->nwarnings, &d->warnings_cap_, sizeof *d->warnings, b->line,
                              "<gaze id=\"%s\"> target '%s' approximated: fuzzyface knows only the interlocutor "
                              "(the camera); the offset is taken from there", b->id, b->target))
        return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    if (!b->exact_eyes) {
        double yaw, pitch;
        gaze_offset(b, &yaw, &pitch);
        double eyes = strcmp(b->influence, "EYES") ? 1 - bd->p->gaze_head_share : 1;
        if (eyes < 1) {
            int rc = gaze_head_track(bd, b, yaw, pitch);
            if (rc) return rc;
        }
        b->yaw = eyes * yaw;
        b->pitch = eyes * pitch;
    }
    const fface_bml_behaviour **g = realloc(bd->r->gaze, (bd->r->ngaze + 1) * sizeof *g);
    if (!g) return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    bd->r->gaze = g;
    g[bd->r->ngaze++] = b;
    return FFACE_OK;
}

/* The face behaviour with ff:keys whose ff:track covers behaviour i (fface_bml_behaviour.covered),
 * or -1. */
static long covering(const fface_bml_doc *d, size_t i)
{
    const fface_bml_behaviour *b = &d->items[i];
    if (b->nkeys || !is_face_kind(b->kind) || !strcmp(b->track, b->id)) return -1;
    for (size_t j = 0; j < d->n; j++)
        if (d->items[j].nkeys && is_face_kind(d->items[j].kind) && !strcmp(d->items[j].track, b->track)) return (long)j;
    return -1;
}

static int build_tracks(builder *bd, fface_bml_doc *d)
{
    unsigned char *done = calloc(d->n ? d->n : 1, 1);
    if (!done) return fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    int rc = FFACE_OK;
    for (size_t i = 0; i < d->n && !rc; i++) {
        fface_bml_behaviour *b = &d->items[i];
        b->covered = covering(d, i) >= 0;
        if (b->nkeys && !done[i]) rc = exact_track(bd, i, done);
        if (!rc && b->kind == FFACE_BML_GAZE) rc = gaze_of(bd, d, b);
        else if (!rc && !done[i] && b->kind == FFACE_BML_HEAD) rc = head_track(bd, b);
        else if (!rc && !done[i] && !b->covered) rc = face_track(bd, b);
    }
    for (size_t i = 0; i < d->n && !rc; i++)
        if (d->items[i].covered) bd->r->behaviour_track[i] = bd->r->behaviour_track[covering(d, i)];
    free(done);
    for (size_t i = 0; i < bd->r->ntracks && !rc; i++)
        if (fface_keytrack_prepare(bd->r->tracks[i])) rc = fface_error_set(bd->err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    return rc;
}

void fface_bml_realised_free(fface_bml_realised *r)
{
    if (!r) return;
    for (size_t i = 0; i < r->ntracks; i++) fface_keytrack_free(r->tracks[i]);
    BASE_FREE(r->tracks, r->track_is_face, r->gaze, r->behaviour_track, r);
}

static int resolve_all(fface_bml_doc *doc, const fface_speech *sp, const fface_bml_params *p, fface_error *err)
{
    resolver rs = {.d = doc, .sp = sp, .p = p, .err = err, .state = calloc(doc->n ? doc->n : 1, 1),
                   .stack = malloc((doc->n ? doc->n : 1) * sizeof(size_t))};
    int rc = rs.state && rs.stack ? FFACE_OK : fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    for (size_t i = 0; i < doc->n && !rc; i++) rc = resolve_behaviour(&rs, i);
    BASE_FREE(rs.state, rs.stack);
    return rc;
}

int fface_bml_realise(fface_bml_doc *doc, const fface_speech *sp, const fface_bml_opts *opts, fface_bml_realised **out,
                      fface_error *err)
{
    *out = NULL;
    if (!doc || !opts || !opts->library || !(opts->fps > 0 && opts->fps <= 1000) || (doc->speech->nwords && !sp) ||
        (sp && sp->nwords != doc->speech->nwords))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "bml realise: NULL argument, bad fps or speech mismatch");
    fface_bml_params *own = NULL;
    const fface_bml_params *p = opts->params;
    int rc = p ? FFACE_OK : fface_bml_params_load_bundled(&own, err);
    if (!p) p = own;
    if (!rc) rc = resolve_all(doc, sp, p, err);
    builder bd = {.d = doc, .o = opts, .p = p, .err = err, .r = calloc(1, sizeof(fface_bml_realised)),
                  .res = fface_complex_result_alloc(), .aus = opts->aus};
    if (bd.r) bd.r->behaviour_track = malloc((doc->n ? doc->n : 1) * sizeof(long));
    if (!rc && (!bd.r || !bd.res || !bd.r->behaviour_track)) rc = fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    for (size_t i = 0; !rc && i < doc->n; i++) bd.r->behaviour_track[i] = -1;
    if (!rc) rc = build_tracks(&bd, doc);
    fface_complex_workspace_free(bd.ws);
    fface_complex_result_free(bd.res);
    fface_aulib_free(bd.own_aus);
    fface_bml_params_free(own);
    if (!rc) {
        double dur = sp ? sp->duration : 0;
        for (size_t i = 0; i < doc->n; i++) dur = fmax(dur, doc->items[i].t[FFACE_BML_END]);
        bd.r->duration = doc->duration >= 0 ? doc->duration : dur;
        bd.r->fps = opts->fps;
        bd.r->nframes = fface_plan_frames(bd.r->duration, opts->fps);
        if (bd.r->nframes > FFACE_FAP_RESAMPLE_MAX)
            rc = fface_error_set(err, FFACE_ERANGE, doc->name, 0, 0, "the block lasts %g s: too long", bd.r->duration);
    }
    return BASE_HAND_OVER(rc, out, bd.r, fface_bml_realised_free);
}

static void set(fface_fap_frame *f, int fap, double v)
{
    f->value[fap] = v;
    f->active[fap] = 1;
}

/* One frame at time t: the head and face tracks summed, the eyes. */
static void sample_frame(const fface_bml_realised *r, size_t *cursor, double t, fface_fap_frame *f)
{
    double v[DIM], head[3] = {0, 0, 0}, face[DIM] = {0}, pos[DIM] = {0}, neg[DIM] = {0};
    for (size_t i = 0; i < r->ntracks; i++) {
        fface_keytrack_eval(r->tracks[i], t, &cursor[i], v);
        size_t dim = r->track_is_face[i] ? DIM : 3;
        double *sum = r->track_is_face[i] ? face : head;
        for (size_t c = 0; r->track_is_face[i] == 2 && c < dim; c++) {   /* the AU rule */
            pos[c] = fmax(pos[c], v[c]);
            neg[c] = fmin(neg[c], v[c]);
        }
        for (size_t c = 0; r->track_is_face[i] != 2 && c < dim; c++) sum[c] += v[c];
    }
    for (size_t c = 0; c < DIM; c++) face[c] += pos[c] + neg[c];
    set(f, 48, head[0]);
    set(f, 49, head[1]);
    set(f, 50, head[2]);
    const fface_bml_behaviour *g = NULL;
    for (size_t i = 0; i < r->ngaze; i++)
        if (r->gaze[i]->t[FFACE_BML_START] <= t && t < r->gaze[i]->t[FFACE_BML_END]) g = r->gaze[i];
    double yaw = g ? g->yaw : -head[1], pitch = g ? g->pitch : -head[0];
    set(f, 23, yaw);
    set(f, 24, yaw);
    set(f, 25, pitch);
    set(f, 26, pitch);
    for (int k = 1; k < DIM; k++)
        if (r->used[k]) set(f, k, face[k]);
}

int fface_bml_sample_frames(const fface_bml_realised *r, size_t *cursors, fface_fap_frame *frames, size_t n,
                            fface_error *err)
{
    if (!r || (r->ntracks && !cursors) || (n && !frames))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "bml sample: no realisation, cursors or frames");
    for (size_t i = 0; i < n; i++)
        if (frames[i].number < 0 || frames[i].number >= r->nframes)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "bml sample: frame %ld is not in 0..%ld",
                                   frames[i].number, r->nframes - 1);
    for (size_t i = 0; i < n; i++) sample_frame(r, cursors, (double)frames[i].number / r->fps, &frames[i]);
    return FFACE_OK;
}

int fface_bml_sample(const fface_bml_realised *r, fface_fap_anim *anim, fface_error *err)
{
    if (!r || !anim || anim->nframes != r->nframes || anim->header.fps != r->fps)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "bml sample: the animation must have %ld frames at %g fps",
                               r ? r->nframes : 0, r ? r->fps : 0);
    size_t *cursor = calloc(r->ntracks ? r->ntracks : 1, sizeof *cursor);
    if (!cursor) return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    for (long n = 0; n < anim->nframes; n++) sample_frame(r, cursor, (double)n / r->fps, &anim->frames[n]);
    free(cursor);
    return FFACE_OK;
}

int fface_bml_pad_speech(fface_speech *sp, double duration, fface_error *err)
{
    return fface_speech_pad(sp, duration, NULL, NULL, err);
}
