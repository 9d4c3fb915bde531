/* Lips: the viseme table reader and the coarticulated blend of viseme targets (lips.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/lips.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/data.h"

#define MAX_LINE 4096
#define MAX_VALUE 1000.0
#define MIN_TAU 0.005      /* seconds: a tau below makes the blend jump between any two frames */
#define MAX_TAU 1.0
enum { FIXED = 5 };        /* viseme, name, dominance, tau, phonemes */

typedef struct symbol {
    char name[16];
    int viseme;
} symbol;

struct fface_lips {
    int nfaps;
    int fap[FFACE_NFAPS];                          /* the FAP of each value column */
    double value[FFACE_LIPS_NVISEMES][FFACE_NFAPS];
    double dominance[FFACE_LIPS_NVISEMES];
    double tau[FFACE_LIPS_NVISEMES];               /* seconds */
    symbol *sym;
    size_t nsym, symcap;
};

void fface_lips_free(fface_lips *lips)
{
    if (lips)
        BASE_FREE(lips->sym, lips);
}

/* ==== Reading the table ==== */

typedef struct table_reader {
    fface_lips *lips;
    const char *path;
    long line;
    int seen[FFACE_LIPS_NVISEMES];
    fface_error *err;
} table_reader;

/* Split line in place at commas; returns the number of fields (at most cap). */
static int split(char *line, char **field, int cap)
{
    int n = 0;
    for (char *p = line; n < cap;) {
        field[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

static int is_lip_fap(int fap)
{
    const fface_fap_info *info = fface_fap_by_number(fap);
    return info && (info->group == 2 || info->group == 8);
}

static int read_header(table_reader *r, char *line)
{
    static const char *const fixed[] = {"viseme", "name", "dominance", "tau", "phonemes"};
    char *f[FFACE_NFAPS + 8];
    int n = split(line, f, FFACE_NFAPS + 8);
    for (int i = 0; i < FIXED; i++)
        if (i >= n || strcmp(f[i], fixed[i]))
            return fface_error_set(r->err, FFACE_EPARSE, r->path, r->line, 0,
                                   "the header must start with viseme,name,dominance,tau,phonemes");
    if (n > FFACE_NFAPS + FIXED) return fface_error_set(r->err, FFACE_EPARSE, r->path, r->line, 0, "too many columns");
    fface_lips *l = r->lips;
    for (int i = FIXED; i < n; i++) {
        const fface_fap_info *info = fface_fap_by_name(f[i]);
        if (!info) return fface_error_set(r->err, FFACE_ENOTFOUND, r->path, r->line, 0, "unknown FAP '%s'", f[i]);
        if (!is_lip_fap(info->number))
            return fface_error_set(r->err, FFACE_ERANGE, r->path, r->line, 0,
                                   "FAP %d (%s) is not a lip or jaw FAP (groups 2 and 8)", info->number, info->name);
        for (int j = 0; j < l->nfaps; j++)
            if (l->fap[j] == info->number)
                return fface_error_set(r->err, FFACE_EDUP, r->path, r->line, 0, "FAP %s given twice", info->name);
        l->fap[l->nfaps++] = info->number;
    }
    return FFACE_OK;
}

static int number(table_reader *r, const char *s, const char *what, double *x)
{
    char *end;
    *x = strtod(s, &end);
    if (end == s || *end || !isfinite(*x))
        return fface_error_set(r->err, FFACE_EPARSE, r->path, r->line, 0, "%s: '%s' is not a number", what, s);
    return FFACE_OK;
}

static int add_symbol(table_reader *r, const char *name, int viseme)
{
    fface_lips *l = r->lips;
    if (strlen(name) >= sizeof l->sym->name)
        return fface_error_set(r->err, FFACE_ERANGE, r->path, r->line, 0, "phoneme '%s' longer than 15 bytes", name);
    for (size_t i = 0; i < l->nsym; i++)
        if (!strcmp(l->sym[i].name, name))
            return fface_error_set(r->err, FFACE_EDUP, r->path, r->line, 0, "phoneme '%s' listed twice", name);
    if (BASE_GROW(l->sym, l->symcap, l->nsym))
        return fface_error_set(r->err, FFACE_ENOMEM, r->path, r->line, 0, "out of memory");
    snprintf(l->sym[l->nsym].name, sizeof l->sym->name, "%s", name);
    l->sym[l->nsym++].viseme = viseme;
    return FFACE_OK;
}

static int read_phonemes(table_reader *r, char *list, int viseme)
{
    int rc = FFACE_OK;
    for (char *save = NULL, *p = strtok_r(list, " ", &save); p && !rc; p = strtok_r(NULL, " ", &save))
        rc = add_symbol(r, p, viseme);
    return rc;
}

static int read_row(table_reader *r, char *line)
{
    fface_lips *l = r->lips;
    char *f[FFACE_NFAPS + 8];
    int n = split(line, f, FFACE_NFAPS + 8);
    if (n != FIXED + l->nfaps)
        return fface_error_set(r->err, FFACE_EPARSE, r->path, r->line, 0, "%d fields, the header has %d", n,
                               FIXED + l->nfaps);
    double v, dom, tau;
    int rc = number(r, f[0], "viseme", &v);
    if (rc) return rc;
    if (v != floor(v) || v < 0 || v >= FFACE_LIPS_NVISEMES)
        return fface_error_set(r->err, FFACE_ERANGE, r->path, r->line, 0, "viseme %s is not an integer in 0..14", f[0]);
    int k = (int)v;
    if (r->seen[k]++) return fface_error_set(r->err, FFACE_EDUP, r->path, r->line, 0, "viseme %d given twice", k);
    if ((rc = number(r, f[2], "dominance", &dom)) || (rc = number(r, f[3], "tau", &tau))) return rc;
    if (!(dom > 0 && dom <= MAX_VALUE))
        return fface_error_set(r->err, FFACE_ERANGE, r->path, r->line, 0, "dominance %g is not in (0, %g]", dom, MAX_VALUE);
    if (!(tau >= MIN_TAU && tau <= MAX_TAU))
        return fface_error_set(r->err, FFACE_ERANGE, r->path, r->line, 0, "tau %g s is not in [%g, %g]", tau, MIN_TAU,
                               MAX_TAU);
    l->dominance[k] = dom;
    l->tau[k] = tau;
    for (int j = 0; j < l->nfaps; j++) {
        if ((rc = number(r, f[FIXED + j], fface_fap_by_number(l->fap[j])->name, &v))) return rc;
        if (fabs(v) > MAX_VALUE)
            return fface_error_set(r->err, FFACE_ERANGE, r->path, r->line, 0, "value %g beyond +-%g", v, MAX_VALUE);
        l->value[k][j] = v;
    }
    return read_phonemes(r, f[4], k);
}

static int read_table(table_reader *r, FILE *fp)
{
    char line[MAX_LINE + 2];
    int header = 0, rc = FFACE_OK;
    while (!rc && fgets(line, sizeof line, fp)) {
        r->line++;
        size_t len = strlen(line);
        if (len > MAX_LINE)
            return fface_error_set(r->err, FFACE_ERANGE, r->path, r->line, 0, "line longer than %d bytes", MAX_LINE);
        line[strcspn(line, "\r\n")] = '\0';
        if (!line[0] || line[0] == '#') continue;
        rc = header ? read_row(r, line) : read_header(r, line);
        header = 1;
    }
    if (rc) return rc;
    if (ferror(fp)) return fface_error_set(r->err, FFACE_EIO, r->path, r->line, 0, "read error");
    if (!header) return fface_error_set(r->err, FFACE_EPARSE, r->path, r->line, 0, "no header");
    for (int k = 0; k < FFACE_LIPS_NVISEMES; k++)
        if (!r->seen[k]) return fface_error_set(r->err, FFACE_ESCHEMA, r->path, r->line, 0, "viseme %d is missing", k);
    return FFACE_OK;
}

int fface_lips_read(FILE *fp, const char *name, fface_lips **out, fface_error *err)
{
    *out = NULL;
    if (!name) name = "<stream>";
    table_reader r = {.lips = calloc(1, sizeof(fface_lips)), .path = name, .err = err};
    int rc = r.lips ? read_table(&r, fp) : fface_error_set(err, FFACE_ENOMEM, name, 0, 0, "out of memory");
    if (rc) fface_lips_free(r.lips);
    else *out = r.lips;
    return rc;
}

int fface_lips_load(const char *path, fface_lips **out, fface_error *err)
{
    char bundled[4096];
    *out = NULL;
    if (!path) {
        if (fface_data_path(FFACE_LIPS_TABLE, bundled, sizeof bundled))
            return fface_error_set(err, FFACE_EIO, FFACE_LIPS_TABLE, 0, 0, "data directory path too long");
        path = bundled;
    }
    FILE *fp = fopen(path, "r");
    if (!fp) return fface_error_set(err, FFACE_EIO, path, 0, 0, "cannot open the viseme table");
    int rc = fface_lips_read(fp, path, out, err);
    fclose(fp);
    return rc;
}

/* ==== Lookups ==== */

static int exact(const fface_lips *l, const char *name)
{
    for (size_t i = 0; i < l->nsym; i++)
        if (!strcmp(l->sym[i].name, name)) return l->sym[i].viseme;
    return -1;
}

/* Length in bytes of a modifier at s (length, stress, secondary articulation, combining mark), else 0. */
static size_t modifier(const char *s)
{
    static const char *const marks[] = {"ː", "ˑ", "ˈ", "ˌ", "ʰ", "ʲ", "ʷ", "˞"};
    for (size_t i = 0; i < sizeof marks / sizeof marks[0]; i++)
        if (!strncmp(s, marks[i], strlen(marks[i]))) return strlen(marks[i]);
    const unsigned char *u = (const unsigned char *)s;
    /* U+0300..U+036F: 0xCC 0x80 .. 0xCD 0xAF */
    if ((u[0] == 0xCC && u[1] >= 0x80 && u[1] <= 0xBF) || (u[0] == 0xCD && u[1] >= 0x80 && u[1] <= 0xAF)) return 2;
    return 0;
}

int fface_lips_viseme(const fface_lips *lips, const char *phoneme)
{
    int v = exact(lips, phoneme);
    if (v >= 0) return v;
    char bare[64];
    size_t n = 0;
    for (const char *p = phoneme; *p && n < sizeof bare - 1;) {
        size_t m = modifier(p);
        if (m) p += m;
        else bare[n++] = *p++;
    }
    bare[n] = '\0';
    if ((v = exact(lips, bare)) >= 0) return v;
    size_t best = 0;
    for (size_t i = 0; i < lips->nsym; i++) {
        size_t len = strlen(lips->sym[i].name);
        if (len > best && !strncmp(bare, lips->sym[i].name, len)) {
            best = len;
            v = lips->sym[i].viseme;
        }
    }
    return v;
}

static int column_of(const fface_lips *l, int fap)
{
    for (int j = 0; j < l->nfaps; j++)
        if (l->fap[j] == fap) return j;
    return -1;
}

double fface_lips_value(const fface_lips *lips, int viseme, int fap)
{
    int j = column_of(lips, fap);
    return j >= 0 && viseme >= 0 && viseme < FFACE_LIPS_NVISEMES ? lips->value[viseme][j] : 0;
}

int fface_lips_faps(const fface_lips *lips, int *faps)
{
    int n = 0;
    for (int fap = 1; fap <= FFACE_NFAPS; fap++)
        if (column_of(lips, fap) >= 0) faps[n++] = fap;
    return n;
}

double fface_lips_max_step(const fface_lips *lips, int fap, double fps)
{
    int j = column_of(lips, fap);
    if (j < 0) return 0;
    double lo = 0, hi = 0, tau = MAX_TAU;
    for (int k = 0; k < FFACE_LIPS_NVISEMES; k++) {
        lo = fmin(lo, lips->value[k][j]);
        hi = fmax(hi, lips->value[k][j]);
        tau = fmin(tau, lips->tau[k]);
    }
    return (hi - lo) / (fps * tau);
}

/* ==== The blend ==== */

typedef struct target {
    double time, dominance, tau;
    int viseme;
} target;

static int check_phonemes(const fface_phoneme *ph, size_t n, fface_error *err)
{
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(ph[i].start) || !isfinite(ph[i].end) || ph[i].start > ph[i].end)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "phoneme %zu: bad times [%g, %g]", i, ph[i].start,
                                   ph[i].end);
        if (i && ph[i].start < ph[i - 1].start)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "phoneme %zu starts before phoneme %zu", i, i - 1);
    }
    return FFACE_OK;
}

static int cmp_target(const void *a, const void *b)
{
    double x = ((const target *)a)->time, y = ((const target *)b)->time;
    return (x > y) - (x < y);
}

/* The blend at time t over targets tg[lo..hi) into v (one value per table column). */
static void blend(const fface_lips *l, const target *tg, size_t lo, size_t hi, double t, double *v)
{
    double w = FFACE_LIPS_REST;
    for (int j = 0; j < l->nfaps; j++) v[j] = 0;
    for (size_t i = lo; i < hi; i++) {
        double d = tg[i].dominance * exp(-fabs(t - tg[i].time) / tg[i].tau);
        w += d;
        for (int j = 0; j < l->nfaps; j++) v[j] += d * l->value[tg[i].viseme][j];
    }
    for (int j = 0; j < l->nfaps; j++) v[j] /= w;
}

struct fface_lips_track {
    const fface_lips *lips;
    target *tg;        /* the visemes' targets, by time */
    size_t m;
    double reach;      /* FFACE_LIPS_CUTOFF times the table's largest tau */
};

int fface_lips_track_alloc(const fface_lips *lips, const fface_phoneme *ph, size_t n, fface_lips_track **out,
                           fface_error *err)
{
    *out = NULL;
    if (!lips || (n && !ph)) return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "lips: no table or phonemes");
    int rc = check_phonemes(ph, n, err);
    if (rc) return rc;
    fface_lips_track *tr = calloc(1, sizeof *tr);
    if (!tr || !(tr->tg = malloc((n ? n : 1) * sizeof *tr->tg))) {
        free(tr);
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    }
    tr->lips = lips;
    for (size_t i = 0; i < n; i++) {
        int v = fface_lips_viseme(lips, ph[i].name);
        if (v >= 0)
            tr->tg[tr->m++] = (target){.time = (ph[i].start + ph[i].end) / 2, .dominance = lips->dominance[v],
                                       .tau = lips->tau[v], .viseme = v};
    }
    /* Overlapping phonemes may put centres out of order; the window below needs them sorted. */
    qsort(tr->tg, tr->m, sizeof *tr->tg, cmp_target);
    double tau_max = 0;
    for (int k = 0; k < FFACE_LIPS_NVISEMES; k++) tau_max = fmax(tau_max, lips->tau[k]);
    tr->reach = FFACE_LIPS_CUTOFF * tau_max;
    *out = tr;
    return FFACE_OK;
}

void fface_lips_track_free(fface_lips_track *track)
{
    if (!track) return;
    free(track->tg);
    free(track);
}

/* The blend at the time of frame fr added to it; the window [lo, hi) of targets moves forward. */
static void apply_frame(const fface_lips_track *tr, fface_lips_cursor *c, double fps, fface_fap_frame *fr)
{
    const fface_lips *lips = tr->lips;
    double t = (double)fr->number / fps, v[FFACE_NFAPS];
    while (c->lo < tr->m && tr->tg[c->lo].time < t - tr->reach) c->lo++;
    if (c->hi < c->lo) c->hi = c->lo;
    while (c->hi < tr->m && tr->tg[c->hi].time <= t + tr->reach) c->hi++;
    blend(lips, tr->tg, c->lo, c->hi, t, v);
    for (int j = 0; j < lips->nfaps; j++) {
        int fap = lips->fap[j];
        fr->value[fap] = (fr->active[fap] ? fr->value[fap] : 0) + v[j];
        fr->active[fap] = 1;
    }
}

int fface_lips_track_apply(const fface_lips_track *track, fface_lips_cursor *cursor, double fps,
                           fface_fap_frame *frames, size_t n, fface_error *err)
{
    if (!track || !cursor || (n && !frames) || !(fps > 0) || !isfinite(fps))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "lips: no track, cursor or frames, or a bad fps");
    for (size_t i = 0; i < n; i++) {
        long prev = i ? frames[i - 1].number : cursor->last;
        if (frames[i].number < 0 || frames[i].number < prev)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "lips: frame %ld comes after frame %ld",
                                   frames[i].number, prev);
    }
    for (size_t i = 0; i < n; i++) apply_frame(track, cursor, fps, &frames[i]);
    if (n) cursor->last = frames[n - 1].number;
    return FFACE_OK;
}

int fface_lips_apply(const fface_lips *lips, const fface_phoneme *ph, size_t n, fface_fap_anim *anim,
                     fface_error *err)
{
    fface_lips_track *tr;
    int rc = fface_lips_track_alloc(lips, ph, n, &tr, err);
    if (rc) return rc;
    fface_lips_cursor c = {0, 0, 0};
    for (long f = 0; f < anim->nframes; f++) apply_frame(tr, &c, anim->header.fps, &anim->frames[f]);
    fface_lips_track_free(tr);
    return FFACE_OK;
}
