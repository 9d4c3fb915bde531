/* What `fuzzyface complex` and `fuzzyface stimuli` share: the options that set up a complex-expression
 * context, loading it, and writing results (text FAP lists, library XML, .fap; JSON: complex_json.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TOOLS_COMPLEX_CLI_H
#define FFACE_TOOLS_COMPLEX_CLI_H

#include <getopt.h>
#include <stdio.h>

#include "fuzzyface/complex.h"
#include "common/profile_cli.h"

/* getopt_long codes of the shared options; CX_LONGOPTS lists their entries (cli_opt, common/cli.h). */
enum { CX_OPT_LIBRARY = 300, CX_OPT_RULES, CX_OPT_AREAMAP, CX_OPT_WTA, CX_OPT_UNDECIDED, CX_OPT_SEED,
       CX_OPT_THRESHOLD, CX_OPT_ATTACK, CX_OPT_SUSTAIN, CX_OPT_RELEASE, CX_OPT_FPS, CX_OPT_MEASURE, CX_OPT_OWA,
       CX_OPT_RANGES, CX_OPT_DIVISOR, CX_OPT_PROFILE, CX_OPT_SET, CX_OPT_FILL, CX_OPT_BASIC, CX_OPT_LAST };

#define CX_LONGOPTS                                                                                           \
    CLI_OPT("library", required_argument, CX_OPT_LIBRARY), CLI_OPT("rules", required_argument, CX_OPT_RULES), \
    CLI_OPT("area-map", required_argument, CX_OPT_AREAMAP),                                                   \
    CLI_OPT("winner-take-all", no_argument, CX_OPT_WTA),                                                      \
    CLI_OPT("undecided", required_argument, CX_OPT_UNDECIDED),                                                \
    CLI_OPT("seed", required_argument, CX_OPT_SEED),                                                          \
    CLI_OPT("threshold", required_argument, CX_OPT_THRESHOLD),                                                \
    CLI_OPT("attack", required_argument, CX_OPT_ATTACK),                                                      \
    CLI_OPT("sustain", required_argument, CX_OPT_SUSTAIN),                                                    \
    CLI_OPT("release", required_argument, CX_OPT_RELEASE), CLI_OPT("fps", required_argument, CX_OPT_FPS),     \
    CLI_OPT("measure", required_argument, CX_OPT_MEASURE), CLI_OPT("owa", required_argument, CX_OPT_OWA),     \
    CLI_OPT("ranges", required_argument, CX_OPT_RANGES),                                                      \
    CLI_OPT("divisor", required_argument, CX_OPT_DIVISOR),                                                    \
    CLI_OPT("profile", required_argument, CX_OPT_PROFILE), CLI_OPT("set", required_argument, CX_OPT_SET),     \
    CLI_OPT("fill", required_argument, CX_OPT_FILL), CLI_OPT("basic", required_argument, CX_OPT_BASIC)

#define CX_BASIC_MAX 7           /* members of the default basic set */

typedef struct cx_setup {
    const char *cmd;            /* the command, for messages (default "complex") */
    const char *library;        /* NULL = bundled */
    const fface_aulib *aus;     /* the AU library of a library written as AUs (NULL: the bundled one) */
    const char *basic_library;  /* --basic LIB: the basic set's library; NULL = the library's own */
    const char *basic_from[CX_BASIC_MAX + 1]; /* --basic joy=NAME,...: per member of the default basic
                                   set (fface_complex_default_basic order), NULL = its own name */
    char basic_names[CX_BASIC_MAX][128];      /* storage of basic_from */
    const char *rules;          /* a folder of the three rule files, overriding the profile's; NULL = the profile's */
    const char *area_map;       /* overrides the profile's; NULL = the profile's */
    cli_profile profile;        /* --profile and the options overriding its fields */
    const fface_complex_opts *spec_opts; /* stimuli: the spec's <options>, which override the profile's */
    unsigned spec_given;        /* which of them the spec gave (FFACE_STIMULI_GIVEN_*) */
    fface_envelope envelope;
    fface_complex_opts opts;    /* filled by cx_session_open from the profile: what cx_compute uses */
    char provenance[512];       /* the model options given, as they are written on the command line */
} cx_setup;

/* The help text of the basic-set option. */
#define CX_BASIC_HELP                                                                                 \
    "  --basic LIB|E=NAME,...  the basic set the rules compare with (anger, disgust, fear, joy,\n"     \
    "                        sadness, surprise, neutral): from library LIB instead of --library's,\n" \
    "                        and/or played by other expressions (joy=small_joy,anger=rage); repeat\n" \
    "                        to give both\n"

/* The help text of the shared similarity options. */
#define CX_SIM_HELP                                                                                   \
    CLI_PROFILE_HELP                                                                                  \
    CLI_FILL_HELP                                                                                     \
    "  --measure NAME        per-FAP measure of the similarity: resemblance (default), satisfiability,\n" \
    "                        inclusion, consistency, hamming, alphacut, greta2007 (the original variant)\n" \
    "  --owa SPEC            aggregation over the FAPs: mean (default), min, max, quantifier:A,\n"       \
    "                        orness:X, weights:w1,w2,...\n"                                             \
    "  --ranges SPEC         FAP ranges for fuzzifying crisp values: library (default), greta2007 or a\n" \
    "                        ranges FILE\n"                                                             \
    "  --divisor D           fuzzification width divisor (default 15)\n"

void cx_setup_init(cx_setup *s);
/* Apply one shared option (code CX_OPT_*); CLI_OK or CLI_USAGE (message printed). */
int cx_parse_common(const char *cmd, int code, const char *arg, cx_setup *s);

typedef struct cx_session {
    cx_setup setup;
    fface_profile profile;       /* the profile with every override applied */
    fface_fuzzifier fz;
    fface_simopts sim;
    fface_library *lib;          /* fuzzified with the context's fuzzifier */
    fface_library *basic_lib;    /* --basic LIB, or NULL */
    fface_complex *ctx;
    fface_complex_workspace *ws; /* for single-threaded use */
} cx_session;

/* Load the library, the context and a workspace; CLI_OK or CLI_FAIL (error printed). */
int cx_session_open(cx_session *s, const cx_setup *setup);
void cx_session_close(cx_session *s);

/* The expression of that name, or NULL after printing an error listing the library's names. */
const fface_expr *cx_find(const cx_session *s, const char *name);

/* Dispatch by type: masked (e1 felt, e2 fake), fake (e1), inhibited (e1), qualified (e1, with e2),
 * modulated (e1, factor). */
int cx_compute(const cx_session *s, fface_complex_workspace *ws, fface_complex_type t, const fface_expr *e1,
               const fface_expr *e2, double factor, fface_complex_result *res, fface_error *err);

/* Text: the FAPs of the result, one line each (FAP, name, area, source, apex value). */
void cx_write_faps(FILE *fp, const cx_session *s, const fface_complex_result *res);
/* A one-expression library holding e (loads again with fface_library_load). */
int cx_write_xml(FILE *fp, const fface_expr *e, fface_error *err);
/* e under the envelope as a .fap animation. */
int cx_write_fap(FILE *fp, const fface_expr *e, const fface_envelope *env, fface_error *err);

#endif
