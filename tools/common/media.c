/* Running the media commands in fuzzyface-media (media.h). SPDX-License-Identifier: GPL-3.0-or-later */
#include "common/media.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "common/cli.h"

#ifndef FFACE_MEDIA_RELPATH
#define FFACE_MEDIA_RELPATH "../libexec/fuzzyface/fuzzyface-media"
#endif

/* The folder of the running program, with its trailing '/', into buf; 0, or -1. */
static int own_folder(char *buf, size_t n)
{
    ssize_t len = readlink("/proc/self/exe", buf, n - 1);
    if (len <= 0 || (size_t)len >= n - 1)
        return -1;
    buf[len] = '\0';
    char *slash = strrchr(buf, '/');
    if (!slash)
        return -1;
    slash[1] = '\0';
    return 0;
}

int cli_media_path(char *buf, size_t n)
{
    const char *env = getenv("FUZZYFACE_MEDIA");
    if (env && *env) {
        snprintf(buf, n, "%s", env);
        return access(buf, X_OK) == 0 ? 0 : -1;
    }
    char dir[4096];
    if (own_folder(dir, sizeof dir) != 0) {
        snprintf(buf, n, "fuzzyface-media");
        return -1;
    }
    const char *places[] = {"fuzzyface-media", FFACE_MEDIA_RELPATH};
    for (size_t i = 0; i < sizeof places / sizeof places[0]; i++) {
        snprintf(buf, n, "%s%s", dir, places[i]);
        if (access(buf, X_OK) == 0)
            return 0;
    }
    return -1;
}

int cli_run_media(int argc, char **argv)
{
    char path[4200];
    if (cli_media_path(path, sizeof path) != 0) {
        cli_error("%s: the media program is not installed (looked for %s; FUZZYFACE_MEDIA names it)", argv[0],
                  path);
        return CLI_FAIL;
    }
    char **args = malloc((size_t)(argc + 2) * sizeof *args);
    if (!args) {
        cli_error("out of memory");
        return CLI_FAIL;
    }
    args[0] = (char *)"fuzzyface";
    memcpy(args + 1, argv, (size_t)(argc + 1) * sizeof *args);
    fflush(NULL);
    execv(path, args);
    int e = errno;
    free(args);
    cli_error("%s: cannot run %s: %s", argv[0], path, strerror(e));
    return CLI_FAIL;
}
