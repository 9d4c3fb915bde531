/* The subcommands, one per line of commands.def: the entry point `int fface_cmd_<name>(argc, argv)`,
 * argv[0] being the subcommand's name, and the text of `fuzzyface <name> --help`, which main.c
 * prints for every command (a command with subcommands of its own help, `study`, exports "" and
 * prints its help itself). SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TOOLS_COMMANDS_H
#define FFACE_TOOLS_COMMANDS_H
#define FFACE_COMMAND(name, summary) \
    int fface_cmd_##name(int argc, char **argv); \
    extern const char fface_usage_##name[];
#define FFACE_COMMAND_MEDIA FFACE_COMMAND
#include "commands.def"
#undef FFACE_COMMAND_MEDIA
#undef FFACE_COMMAND
#endif
