/* Folder trees under a temporary name and file copies for `fuzzyface study` (study_files.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#define _XOPEN_SOURCE 700
#include "study_files.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "common/cli.h"
#include "common/temps.h"

static bool exists(const char *dir, const char *name)
{
    char *p = cli_path_join(dir, name);
    struct stat st;
    bool yes = p && stat(p, &st) == 0;
    free(p);
    return yes;
}

/* 1 when folder dir/name holds anything but "." and "..". */
static bool holds_files(const char *dir, const char *name)
{
    char *p = cli_path_join(dir, name);
    DIR *d = p ? opendir(p) : NULL;
    bool any = false;
    for (struct dirent *e; d && (e = readdir(d));)
        any |= strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    if (d)
        closedir(d);
    free(p);
    return any;
}

int sf_tree_open(cli_dir *t, const char *path, bool force, const char *marker, const char *protect)
{
    if (cli_dir_open(t, path, force) != CLI_OK)
        return CLI_FAIL;
    t->tree = true;
    struct stat st;
    if (!force || stat(t->path, &st) != 0)
        return CLI_OK;
    if (!S_ISDIR(st.st_mode) || !exists(t->path, marker))
        cli_error("%s: not replaced: it is not a folder this command made (no %s in it)", t->path, marker);
    else if (protect && holds_files(t->path, protect))
        cli_error("%s: not replaced: %s/%s holds files (collected data are never deleted; move them first)", t->path,
                  t->path, protect);
    else
        return CLI_OK;
    cli_dir_abort(t);
    return CLI_FAIL;
}

int sf_copy(const char *from, const char *to)
{
    FILE *in = fopen(from, "rb");
    if (!in) {
        cli_error("%s: cannot open: %s", from, strerror(errno));
        return CLI_FAIL;
    }
    FILE *out = fopen(to, "wb");
    int bad = !out;
    char buf[65536];
    for (size_t n; !bad && (n = fread(buf, 1, sizeof buf, in)) > 0;)
        bad = fwrite(buf, 1, n, out) != n;
    bad |= ferror(in);
    fclose(in);
    if (out)
        bad |= fclose(out) != 0;
    if (bad)
        cli_error("%s: cannot copy to %s: %s", from, to, strerror(errno));
    return bad ? CLI_FAIL : CLI_OK;
}

char *sf_mkdir(const char *dir, const char *name)
{
    char *p = cli_path_join(dir, name);
    if (!p || mkdir(p, 0777) != 0) {
        cli_error("%s/%s: cannot create: %s", dir, name, p ? strerror(errno) : "out of memory");
        free(p);
        return NULL;
    }
    return p;
}
