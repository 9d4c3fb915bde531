/* `fuzzyface render`: pictures and videos of the face from FAPs (a .fap animation, an expression of
 * a library, or a complex expression as `fuzzyface complex --format json` writes it, with its
 * facial areas circled by source as in Figure 5 of the paper).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <getopt.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "common/cli.h"
#include "common/complex_json.h"
#include "common/render_cli.h"
#include "render_html.h"
#include "fuzzyface/face.h"

const char fface_usage_render[] =
    "Usage: fuzzyface render FILE.fap -o DIR [--force]           one PNG per frame: DIR/frame_NNNNN.png\n"
    "       fuzzyface render FILE.fap -o OUT.mp4 [--wav SPEECH.wav] video through ffmpeg (.mp4 .mkv .mov)\n"
    "       fuzzyface render FILE.fap --frame N -o FACE.png          frame number N only (.csv: its feature points)\n"
    "       fuzzyface render FILE.fap --html OUT.html [--wav SPEECH.wav] a face player for the browser\n"
    "       fuzzyface render expression LIB EXPR -o FACE.png         an expression's apex values\n"
    "       fuzzyface render complex RESULT.json -o FACE.png [--areas]\n"
    "Draw the face model (datasets/face/face.xml) moved by MPEG-4 FAPs. Pictures are PNG, SVG or PDF\n"
    "by the extension of -o. RESULT.json is the output of `fuzzyface complex --format json`; --areas\n"
    "circles each facial area by its source (felt blue, fake red, neutral grey dashed). FAP values\n"
    "outside the model's ranges are clamped, with a warning naming the FAP and the frame. A video's\n"
    "duration is its frame count / fps; the wav is cut or padded with silence to it. When ffmpeg is\n"
    "missing or fails, nothing is written at OUT and the frames go to OUT.frames/ instead (exit 1).\n"
    "Every output is written under a temporary name and renamed when complete.\n\n"
    "Options:\n"
    "  -o, --output PATH     the picture, video or folder to write (required; - : a PNG on stdout)\n"
    "  --force               replace an existing folder of frames\n"
    "  --frame N             render the frame numbered N (as written in FILE.fap)\n"
    "  --wav FILE            audio to mux into the video, or to play with --html\n"
    "  --html OUT.html       one self-contained page: the face as SVG moved by the frames, play/pause,\n"
    "                        a frame scrubber, in sync with the wav\n"
    "  --areas               (complex) circle the facial areas by source, with a legend\n"
    "  --area-map NAME       (complex) the area map of datasets/areas.xml (default masking)\n"
    RC_HELP
    "  --quiet               no progress bar\n"
    "  -h, --help            show this help\n\n"
    "Exit status: 0 success, 1 bad input or failure (unreadable input, existing folder, ffmpeg missing\n"
    "or failing), 2 usage error.\n";

enum { OPT_FORCE = 256, OPT_FRAME, OPT_WAV, OPT_AREAS, OPT_AREAMAP, OPT_QUIET, OPT_HTML };

typedef struct args {
    rc_setup setup;
    const char *output, *wav, *area_map, *html;
    const char *pos[4];
    int npos;
    bool force, areas, has_frame;
    long frame;
} args;

static int take_option(void *ctx, int c, const char *arg)
{
    args *a = ctx;
    switch (c) {
    case OPT_FRAME:
        a->has_frame = true;
        return cli_long_option("render", "--frame", arg, 0, LONG_MAX, "a frame number", &a->frame);
    case ':':
    case '?': return cli_bad_option("render", c, arg);
    default: return rc_parse_common("render", c, arg, &a->setup);
    }
    return CLI_OK;
}

static int parse_args(int argc, char **argv, args *a)
{
    memset(a, 0, sizeof *a);
    rc_setup_init(&a->setup);
    a->area_map = "masking";
    const cli_opt opts[] = {
        CLI_VALUE("output", 'o', &a->output), CLI_FLAG("force", OPT_FORCE, &a->force),
        CLI_OPT("frame", required_argument, OPT_FRAME), CLI_VALUE("wav", OPT_WAV, &a->wav),
        CLI_FLAG("areas", OPT_AREAS, &a->areas), CLI_VALUE("area-map", OPT_AREAMAP, &a->area_map),
        CLI_FLAG("quiet", OPT_QUIET, &a->setup.quiet), CLI_VALUE("html", OPT_HTML, &a->html),
        CLI_OPT("help", no_argument, 'h'), RC_LONGOPTS, CLI_OPTS_END};
    int rc = cli_options(argc, argv, ":o:h", opts, take_option, a);
    if (rc != CLI_OK)
        return rc;
    for (int i = optind; i < argc; i++) {
        if (a->npos == 4)
            return cli_usage_error("render", "unexpected argument '%s'", argv[i]);
        a->pos[a->npos++] = argv[i];
    }
    if (!a->npos)
        return cli_usage_error("render", "missing the input (FILE.fap, expression LIB EXPR or complex RESULT.json)");
    if (a->html && a->output)
        return cli_usage_error("render", "--html OUT.html is the output: no -o with it");
    if (!a->html && (!a->output || !*a->output))
        return cli_usage_error("render", "-o PATH is required");
    return CLI_OK;
}

/* ---- render FILE.fap ---- */

static int one_frame(const args *a, const fface_mesh *face, const fface_fap_anim *anim, rc_warner *w)
{
    for (long i = 0; i < anim->nframes; i++)
        if (anim->frames[i].number == a->frame) {
            fface_mesh_pose *pose = rc_pose_alloc(&a->setup, face);
            if (!pose) {
                cli_error("out of memory");
                return CLI_FAIL;
            }
            rc_pose_frame(face, pose, &anim->frames[i], a->frame, w);
            int rc = rh_is_points(a->output) ? rh_write_points(face, pose, a->output)
                                             : rc_write_picture(&a->setup, pose, NULL, a->output);
            fface_mesh_pose_free(pose);
            return rc;
        }
    cli_error("%s: no frame numbered %ld (%ld frames, numbered %ld..%ld)", a->pos[0], a->frame, anim->nframes,
              anim->nframes ? anim->frames[0].number : 0, anim->nframes ? anim->frames[anim->nframes - 1].number : 0);
    return CLI_FAIL;
}

/* The .fap file path, whole; CLI_OK or CLI_FAIL (message printed). */
static int load_anim(const char *path, fface_fap_anim **anim)
{
    fface_error err;
    fface_error_clear(&err);
    return fface_fap_anim_load(path, anim, &err) ? cli_report(&err) : CLI_OK;
}

static int render_html(const args *a, const fface_mesh *face)
{
    if (a->has_frame)
        return cli_usage_error("render", "--html plays every frame: no --frame");
    fface_fap_anim *anim;
    if (load_anim(a->pos[0], &anim) != CLI_OK)
        return CLI_FAIL;
    int rc = rh_write_html(&a->setup, face, anim, a->wav, a->html);
    fface_fap_anim_free(anim);
    return rc;
}

/* The extension of path's last component ("" when it has none; a trailing '/' means a folder). */
static const char *extension(const char *path)
{
    const char *base = strrchr(path, '/'), *dot = strrchr(path, '.');
    return dot && (!base || dot > base) && dot[1] ? dot : "";
}

static int render_fap(const args *a, const fface_mesh *face)
{
    if (a->npos != 1)
        return cli_usage_error("render", "unexpected argument '%s'", a->pos[1]);
    if (a->html)
        return render_html(a, face);
    bool video = rc_is_video(a->output);
    fface_render_format fmt;
    bool picture = fface_render_format_from_path(a->output, &fmt) == FFACE_OK || strcmp(a->output, "-") == 0 ||
                   rh_is_points(a->output);
    if (!video && !picture && *extension(a->output))   /* x.gif used to become a folder of PNGs */
        return cli_usage_error("render", "-o %s: unknown extension '%s': a video is .mp4, .mkv or .mov, a picture "
                               ".png, .svg or .pdf (with --frame); a folder of frames has no extension (or end "
                               "it with '/')", a->output, extension(a->output));
    if (a->has_frame && !picture)
        return cli_usage_error("render", "--frame needs a picture (-o FACE.png, .svg or .pdf)");
    if (!a->has_frame && picture)
        return cli_usage_error("render", "-o %s is one picture: give --frame N, or a folder or a video", a->output);
    if (a->wav && !video)
        return cli_usage_error("render", "--wav needs a video output (.mp4, .mkv, .mov)");
    fface_fap_anim *anim;
    if (load_anim(a->pos[0], &anim) != CLI_OK)
        return CLI_FAIL;
    rc_warner w;
    rc_warner_init(&w, a->pos[0], &a->setup);
    int rc;
    if (a->has_frame) {
        rc = one_frame(a, face, anim, &w);
    } else if (video) {
        size_t n = strlen(a->output) + 8;
        char *fallback = malloc(n);
        if (fallback)
            snprintf(fallback, n, "%s.frames", a->output);
        rc = fallback ? rc_write_video(&a->setup, face, anim, a->output, a->wav, fallback, a->force, &w)
                      : (cli_error("out of memory"), CLI_FAIL);
        free(fallback);
    } else {
        rc = rc_write_frames(&a->setup, face, anim, a->output, a->force, &w);
    }
    rc_warner_finish(&w);
    fface_fap_anim_free(anim);
    return rc;
}

/* ---- render expression LIB EXPR ---- */

static int render_expression(const args *a, const fface_mesh *face)
{
    if (a->npos != 3)
        return cli_usage_error("render", "expression needs LIB and EXPR");
    fface_library *lib;
    fface_error err;
    fface_error_clear(&err);
    if (fface_library_load(a->pos[1], &lib, &err))
        return cli_report(&err);
    const fface_expr *e = fface_library_find(lib, a->pos[2]);
    int rc = CLI_FAIL;
    fface_mesh_pose *pose = rc_pose_alloc(&a->setup, face);
    if (!e) {
        cli_error("%s: no expression named '%s'", a->pos[1], a->pos[2]);
    } else if (!pose) {
        cli_error("out of memory");
    } else {
        fface_fap_frame frame;
        fface_render_frame_from_expr(e, &frame);
        rc_warner w;
        rc_warner_init(&w, a->pos[2], &a->setup);
        rc_pose_frame(face, pose, &frame, 0, &w);
        rc_warner_finish(&w);
        rc = rc_write_picture(&a->setup, pose, NULL, a->output);
    }
    fface_mesh_pose_free(pose);
    fface_library_free(lib);
    return rc;
}

/* ---- render complex RESULT.json ---- */

/* The apex values of the result's FAPs into frame. */
static int result_frame(const char *path, const cxj_result *r, fface_fap_frame *frame)
{
    fface_fap_frame_clear(frame);
    if (!r->has_faps) {
        cli_error("%s: no \"faps\" array (is it `fuzzyface complex --format json` output?)", path);
        return CLI_FAIL;
    }
    for (size_t i = 0; i < r->nfaps; i++) {
        frame->value[r->faps[i].fap] = r->faps[i].value;
        frame->active[r->faps[i].fap] = 1;
    }
    return CLI_OK;
}

/* The FAPs of the result must sit in the areas the map gives them ("-": in no area, as `complex`
 * writes FAP 18, the head and the tongue). */
static int check_map(const char *path, const cxj_result *r, const fface_areamap *m)
{
    for (size_t i = 0; i < r->nfaps; i++) {
        const char *area = r->faps[i].area;
        int k = r->faps[i].fap, in = fface_areamap_area_of(m, k);
        if (area && in < 0 && strcmp(area, "-") == 0)
            continue;
        if (area && (in < 0 || strcmp(m->area_name[in], area) != 0)) {
            cli_error("%s: FAP %d is in area '%s' there but in '%s' in map '%s' (choose the map with --area-map)", path,
                      k, area, in < 0 ? "none" : m->area_name[in], m->name);
            return CLI_FAIL;
        }
    }
    return CLI_OK;
}

static const double blue[4] = {0.10, 0.35, 0.85, 1}, red[4] = {0.85, 0.12, 0.12, 1}, grey[4] = {0.45, 0.45, 0.45, 1};

/* The circles of one area; kind 0 felt, 1 fake, 2 neutral (the legend's order). */
static int add_area(const char *path, const cxj_area *ar, size_t i, const fface_mesh_pose *pose, const fface_areamap *m,
                    fface_render_overlay *ov, int used[3])
{
    long idx = fface_areamap_index(m, ar->name);
    if (idx < 0) {
        cli_error("%s: areas[%zu]: needs an \"area\" of map '%s'", path, i, m->name);
        return CLI_FAIL;
    }
    int kind = ar->source == FFACE_PLOT_SOURCE_FELT ? 0 : ar->source == FFACE_PLOT_SOURCE_FAKE ? 1 : 2;
    used[kind] = 1;
    fface_render_circle c[4];
    size_t n = fface_mesh_area_circles(pose, m, (int)idx, 2.5, c, 4);
    char label[24];
    snprintf(label, sizeof label, "F%d", (int)idx + 1);   /* idx < FFACE_MAX_AREAS */
    for (size_t k = 0; k < n && k < 4; k++)
        fface_render_overlay_add(ov, &c[k], kind == 0 ? blue : kind == 1 ? red : grey, kind == 2, label);
    return CLI_OK;
}

static int areas_overlay(const args *a, const cxj_result *r, const fface_mesh_pose *pose, fface_render_overlay *ov)
{
    fface_areamap m;
    fface_error err;
    fface_error_clear(&err);
    if (fface_areamap_load_bundled(a->area_map, &m, &err))
        return cli_report(&err);
    if (!r->has_areas) {
        cli_error("%s: no \"areas\" array", a->pos[1]);
        return CLI_FAIL;
    }
    if (check_map(a->pos[1], r, &m) != CLI_OK)
        return CLI_FAIL;
    int used[3] = {0, 0, 0};
    for (size_t i = 0; i < r->nareas; i++)
        if (add_area(a->pos[1], &r->areas[i], i, pose, &m, ov, used) != CLI_OK)
            return CLI_FAIL;
    char text[96];
    if (used[0]) {
        snprintf(text, sizeof text, "felt: %s", r->felt ? r->felt : "?");
        fface_render_overlay_legend(ov, blue, text);
    }
    if (used[1]) {
        snprintf(text, sizeof text, "fake: %s", r->fake ? r->fake : "?");
        fface_render_overlay_legend(ov, red, text);
    }
    if (used[2])
        fface_render_overlay_legend(ov, grey, "neutral");
    return CLI_OK;
}

static int render_complex(const args *a, const fface_mesh *face)
{
    if (a->npos != 2)
        return cli_usage_error("render", "complex needs RESULT.json");
    cxj_result r;
    fface_error err;
    fface_error_clear(&err);
    if (cxj_read_file(a->pos[1], &r, &err))
        return cli_report(&err);
    fface_fap_frame frame;
    fface_mesh_pose *pose = rc_pose_alloc(&a->setup, face);
    fface_render_overlay *ov = calloc(1, sizeof *ov);
    int rc = !pose || !ov ? (cli_error("out of memory"), CLI_FAIL) : result_frame(a->pos[1], &r, &frame);
    if (rc == CLI_OK) {
        rc_warner w;
        rc_warner_init(&w, a->pos[1], &a->setup);
        rc_pose_frame(face, pose, &frame, 0, &w);
        rc_warner_finish(&w);
        if (a->areas)
            rc = areas_overlay(a, &r, pose, ov);
    }
    if (rc == CLI_OK)
        rc = rc_write_picture(&a->setup, pose, a->areas ? ov : NULL, a->output);
    free(ov);
    fface_mesh_pose_free(pose);
    cxj_result_free(&r);
    return rc;
}

int fface_cmd_render(int argc, char **argv)
{
    args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != CLI_OK)
        return rc;
    bool is_expr = strcmp(a.pos[0], "expression") == 0, is_cx = strcmp(a.pos[0], "complex") == 0;
    if ((is_expr || is_cx) && (a.has_frame || a.wav || a.html || rc_is_video(a.output)))
        return cli_usage_error("render", "%s renders one picture: no --frame, --wav or video", a.pos[0]);
    if (!is_cx && a.areas)
        return cli_usage_error("render", "--areas is for render complex");
    fface_mesh *face;
    if (rc_load_face(&a.setup, &face) != CLI_OK)
        return CLI_FAIL;
    rc = is_expr ? render_expression(&a, face) : is_cx ? render_complex(&a, face) : render_fap(&a, face);
    fface_mesh_free(face);
    fface_render_cleanup();   /* the overlay's fonts: leave nothing for leak checkers */
    return rc;
}
