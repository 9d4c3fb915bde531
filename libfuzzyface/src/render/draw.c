/* Drawing a pose with cairo: the model's shapes in order (regions as smooth closed curves, filled
 * and outlined; lines as smooth open curves; irises clipped to the eye whites), an overlay of
 * labelled circles with a legend, and the outputs: an RGB raster, PNG, SVG and PDF.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "render/render_internal.h"

#include <cairo.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <ctype.h>
#include <dlfcn.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define RF_TWO_PI 6.283185307179586476925

struct fface_renderer {
    const fface_mesh *face;
    fface_render_opts opts;
    cairo_surface_t *surface;
    cairo_t *cr;
};

/* ---- options and colours ---- */

void fface_render_opts_init(fface_render_opts *o)
{
    memset(o, 0, sizeof *o);
    o->width = o->height = 512;
    o->background[0] = o->background[1] = o->background[2] = o->background[3] = 1.0;
    o->style = FFACE_RENDER_FILLED;
    o->line_width = 1.0;
    o->line_color[3] = 1.0;
}

static int unit_colour(const double c[4])
{
    for (int i = 0; i < 4; i++)
        if (!(c[i] >= 0.0 && c[i] <= 1.0))
            return 0;
    return 1;
}

int fface_render_opts_check(const fface_render_opts *o, fface_error *err)
{
    if (o->width < 1 || o->width > FFACE_RENDER_MAX_SIDE || o->height < 1 || o->height > FFACE_RENDER_MAX_SIDE)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "size %dx%d outside 1..%d", o->width, o->height,
                               FFACE_RENDER_MAX_SIDE);
    if (!(o->line_width > 0.0 && o->line_width <= 20.0))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "line width %g outside (0, 20]", o->line_width);
    if (!unit_colour(o->background) || !unit_colour(o->line_color))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "colour components outside [0, 1]");
    if (o->style != FFACE_RENDER_FILLED && o->style != FFACE_RENDER_LINES)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "unknown style %d", (int)o->style);
    return FFACE_OK;
}

static int hex_digit(int c)
{
    return isdigit(c) ? c - '0' : tolower(c) - 'a' + 10;
}

int rf_parse_hex(const char *s, double rgba[4])
{
    size_t n = s[0] == '#' ? strlen(s + 1) : 0;
    if (n != 3 && n != 6 && n != 8)
        return FFACE_EINVAL;
    for (size_t i = 1; i <= n; i++)
        if (!isxdigit((unsigned char)s[i]))
            return FFACE_EINVAL;
    double c[4] = {0, 0, 0, 1};
    for (int k = 0; k < (int)(n == 3 ? 3 : n / 2); k++)
        c[k] = n == 3 ? hex_digit(s[1 + k]) * 17 / 255.0
                      : (hex_digit(s[1 + 2 * k]) * 16 + hex_digit(s[2 + 2 * k])) / 255.0;
    memcpy(rgba, c, sizeof c);
    return FFACE_OK;
}

int fface_render_parse_color(const char *s, double rgba[4])
{
    static const struct {
        const char *name;
        double c[4];
    } names[] = {{"none", {0, 0, 0, 0}},          {"white", {1, 1, 1, 1}}, {"black", {0, 0, 0, 1}},
                 {"grey", {0.5, 0.5, 0.5, 1}}, {"gray", {0.5, 0.5, 0.5, 1}}};
    if (!s)
        return FFACE_EINVAL;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strcasecmp(s, names[i].name) == 0) {
            memcpy(rgba, names[i].c, sizeof names[i].c);
            return FFACE_OK;
        }
    return rf_parse_hex(s, rgba);
}

int fface_render_format_from_path(const char *path, fface_render_format *fmt)
{
    const char *dot = path ? strrchr(path, '.') : NULL;
    if (!dot || strchr(dot, '/'))
        return FFACE_EUNSUPPORTED;
    static const struct {
        const char *ext;
        fface_render_format f;
    } exts[] = {{".png", FFACE_RENDER_PNG}, {".svg", FFACE_RENDER_SVG}, {".pdf", FFACE_RENDER_PDF}};
    for (size_t i = 0; i < 3; i++)
        if (strcasecmp(dot, exts[i].ext) == 0) {
            *fmt = exts[i].f;
            return FFACE_OK;
        }
    return FFACE_EUNSUPPORTED;
}

/* ---- overlay ---- */

void fface_render_overlay_clear(fface_render_overlay *ov)
{
    memset(ov, 0, sizeof *ov);
}

int fface_render_overlay_add(fface_render_overlay *ov, const fface_render_circle *c, const double rgba[4], int dashed,
                             const char *label)
{
    if (ov->n == FFACE_RENDER_MAX_MARKS)
        return FFACE_ERANGE;
    fface_render_mark *m = &ov->mark[ov->n++];
    m->circle = *c;
    memcpy(m->rgba, rgba, sizeof m->rgba);
    m->dashed = dashed;
    snprintf(m->label, sizeof m->label, "%s", label ? label : "");
    return FFACE_OK;
}

int fface_render_overlay_legend(fface_render_overlay *ov, const double rgba[4], const char *text)
{
    if (ov->nlegend == FFACE_RENDER_MAX_LEGEND)
        return FFACE_ERANGE;
    memcpy(ov->legend[ov->nlegend].rgba, rgba, sizeof ov->legend[0].rgba);
    snprintf(ov->legend[ov->nlegend].text, sizeof ov->legend[0].text, "%s", text ? text : "");
    ov->nlegend++;
    return FFACE_OK;
}

/* ---- paths ---- */

static void set_rgba(cairo_t *cr, const double c[4])
{
    cairo_set_source_rgba(cr, c[0], c[1], c[2], c[3]);
}

/* A smooth curve through the shape's points (Catmull-Rom turned into cubic Bezier segments, the
 * tangent at P[i] parallel to P[i+1] - P[i-1]); at a corner, and at the ends of an open curve,
 * each side's tangent points at its neighbour instead, which leaves a kink. */
static void shape_path(cairo_t *cr, const fface_mesh_pose *pose, const rf_shape *sh, int closed)
{
    const double *xy = pose->xy;
    size_t n = sh->n, segs = closed ? n : n - 1;
#define PT(i) (xy + 2 * sh->pts[(i) % n])
    cairo_new_path(cr);
    cairo_move_to(cr, PT(0)[0], PT(0)[1]);
    for (size_t i = 0; i < segs; i++) {
        const double *p1 = PT(i), *p2 = PT(i + 1), *p0 = PT(i + n - 1), *p3 = PT(i + 2);
        int k1 = sh->corner[i] || (!closed && i == 0), k2 = sh->corner[(i + 1) % n] || (!closed && i + 1 == n - 1);
        double t1[2], t2[2];
        for (int d = 0; d < 2; d++) {
            t1[d] = k1 ? (p2[d] - p1[d]) / 3.0 : (p2[d] - p0[d]) / 6.0;
            t2[d] = k2 ? (p2[d] - p1[d]) / 3.0 : (p3[d] - p1[d]) / 6.0;
        }
        cairo_curve_to(cr, p1[0] + t1[0], p1[1] + t1[1], p2[0] - t2[0], p2[1] - t2[1], p2[0], p2[1]);
    }
#undef PT
    if (closed)
        cairo_close_path(cr);
}

static void clip_to(cairo_t *cr, const fface_mesh_pose *pose, const rf_shape *sh)
{
    if (sh->clip < 0)
        return;
    shape_path(cr, pose, &pose->face->shapes[sh->clip], 1);
    cairo_clip(cr);
}

/* ---- shapes ---- */

static void stroke_with(cairo_t *cr, const double c[4], double width)
{
    set_rgba(cr, c);
    cairo_set_line_width(cr, width);
    cairo_stroke(cr);
}

/* How much of a wrinkle shows: 1 for every other shape. */
static double opacity(const fface_mesh_pose *pose, const rf_shape *sh)
{
    if (!sh->appear)
        return 1.0;
    double a = pose->value[sh->appear] / sh->full;
    return a < 0 ? 0 : a > 1 ? 1 : a;
}

static void draw_outline(cairo_t *cr, const fface_mesh_pose *pose, const rf_shape *sh, const fface_render_opts *o)
{
    int closed = sh->kind == RF_REGION;
    double alpha = opacity(pose, sh);
    if (alpha <= 0)
        return;
    cairo_save(cr);
    clip_to(cr, pose, sh);
    shape_path(cr, pose, sh, closed);
    double line[4], fill[4], stroke[4];
    memcpy(line, o->line_color, sizeof line);
    memcpy(fill, sh->fill, sizeof fill);
    memcpy(stroke, sh->stroke, sizeof stroke);
    line[3] *= alpha;
    fill[3] *= alpha;
    stroke[3] *= alpha;
    if (o->style == FFACE_RENDER_LINES) {
        /* an opaque region hides what lies under it, as in a drawing: filled with the background,
         * or white when the background is not opaque (painting with OVER keeps SVG and PDF vector
         * drawings; SOURCE or CLEAR would make cairo fall back to an embedded image); a
         * translucent tint without an outline (the cheeks) is no line at all */
        int opaque = closed && sh->has_fill && sh->fill[3] >= 1.0;
        if (opaque) {
            const double white[4] = {1, 1, 1, 1};
            set_rgba(cr, o->background[3] >= 1.0 ? o->background : white);
            cairo_fill_preserve(cr);
        }
        if (opaque || sh->has_stroke)
            stroke_with(cr, line, (sh->width > 0.5 ? sh->width : 0.5) * o->line_width);
    } else {
        if (closed && sh->has_fill) {
            set_rgba(cr, fill);
            sh->has_stroke && sh->width > 0 ? cairo_fill_preserve(cr) : cairo_fill(cr);
        }
        if (sh->has_stroke && sh->width > 0)
            stroke_with(cr, stroke, sh->width * o->line_width);
    }
    cairo_new_path(cr);
    cairo_restore(cr);
}

static void ellipse(cairo_t *cr, double cx, double cy, double rx, double ry)
{
    cairo_save(cr);
    cairo_translate(cr, cx, cy);
    cairo_scale(cr, rx > 1e-6 ? rx : 1e-6, ry > 1e-6 ? ry : 1e-6);
    cairo_new_sub_path(cr);
    cairo_arc(cr, 0, 0, 1, 0, RF_TWO_PI);
    cairo_restore(cr);
}

static void draw_iris(cairo_t *cr, const fface_mesh_pose *pose, const rf_shape *sh, const fface_render_opts *o)
{
    double c[2], r[2];
    if (fface_mesh_pose_iris(pose, sh->eye, c, r))
        return;
    double k = pose->pupil_r[sh->eye] / pose->face->eye[sh->eye].iris;
    int lines = o->style == FFACE_RENDER_LINES;
    cairo_save(cr);
    clip_to(cr, pose, sh);
    cairo_new_path(cr);
    ellipse(cr, c[0], c[1], r[0], r[1]);
    if (!lines) {
        set_rgba(cr, sh->fill);
        cairo_fill_preserve(cr);
    }
    if (lines || (sh->has_stroke && sh->width > 0))
        stroke_with(cr, lines ? o->line_color : sh->stroke, (sh->width > 0 ? sh->width : 0.5) * o->line_width);
    ellipse(cr, c[0], c[1], k * r[0], k * r[1]);
    set_rgba(cr, lines ? o->line_color : sh->pupil);
    cairo_fill(cr);
    if (!lines) {   /* a catch light, up and to the viewer's left, so that the eye looks alive */
        ellipse(cr, c[0] - 0.35 * r[0], c[1] + 0.35 * r[1], 0.2 * r[0], 0.2 * r[1]);
        cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
        cairo_fill(cr);
    }
    cairo_restore(cr);
}

/* ---- overlay ---- */

static void draw_overlay(cairo_t *cr, const fface_render_overlay *ov, const fface_render_opts *o)
{
    double font = o->height / 32.0 > 9.0 ? o->height / 32.0 : 9.0, lw = font / 6.0;
    for (size_t i = 0; i < ov->n; i++) {
        const fface_render_mark *m = &ov->mark[i];
        double x, y, r = m->circle.r;
        cairo_new_path(cr);
        cairo_arc(cr, m->circle.x, m->circle.y, r, 0, RF_TWO_PI);
        cairo_save(cr);
        cairo_identity_matrix(cr);   /* line width and dashes in device units */
        double dash[2] = {lw * 3, lw * 2};
        cairo_set_dash(cr, dash, m->dashed ? 2 : 0, 0);
        stroke_with(cr, m->rgba, lw);
        cairo_restore(cr);
        x = m->circle.x + 0.72 * r;
        y = m->circle.y + 0.72 * r;
        cairo_user_to_device(cr, &x, &y);
        cairo_save(cr);
        cairo_identity_matrix(cr);
        cairo_set_font_size(cr, font * 0.8);
        set_rgba(cr, m->rgba);
        cairo_move_to(cr, x + 1, y - 1);
        cairo_show_text(cr, m->label);
        cairo_restore(cr);
    }
    cairo_save(cr);
    cairo_identity_matrix(cr);
    cairo_set_font_size(cr, font);
    for (size_t i = 0; i < ov->nlegend; i++) {
        double y = o->height - font * (0.6 + 1.3 * (double)(ov->nlegend - 1 - i));
        cairo_new_path(cr);
        cairo_arc(cr, font * 0.9, y - font * 0.35, font * 0.38, 0, RF_TWO_PI);
        set_rgba(cr, ov->legend[i].rgba);
        cairo_fill(cr);
        cairo_move_to(cr, font * 1.6, y);
        cairo_set_source_rgba(cr, 0.1, 0.1, 0.1, 1);
        cairo_show_text(cr, ov->legend[i].text);
    }
    cairo_restore(cr);
}

/* ---- the picture ---- */

/* Background, then the model's view box fitted in the picture (aspect kept, centred, y up). */
static void set_view(cairo_t *cr, const fface_mesh *f, const fface_render_opts *o)
{
    cairo_identity_matrix(cr);
    cairo_reset_clip(cr);
    cairo_save(cr);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    set_rgba(cr, o->background);
    cairo_paint(cr);
    cairo_restore(cr);
    const double *v = f->view;
    double sx = o->width / (v[2] - v[0]), sy = o->height / (v[3] - v[1]), s = sx < sy ? sx : sy;
    cairo_translate(cr, 0.5 * o->width, 0.5 * o->height);
    cairo_scale(cr, s, -s);
    cairo_translate(cr, -0.5 * (v[0] + v[2]), -0.5 * (v[1] + v[3]));
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
}

static int draw_all(cairo_t *cr, const fface_mesh_pose *pose, const fface_render_opts *o,
                    const fface_render_overlay *ov, fface_error *err)
{
    const fface_mesh *f = pose->face;
    set_view(cr, f, o);
    for (size_t i = 0; i < f->nshapes; i++) {
        if (f->shapes[i].kind == RF_IRIS)
            draw_iris(cr, pose, &f->shapes[i], o);
        else
            draw_outline(cr, pose, &f->shapes[i], o);
    }
    if (ov)
        draw_overlay(cr, ov, o);
    cairo_status_t st = cairo_status(cr);
    if (st != CAIRO_STATUS_SUCCESS)
        return fface_error_set(err, st == CAIRO_STATUS_NO_MEMORY ? FFACE_ENOMEM : FFACE_EIO, NULL, 0, 0, "cairo: %s",
                               cairo_status_to_string(st));
    return FFACE_OK;
}

/* ---- the raster renderer ---- */

int fface_renderer_alloc(const fface_mesh *face, const fface_render_opts *opts, fface_renderer **out,
                         fface_error *err)
{
    *out = NULL;
    int rc = fface_render_opts_check(opts, err);
    if (rc)
        return rc;
    fface_renderer *r = calloc(1, sizeof *r);
    if (!r)
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "out of memory");
    r->face = face;
    r->opts = *opts;
    r->surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, opts->width, opts->height);
    r->cr = cairo_create(r->surface);
    if (cairo_surface_status(r->surface) != CAIRO_STATUS_SUCCESS || cairo_status(r->cr) != CAIRO_STATUS_SUCCESS) {
        fface_renderer_free(r);
        return fface_error_set(err, FFACE_ENOMEM, NULL, 0, 0, "cannot allocate a %dx%d image", opts->width,
                               opts->height);
    }
    *out = r;
    return FFACE_OK;
}

void fface_renderer_free(fface_renderer *r)
{
    if (!r)
        return;
    if (r->cr)
        cairo_destroy(r->cr);
    if (r->surface)
        cairo_surface_destroy(r->surface);
    free(r);
}

int fface_renderer_draw(fface_renderer *r, const fface_mesh_pose *pose, const fface_render_overlay *ov,
                        fface_error *err)
{
    if (!pose || pose->face != r->face)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "the pose is not of the renderer's face");
    int rc = draw_all(r->cr, pose, &r->opts, ov, err);
    cairo_surface_flush(r->surface);
    return rc;
}

void fface_renderer_rgb(const fface_renderer *r, unsigned char *rgb)
{
    const unsigned char *data = cairo_image_surface_get_data(r->surface);
    int stride = cairo_image_surface_get_stride(r->surface);
    for (int y = 0; y < r->opts.height; y++) {
        const uint32_t *row = (const uint32_t *)(const void *)(data + (size_t)y * (size_t)stride);
        unsigned char *o = rgb + (size_t)y * (size_t)r->opts.width * 3;
        for (int x = 0; x < r->opts.width; x++) {
            uint32_t px = row[x];   /* native-endian premultiplied 0xAARRGGBB */
            o[3 * x] = (unsigned char)(px >> 16);
            o[3 * x + 1] = (unsigned char)(px >> 8);
            o[3 * x + 2] = (unsigned char)px;
        }
    }
}

static cairo_status_t write_cb(void *closure, const unsigned char *data, unsigned int length)
{
    return fwrite(data, 1, length, (FILE *)closure) == length ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

int fface_renderer_write_png(const fface_renderer *r, FILE *fp, fface_error *err)
{
    cairo_status_t st = cairo_surface_write_to_png_stream(r->surface, write_cb, fp);
    if (st == CAIRO_STATUS_SUCCESS && (fflush(fp) != 0 || ferror(fp)))
        st = CAIRO_STATUS_WRITE_ERROR;   /* fwrite buffers: a full disk shows at the flush */
    if (st != CAIRO_STATUS_SUCCESS)
        return fface_error_set(err, FFACE_EIO, NULL, 0, 0, "cannot write PNG: %s", cairo_status_to_string(st));
    return FFACE_OK;
}

/* ---- one-shot output in any format ---- */

static int write_vector(const fface_mesh_pose *pose, const fface_render_opts *opts, const fface_render_overlay *ov,
                        fface_render_format fmt, FILE *fp, fface_error *err)
{
    cairo_surface_t *s = fmt == FFACE_RENDER_SVG
                             ? cairo_svg_surface_create_for_stream(write_cb, fp, opts->width, opts->height)
                             : cairo_pdf_surface_create_for_stream(write_cb, fp, opts->width, opts->height);
    cairo_t *cr = cairo_create(s);
    int rc = draw_all(cr, pose, opts, ov, err);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    cairo_status_t st = cairo_surface_status(s);
    if (st == CAIRO_STATUS_SUCCESS && (fflush(fp) != 0 || ferror(fp)))
        st = CAIRO_STATUS_WRITE_ERROR;
    cairo_surface_destroy(s);
    if (!rc && st != CAIRO_STATUS_SUCCESS)
        rc = fface_error_set(err, st == CAIRO_STATUS_NO_MEMORY ? FFACE_ENOMEM : FFACE_EIO, NULL, 0, 0,
                             "cannot write %s: %s", fmt == FFACE_RENDER_SVG ? "SVG" : "PDF", cairo_status_to_string(st));
    return rc;
}

int fface_render_write(const fface_mesh_pose *pose, const fface_render_opts *opts, const fface_render_overlay *ov,
                       fface_render_format fmt, FILE *fp, fface_error *err)
{
    if (!pose || !opts || !fp)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "no pose, options or stream");
    if (fmt != FFACE_RENDER_PNG) {
        int rc = fface_render_opts_check(opts, err);
        return rc ? rc : write_vector(pose, opts, ov, fmt, fp, err);
    }
    fface_renderer *r = NULL;
    int rc = fface_renderer_alloc(pose->face, opts, &r, err);
    if (!rc)
        rc = fface_renderer_draw(r, pose, ov, err);
    if (!rc)
        rc = fface_renderer_write_png(r, fp, err);
    fface_renderer_free(r);
    return rc;
}

void fface_render_cleanup(void)
{
    cairo_debug_reset_static_data();
    /* cairo leaves fontconfig's own configuration; FcFini frees it. fontconfig is cairo's
     * dependency, not ours: find it among the loaded libraries instead of linking it. */
    void *fc = dlopen("libfontconfig.so.1", RTLD_LAZY);
    if (!fc)
        return;
    void (*fini)(void);
    *(void **)&fini = dlsym(fc, "FcFini");
    if (fini)
        fini();
    dlclose(fc);
}
