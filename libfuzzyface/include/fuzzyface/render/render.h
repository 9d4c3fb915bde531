/* fuzzyface-render: a headless face renderer driven by MPEG-4 FAPs (the consumer library `render`).
 *
 * Three layers:
 *   - a face mesh (fface_mesh): the feature points of a neutral face read from an XML file
 *     (datasets/face/face.xml, schema face.rng, format in docs/render.md), the FAPU measured on it,
 *     the point each FAP moves and the weights of the points that follow it, and a drawing;
 *   - a pose (fface_mesh_pose): the model deformed by one FAP frame: each FAP moves its point by
 *     value x FAPU along the standard's direction (fap.h), followers by weight x that, eyes turned
 *     by FAP 23-26, the head turned in 3D by FAP 48-50 about the model's pivot and projected;
 *   - drawing (fface_renderer, fface_render_write): smooth contours and filled regions with cairo,
 *     to an RGB raster (video frames), PNG, SVG or PDF, with an optional overlay of circles (the
 *     facial areas of a complex expression, as in Figure 5 of the paper).
 *
 * The header does not expose cairo: callers need neither its headers nor its types. The library
 * never prints, never exits and never runs another program (video encoding is the tool's).
 * Coordinates: model units (millimetres for the bundled face), x to the face's left (the viewer's
 * right), y up, z toward the viewer.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_RENDER_RENDER_H
#define FFACE_RENDER_RENDER_H
#include "fuzzyface/export.h"

#include <stddef.h>
#include <stdio.h>
#include "fuzzyface/error.h"
#include "fuzzyface/face.h"
#include "fuzzyface/fap.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------------------------ */
/* The face model */

typedef struct fface_mesh fface_mesh;

/* Read a face model (validated against datasets/face/face.rng, then checked: see docs/render.md).
 * Errors with file:line: FFACE_EIO, FFACE_EPARSE (not well-formed, entity declarations),
 * FFACE_ESCHEMA, FFACE_EDUP (a point id, region name, FAP or eye side given twice),
 * FFACE_ENOTFOUND (a reference to an unknown point or region, a FAPU point missing),
 * FFACE_ERANGE (a weight outside [-4, 4], min >= max, a size <= 0, too many points, a FAP that
 * needs a point without one or the reverse, degenerate FAPU distances), FFACE_ENOMEM.
 * *out is the caller's (fface_mesh_free); untouched on failure. */
FFACE_API int fface_mesh_load(const char *path, fface_mesh **out, fface_error *err);
/* The same from memory; name labels errors. */
FFACE_API int fface_mesh_load_memory(const char *data, size_t len, const char *name, fface_mesh **out,
                           fface_error *err);
/* The bundled model, datasets/face/face.xml of the data directory. */
FFACE_API int fface_mesh_load_bundled(fface_mesh **out, fface_error *err);
/* Free a model; NULL is a no-op. */
FFACE_API void fface_mesh_free(fface_mesh *face);

/* The model's name (the name attribute of <face>). */
FFACE_API const char *fface_mesh_name(const fface_mesh *face);
/* The neutral-face distances measured on the model's feature points (ES0 = |3.5-3.6|, IRISD0 =
 * |3.1-3.3|, ENS0 = vertical 3.5 to 9.15, MNS0 = vertical 9.15 to 2.2, MW0 = |8.3-8.4|) and the
 * FAPU computed from them with fface_fapu_from_distances. Either pointer may be NULL. */
FFACE_API void fface_mesh_fapu(const fface_mesh *face, fface_mesh_distances *d, fface_fapu *u);
/* Number of points, the index of a point by id (-1 when unknown), the id of index i (NULL when
 * out of range) and its neutral position (xyz; FFACE_EINVAL when out of range). */
FFACE_API size_t fface_mesh_npoints(const fface_mesh *face);
FFACE_API long fface_mesh_point_find(const fface_mesh *face, const char *id);
FFACE_API const char *fface_mesh_point_id(const fface_mesh *face, size_t i);
FFACE_API int fface_mesh_point_neutral(const fface_mesh *face, size_t i, double xyz[3]);
/* The plausible range [*lo, *hi] of FAP fap on this model, to which pose values are clamped.
 * FFACE_ENOTFOUND when the model does not render that FAP (FAP 1, 2, the tongue...). */
FFACE_API int fface_mesh_fap_range(const fface_mesh *face, int fap, double *lo, double *hi);

/* The model as JSON for other renderers (the browser face player of `fuzzyface render --html`):
 * its points, the terms each FAP moves them by, ranges, eyes, order constraints and shapes, numbers
 * in exact form; the rules that turn them into a pose are docs/render.md's. *json is the caller's
 * (free()). FFACE_EINVAL, FFACE_ENOMEM. */
FFACE_API int fface_render_rig_json(const fface_mesh *face, char **json, fface_error *err);

/* ------------------------------------------------------------------------------------------ */
/* Poses */

typedef struct fface_mesh_pose fface_mesh_pose;

/* A pose of face (the neutral face until set). face must outlive it. NULL when out of memory. */
FFACE_API fface_mesh_pose *fface_mesh_pose_alloc(const fface_mesh *face);
/* Free a pose; NULL is a no-op. */
FFACE_API void fface_mesh_pose_free(fface_mesh_pose *pose);

/* Deform the neutral face by the active FAPs of frame (inactive FAPs count as 0, the neutral
 * value; FAP 1 and 2 and the FAPs the model does not render are ignored), each multiplied by the
 * pose's gain first when the gain applies to it (fface_mesh_pose_set_gain). A value (after the
 * gain) outside the model's range, or not finite, is clamped to the range (NaN to 0); clamped, when not NULL, has
 * FFACE_NFAPS + 1 slots and gets 1 for each FAP clamped, 0 for the others. Returns the number of
 * FAPs clamped. Then the order constraints are applied (a lower point never above its upper
 * point: both go to their mean height) and the head rotation. Never allocates. */
FFACE_API int fface_mesh_pose_set(fface_mesh_pose *pose, const fface_fap_frame *frame, unsigned char *clamped);

/* Exaggeration of expressions: the gain multiplies every FAP value of the frames given to
 * fface_mesh_pose_set before they are clamped to the model's ranges, except the eyeball rotations
 * (FAP 23-26) and the head rotation (FAP 48-50): those are where the eyes look and how the head is
 * turned, not how intense the expression is, so a gain would change the gaze and pose of a stimulus
 * instead of its expression. Perception studies use it because the bundled library's values are
 * mild on this model (joy's lip corners at 127 MNS move 2.7 mm); 1, the default, renders the values
 * as given. */
#define FFACE_RENDER_MAX_GAIN 10.0
/* Set the gain of pose for the next fface_mesh_pose_set calls (the current points are not
 * changed). FFACE_EINVAL, gain untouched, unless 0 < gain <= FFACE_RENDER_MAX_GAIN. */
FFACE_API int fface_mesh_pose_set_gain(fface_mesh_pose *pose, double gain);
/* The gain of pose (1 for a new pose). */
FFACE_API double fface_mesh_pose_gain(const fface_mesh_pose *pose);
/* 1 when the gain applies to FAP fap (3..68 but not 23-26 and 48-50), 0 otherwise. */
FFACE_API int fface_render_fap_has_gain(int fap);

/* A frame holding the crisp apex values of expression e (each FAP of e active, the others not). */
FFACE_API void fface_render_frame_from_expr(const fface_expr *e, fface_fap_frame *frame);

/* Point i after the FAPs, before the head rotation (xyz), and after the rotation, projected on
 * the picture plane (xy, model units). FFACE_EINVAL when i is out of range. */
FFACE_API int fface_mesh_pose_point(const fface_mesh_pose *pose, size_t i, double xyz[3]);
FFACE_API int fface_mesh_pose_view(const fface_mesh_pose *pose, size_t i, double xy[2]);
/* Where the iris of eye side (0 left, 1 right) is drawn: its centre on the picture plane and its
 * horizontal and vertical radii (the iris foreshortened by the eye and head angles). FFACE_EINVAL
 * for an eye the model lacks. */
FFACE_API int fface_mesh_pose_iris(const fface_mesh_pose *pose, int side, double centre[2], double radii[2]);
/* The radius of the pupil of eye side (0 left, 1 right), in model units before foreshortening: the
 * model's pupil-radius grown by half of its dilation FAP (29, 30: the pupil's diameter in IRISD),
 * kept between 0.2 times the rest radius and 0.95 times the iris. FFACE_EINVAL for an eye the model
 * lacks. */
FFACE_API int fface_mesh_pose_pupil(const fface_mesh_pose *pose, int side, double *radius);

/* ------------------------------------------------------------------------------------------ */
/* Facial areas on the picture */

typedef struct fface_render_circle {
    double x, y, r;     /* centre and radius on the picture plane, model units */
} fface_render_circle;

/* The circles that mark area `area` (0-based) of map m on the pose: the points its FAPs move
 * (each FAP's point, its followers of weight >= 0.5, an eye's iris for eye FAPs): one circle
 * centred on their bounding box with a radius of half its longer side, or one per side when none
 * lies on the midline (brows, eyes, cheeks).
 * margin (model units, >= 0) is added to each radius. Writes at most cap circles and returns how
 * many the area has (0: the model has no point for any FAP of the area). */
FFACE_API size_t fface_mesh_area_circles(const fface_mesh_pose *pose, const fface_areamap *m, int area,
                               double margin, fface_render_circle *out, size_t cap);

/* ------------------------------------------------------------------------------------------ */
/* Drawing */

typedef enum {
    FFACE_RENDER_PNG,
    FFACE_RENDER_SVG,
    FFACE_RENDER_PDF
} fface_render_format;

/* The format a file name asks for by its extension (.png, .svg, .pdf, any case).
 * FFACE_EUNSUPPORTED for another or no extension (*fmt untouched). */
FFACE_API int fface_render_format_from_path(const char *path, fface_render_format *fmt);

typedef enum {
    FFACE_RENDER_FILLED,   /* filled regions with their outlines (the model's colours) */
    FFACE_RENDER_LINES     /* line drawing: contours stroked in the line colour; opaque regions
                              filled with the background (white when it is not opaque), so
                              they hide what they cover */
} fface_render_style;

#define FFACE_RENDER_MAX_SIDE 8192   /* largest width or height, pixels */

typedef struct fface_render_opts {
    int width, height;          /* pixels (PNG, raster) or points (SVG, PDF), 1..FFACE_RENDER_MAX_SIDE */
    double background[4];       /* r, g, b, alpha in [0, 1]; alpha 0 = transparent */
    fface_render_style style;
    double line_width;          /* multiplier of the model's line widths, in (0, 20] */
    double line_color[4];       /* the strokes of FFACE_RENDER_LINES */
} fface_render_opts;

/* Defaults: 512 x 512, opaque white, filled, line width x1, black lines. */
FFACE_API void fface_render_opts_init(fface_render_opts *o);
/* FFACE_EINVAL (err says which field) for sizes, colours or widths out of range. */
FFACE_API int fface_render_opts_check(const fface_render_opts *o, fface_error *err);
/* Parse a colour: "#rgb", "#rrggbb", "#rrggbbaa", "none" (transparent), or one of the names
 * white, black, grey, gray. FFACE_EINVAL for anything else (rgba untouched). */
FFACE_API int fface_render_parse_color(const char *s, double rgba[4]);

/* An overlay drawn over the face: circles with a label each, and a legend. */
#define FFACE_RENDER_MAX_MARKS 64
#define FFACE_RENDER_MAX_LEGEND 8
typedef struct fface_render_mark {
    fface_render_circle circle;
    double rgba[4];
    int dashed;                 /* 1: a dashed circle */
    char label[16];             /* drawn beside the circle ("F1"); may be "" */
} fface_render_mark;
typedef struct fface_render_overlay {
    size_t n, nlegend;
    fface_render_mark mark[FFACE_RENDER_MAX_MARKS];
    struct {
        double rgba[4];
        char text[96];
    } legend[FFACE_RENDER_MAX_LEGEND];
} fface_render_overlay;

/* Empty the overlay. */
FFACE_API void fface_render_overlay_clear(fface_render_overlay *ov);
/* Append a circle / a legend line. FFACE_ERANGE when full. label and text are truncated to fit. */
FFACE_API int fface_render_overlay_add(fface_render_overlay *ov, const fface_render_circle *c, const double rgba[4],
                             int dashed, const char *label);
FFACE_API int fface_render_overlay_legend(fface_render_overlay *ov, const double rgba[4], const char *text);

/* A raster renderer: one image of opts' size, reused frame after frame (video). */
typedef struct fface_renderer fface_renderer;

/* A renderer of face at opts (copied; checked as fface_render_opts_check). face must outlive it.
 * FFACE_EINVAL, FFACE_ENOMEM (*out NULL then). *out is the caller's (fface_renderer_free). */
FFACE_API int fface_renderer_alloc(const fface_mesh *face, const fface_render_opts *opts, fface_renderer **out,
                         fface_error *err);
FFACE_API void fface_renderer_free(fface_renderer *r);

/* Draw pose (of the renderer's face) and the overlay (may be NULL) into the raster.
 * FFACE_EINVAL for a pose of another face; FFACE_ENOMEM when cairo fails. */
FFACE_API int fface_renderer_draw(fface_renderer *r, const fface_mesh_pose *pose, const fface_render_overlay *ov,
                        fface_error *err);
/* The raster as packed 8-bit RGB, row after row, width x height x 3 bytes into rgb (alpha is
 * dropped: a transparent background comes out black). */
FFACE_API void fface_renderer_rgb(const fface_renderer *r, unsigned char *rgb);
/* Write the raster as PNG to fp (not closed). FFACE_EIO when writing fails. */
FFACE_API int fface_renderer_write_png(const fface_renderer *r, FILE *fp, fface_error *err);

/* Draw pose and overlay (may be NULL) in format fmt to fp (not closed): PNG through a raster,
 * SVG and PDF as vector drawings. FFACE_EINVAL (options, a pose of another face), FFACE_EIO,
 * FFACE_ENOMEM. */
FFACE_API int fface_render_write(const fface_mesh_pose *pose, const fface_render_opts *opts,
                       const fface_render_overlay *ov, fface_render_format fmt, FILE *fp,
                       fface_error *err);

/* Release the caches cairo keeps for the whole process (fonts of the overlay's text: cairo's font
 * faces and the fontconfig patterns they hold). Only for programs about to exit that want a clean
 * leak check (valgrind, LeakSanitizer); no renderer may be in use, and none is needed after. */
FFACE_API void fface_render_cleanup(void);

#ifdef __cplusplus
}
#endif
#endif
