/* What the commands that compute similarity share about profiles: --profile NAME|FILE, the options
 * that override one field of it (collected while parsing, applied once the profile is loaded, in
 * the order given), and the one set-up of fuzzifier and similarity options from the result.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TOOLS_PROFILE_CLI_H
#define FFACE_TOOLS_PROFILE_CLI_H

#include "fuzzyface/profile.h"

#define CLI_PROFILE_MAX_OVERRIDES 64

typedef struct cli_profile {
    const char *spec;                  /* --profile; NULL = "default" */
    size_t n;
    const char *key[CLI_PROFILE_MAX_OVERRIDES];
    const char *value[CLI_PROFILE_MAX_OVERRIDES];
    char kv[CLI_PROFILE_MAX_OVERRIDES][2][256];   /* --set KEY=VALUE split here */
} cli_profile;

/* The help lines of --profile and --set. */
#define CLI_PROFILE_HELP                                                                              \
    "  --profile NAME|FILE   the model's configuration: default (datasets/profiles/default.xml),\n"    \
    "                        paper, greta2007 (the 2007 original), greta2007-java, or a profile file\n" \
    "                        (docs/profile.md); the options below override its fields\n"              \
    "  --set KEY=VALUE       override any field of the profile (docs/profile.md lists the keys)\n"

/* Remember an override (key is a field of fface_profile_set); CLI_OK or a usage error. */
int cli_profile_override(const char *cmd, cli_profile *cp, const char *key, const char *value);
/* The same, checking the value at once (a usage error "--KEY: why" before any file is read); for
 * fields whose check reads no file (measure, owa, divisor, ...). */
int cli_profile_field(const char *cmd, cli_profile *cp, const char *key, const char *value);
/* --set KEY=VALUE. */
int cli_profile_set_option(const char *cmd, cli_profile *cp, const char *arg);
/* Load the profile and apply the overrides: CLI_OK, CLI_FAIL (the profile does not load: message
 * with file and line) or CLI_USAGE (an override's value is bad). */
int cli_profile_load(const char *cmd, const cli_profile *cp, fface_profile *p);
/* cli_profile_load, then what the command sets directly and wins over the profile: the rule bases'
 * folder (rules-dir) and the area map, each when not NULL. The same statuses (CLI_FAIL for a value
 * the profile refuses, message printed). */
int cli_profile_load_with(const char *cmd, const cli_profile *cp, const char *rules_dir, const char *area_map,
                          fface_profile *p);
/* The fuzzifier (ranges from libs when the profile says "library") and the similarity options of
 * p; CLI_OK or CLI_FAIL (message printed). opts keeps a pointer to fz. */
int cli_profile_similarity(const fface_profile *p, const fface_library *const *libs, size_t n, fface_fuzzifier *fz,
                           fface_simopts *opts);

/* The help line of --fill. */
#define CLI_FILL_HELP                                                                                 \
    "  --fill auto|on|off    fill FAPs a library's convention lacks (inner/outer lips, one side) from\n" \
    "                        their counterparts, as an MPEG-4 decoder does, before comparing: auto\n"  \
    "                        (default) when the two libraries differ in convention; on: also every\n"  \
    "                        expression's missing lip contour; off (docs/similarity.md)\n"

/* Fill a and b (b may be NULL: a alone) as the profile's fill mode says (fface_fill_flags on their
 * conventions) before they are fuzzified; unless quiet, say what was filled on stderr when it is a
 * terminal. CLI_OK or
 * CLI_FAIL (out of memory, printed). */
int cli_profile_fill(const char *cmd, const fface_profile *p, fface_library *a, fface_library *b, int quiet);

/* For commands with only --ranges and --divisor (library show, plot): the default profile with those
 * two fields overridden (ranges NULL or divisor <= 0: the profile's), its fuzzifier on libs and,
 * when opts is not NULL, its similarity options. CLI_OK or CLI_FAIL / CLI_USAGE (message printed). */
int cli_profile_fuzzifier(const char *cmd, const char *ranges, double divisor, const fface_library *const *libs,
                          size_t n, fface_fuzzifier *fz, fface_simopts *opts);

#endif
