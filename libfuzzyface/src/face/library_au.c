/* Expressions written as FACS action units in our library format (docs/au.md): the attributes of
 * <au> and of the facs attribute, the expansion of an expression's AUs into FAP values through an
 * AU library (fface_au_combine, au.h), and the fuzzy sets spanning an expression's variants.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "face/face_internal.h"
#include "fuzzyface/au.h"
#include "fuzzyface/face.h"
#include "base/base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int fface__actlist_push(fface__actlist *l, const fface_au_act *a, long line)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 8;
        fface_au_act *acts = realloc(l->a, cap * sizeof *acts);
        if (!acts)
            return FFACE_ENOMEM;
        l->a = acts;
        long *lines = realloc(l->line, cap * sizeof *lines);
        if (!lines)
            return FFACE_ENOMEM;
        l->line = lines;
        l->cap = cap;
    }
    l->a[l->n] = *a;
    l->line[l->n++] = line;
    return FFACE_OK;
}

void fface__actlist_free(fface__actlist *l)
{
    BASE_FREE(l->a, l->line);
    memset(l, 0, sizeof *l);
}

/* ---- Attributes ---- */

static int parse_intensity(const char *text, double *x, char *msg, size_t msg_size)
{
    size_t len = strlen(text);
    if (len == 1 && ((text[0] >= 'A' && text[0] <= 'Z') || (text[0] >= 'a' && text[0] <= 'z'))) {
        if (fface_au_intensity_letter(text[0], x) == FFACE_OK)
            return FFACE_OK;
        snprintf(msg, msg_size, "intensity '%s' is not a FACS letter A..E", text);
        return FFACE_EINVAL;
    }
    if (base_xml_number(text, x)) {
        snprintf(msg, msg_size, "intensity '%.40s' is neither a number nor a FACS letter A..E", text);
        return FFACE_EINVAL;
    }
    if (!(*x >= 0 && *x <= 1)) {
        snprintf(msg, msg_size, "intensity %.40s is outside [0, 1]", text);
        return FFACE_ERANGE;
    }
    return FFACE_OK;
}

int fface__au_parse(const char *name, const char *intensity, const char *side, fface_au_act *act, char *msg,
                    size_t msg_size)
{
    memset(act, 0, sizeof *act);
    act->intensity = 1.0;
    act->side = FFACE_SIDE_BOTH;
    size_t len = name ? strlen(name) : 0;
    if (len == 0 || len >= FFACE_AU_NAME_MAX) {
        snprintf(msg, msg_size, "an AU name has 1 to %d characters", FFACE_AU_NAME_MAX - 1);
        return len ? FFACE_ERANGE : FFACE_EINVAL;
    }
    if (strpbrk(name, ": \t\r\n")) {
        snprintf(msg, msg_size, "AU name '%s' holds white space or ':'", name);
        return FFACE_EINVAL;
    }
    memcpy(act->name, name, len);
    int rc = intensity ? parse_intensity(intensity, &act->intensity, msg, msg_size) : FFACE_OK;
    if (rc == FFACE_OK && side && fface_side_parse(side, &act->side)) {
        snprintf(msg, msg_size, "side '%.40s' is not both, left or right", side);
        rc = FFACE_EINVAL;
    }
    return rc;
}

/* One token "AUn[:intensity[:side]]" of a facs attribute (tok is modified). */
static int facs_token(char *tok, fface_au_act *act, char *msg, size_t msg_size)
{
    char *intensity = strchr(tok, ':'), *side = NULL;
    if (intensity) {
        *intensity++ = '\0';
        if ((side = strchr(intensity, ':')))
            *side++ = '\0';
    }
    if ((intensity && !intensity[0]) || (side && (!side[0] || strchr(side, ':')))) {
        snprintf(msg, msg_size, "facs token '%s...': AUn[:intensity[:side]] expected", tok);
        return FFACE_EINVAL;
    }
    char why[300];
    int rc = fface__au_parse(tok, intensity, side, act, why, sizeof why);
    if (rc)
        snprintf(msg, msg_size, "facs: %s", why);
    return rc;
}

int fface__facs_parse(const char *text, fface_au_act **acts, size_t *n, char *msg, size_t msg_size)
{
    *acts = NULL;
    *n = 0;
    char *copy = base_strdup(text);
    size_t cap = strlen(text) / 2 + 1;   /* tokens are at least one character and a separator */
    fface_au_act *out = calloc(cap, sizeof *out);
    int rc = copy && out ? FFACE_OK : FFACE_ENOMEM;
    if (rc)
        snprintf(msg, msg_size, "out of memory");
    size_t m = 0;
    for (char *save = NULL, *tok = rc ? NULL : strtok_r(copy, " \t\r\n", &save); tok && rc == FFACE_OK;
         tok = strtok_r(NULL, " \t\r\n", &save))
        rc = facs_token(tok, &out[m++], msg, msg_size);
    if (rc == FFACE_OK && m == 0) {
        snprintf(msg, msg_size, "facs is empty");
        rc = FFACE_EINVAL;
    }
    free(copy);
    if (rc) {
        free(out);
        return rc;
    }
    *acts = out;
    *n = m;
    return FFACE_OK;
}

/* ---- Expansion ---- */

/* The combined FAP vector of acts; on failure *line and msg say why. */
static int combine(const fface_aulib *aus, const fface__actlist *acts, double value[FFACE_NFAPS + 1], long *line,
                   char *msg, size_t msg_size)
{
    size_t bad = 0;
    int rc = fface_au_combine(aus, acts->a, acts->n, NULL, value, &bad);
    if (rc == FFACE_OK)
        return rc;
    *line = rc == FFACE_ENOMEM ? 0 : acts->line[bad];
    const char *lib = fface_aulib_name(aus) ? fface_aulib_name(aus) : "?";
    if (rc == FFACE_ENOTFOUND)
        snprintf(msg, msg_size, "AU %s is not in the AU library '%s'", acts->a[bad].name, lib);
    else if (rc == FFACE_ERANGE)
        snprintf(msg, msg_size, "AU %s moves a FAP beyond %g", acts->a[bad].name, FFACE_FAP_VALUE_MAX);
    else
        snprintf(msg, msg_size, "%s", fface_strerror(rc));
    return rc;
}

/* Explicit FAPs of e win over the AU-derived value in every vector; a FAP given as a set is kept. */
static void override(const fface_expr *e, double value[FFACE_NFAPS + 1], unsigned char *keep)
{
    for (size_t j = 0; j < e->n; j++) {
        const fface_fapvalue *v = &e->v[j];
        value[v->fap] = v->kind == FFACE_VALUE_CRISP ? v->value : 0;
        if (keep && v->kind == FFACE_VALUE_SET)
            keep[v->fap] = 1;
    }
}

/* The spread of an expression with variants: the prototype's vector, then each variant's. */
static int make_spread(const fface_aulib *aus, const fface_expr *e, const double proto[FFACE_NFAPS + 1],
                       const fface__variant *vars, size_t nvars, fface__spread *spread, long *line, char *msg,
                       size_t msg_size)
{
    memset(spread, 0, sizeof *spread);
    spread->nvec = nvars + 1;
    if (!(spread->vec = calloc(spread->nvec, sizeof *spread->vec))) {
        snprintf(msg, msg_size, "out of memory");
        return FFACE_ENOMEM;
    }
    memcpy(spread->vec[0], proto, sizeof spread->vec[0]);
    override(e, spread->vec[0], spread->keep);
    for (size_t v = 0; v < nvars; v++) {
        int rc = combine(aus, &vars[v].acts, spread->vec[v + 1], line, msg, msg_size);
        if (rc) {
            free(spread->vec);
            spread->vec = NULL;
            return rc;
        }
        override(e, spread->vec[v + 1], NULL);
    }
    return FFACE_OK;
}

int fface__au_expand(const fface_aulib *aus, fface_expr *e, fface__actlist *proto, const fface__variant *vars,
                     size_t nvars, fface__spread *spread, int *has_spread, long *line, char *msg, size_t msg_size)
{
    double value[FFACE_NFAPS + 1];
    *has_spread = 0;
    int rc = combine(aus, proto, value, line, msg, msg_size);
    if (rc == FFACE_OK && nvars) {
        rc = make_spread(aus, e, value, vars, nvars, spread, line, msg, msg_size);
        *has_spread = rc == FFACE_OK;
    }
    for (int k = FFACE_FAP_FIRST; rc == FFACE_OK && k <= FFACE_NFAPS; k++)
        if (value[k] != 0 && !fface_expr_get(e, k) && (rc = fface_expr_set_crisp(e, k, value[k]))) {
            *line = 0;
            snprintf(msg, msg_size, "cannot store FAP %d: %s", k, fface_strerror(rc));
        }
    if (rc) {
        if (*has_spread)
            free(spread->vec);
        *has_spread = 0;
        return rc;
    }
    free(e->aus);
    e->aus = proto->a;
    e->n_aus = proto->n;
    proto->a = NULL;
    fface__actlist_free(proto);
    return FFACE_OK;
}

/* ---- Variants ---- */

/* The trapezoid spanning [lo, hi] with the widths of MODEL.md §2 for a FAP of range w. */
static int spanning(double lo, double hi, double w, double divisor, fface_set *s)
{
    double half = w > 0 ? w / (2 * divisor) : 1, slope = w > 0 ? w / divisor : 1;
    return fface_set_trapezoid(s, lo - half - slope, lo - half, hi + half, hi + half + slope, 1.0, NULL);
}

static int spread_one(fface_expr *e, const fface__spread *sp, const fface_ranges *r, double divisor)
{
    for (int k = FFACE_FAP_FIRST; k <= FFACE_NFAPS; k++) {
        if (sp->keep[k])
            continue;
        double lo = sp->vec[0][k], hi = lo;
        for (size_t j = 1; j < sp->nvec; j++) {
            lo = fmin(lo, sp->vec[j][k]);
            hi = fmax(hi, sp->vec[j][k]);
        }
        if (lo == 0 && hi == 0)
            continue;
        fface_set s;
        int rc = spanning(lo, hi, r->hi[k] - r->lo[k], divisor, &s);
        if (rc == FFACE_OK)
            rc = fface_expr_set_set(e, k, &s);
        if (rc)
            return rc;
    }
    return FFACE_OK;
}

int fface__spread_apply(fface_library *lib, const fface__spread *spreads, size_t n, double divisor, size_t *bad)
{
    fface_ranges r;
    const fface_library *libs[1] = {lib};
    int rc = fface_ranges_from_libraries(libs, 1, &r);
    for (size_t i = 0; rc == FFACE_OK && i < n; i++)
        for (size_t j = 0; j < spreads[i].nvec; j++)
            for (int k = FFACE_FAP_FIRST; k <= FFACE_NFAPS; k++) {
                r.lo[k] = fmin(r.lo[k], spreads[i].vec[j][k]);
                r.hi[k] = fmax(r.hi[k], spreads[i].vec[j][k]);
            }
    for (size_t i = 0; rc == FFACE_OK && i < n; i++)
        if ((rc = spread_one(&lib->expr[spreads[i].expr], &spreads[i], &r, divisor)))
            *bad = i;
    return rc;
}
