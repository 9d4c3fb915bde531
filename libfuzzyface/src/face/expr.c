/* Facial expressions: a named, sorted vector of FAP entries, each a crisp apex value or a fuzzy set,
 * with provenance. Also the warning list the parsers of this module fill.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "fuzzyface/face.h"
#include "face/face_internal.h"
#include "base/base.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int fface_expr_init(fface_expr *e, const char *name)
{
    memset(e, 0, sizeof *e);
    return fface_expr_set_name(e, name);
}

void fface_expr_free(fface_expr *e)
{
    if (!e)
        return;
    BASE_FREE(e->name, e->source, e->notes, e->v, e->aus);
    memset(e, 0, sizeof *e);
}

/* Replace *slot by a copy of text (NULL clears); the old string is kept when the copy fails. */
static int replace_string(char **slot, const char *text)
{
    char *copy = NULL;
    if (text && !(copy = base_strdup(text)))
        return FFACE_ENOMEM;
    free(*slot);
    *slot = copy;
    return FFACE_OK;
}

int fface_expr_set_name(fface_expr *e, const char *name)
{
    if (!name || !name[0])
        return FFACE_EINVAL;
    return replace_string(&e->name, name);
}

int fface_expr_set_source(fface_expr *e, const char *source)
{
    return replace_string(&e->source, source);
}

int fface_expr_set_notes(fface_expr *e, const char *notes)
{
    return replace_string(&e->notes, notes);
}

int fface_expr_copy(fface_expr *dst, const fface_expr *src)
{
    memset(dst, 0, sizeof *dst);
    if ((src->name && !(dst->name = base_strdup(src->name))) ||
        (src->source && !(dst->source = base_strdup(src->source))) ||
        (src->notes && !(dst->notes = base_strdup(src->notes))))
        goto nomem;
    if ((src->n && !(dst->v = base_memdup(src->v, src->n * sizeof *dst->v))) ||
        (src->n_aus && !(dst->aus = base_memdup(src->aus, src->n_aus * sizeof *dst->aus))))
        goto nomem;
    dst->n = src->n;
    dst->n_aus = src->n_aus;
    return FFACE_OK;
nomem:
    fface_expr_free(dst);
    return FFACE_ENOMEM;
}

/* Index of the first entry whose FAP is >= fap (entries are sorted by FAP number). */
static size_t lower_bound(const fface_expr *e, int fap)
{
    size_t lo = 0, hi = e->n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (e->v[mid].fap < fap)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

const fface_fapvalue *fface_expr_get(const fface_expr *e, int fap)
{
    size_t i = lower_bound(e, fap);
    return (i < e->n && e->v[i].fap == fap) ? &e->v[i] : NULL;
}

static int check_fap_value(int fap, double value)
{
    if (fap < FFACE_FAP_FIRST || fap > FFACE_NFAPS)
        return FFACE_ERANGE;
    if (!isfinite(value))
        return FFACE_EINVAL;
    if (fabs(value) > FFACE_FAP_VALUE_MAX)
        return FFACE_ERANGE;
    return FFACE_OK;
}

/* Store entry (already checked) at its sorted place, replacing an entry for the same FAP. Entries are
 * few (at most 66), so growing by one and shifting is cheaper than anything cleverer. */
static int put_entry(fface_expr *e, const fface_fapvalue *entry)
{
    size_t i = lower_bound(e, entry->fap);
    if (i < e->n && e->v[i].fap == entry->fap) {
        e->v[i] = *entry;
        return FFACE_OK;
    }
    fface_fapvalue *bigger = realloc(e->v, (e->n + 1) * sizeof *bigger);
    if (!bigger)
        return FFACE_ENOMEM;
    e->v = bigger;
    memmove(&e->v[i + 1], &e->v[i], (e->n - i) * sizeof *e->v);
    e->v[i] = *entry;
    e->n++;
    return FFACE_OK;
}

int fface_expr_set_crisp(fface_expr *e, int fap, double value)
{
    int rc = check_fap_value(fap, value);
    if (rc)
        return rc;
    fface_fapvalue entry = {.fap = fap, .kind = FFACE_VALUE_CRISP, .value = value};
    fface_set_singleton(&entry.set, value, NULL);
    return put_entry(e, &entry);
}

/* A set is acceptable when the fuzzy module's own constructor accepts its points and every abscissa
 * stays within the value bound (so ranges and scaling cannot overflow). */
static int check_set(const fface_set *s)
{
    fface_set probe;
    if (s->n < 1 || s->n > FFACE_SET_MAX_POINTS || fface_set_polyline(&probe, s->p, s->n, NULL) != FFACE_OK)
        return FFACE_EINVAL;
    for (unsigned i = 0; i < s->n; i++)
        if (fabs(s->p[i].x) > FFACE_FAP_VALUE_MAX)
            return FFACE_ERANGE;
    return FFACE_OK;
}

int fface_expr_set_set(fface_expr *e, int fap, const fface_set *s)
{
    int rc = check_fap_value(fap, 0.0);
    if (rc || (rc = check_set(s)))
        return rc;
    double lo, hi;
    fface_set_core(s, &lo, &hi);
    fface_fapvalue entry = {.fap = fap, .kind = FFACE_VALUE_SET, .value = lo + (hi - lo) / 2, .set = *s};
    return put_entry(e, &entry);
}

int fface_expr_remove(fface_expr *e, int fap)
{
    size_t i = lower_bound(e, fap);
    if (i >= e->n || e->v[i].fap != fap)
        return FFACE_ENOTFOUND;
    memmove(&e->v[i], &e->v[i + 1], (e->n - i - 1) * sizeof *e->v);
    e->n--;
    return FFACE_OK;
}

/* Largest |x| of an entry: its value and every abscissa of its set. */
static double entry_magnitude(const fface_fapvalue *v)
{
    double m = fabs(v->value);
    for (unsigned i = 0; i < v->set.n; i++)
        if (fabs(v->set.p[i].x) > m)
            m = fabs(v->set.p[i].x);
    return m;
}

int fface_expr_scale(fface_expr *e, double factor)
{
    if (!isfinite(factor))
        return FFACE_EINVAL;
    /* Check everything first so that a failure leaves e unchanged. */
    for (size_t i = 0; i < e->n; i++)
        if (entry_magnitude(&e->v[i]) * fabs(factor) > FFACE_FAP_VALUE_MAX)
            return FFACE_EINVAL;
    for (size_t i = 0; i < e->n; i++) {
        e->v[i].value *= factor;
        fface_set_scale(&e->v[i].set, factor);
    }
    return FFACE_OK;
}

void fface_warnings_init(fface_warnings *w)
{
    memset(w, 0, sizeof *w);
}

void fface_warnings_free(fface_warnings *w)
{
    if (!w)
        return;
    free(w->item);
    memset(w, 0, sizeof *w);
}

int fface_warnings_add(fface_warnings *w, int code, const char *file, long line, const char *fmt, ...)
{
    if (!w)
        return FFACE_OK;
    if (BASE_GROW(w->item, w->cap, w->n))
        return FFACE_ENOMEM;
    fface_error *item = &w->item[w->n++];
    fface_error_set(item, code, file, line, 0, "%s", "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(item->message, sizeof item->message, fmt, ap);
    va_end(ap);
    return FFACE_OK;
}
