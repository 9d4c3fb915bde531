/* The face model as data for other renderers (the browser face player, web/player/player.js): the
 * neutral points, what each FAP moves and how far, the eyes, the order constraints and the shapes,
 * exactly as pose.c and draw.c use them, so that a renderer that follows docs/render.md's rules
 * gives the same geometry. JSON through jansson.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "render_internal.h"

#include <jansson.h>
#include <stdlib.h>

/* Every builder below sets *bad when one of jansson's allocations failed (a value or a container
 * it could not make, an append or a set it refused), so that the document is dropped rather than
 * handed over with pieces missing. */
static json_t *ok(json_t *v, int *bad)
{
    if (!v)
        *bad = 1;
    return v;
}

/* Append v (NULL: not made) to array a; a fails too when a is NULL (v is freed then). */
static void append(json_t *a, json_t *v, int *bad)
{
    if (json_array_append_new(a, v))
        *bad = 1;
}

static void set(json_t *o, const char *key, json_t *v, int *bad)
{
    if (json_object_set_new(o, key, v))
        *bad = 1;
}

static json_t *vec(const double *v, size_t n, int *bad)
{
    json_t *a = ok(json_array(), bad);
    for (size_t i = 0; i < n; i++)
        append(a, json_real(v[i]), bad);
    return a;
}

static json_t *points_json(const fface_mesh *f, int *bad)
{
    json_t *a = ok(json_array(), bad);
    for (size_t i = 0; i < f->npts; i++)
        append(a, json_pack("{s:s, s:o, s:b}", "id", f->pts[i].id, "p", vec(f->pts[i].p, 3, bad), "head",
                            f->pts[i].head), bad);
    return a;
}

/* Per FAP number (index 0..68; null for the FAPs the model does not render). */
static json_t *faps_json(const fface_mesh *f, int *bad)
{
    json_t *a = ok(json_array(), bad);
    for (int k = 0; k <= FFACE_NFAPS; k++) {
        const rf_fap *fp = &f->fap[k];
        if (!fp->present) {
            append(a, json_null(), bad);
            continue;
        }
        json_t *terms = ok(json_array(), bad);
        for (size_t t = fp->first; t < fp->first + fp->n; t++)
            append(terms, json_pack("[i, f]", f->terms[t].point, f->terms[t].weight), bad);
        append(a, json_pack("{s:i, s:f, s:f, s:o, s:f, s:o}", "point", fp->point, "lo", fp->lo, "hi", fp->hi, "dir",
                            vec(fp->dir, 3, bad), "unit", fp->unit, "terms", terms), bad);
    }
    return a;
}

static json_t *eyes_json(const fface_mesh *f, int *bad)
{
    json_t *a = ok(json_array(), bad);
    for (int s = 0; s < 2; s++) {
        const rf_eye *e = &f->eye[s];
        append(a, !e->present ? json_null()
                              : json_pack("{s:i, s:f, s:f, s:f, s:i, s:i, s:i}", "pupil", e->pupil, "depth", e->depth,
                                          "iris", e->iris, "pupil_r", e->pupil_r, "yaw", e->yaw, "pitch", e->pitch,
                                          "dilate", e->dilate),
               bad);
    }
    return a;
}

static const char *kind_name(rf_shape_kind k)
{
    return k == RF_REGION ? "region" : k == RF_LINE ? "line" : "iris";
}

static json_t *shape_json(const rf_shape *sh, int *bad)
{
    json_t *pts = ok(json_array(), bad), *corner = ok(json_array(), bad);
    for (size_t i = 0; i < sh->n; i++) {
        append(pts, json_integer(sh->pts[i]), bad);
        append(corner, json_integer(sh->corner[i]), bad);
    }
    json_t *o = ok(json_pack("{s:s, s:s, s:o, s:o, s:f, s:i, s:i, s:i, s:f}", "kind", kind_name(sh->kind), "name",
                             sh->name, "pts", pts, "corner", corner, "width", sh->width, "clip", sh->clip, "eye", sh->eye,
                             "appear", sh->appear, "full", sh->full),
                   bad);
    set(o, "fill", sh->has_fill || sh->kind == RF_IRIS ? vec(sh->fill, 4, bad) : json_null(), bad);
    set(o, "stroke", sh->has_stroke ? vec(sh->stroke, 4, bad) : json_null(), bad);
    if (sh->kind == RF_IRIS)
        set(o, "pupil", vec(sh->pupil, 4, bad), bad);
    return o;
}

/* The whole rig, or NULL when an allocation failed. */
static json_t *rig_json(const fface_mesh *f)
{
    int bad = 0;
    json_t *shapes = ok(json_array(), &bad), *above = ok(json_array(), &bad);
    for (size_t i = 0; i < f->nshapes; i++)
        append(shapes, shape_json(&f->shapes[i], &bad), &bad);
    for (size_t i = 0; i < f->nabove; i++)
        append(above, json_pack("[i, i]", f->above[i].upper, f->above[i].lower), &bad);
    json_t *root = ok(json_pack("{s:s, s:o, s:o, s:f, s:f, s:o, s:o, s:o, s:o, s:o}", "name", f->name, "view",
                                vec(f->view, 4, &bad), "pivot", vec(f->pivot, 3, &bad), "au", f->fapu.au, "irisd",
                                f->fapu.irisd, "points", points_json(f, &bad), "faps", faps_json(f, &bad), "eyes",
                                eyes_json(f, &bad), "above", above, "shapes", shapes),
                      &bad);
    if (bad) {
        json_decref(root);
        return NULL;
    }
    return root;
}

int fface_render_rig_json(const fface_mesh *face, char **json, fface_error *err)
{
    if (!face || !json)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "fface_render_rig_json: NULL argument");
    json_t *root = rig_json(face);
    /* real numbers in their shortest exact form, so that both renderers start from the same doubles */
    *json = root ? json_dumps(root, JSON_COMPACT | JSON_ENSURE_ASCII | JSON_REAL_PRECISION(17)) : NULL;
    json_decref(root);
    return *json ? FFACE_OK : fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
}
