/* The media commands (speech, rendering: commands.def's FFACE_COMMAND_MEDIA lines) live in a second
 * program, fuzzyface-media, so that `fuzzyface` itself loads only the core's shared libraries
 * (about 15 instead of 57: a third of the start-up time of rules eval or similarity). `fuzzyface`
 * runs them by replacing itself with that program. SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TOOLS_MEDIA_H
#define FFACE_TOOLS_MEDIA_H

#include <stddef.h>

/* Where fuzzyface-media is: $FUZZYFACE_MEDIA when set, else beside this program (the build tree),
 * else at FFACE_MEDIA_RELPATH from this program's folder (the installed libexec place). Writes
 * the path into buf (size n); returns 0, or -1 when none exists (buf then holds the last tried). */
int cli_media_path(char *buf, size_t n);

/* Run the media command argv[0] with its arguments (argv[argc] == NULL) in fuzzyface-media, which
 * replaces this process. Returns only on failure: CLI_FAIL, after saying why. */
int cli_run_media(int argc, char **argv);

#endif
