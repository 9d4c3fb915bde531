/* Keyframe tracks, Kochanek-Bartels interpolation and the expressivity maps (keyframes.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/anim/keyframes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DIM 1024

const char *fface_key_role_name(int role)
{
    static const char *const names[] = {[FFACE_KEY_REST] = "rest", [FFACE_KEY_TARGET] = "target",
                                        [FFACE_KEY_SETTLE] = "settle"};
    return role >= 0 && role < (int)(sizeof names / sizeof *names) ? names[role] : "?";
}

fface_keytrack *fface_keytrack_alloc(size_t dim)
{
    if (dim < 1 || dim > MAX_DIM)
        return NULL;
    fface_keytrack *tr = calloc(1, sizeof *tr);
    if (tr)
        tr->dim = dim;
    return tr;
}

void fface_keytrack_free(fface_keytrack *tr)
{
    if (!tr)
        return;
    free(tr->key);
    free(tr->v);
    free(tr->ts);
    free(tr->td);
    free(tr);
}

static double clamp1(double x)
{
    return x < -1 ? -1 : x > 1 ? 1 : x;
}

/* Grow keys, values and both tangent arrays together, so prepare never allocates. */
static int reserve(fface_keytrack *tr, size_t need)
{
    if (need <= tr->cap)
        return FFACE_OK;
    size_t cap = tr->cap ? tr->cap * 2 : 16;
    while (cap < need)
        cap *= 2;
    fface_key *k = realloc(tr->key, cap * sizeof *k);
    if (!k)
        return FFACE_ENOMEM;
    tr->key = k;
    double **arrays[] = {&tr->v, &tr->ts, &tr->td};
    for (size_t a = 0; a < 3; a++) {
        double *p = realloc(*arrays[a], cap * tr->dim * sizeof *p);
        if (!p)
            return FFACE_ENOMEM;
        *arrays[a] = p;
    }
    tr->cap = cap;
    return FFACE_OK;
}

int fface_keytrack_add(fface_keytrack *tr, const fface_key *key, const double *values)
{
    if (!tr || !key || !values || !isfinite(key->t) || (tr->n && key->t < tr->key[tr->n - 1].t))
        return FFACE_EINVAL;
    for (size_t c = 0; c < tr->dim; c++)
        if (!isfinite(values[c]))
            return FFACE_EINVAL;
    if (reserve(tr, tr->n + 1))
        return FFACE_ENOMEM;
    fface_key k = *key;
    k.tcb.tension = clamp1(k.tcb.tension);
    k.tcb.continuity = clamp1(k.tcb.continuity);
    k.tcb.bias = clamp1(k.tcb.bias);
    tr->key[tr->n] = k;
    memcpy(tr->v + tr->n * tr->dim, values, tr->dim * sizeof *values);
    tr->n++;
    tr->prepared = 0;
    return FFACE_OK;
}

int fface_keytrack_remove(fface_keytrack *tr, size_t i)
{
    if (!tr || i >= tr->n)
        return FFACE_EINVAL;
    memmove(tr->key + i, tr->key + i + 1, (tr->n - i - 1) * sizeof *tr->key);
    memmove(tr->v + i * tr->dim, tr->v + (i + 1) * tr->dim, (tr->n - i - 1) * tr->dim * sizeof *tr->v);
    tr->n--;
    tr->prepared = 0;
    return FFACE_OK;
}

double *fface_keytrack_values(fface_keytrack *tr, size_t i)
{
    if (!tr || i >= tr->n)
        return NULL;
    tr->prepared = 0;
    return tr->v + i * tr->dim;
}

void fface_kb_tangents(const fface_tcb *tcb, double prev, double p, double next, double dt_prev, double dt_next,
                       double *ts, double *td)
{
    double t = tcb->tension, c = tcb->continuity, b = tcb->bias;
    double in = p - prev, out = next - p;
    double s = (1 - t) * (1 + b) * (1 + c) / 2 * in + (1 - t) * (1 - b) * (1 - c) / 2 * out;
    double d = (1 - t) * (1 + b) * (1 - c) / 2 * in + (1 - t) * (1 - b) * (1 + c) / 2 * out;
    /* Kochanek and Bartels' correction for unequal spacing: each tangent is measured in the
     * parameter of its own segment, so it is scaled by that segment's share of the two. */
    *ts = s * 2 * dt_next / (dt_prev + dt_next);
    *td = d * 2 * dt_prev / (dt_prev + dt_next);
}

double fface_hermite(double p0, double m0, double p1, double m1, double s)
{
    double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1;
}

int fface_keytrack_prepare(fface_keytrack *tr)
{
    if (!tr)
        return FFACE_EINVAL;
    size_t n = tr->n, dim = tr->dim;
    for (size_t i = 0; i < n; i++) {
        double *ts = tr->ts + i * dim, *td = tr->td + i * dim;
        int inner = i > 0 && i + 1 < n;
        const double *p = tr->v + i * dim, *pp = inner ? p - dim : p, *pn = inner ? p + dim : p;
        double dtp = inner ? tr->key[i].t - tr->key[i - 1].t : 0;
        double dtn = inner ? tr->key[i + 1].t - tr->key[i].t : 0;
        for (size_t c = 0; c < dim; c++) {
            ts[c] = td[c] = 0;
            if (!inner || dtp <= 0 || dtn <= 0)
                continue;   /* ends and jumps: zero tangents */
            if (pp[c] == p[c] || pn[c] == p[c])
                continue;   /* a hold stays flat */
            fface_kb_tangents(&tr->key[i].tcb, pp[c], p[c], pn[c], dtp, dtn, &ts[c], &td[c]);
        }
    }
    tr->prepared = 1;
    return FFACE_OK;
}

/* The segment [key i, key i+1] holding t, for t inside the keys' span; starts from *cursor. */
static size_t find_segment(const fface_keytrack *tr, double t, size_t hint)
{
    size_t i = hint < tr->n - 1 ? hint : 0;
    if (tr->key[i].t > t)
        i = 0;
    if (i + 8 < tr->n && tr->key[i + 8].t <= t) {   /* far away: bisect instead of walking */
        size_t lo = i, hi = tr->n - 1;
        while (hi - lo > 1) {
            size_t mid = lo + (hi - lo) / 2;
            if (tr->key[mid].t <= t)
                lo = mid;
            else
                hi = mid;
        }
        return lo;
    }
    while (i + 2 < tr->n && tr->key[i + 1].t <= t)
        i++;
    return i;
}

int fface_keytrack_eval(const fface_keytrack *tr, double t, size_t *cursor, double *out)
{
    if (!tr || !out || !tr->prepared || !isfinite(t))
        return FFACE_EINVAL;
    size_t dim = tr->dim, n = tr->n;
    if (n == 0 || t <= tr->key[0].t || t >= tr->key[n - 1].t) {
        const double *v = n == 0 ? NULL : tr->v + (t <= tr->key[0].t ? 0 : n - 1) * dim;
        for (size_t c = 0; c < dim; c++)
            out[c] = v ? v[c] : 0;
        return FFACE_OK;
    }
    size_t i = find_segment(tr, t, cursor ? *cursor : 0);
    if (cursor)
        *cursor = i;
    double len = tr->key[i + 1].t - tr->key[i].t;
    double s = len > 0 ? (t - tr->key[i].t) / len : 1;
    const double *p0 = tr->v + i * dim, *p1 = p0 + dim;
    const double *m0 = tr->ts + i * dim, *m1 = tr->td + (i + 1) * dim;
    for (size_t c = 0; c < dim; c++)
        out[c] = fface_hermite(p0[c], m0[c], p1[c], m1[c], s);
    return FFACE_OK;
}

/* ---- Expressivity maps ---- */

double fface_expressivity_amplitude(const fface_expressivity *e)
{
    return 1 + e->spc / 2;
}

double fface_expressivity_duration(const fface_expressivity *e)
{
    return 1 - e->tmp / 2;
}

fface_tcb fface_expressivity_tcb(const fface_expressivity *e)
{
    fface_tcb tcb = {.tension = clamp1(e->pwr), .continuity = e->fld < 0 ? clamp1(e->fld) : 0, .bias = 0};
    return tcb;
}

double fface_expressivity_fluidity(const fface_expressivity *e)
{
    return e->fld > 0 ? 1 + e->fld : 1;
}

double fface_expressivity_overshoot(const fface_expressivity *e)
{
    return e->pwr > 0 ? 0.2 * e->pwr : 0;
}

int fface_expressivity_repetitions(const fface_expressivity *e, int n0)
{
    if (n0 < 2)
        return n0 < 1 ? 1 : n0;
    long r = lround(n0 * (1 + e->rep));
    return r < 1 ? 1 : (int)r;
}

int fface_expressivity_active(const fface_expressivity *e, double activation)
{
    /* A small tolerance so that OAC = 0.5 keeps a behaviour of activation 0.5 despite rounding. */
    return activation >= 1 - e->oac - 1e-12;
}
