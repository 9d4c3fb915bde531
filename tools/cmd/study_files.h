/* What `fuzzyface study` and `fuzzyface study results` share: folder trees built under a temporary
 * name (a study holds subfolders, which cli_dir does not), file copies, and the command's entry
 * points. SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TOOLS_STUDY_FILES_H
#define FFACE_TOOLS_STUDY_FILES_H

#include <stdbool.h>

#include "common/cli.h"

/* A folder tree that appears only when complete: a cli_dir whose existing path is replaced (with
 * force) only when it holds the file marker (a generated study or results folder) and, when
 * protect is not NULL, its subfolder protect holds no file (collected data are never deleted).
 * cli_dir_commit renames it into place, cli_dir_abort removes it. CLI_OK or CLI_FAIL (message
 * printed). */
int sf_tree_open(cli_dir *t, const char *path, bool force, const char *marker, const char *protect);

/* Copy file from to to (created); CLI_OK or CLI_FAIL (message printed). */
int sf_copy(const char *from, const char *to);
/* mkdir dir/name; the new path (caller frees) or NULL (message printed). */
char *sf_mkdir(const char *dir, const char *name);

/* `study results`, argv[0] being "results"; fface_cmd_study prints its --help. */
int fface_cmd_study_results(int argc, char **argv);
extern const char study_results_usage[];

#endif
