/* Poses of a face model: the neutral points moved by one FAP frame (value x FAPU along the FAP's
 * direction, followers by their weights), the order constraints, the eyes (FAP 23-26, 29, 30), the
 * head rotation (FAP 48-50) about the model's pivot, the projection on the picture plane, and the
 * circles that mark a facial area.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "render/render_internal.h"
#include "base/base.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

fface_mesh_pose *fface_mesh_pose_alloc(const fface_mesh *face)
{
    if (!face)
        return NULL;
    fface_mesh_pose *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    p->face = face;
    p->gain = 1.0;
    p->xyz = malloc((face->npts ? face->npts : 1) * 3 * sizeof *p->xyz);
    p->xy = malloc((face->npts ? face->npts : 1) * 2 * sizeof *p->xy);
    if (!p->xyz || !p->xy) {
        fface_mesh_pose_free(p);
        return NULL;
    }
    fface_fap_frame neutral;
    fface_fap_frame_clear(&neutral);
    fface_mesh_pose_set(p, &neutral, NULL);
    return p;
}

void fface_mesh_pose_free(fface_mesh_pose *pose)
{
    if (pose)
        BASE_FREE(pose->xyz, pose->xy, pose);
}

void fface_render_frame_from_expr(const fface_expr *e, fface_fap_frame *frame)
{
    fface_fap_frame_clear(frame);
    for (size_t i = 0; i < e->n; i++) {
        int k = e->v[i].fap;
        if (k >= FFACE_FAP_FIRST && k <= FFACE_NFAPS) {
            frame->value[k] = e->v[i].value;
            frame->active[k] = 1;
        }
    }
}

int fface_mesh_pose_set_gain(fface_mesh_pose *pose, double gain)
{
    /* written so that NaN fails too */
    if (!(gain > 0.0 && gain <= FFACE_RENDER_MAX_GAIN))
        return FFACE_EINVAL;
    pose->gain = gain;
    return FFACE_OK;
}

double fface_mesh_pose_gain(const fface_mesh_pose *pose)
{
    return pose->gain;
}

int fface_render_fap_has_gain(int fap)
{
    return fap >= FFACE_FAP_FIRST && fap <= FFACE_NFAPS && !(fap >= 23 && fap <= 26) && !(fap >= 48 && fap <= 50);
}

/* The value of FAP k in the frame, times the gain when it applies to k, clamped to the model's
 * range; *clamped set when it had to be. */
static double fap_value(const fface_mesh_pose *p, const fface_fap_frame *frame, int k, int *clamped)
{
    const fface_mesh *f = p->face;
    *clamped = 0;
    if (!frame->active[k] || !f->fap[k].present)
        return 0.0;
    double v = frame->value[k];
    if (fface_render_fap_has_gain(k))
        v *= p->gain;
    if (isnan(v)) {
        *clamped = 1;
        return 0.0;
    }
    if (v < f->fap[k].lo || v > f->fap[k].hi) {
        *clamped = 1;
        return v < f->fap[k].lo ? f->fap[k].lo : f->fap[k].hi;
    }
    return v;
}

/* R = Ry(yaw) Rx(pitch) Rz(roll): roll first, then pitch, then yaw; signs as the FAP table says
 * (pitch positive: the face turns down; yaw positive: to its left; roll positive: to its right). */
static void head_matrix(double pitch, double yaw, double roll, double m[3][3])
{
    double cp = cos(pitch), sp = sin(pitch), cy = cos(yaw), sy = sin(yaw), cr = cos(roll), sr = sin(roll);
    double rz[3][3] = {{cr, -sr, 0}, {sr, cr, 0}, {0, 0, 1}};
    double rx[3][3] = {{1, 0, 0}, {0, cp, -sp}, {0, sp, cp}};
    double ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
    double t[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            t[i][j] = rx[i][0] * rz[0][j] + rx[i][1] * rz[1][j] + rx[i][2] * rz[2][j];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[i][j] = ry[i][0] * t[0][j] + ry[i][1] * t[1][j] + ry[i][2] * t[2][j];
}

void rf_rotate(const double *rot, const double pivot[3], const double v[3], double out[3])
{
    double d[3] = {v[0] - pivot[0], v[1] - pivot[1], v[2] - pivot[2]};
    for (int i = 0; i < 3; i++)
        out[i] = pivot[i] + rot[3 * i] * d[0] + rot[3 * i + 1] * d[1] + rot[3 * i + 2] * d[2];
}

/* Every FAP that moves a point: its terms add weight x value x FAPU x direction to their points. */
static int displace(fface_mesh_pose *p, const fface_fap_frame *frame, unsigned char *clamped)
{
    const fface_mesh *f = p->face;
    int nclamped = 0;
    for (int k = FFACE_FAP_FIRST; k <= FFACE_NFAPS; k++) {
        int c;
        double v = fap_value(p, frame, k, &c);
        nclamped += c;
        p->value[k] = v;
        if (clamped)
            clamped[k] = (unsigned char)c;
        const rf_fap *fp = &f->fap[k];
        if (v == 0.0 || fp->point < 0)
            continue;
        double d = v * fp->unit;
        for (size_t t = fp->first; t < fp->first + fp->n; t++) {
            double *x = p->xyz + 3 * f->terms[t].point, w = f->terms[t].weight * d;
            x[0] += w * fp->dir[0];
            x[1] += w * fp->dir[1];
            x[2] += w * fp->dir[2];
        }
    }
    return nclamped;
}

/* A lower point never above its upper point (lids, lips): both go to their mean height. */
static void constrain(fface_mesh_pose *p)
{
    const fface_mesh *f = p->face;
    for (size_t i = 0; i < f->nabove; i++) {
        double *u = p->xyz + 3 * f->above[i].upper, *l = p->xyz + 3 * f->above[i].lower;
        if (u[1] < l[1])
            u[1] = l[1] = 0.5 * (u[1] + l[1]);
    }
}

static void set_eyes(fface_mesh_pose *p, const fface_fap_frame *frame)
{
    const fface_mesh *f = p->face;
    for (int s = 0; s < 2; s++) {
        const rf_eye *e = &f->eye[s];
        if (!e->present)
            continue;
        int c;
        p->eye_yaw[s] = fap_value(p, frame, e->yaw, &c) * f->fapu.au;
        p->eye_pitch[s] = fap_value(p, frame, e->pitch, &c) * f->fapu.au;
        /* dilate counts pupil diameter in IRISD: the radius grows by half of it */
        double r = e->pupil_r + 0.5 * fap_value(p, frame, e->dilate, &c) * f->fapu.irisd;
        double lo = 0.2 * e->pupil_r, hi = 0.95 * e->iris;
        p->pupil_r[s] = r < lo ? lo : r > hi ? hi : r;
    }
}

int fface_mesh_pose_set(fface_mesh_pose *pose, const fface_fap_frame *frame, unsigned char *clamped)
{
    const fface_mesh *f = pose->face;
    for (size_t i = 0; i < f->npts; i++)
        memcpy(pose->xyz + 3 * i, f->pts[i].p, sizeof f->pts[i].p);
    if (clamped)
        memset(clamped, 0, FFACE_NFAPS + 1);
    int n = displace(pose, frame, clamped);
    constrain(pose);
    set_eyes(pose, frame);
    int c;
    pose->head_pitch = fap_value(pose, frame, 48, &c) * f->fapu.au;
    pose->head_yaw = fap_value(pose, frame, 49, &c) * f->fapu.au;
    pose->head_roll = fap_value(pose, frame, 50, &c) * f->fapu.au;
    head_matrix(pose->head_pitch, pose->head_yaw, pose->head_roll, pose->rot);
    for (size_t i = 0; i < f->npts; i++) {
        double v[3];
        if (f->pts[i].head)
            rf_rotate(&pose->rot[0][0], f->pivot, pose->xyz + 3 * i, v);
        else
            memcpy(v, pose->xyz + 3 * i, sizeof v);
        /* orthographic projection on the picture plane (z is depth only) */
        pose->xy[2 * i] = v[0];
        pose->xy[2 * i + 1] = v[1];
    }
    return n;
}

int fface_mesh_pose_point(const fface_mesh_pose *pose, size_t i, double xyz[3])
{
    if (i >= pose->face->npts)
        return FFACE_EINVAL;
    memcpy(xyz, pose->xyz + 3 * i, 3 * sizeof *xyz);
    return FFACE_OK;
}

int fface_mesh_pose_view(const fface_mesh_pose *pose, size_t i, double xy[2])
{
    if (i >= pose->face->npts)
        return FFACE_EINVAL;
    memcpy(xy, pose->xy + 2 * i, 2 * sizeof *xy);
    return FFACE_OK;
}

/* The iris centre: the eyeball (depth behind the pupil) turned by the eye's yaw and pitch, then the
 * head; the radii foreshortened by the cosines of the eye and head angles. */
int fface_mesh_pose_iris(const fface_mesh_pose *pose, int side, double centre[2], double radii[2])
{
    const fface_mesh *f = pose->face;
    if (side < 0 || side > 1 || !f->eye[side].present)
        return FFACE_EINVAL;
    const rf_eye *e = &f->eye[side];
    const double *pu = pose->xyz + 3 * e->pupil;
    double y = pose->eye_yaw[side], p = pose->eye_pitch[side];
    double c[3] = {pu[0] + e->depth * sin(y) * cos(p), pu[1] - e->depth * sin(p),
                   pu[2] - e->depth + e->depth * cos(y) * cos(p)};
    double v[3];
    if (f->pts[e->pupil].head)
        rf_rotate(&pose->rot[0][0], f->pivot, c, v);
    else
        memcpy(v, c, sizeof v);
    centre[0] = v[0];
    centre[1] = v[1];
    radii[0] = e->iris * fabs(cos(y + pose->head_yaw));
    radii[1] = e->iris * fabs(cos(p + pose->head_pitch));
    return FFACE_OK;
}

int fface_mesh_pose_pupil(const fface_mesh_pose *pose, int side, double *radius)
{
    if (side < 0 || side > 1 || !pose->face->eye[side].present)
        return FFACE_EINVAL;
    *radius = pose->pupil_r[side];
    return FFACE_OK;
}

/* ---- area circles ---- */

typedef struct bbox {
    double x0, y0, x1, y1;
    int n;
} bbox;

static void bbox_add(bbox *b, double x, double y)
{
    if (!b->n || x < b->x0)
        b->x0 = x;
    if (!b->n || x > b->x1)
        b->x1 = x;
    if (!b->n || y < b->y0)
        b->y0 = y;
    if (!b->n || y > b->y1)
        b->y1 = y;
    b->n++;
}

/* Which side a neutral x is on: 0 the face's left (x > 0), 1 its right, 2 the midline. */
static int side_of(double x)
{
    return x > 1e-9 ? 0 : x < -1e-9 ? 1 : 2;
}

/* Add to box[side] what FAP k of the area moves. */
static void area_fap(const fface_mesh_pose *pose, int k, bbox box[3])
{
    const fface_mesh *f = pose->face;
    const rf_fap *fp = &f->fap[k];
    for (size_t t = fp->first; fp->point >= 0 && t < fp->first + fp->n; t++) {
        int i = f->terms[t].point;
        if (fabs(f->terms[t].weight) >= 0.5)
            bbox_add(&box[side_of(f->pts[i].p[0])], pose->xy[2 * i], pose->xy[2 * i + 1]);
    }
    for (int s = 0; s < 2; s++) {
        const rf_eye *e = &f->eye[s];
        double c[2], r[2];
        if (!e->present || (k != e->yaw && k != e->pitch && k != e->dilate) || fface_mesh_pose_iris(pose, s, c, r))
            continue;
        bbox *b = &box[side_of(f->pts[e->pupil].p[0])];
        bbox_add(b, c[0] - r[0], c[1] - r[1]);
        bbox_add(b, c[0] + r[0], c[1] + r[1]);
    }
}

static fface_render_circle circle_of(const bbox *b, double margin)
{
    double w = b->x1 - b->x0, h = b->y1 - b->y0;
    /* half the longer side: the circle spans the area's long axis (a brow's length) without reaching
     * far past its short one, as the circles of the paper's Figure 5 do */
    fface_render_circle c = {0.5 * (b->x0 + b->x1), 0.5 * (b->y0 + b->y1), 0.5 * (w > h ? w : h) + margin};
    return c;
}

size_t fface_mesh_area_circles(const fface_mesh_pose *pose, const fface_areamap *m, int area, double margin,
                               fface_render_circle *out, size_t cap)
{
    bbox box[3] = {{0}};
    if (area < 0 || area >= m->n_areas)
        return 0;
    for (int k = 1; k <= FFACE_NFAPS; k++)
        if (m->area_of_fap[k] == area && pose->face->fap[k].present)
            area_fap(pose, k, box);
    if (margin < 0)
        margin = 0;
    size_t n = 0;
    if (box[2].n || !box[0].n || !box[1].n) {  /* on the midline or one-sided: one circle round all */
        bbox all = {0};
        for (int s = 0; s < 3; s++)
            if (box[s].n) {
                bbox_add(&all, box[s].x0, box[s].y0);
                bbox_add(&all, box[s].x1, box[s].y1);
            }
        if (!all.n)
            return 0;
        if (cap > 0)
            out[0] = circle_of(&all, margin);
        return 1;
    }
    for (int s = 0; s < 2; s++, n++)
        if (n < cap)
            out[n] = circle_of(&box[s], margin);
    return n;
}
