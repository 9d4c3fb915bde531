/* Action units: sides, FACS intensity letters, the in-memory AU library (lookup, merge) and the
 * combination of activations into one FAP vector (Greta's rule, MODEL.md §8). The reader of AU
 * library files is au_read.c. SPDX-License-Identifier: GPL-3.0-or-later */
#include "au/au_internal.h"
#include "fuzzyface/au.h"
#include "base/base.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---- Sides ---- */

const char *fface_side_name(fface_side side)
{
    switch (side) {
    case FFACE_SIDE_BOTH: return "both";
    case FFACE_SIDE_LEFT: return "left";
    case FFACE_SIDE_RIGHT: return "right";
    default: return NULL;
    }
}

int fface_side_parse(const char *name, fface_side *side)
{
    static const fface_side all[] = {FFACE_SIDE_BOTH, FFACE_SIDE_LEFT, FFACE_SIDE_RIGHT};
    for (size_t i = 0; name && i < sizeof all / sizeof all[0]; i++)
        if (strcasecmp(name, fface_side_name(all[i])) == 0) {
            *side = all[i];
            return FFACE_OK;
        }
    return FFACE_ENOTFOUND;
}

/* MODEL.md §8: the left FAPs are 6 8 10 12 and the odd ones of 19..41, 53..61 and 65..67; the right
 * ones the next numbers up; everything else is a centre FAP. */
fface_side fface_fap_side(int fap)
{
    if (fap >= 6 && fap <= 13)
        return fap % 2 == 0 ? FFACE_SIDE_LEFT : FFACE_SIDE_RIGHT;
    if ((fap >= 19 && fap <= 42) || (fap >= 53 && fap <= 62) || (fap >= 65 && fap <= 68))
        return fap % 2 == 1 ? FFACE_SIDE_LEFT : FFACE_SIDE_RIGHT;
    return FFACE_SIDE_BOTH;
}

int fface_side_moves(fface_side side, int fap)
{
    fface_side s = fface_fap_side(fap);
    return side == FFACE_SIDE_BOTH || s == FFACE_SIDE_BOTH || s == side;
}

/* ---- Intensity ---- */

int fface_au_intensity_letter(char letter, double *intensity)
{
    int c = toupper((unsigned char)letter);
    if (c < 'A' || c > 'E')
        return FFACE_EINVAL;
    *intensity = (c - 'A' + 1) / 5.0;
    return FFACE_OK;
}

/* ---- Names ---- */

int fface__au_canonical(const char *name, char out[FFACE_AU_NAME_MAX])
{
    if (!name || toupper((unsigned char)name[0]) != 'A' || toupper((unsigned char)name[1]) != 'U')
        return -1;
    const char *p = name + 2;
    while (*p == '0')
        p++;
    int number = 0, digits = 0;
    for (; isdigit((unsigned char)*p) && digits < 3; p++, digits++)
        number = 10 * number + (*p - '0');
    if (number < 1 || number > 99 || isdigit((unsigned char)*p))
        return -1;
    char letter = 0;
    if (isalpha((unsigned char)*p))
        letter = (char)toupper((unsigned char)*p++);
    if (*p)
        return -1;
    if (letter)
        snprintf(out, FFACE_AU_NAME_MAX, "AU%d%c", number, letter);
    else
        snprintf(out, FFACE_AU_NAME_MAX, "AU%d", number);
    return 0;
}

/* ---- The library ---- */

fface_aulib *fface__aulib_new(const char *name, int exact)
{
    fface_aulib *lib = calloc(1, sizeof *lib);
    if (lib && name && !(lib->name = base_strdup(name))) {
        free(lib);
        return NULL;
    }
    if (lib)
        lib->exact = exact;
    return lib;
}

long fface__aulib_add(fface_aulib *lib, const char *name, const char *label)
{
    if (BASE_GROW(lib->au, lib->cap, lib->n))
        return -1;
    fface__au *a = &lib->au[lib->n];
    memset(a, 0, sizeof *a);
    if (!(a->name = base_strdup(name)) || (label && !(a->label = base_strdup(label)))) {
        free(a->name);
        a->name = NULL;
        return -1;
    }
    return (long)lib->n++;
}

void fface__aulib_clear(fface_aulib *lib, size_t i)
{
    lib->au[i].n = 0;
}

int fface__aulib_set_fap(fface_aulib *lib, size_t i, int fap, double value)
{
    fface__au *a = &lib->au[i];
    size_t at = 0;
    while (at < a->n && a->fap[at] < fap)
        at++;
    if (at < a->n && a->fap[at] == fap) {
        a->value[at] = value;
        return 1;
    }
    memmove(&a->fap[at + 1], &a->fap[at], (a->n - at) * sizeof a->fap[0]);
    memmove(&a->value[at + 1], &a->value[at], (a->n - at) * sizeof a->value[0]);
    a->fap[at] = fap;
    a->value[at] = value;
    a->n++;
    return 0;
}

void fface_aulib_free(fface_aulib *lib)
{
    if (!lib)
        return;
    for (size_t i = 0; i < lib->n; i++)
        BASE_FREE(lib->au[i].name, lib->au[i].label);
    BASE_FREE(lib->au, lib->name, lib);
}

const char *fface_aulib_name(const fface_aulib *lib)
{
    return lib ? lib->name : NULL;
}

size_t fface_aulib_count(const fface_aulib *lib)
{
    return lib ? lib->n : 0;
}

const char *fface_aulib_au_name(const fface_aulib *lib, size_t i)
{
    return lib && i < lib->n ? lib->au[i].name : NULL;
}

const char *fface_aulib_au_label(const fface_aulib *lib, size_t i)
{
    return lib && i < lib->n ? lib->au[i].label : NULL;
}

/* An exact match first (Greta's names, and ours, which are canonical); then, unless the library
 * compares exactly, the FACS reading of both names (AU01 is AU1, au12 is AU12). */
long fface_aulib_find(const fface_aulib *lib, const char *name)
{
    if (!lib || !name)
        return -1;
    for (size_t i = 0; i < lib->n; i++)
        if (strcmp(lib->au[i].name, name) == 0)
            return (long)i;
    char want[FFACE_AU_NAME_MAX], have[FFACE_AU_NAME_MAX];
    if (lib->exact || fface__au_canonical(name, want))
        return -1;
    for (size_t i = 0; i < lib->n; i++)
        if (fface__au_canonical(lib->au[i].name, have) == 0 && strcmp(have, want) == 0)
            return (long)i;
    return -1;
}

size_t fface_aulib_faps(const fface_aulib *lib, size_t i, int *faps, double *values, size_t cap)
{
    if (!lib || i >= lib->n)
        return 0;
    const fface__au *a = &lib->au[i];
    for (size_t k = 0; k < a->n && k < cap; k++) {
        if (faps)
            faps[k] = a->fap[k];
        if (values)
            values[k] = a->value[k];
    }
    return a->n;
}

/* Append a copy of AU a of another library to out. */
static int copy_au(fface_aulib *out, const fface__au *a)
{
    long i = fface__aulib_add(out, a->name, a->label);
    if (i < 0)
        return FFACE_ENOMEM;
    fface__au *to = &out->au[i];
    to->n = a->n;
    memcpy(to->fap, a->fap, sizeof to->fap);
    memcpy(to->value, a->value, sizeof to->value);
    return FFACE_OK;
}

int fface_aulib_merge(const fface_aulib *own, const fface_aulib *fallback, fface_aulib **out)
{
    *out = NULL;
    const char *name = own && own->name ? own->name : fallback ? fallback->name : NULL;
    fface_aulib *m = fface__aulib_new(name, (own && own->exact) || (fallback && fallback->exact));
    int rc = m ? FFACE_OK : FFACE_ENOMEM;
    for (size_t i = 0; rc == FFACE_OK && own && i < own->n; i++)
        rc = copy_au(m, &own->au[i]);
    for (size_t i = 0; rc == FFACE_OK && fallback && i < fallback->n; i++)
        if (fface_aulib_find(own, fallback->au[i].name) < 0)
            rc = copy_au(m, &fallback->au[i]);
    return BASE_HAND_OVER(rc, out, m, fface_aulib_free);
}

/* ---- Combination ---- */

void fface_au_opts_default(fface_au_opts *opts)
{
    opts->truncate = 0;
}

/* An intensity times a FAP value, truncated toward zero when asked. A product within 1e-9 (relative)
 * of an integer counts as that integer, so 0.3 x 130 gives 39 as decimal arithmetic does, not 38 as
 * the binary product 38.99999999999999 would. */
static double contribution(double value, double intensity, int truncate)
{
    double p = value * intensity;
    if (!truncate)
        return p;
    double r = nearbyint(p);
    if (fabs(p - r) <= 1e-9 * fmax(1.0, fabs(p)))
        p = r;
    return trunc(p);
}

/* 1 when a later activation of the same AU on the same side replaces activation i. */
static int overridden(const long *idx, const fface_au_act *acts, size_t n, size_t i)
{
    for (size_t j = i + 1; j < n; j++)
        if (idx[j] == idx[i] && acts[j].side == acts[i].side)
            return 1;
    return 0;
}

/* The combination over the activations whose index is >= 0. */
static int combine_indexed(const fface_aulib *lib, const fface_au_act *acts, const long *idx, size_t n,
                           const fface_au_opts *opts, double value[FFACE_NFAPS + 1], size_t *bad)
{
    double pos[FFACE_NFAPS + 1] = {0}, neg[FFACE_NFAPS + 1] = {0};
    int truncate = opts && opts->truncate;
    for (size_t i = 0; i < n; i++) {
        if (idx[i] < 0 || overridden(idx, acts, n, i))
            continue;
        const fface__au *a = &lib->au[idx[i]];
        for (size_t j = 0; j < a->n; j++) {
            if (!fface_side_moves(acts[i].side, a->fap[j]))
                continue;
            double c = contribution(a->value[j], acts[i].intensity, truncate);
            if (!(fabs(c) <= FFACE_FAP_VALUE_MAX)) {
                if (bad)
                    *bad = i;
                return FFACE_ERANGE;
            }
            pos[a->fap[j]] = fmax(pos[a->fap[j]], c);
            neg[a->fap[j]] = fmin(neg[a->fap[j]], c);
        }
    }
    value[0] = 0;
    for (int k = 1; k <= FFACE_NFAPS; k++)
        value[k] = pos[k] + neg[k] + 0.0;   /* + 0.0: no -0 */
    return FFACE_OK;
}

/* Look the activations up; skip (index -1, counted in *missing) or fail on the first unknown AU. */
static int resolve(const fface_aulib *lib, const fface_au_act *acts, size_t n, int skip, long *idx,
                   size_t *missing, size_t *bad)
{
    size_t lacking = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(acts[i].intensity)) {
            if (bad)
                *bad = i;
            return FFACE_EINVAL;
        }
        char name[FFACE_AU_NAME_MAX];
        memcpy(name, acts[i].name, sizeof name);
        name[sizeof name - 1] = '\0';
        idx[i] = fface_aulib_find(lib, name);
        if (idx[i] < 0 && !skip) {
            if (bad)
                *bad = i;
            return FFACE_ENOTFOUND;
        }
        lacking += idx[i] < 0;
    }
    if (missing)
        *missing = lacking;
    return FFACE_OK;
}

static int combine(const fface_aulib *lib, const fface_au_act *acts, size_t n, const fface_au_opts *opts,
                   double value[FFACE_NFAPS + 1], int skip, size_t *missing, size_t *bad)
{
    long *idx = malloc((n ? n : 1) * sizeof *idx);
    if (!idx)
        return FFACE_ENOMEM;
    double out[FFACE_NFAPS + 1];
    int rc = resolve(lib, acts, n, skip, idx, missing, bad);
    if (rc == FFACE_OK)
        rc = combine_indexed(lib, acts, idx, n, opts, out, bad);
    if (rc == FFACE_OK)
        memcpy(value, out, sizeof out);
    free(idx);
    return rc;
}

int fface_au_combine(const fface_aulib *lib, const fface_au_act *acts, size_t n, const fface_au_opts *opts,
                     double value[FFACE_NFAPS + 1], size_t *bad)
{
    return combine(lib, acts, n, opts, value, 0, NULL, bad);
}

int fface_au_combine_known(const fface_aulib *lib, const fface_au_act *acts, size_t n,
                           const fface_au_opts *opts, double value[FFACE_NFAPS + 1], size_t *missing)
{
    return combine(lib, acts, n, opts, value, 1, missing, NULL);
}
