/* What `fuzzyface render` and `fuzzyface stimuli --render` share: the picture options, the face
 * model, rendering an animation to a folder of PNG frames or to a video through ffmpeg (an external
 * program, run with fork + exec; raw RGB frames on its standard input), and one picture to a file.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TOOLS_RENDER_CLI_H
#define FFACE_TOOLS_RENDER_CLI_H

#include <getopt.h>
#include <stdbool.h>

#include "fuzzyface/fap.h"
#include "fuzzyface/render/render.h"

/* getopt_long codes of the picture options; RC_LONGOPTS lists their entries (cli_opt, common/cli.h). */
enum { RC_OPT_SIZE = 400, RC_OPT_BACKGROUND, RC_OPT_STYLE, RC_OPT_LINE_WIDTH, RC_OPT_LINE_COLOR, RC_OPT_FACE,
       RC_OPT_FFMPEG, RC_OPT_GAIN, RC_OPT_VERBOSE, RC_OPT_LAST };

#define RC_LONGOPTS                                                                                       \
    CLI_OPT("size", required_argument, RC_OPT_SIZE),                                                      \
    CLI_OPT("background", required_argument, RC_OPT_BACKGROUND),                                          \
    CLI_OPT("style", required_argument, RC_OPT_STYLE),                                                    \
    CLI_OPT("line-width", required_argument, RC_OPT_LINE_WIDTH),                                          \
    CLI_OPT("line-color", required_argument, RC_OPT_LINE_COLOR),                                          \
    CLI_OPT("face", required_argument, RC_OPT_FACE), CLI_OPT("ffmpeg", required_argument, RC_OPT_FFMPEG), \
    CLI_OPT("gain", required_argument, RC_OPT_GAIN), CLI_OPT("verbose", no_argument, RC_OPT_VERBOSE)

#define RC_HELP                                                                                       \
    "  --size WxH            picture size in pixels (default 512x512; even sizes for video)\n"      \
    "  --background COLOR    #rrggbb, #rrggbbaa, white, black, grey or none (default white)\n"        \
    "  --style STYLE         filled (default) or lines (a line drawing)\n"                          \
    "  --line-width X        multiply the model's line widths by X (default 1)\n"                   \
    "  --line-color COLOR    the line colour of --style lines (default black)\n"                     \
    "  --face MODEL.xml      the face model (default datasets/face/face.xml)\n"                       \
    "  --ffmpeg PROGRAM      the ffmpeg to run for video (default: ffmpeg on PATH)\n"                \
    "  --gain G              exaggerate: multiply the FAP values by G, 0 < G <= 10 (default 1),\n"   \
    "                        except eyeball and head rotations (FAP 23-26, 48-50); then clamped\n"  \
    "  --verbose             a clamping warning for every clamped value (default: one per FAP)\n"

typedef struct rc_setup {
    fface_render_opts opts;
    const char *face_path;      /* NULL = bundled */
    const char *ffmpeg;         /* program name or path */
    double gain;                /* --gain: fface_mesh_pose_set_gain of every pose (1 by default) */
    bool quiet;
    bool verbose;               /* --verbose: a clamping warning per frame, not per FAP */
} rc_setup;

void rc_setup_init(rc_setup *s);
/* Apply one picture option (code RC_OPT_*); CLI_OK or CLI_USAGE (message printed). */
int rc_parse_common(const char *cmd, int code, const char *arg, rc_setup *s);
/* Load the face model of the setup; CLI_OK or CLI_FAIL (error printed). */
int rc_load_face(const rc_setup *s, fface_mesh **face);

/* A pose of face with the setup's gain; NULL when out of memory (the caller says so). */
fface_mesh_pose *rc_pose_alloc(const rc_setup *s, const fface_mesh *face);

/* 1 when path names a video file (.mp4, .mkv, .mov). */
bool rc_is_video(const char *path);

/* Clamping warnings of one input: by default one summary line per FAP at the end (a video of a
 * loud expression clamps the same FAP in every frame: 58 lines said one thing); verbose, one line
 * per clamped value as it comes. */
typedef struct rc_warner {
    const char *input;
    bool verbose;
    long count[FFACE_NFAPS + 1];            /* clamped frames per FAP */
    long first[FFACE_NFAPS + 1];            /* the first frame number clamped */
    double low[FFACE_NFAPS + 1], high[FFACE_NFAPS + 1];   /* extremes of the values clamped */
    double lo[FFACE_NFAPS + 1], hi[FFACE_NFAPS + 1];      /* the model's range */
} rc_warner;
void rc_warner_init(rc_warner *w, const char *input, const rc_setup *s);
/* Set pose from frame and note each clamped FAP; verbose, print it now ("INPUT: frame N: FAP k
 * (name) value v clamped to [lo, hi]", with the gain "value 254 (127 x gain 2) clamped": the value
 * clamped is the one after the gain); frame_number is the one reported; pose is of face. */
void rc_pose_frame(const fface_mesh *face, fface_mesh_pose *pose, const fface_fap_frame *frame, long frame_number,
                   rc_warner *w);
/* The summary: one line per clamped FAP ("INPUT: FAP k (name): 58 frames clamped to [lo, hi],
 * values 120 to 380, first at frame 3"); nothing when verbose (every value was printed). */
void rc_warner_finish(const rc_warner *w);

/* One picture of pose in the format of path's extension ("-": PNG on standard output), through a
 * temporary file renamed into place; CLI_OK or CLI_FAIL (error printed). */
int rc_write_picture(const rc_setup *s, const fface_mesh_pose *pose, const fface_render_overlay *ov,
                     const char *path);

/* Every frame of anim as DIR/frame_NNNNN.png (NNNNN = the frame number), built in a temporary folder
 * beside DIR and renamed into place: DIR must not exist unless force (then a folder of files only is
 * replaced). CLI_OK or CLI_FAIL. */
int rc_write_frames(const rc_setup *s, const fface_mesh *face, const fface_fap_anim *anim, const char *dir,
                    bool force, rc_warner *w);

/* anim as a video at path (its frames uniform in time: resampled at its rate when the frame numbers
 * have gaps), encoded by ffmpeg from raw RGB frames, with wav (may be NULL) muxed and cut or padded
 * with silence to the video's duration. The file appears only when ffmpeg succeeded. When ffmpeg is
 * missing or fails, and fallback is not NULL, the frames are written as PNG to the folder fallback
 * (rc_write_frames, same force) and the message says so. CLI_OK or CLI_FAIL. */
int rc_write_video(const rc_setup *s, const fface_mesh *face, const fface_fap_anim *anim, const char *path,
                   const char *wav, const char *fallback, bool force, rc_warner *w);

#endif
