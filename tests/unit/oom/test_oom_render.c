/* Allocation-failure injection on the face renderer (oom.h): the face model read, its rig written
 * as JSON, poses made and drawn in every format with the 1st, 2nd, ... allocation failing; each
 * step must give FFACE_OK or FFACE_ENOMEM and leak nothing. (cairo's own allocations are not
 * injected: they happen inside its shared object.)
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "oom.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

#include "fuzzyface/face.h"
#include "fuzzyface/render/render.h"

static struct {
    fface_mesh *face;
    fface_library *lib;
    fface_areamap map;
} fx;

static int op_mesh_load(void *ctx)
{
    (void)ctx;
    fface_mesh *m;
    int rc = fface_mesh_load_bundled(&m, &oom_err);
    fface_mesh_free(m);
    return rc;
}

static int op_rig_json(void *ctx)
{
    (void)ctx;
    char *json = NULL;
    int rc = fface_render_rig_json(fx.face, &json, &oom_err);
    free(json);
    return rc;
}

static int op_draw(void *ctx)
{
    (void)ctx;
    fface_mesh_pose *pose = fface_mesh_pose_alloc(fx.face);
    if (!pose)
        return FFACE_ENOMEM;
    fface_fap_frame fr;
    fface_render_frame_from_expr(fface_library_find(fx.lib, "joy"), &fr);
    fr.active[48] = fr.active[23] = 1;
    fr.value[48] = 20000;
    fr.value[23] = -30000;
    unsigned char clamped[FFACE_NFAPS + 1];
    int rc = fface_mesh_pose_set_gain(pose, 1.5);
    if (!rc)
        rc = fface_mesh_pose_set(pose, &fr, clamped);
    fface_render_overlay ov;
    fface_render_overlay_clear(&ov);
    fface_render_circle c[8];
    size_t nc = fface_mesh_area_circles(pose, &fx.map, 0, 0.1, c, 8);
    double red[4] = {1, 0, 0, 1};
    for (size_t i = 0; !rc && i < nc && i < 8; i++)
        rc = fface_render_overlay_add(&ov, &c[i], red, (int)(i & 1), "brows");
    if (!rc)
        rc = fface_render_overlay_legend(&ov, red, "felt");
    fface_render_opts o;
    fface_render_opts_init(&o);
    o.width = o.height = 64;
    FILE *fp = fopen("/dev/null", "w");
    assert_non_null(fp);
    for (int fmt = FFACE_RENDER_PNG; !rc && fmt <= FFACE_RENDER_PDF; fmt++)
        rc = fface_render_write(pose, &o, &ov, (fface_render_format)fmt, fp, &oom_err);
    o.style = FFACE_RENDER_LINES;
    fface_renderer *r = NULL;
    if (!rc)
        rc = fface_renderer_alloc(fx.face, &o, &r, &oom_err);
    if (!rc)
        rc = fface_renderer_draw(r, pose, NULL, &oom_err);
    if (!rc)
        rc = fface_renderer_write_png(r, fp, &oom_err);
    fclose(fp);
    fface_renderer_free(r);
    fface_mesh_pose_free(pose);
    return rc;
}

#define CASE(fn) {#fn, NULL, op_##fn, NULL, 0}

static void test_render(void **state)
{
    (void)state;
    static const oom_case cases[] = {CASE(mesh_load), {"rig_json", NULL, op_rig_json, NULL, 1}, CASE(draw)};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        oom_run(&cases[i], NULL);
}

static int setup(void **state)
{
    (void)state;
    fface_error err;
    json_set_alloc_funcs(oom_lib_malloc, free);   /* the rig's JSON: jansson's allocations fail too */
    if (fface_mesh_load_bundled(&fx.face, &err) || fface_library_load_bundled(&fx.lib, &err) ||
        fface_areamap_load_bundled("masking", &fx.map, &err)) {
        print_error("%s:%ld: %s\n", err.file, err.line, err.message);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    fface_library_free(fx.lib);
    fface_mesh_free(fx.face);
    fface_render_cleanup();
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_render)};
    return cmocka_run_group_tests(tests, setup, teardown);
}
