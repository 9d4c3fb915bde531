/* `fuzzyface` (and fuzzyface-media, built from the same file): dispatch to a subcommand. SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>

#include "common/cli.h"
#include "fuzzyface/version.h"

#include "commands.h"
#include "common/media.h"
#include "common/temps.h"

struct command {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
    const char *usage;      /* the text of --help */
};

static const struct command commands[] = {
#define FFACE_COMMAND(name, summary) {#name, fface_cmd_##name, summary, fface_usage_##name},
#ifdef FFACE_TOOL_CORE   /* `fuzzyface`: the media commands run in fuzzyface-media, which prints their help */
#define FFACE_COMMAND_MEDIA(name, summary) {#name, cli_run_media, summary, ""},
#else                    /* fuzzyface-media: every command */
#define FFACE_COMMAND_MEDIA FFACE_COMMAND
#endif
#include "commands.def"
#undef FFACE_COMMAND_MEDIA
#undef FFACE_COMMAND
    {NULL, NULL, NULL, NULL}};

static void print_help(FILE *fp)
{
    fprintf(fp, "Usage: fuzzyface COMMAND [OPTIONS] [ARGS]\n"
                "Fuzzy facial-expression analysis and synthesis for embodied conversational agents.\n\n"
                "Commands:\n");
    for (const struct command *c = commands; c->name; c++)
        fprintf(fp, "  %-12s %s\n", c->name, c->summary);
    fprintf(fp, "\nOptions:\n"
                "  -h, --help     show this help (or 'fuzzyface COMMAND --help' for one command)\n"
                "  --version      print the version\n\n"
                "Exit status: 0 success, 1 bad input or failure, 2 usage error; 130 interrupted (SIGINT),\n"
                "143 terminated (SIGTERM), 129 hung up (SIGHUP): temporaries removed, previous output intact.\n");
}

int main(int argc, char **argv)
{
    cli_temp_init();   /* before any thread: SIGINT/SIGTERM remove the temporaries (temps.h) */
    gsl_set_error_handler_off();
    if (argc < 2) {
        print_help(stderr);
        return CLI_USAGE;
    }
    const char *name = argv[1];
    if (strcmp(name, "-h") == 0 || strcmp(name, "--help") == 0 || strcmp(name, "help") == 0) {
        print_help(stdout);
        return CLI_OK;
    }
    if (strcmp(name, "--version") == 0 || strcmp(name, "version") == 0) {
        printf("fuzzyface %s\n", FFACE_VERSION_STRING);
        return CLI_OK;
    }
    for (const struct command *c = commands; c->name; c++) {
        if (strcmp(c->name, name) != 0)
            continue;
        if (c->usage[0] && cli_wants_help(argc - 1, argv + 1)) {   /* -h or --help anywhere before "--" */
            fputs(c->usage, stdout);
            return CLI_OK;
        }
        return c->run(argc - 1, argv + 1);
    }
    fprintf(stderr, "fuzzyface: unknown command '%s'\nTry 'fuzzyface --help'.\n", name);
    return CLI_USAGE;
}
