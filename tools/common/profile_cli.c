/* --profile and the options that override its fields (profile_cli.h).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "common/profile_cli.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "common/cli.h"

int cli_profile_override(const char *cmd, cli_profile *cp, const char *key, const char *value)
{
    if (cp->n == CLI_PROFILE_MAX_OVERRIDES)
        return cli_usage_error(cmd, "more than %d options overriding the profile", CLI_PROFILE_MAX_OVERRIDES);
    cp->key[cp->n] = key;
    cp->value[cp->n++] = value;
    return CLI_OK;
}

int cli_profile_field(const char *cmd, cli_profile *cp, const char *key, const char *value)
{
    fface_error err;
    fface_error_clear(&err);
    /* measure and owa: the modules' own messages, as before profiles */
    fface_simopts so;
    fface_simopts_default(&so);
    if (strcmp(key, "measure") == 0 && fface_simopts_set_measure(&so, value, &err))
        return cli_usage_error(cmd, "%s", err.message);
    if (strcmp(key, "owa") == 0 && fface_owa_parse(value, &so.owa, &err))
        return cli_usage_error(cmd, "--owa '%s': %s", value, err.message);
    fface_profile *scratch = malloc(sizeof *scratch);
    if (!scratch)
        return cli_error("out of memory"), CLI_FAIL;
    fface_profile_default(scratch);
    int rc = fface_profile_set(scratch, key, value, &err);
    free(scratch);
    if (rc)
        return cli_usage_error(cmd, "--%s: %s", key, err.message);
    return cli_profile_override(cmd, cp, key, value);
}

int cli_profile_set_option(const char *cmd, cli_profile *cp, const char *arg)
{
    const char *eq = strchr(arg, '=');
    size_t klen = eq ? (size_t)(eq - arg) : 0;
    if (!eq || klen == 0 || klen >= sizeof cp->kv[0][0] || strlen(eq + 1) >= sizeof cp->kv[0][1])
        return cli_usage_error(cmd, "--set wants KEY=VALUE (each under 256 bytes), not '%s'", arg);
    if (cp->n == CLI_PROFILE_MAX_OVERRIDES)
        return cli_usage_error(cmd, "more than %d options overriding the profile", CLI_PROFILE_MAX_OVERRIDES);
    memcpy(cp->kv[cp->n][0], arg, klen);
    cp->kv[cp->n][0][klen] = '\0';
    strcpy(cp->kv[cp->n][1], eq + 1);
    return cli_profile_override(cmd, cp, cp->kv[cp->n][0], cp->kv[cp->n][1]);
}

/* The profile of a command without --profile: $FUZZYFACE_PROFILE when set and not empty (e.g.
 * "paper", what the Python bindings compute), else "default". */
static const char *default_profile(void)
{
    const char *env = getenv("FUZZYFACE_PROFILE");
    return env && *env ? env : "default";
}

int cli_profile_load(const char *cmd, const cli_profile *cp, fface_profile *p)
{
    fface_error err;
    fface_error_clear(&err);
    if (fface_profile_load(cp->spec ? cp->spec : default_profile(), p, &err) != FFACE_OK)
        return cli_report(&err);
    for (size_t i = 0; i < cp->n; i++) {
        fface_error_clear(&err);
        int rc = fface_profile_set(p, cp->key[i], cp->value[i], &err);
        if (rc == FFACE_EIO || (rc && err.file[0]))   /* a file named by an option does not read */
            return cli_report(&err);
        if (rc)
            return cli_usage_error(cmd, "%s", err.message);
    }
    return CLI_OK;
}

int cli_profile_load_with(const char *cmd, const cli_profile *cp, const char *rules_dir, const char *area_map,
                          fface_profile *p)
{
    int rc = cli_profile_load(cmd, cp, p);
    fface_error err;
    fface_error_clear(&err);
    if (!rc && rules_dir && fface_profile_set(p, "rules-dir", rules_dir, &err))
        rc = cli_report(&err);
    if (!rc && area_map && fface_profile_set(p, "area-map", area_map, &err))
        rc = cli_report(&err);
    return rc;
}

int cli_profile_similarity(const fface_profile *p, const fface_library *const *libs, size_t n, fface_fuzzifier *fz,
                           fface_simopts *opts)
{
    fface_error err;
    fface_error_clear(&err);
    if (fface_profile_fuzzifier(p, libs, n, fz, &err) || fface_profile_simopts(p, fz, opts, &err))
        return cli_report(&err);
    return CLI_OK;
}

int cli_profile_fuzzifier(const char *cmd, const char *ranges, double divisor, const fface_library *const *libs,
                          size_t n, fface_fuzzifier *fz, fface_simopts *opts)
{
    cli_profile cp = {0};
    char number[40];
    snprintf(number, sizeof number, "%.17g", divisor);
    if (ranges)
        cli_profile_override(cmd, &cp, "ranges", ranges);
    if (divisor > 0)
        cli_profile_override(cmd, &cp, "divisor", number);
    fface_profile p;
    int rc = cli_profile_load(cmd, &cp, &p);
    if (rc)
        return rc;
    fface_simopts scratch;
    return cli_profile_similarity(&p, libs, n, fz, opts ? opts : &scratch);
}

/* Fill one library against the other's convention; report what was done. */
static int fill_one(const char *cmd, fface_fill_mode mode, fface_library *lib, const fface_convention *self,
                    const fface_convention *other, int quiet)
{
    unsigned flags = fface_fill_flags(self, other, mode);
    size_t added = 0;
    if (!flags)
        return CLI_OK;
    if (fface_library_fill(lib, flags, &added))
        return cli_error("out of memory"), CLI_FAIL;
    if (!quiet && added && isatty(fileno(stderr))) {   /* a note, like progress: terminals only */
        static const struct { unsigned flag; const char *what; } rules[] = {
            {FFACE_FILL_INNER, "inner lips from outer"}, {FFACE_FILL_OUTER, "outer lips from inner"},
            {FFACE_FILL_RIGHT, "right side from left"}, {FFACE_FILL_LEFT, "left side from right"}};
        char a[64], b[64], what[128] = "";
        for (size_t k = 0; k < sizeof rules / sizeof rules[0]; k++)
            if (flags & rules[k].flag)
                snprintf(what + strlen(what), sizeof what - strlen(what), "%s%s", what[0] ? ", " : "",
                         rules[k].what);
        fprintf(stderr, "%s: %s (%s, compared with %s): filled %zu FAP values as an MPEG-4 decoder does (%s);"
                        " --fill off compares them as written\n",
                cmd, lib->path ? lib->path : lib->name ? lib->name : "library", fface_convention_format(self, a, sizeof a),
                fface_convention_format(other, b, sizeof b), added, what);
    }
    return CLI_OK;
}

int cli_profile_fill(const char *cmd, const fface_profile *p, fface_library *a, fface_library *b, int quiet)
{
    fface_convention ca, cb;
    fface_library_convention(a, &ca);
    cb = ca;
    if (b)
        fface_library_convention(b, &cb);
    int rc = fill_one(cmd, p->fill, a, &ca, &cb, quiet);
    if (!rc && b)
        rc = fill_one(cmd, p->fill, b, &cb, &ca, quiet);
    return rc;
}
