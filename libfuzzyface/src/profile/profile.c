/* Profiles (fuzzyface/profile.h): the built-in paper values, setting a field by name, and turning a
 * profile into what the similarity and complex modules take. Reading and writing the XML file is
 * profile_xml.c.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "profile/profile_internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzzyface/data.h"

void fface_profile_default(fface_profile *p)
{
    memset(p, 0, sizeof *p);
    snprintf(p->name, sizeof p->name, "paper");
    snprintf(p->measure, sizeof p->measure, "resemblance");
    snprintf(p->owa, sizeof p->owa, "mean");
    snprintf(p->ranges, sizeof p->ranges, "library");
    p->divisor = FFACE_FUZZIFY_DIVISOR;
    p->skip_neutral = 1;
    p->skip_unused = 1;
    /* The never-used list of MODEL.md §3, as fface_simopts_default has it (and datasets/unused-faps.txt). */
    fface_simopts tmp;
    fface_simopts_default(&tmp);
    memcpy(p->unused, tmp.unused, sizeof p->unused);
    snprintf(p->weight_map, sizeof p->weight_map, "masking");
    p->weight_other = 1.0;
    p->rounding = FFACE_PROFILE_ROUND_NONE;
    p->aggregation = FFACE_SFR_ENGINE;
    p->undecided = FFACE_UNDECIDED_FAKE;
    p->seed = 1;
    p->outside = FFACE_OUTSIDE_FAKE;
    snprintf(p->area_map, sizeof p->area_map, "masking");
}

/* ---- setting one field ---- */

static int bad(fface_error *err, const char *key, const char *value, const char *want)
{
    return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "%s: '%.200s' is not %s", key, value, want);
}

static int copy_text(char *dst, size_t n, const char *key, const char *value, fface_error *err)
{
    if (strlen(value) >= n)
        return fface_error_set(err, FFACE_ERANGE, NULL, 0, 0, "%s: value longer than %zu bytes", key, n - 1);
    memcpy(dst, value, strlen(value) + 1);
    return FFACE_OK;
}

/* An area-map name: 1 to n-1 characters of [A-Za-z0-9_.-] (an NCName-like token). */
static int set_map_name(char *dst, size_t n, const char *key, const char *value, fface_error *err)
{
    size_t len = strlen(value);
    if (len == 0 || strspn(value, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") != len)
        return bad(err, key, value, "an area-map name (letters, digits, '_', '.', '-')");
    return copy_text(dst, n, key, value, err);
}

static int parse_bool(const char *key, const char *value, int *out, fface_error *err)
{
    if (strcmp(value, "true") == 0 || strcmp(value, "false") == 0) {
        *out = value[0] == 't';
        return FFACE_OK;
    }
    return bad(err, key, value, "true or false");
}

/* One of names[] (NULL-terminated): its index into *out. */
static int parse_choice(const char *key, const char *value, const char *const *names, const char *want, int *out,
                        fface_error *err)
{
    for (int i = 0; names[i]; i++)
        if (strcmp(value, names[i]) == 0) {
            *out = i;
            return FFACE_OK;
        }
    return bad(err, key, value, want);
}

static int parse_number(const char *key, const char *value, double lo, double hi, double *out, fface_error *err)
{
    char *end;
    errno = 0;
    double x = strtod(value, &end);
    if (end == value || *end || !isfinite(x) || x < lo || x > hi) {
        char want[96];
        snprintf(want, sizeof want, "a number in [%g, %g]", lo, hi);
        return bad(err, key, value, want);
    }
    *out = x;
    return FFACE_OK;
}

static int check_measure(const char *value, fface_error *err)
{
    fface_simopts tmp;
    fface_simopts_default(&tmp);
    return fface_simopts_set_measure(&tmp, value, err);
}

static int check_owa(const char *value, fface_error *err)
{
    fface_owa owa;
    fface_error inner;
    fface_error_clear(&inner);
    int rc = fface_owa_parse(value, &owa, &inner);
    return rc ? fface_error_set(err, rc, NULL, 0, 0, "owa '%.200s': %s", value, inner.message) : FFACE_OK;
}

static int set_unused_list(fface_profile *p, const char *value, fface_error *err)
{
    return fface_fapset_parse(value, NULL, p->unused, err);
}

static int set_unused_file(fface_profile *p, const char *path, fface_error *err)
{
    fface_simopts tmp;
    fface_simopts_default(&tmp);
    int rc = fface_simopts_load_unused(&tmp, path, err);
    if (!rc)
        memcpy(p->unused, tmp.unused, sizeof p->unused);
    return rc;
}

/* "brows brows=1.5" style: AREA=W. */
static int set_area_weight(fface_profile *p, const char *value, fface_error *err)
{
    const char *eq = strchr(value, '=');
    if (!eq || eq == value || (size_t)(eq - value) >= sizeof p->weight_area[0])
        return bad(err, "area-weight", value, "AREA=WEIGHT with an area name of 1 to 31 bytes");
    double w;
    int rc = parse_number("area-weight", eq + 1, 0, 1000, &w, err);
    if (rc)
        return rc;
    size_t len = (size_t)(eq - value), k = 0;
    while (k < p->n_weights && !(strlen(p->weight_area[k]) == len && strncmp(p->weight_area[k], value, len) == 0))
        k++;
    if (k == FFACE_MAX_AREAS)
        return fface_error_set(err, FFACE_ERANGE, NULL, 0, 0, "more than %d area weights", FFACE_MAX_AREAS);
    memcpy(p->weight_area[k], value, len);
    p->weight_area[k][len] = '\0';
    p->weight[k] = w;
    if (k == p->n_weights)
        p->n_weights++;
    p->weighted = 1;
    return FFACE_OK;
}

static int set_tie_order(fface_profile *p, const char *value, fface_error *err)
{
    size_t n = 0;
    char names[FFACE_COMPLEX_MAX_BASIC][64];
    for (const char *s = value; *(s += strspn(s, " \t\r\n,"));) {
        size_t len = strcspn(s, " \t\r\n,");
        if (n == FFACE_COMPLEX_MAX_BASIC || len >= sizeof names[0])
            return fface_error_set(err, FFACE_ERANGE, NULL, 0, 0,
                                   "tie-order: at most %d names of up to 63 bytes", FFACE_COMPLEX_MAX_BASIC);
        memcpy(names[n], s, len);
        names[n][len] = '\0';
        for (size_t i = 0; i < n; i++)
            if (strcmp(names[i], names[n]) == 0)
                return fface_error_set(err, FFACE_EDUP, NULL, 0, 0, "tie-order: '%s' given twice", names[n]);
        n++;
        s += len;
    }
    memcpy(p->tie_order, names, sizeof names);
    p->n_tie_order = n;
    return FFACE_OK;
}

static int check_readable(const char *key, const char *path, fface_error *err)
{
    FILE *fp = fopen(path, "r");
    if (!fp)
        return fface_error_set(err, FFACE_EIO, NULL, 0, 0, "%s: cannot open '%.300s': %s", key, path, strerror(errno));
    fclose(fp);
    return FFACE_OK;
}

static int set_rules_dir(fface_profile *p, const char *dir, fface_error *err)
{
    static const char *const file[3] = {"sfr_felt.fll", "sfr_fake.fll", "compose.fll"};
    char *dst[3] = {p->felt_rules, p->fake_rules, p->compose_rules};
    for (int i = 0; i < 3; i++) {
        char path[FFACE_PROFILE_PATH_MAX];
        if (snprintf(path, sizeof path, "%s/%s", dir, file[i]) >= (int)sizeof path)
            return fface_error_set(err, FFACE_ERANGE, NULL, 0, 0, "rules-dir: path too long");
        int rc = check_readable("rules-dir", path, err);
        if (rc)
            return rc;
        memcpy(dst[i], path, strlen(path) + 1);
    }
    return FFACE_OK;
}

static int set_path(char *dst, const char *key, const char *value, fface_error *err)
{
    int rc = check_readable(key, value, err);
    return rc ? rc : copy_text(dst, FFACE_PROFILE_PATH_MAX, key, value, err);
}

/* "library", a ranges profile name, or a ranges file that must read. */
static int set_ranges(fface_profile *p, const char *value, fface_error *err)
{
    if (strcmp(value, "library") != 0) {
        fface_ranges r;
        int rc = fface_ranges_load(value, &r, err);
        if (rc)
            return rc;
    }
    return copy_text(p->ranges, sizeof p->ranges, "ranges", value, err);
}

/* A whole number in [0, hi] (parse_number's error outside it; what names the kind otherwise). */
static int parse_whole(const char *key, const char *value, double hi, const char *what, double *out, fface_error *err)
{
    int rc = parse_number(key, value, 0, hi, out, err);
    return !rc && *out != floor(*out) ? bad(err, key, value, what) : rc;
}

static int set_number_field(fface_profile *p, const char *key, const char *value, int *handled, fface_error *err)
{
    double x;
    int rc = FFACE_OK;
    *handled = 1;
    if (strcmp(key, "divisor") == 0) {
        rc = parse_number(key, value, 1e-9, 1e6, &x, err);
        if (!rc)
            p->divisor = x;
    } else if (strcmp(key, "decimals") == 0) {
        rc = parse_whole(key, value, 17, "an integer 0..17", &x, err);
        if (!rc)
            p->decimals = (int)x;
    } else if (strcmp(key, "threshold") == 0) {
        rc = parse_number(key, value, 0, 0.999999, &x, err);
        if (!rc)
            p->threshold = x;
    } else if (strcmp(key, "seed") == 0) {
        rc = parse_whole(key, value, 4294967295.0, "a non-negative integer", &x, err);
        if (!rc)
            p->seed = (unsigned long)x;
    } else if (strcmp(key, "weight-other") == 0) {
        rc = parse_number(key, value, 0, 1000, &x, err);
        if (!rc) {
            p->weight_other = x;
            p->weighted = 1;
        }
    } else {
        *handled = 0;
    }
    return rc;
}

static int set_choice_field(fface_profile *p, const char *key, const char *value, int *handled, fface_error *err)
{
    static const char *const arithmetic[] = {"real", "integer", NULL};
    static const char *const rounding[] = {"none", "down", "nearest", NULL};
    static const char *const input[] = {"full", "winner-take-all", NULL};
    static const char *const aggregation[] = {"engine", "not-shown-ties", NULL};
    static const char *const reference[] = {"expression", "basic", NULL};
    static const char *const undecided[] = {"fake", "random", NULL};
    static const char *const outside[] = {"fake", "drop", NULL};
    int v = 0, rc = FFACE_OK;
    *handled = 1;
    if (strcmp(key, "arithmetic") == 0 && !(rc = parse_choice(key, value, arithmetic, "real or integer", &v, err)))
        p->integer_arithmetic = v;
    else if (strcmp(key, "rounding") == 0 && !(rc = parse_choice(key, value, rounding, "none, down or nearest", &v, err)))
        p->rounding = (fface_profile_rounding)v;
    else if (strcmp(key, "input") == 0 && !(rc = parse_choice(key, value, input, "full or winner-take-all", &v, err)))
        p->winner_take_all = v;
    else if (strcmp(key, "aggregation") == 0 &&
             !(rc = parse_choice(key, value, aggregation, "engine or not-shown-ties", &v, err)))
        p->aggregation = v ? FFACE_SFR_NOT_SHOWN_TIES : FFACE_SFR_ENGINE;
    else if (strcmp(key, "reference") == 0 && !(rc = parse_choice(key, value, reference, "expression or basic", &v, err)))
        p->basic_as_reference = v;
    else if (strcmp(key, "undecided") == 0 && !(rc = parse_choice(key, value, undecided, "fake or random", &v, err)))
        p->undecided = v ? FFACE_UNDECIDED_RANDOM : FFACE_UNDECIDED_FAKE;
    else if (strcmp(key, "outside") == 0 && !(rc = parse_choice(key, value, outside, "fake or drop", &v, err)))
        p->outside = v ? FFACE_OUTSIDE_DROP : FFACE_OUTSIDE_FAKE;
    else if (strcmp(key, "skip-neutral") == 0)
        rc = parse_bool(key, value, &p->skip_neutral, err);
    else if (strcmp(key, "skip-unused") == 0)
        rc = parse_bool(key, value, &p->skip_unused, err);
    else if (strcmp(key, "one-fap-shortcut") == 0)
        rc = parse_bool(key, value, &p->one_fap_shortcut, err);
    else if (strcmp(key, "fill") == 0) {
        fface_fill_mode m;
        rc = fface_fill_mode_parse(value, &m) ? bad(err, key, value, "auto, on or off") : FFACE_OK;
        if (!rc)
            p->fill = m;
    }
    else if (!(strcmp(key, "arithmetic") == 0 || strcmp(key, "rounding") == 0 || strcmp(key, "input") == 0 ||
               strcmp(key, "aggregation") == 0 || strcmp(key, "reference") == 0 || strcmp(key, "undecided") == 0 ||
               strcmp(key, "outside") == 0))
        *handled = 0;
    return rc;
}

static int set_text_field(fface_profile *p, const char *key, const char *value, int *handled, fface_error *err)
{
    int rc = FFACE_OK;
    *handled = 1;
    if (strcmp(key, "measure") == 0 && !(rc = check_measure(value, err)))
        rc = copy_text(p->measure, sizeof p->measure, key, value, err);
    else if (strcmp(key, "owa") == 0 && !(rc = check_owa(value, err)))
        rc = copy_text(p->owa, sizeof p->owa, key, value, err);
    else if (strcmp(key, "ranges") == 0)
        rc = set_ranges(p, value, err);
    else if (strcmp(key, "unused") == 0)
        rc = set_unused_list(p, value, err);
    else if (strcmp(key, "unused-file") == 0)
        rc = set_unused_file(p, value, err);
    else if (strcmp(key, "tie-order") == 0)
        rc = set_tie_order(p, value, err);
    else if (strcmp(key, "felt-rules") == 0)
        rc = set_path(p->felt_rules, key, value, err);
    else if (strcmp(key, "fake-rules") == 0)
        rc = set_path(p->fake_rules, key, value, err);
    else if (strcmp(key, "compose-rules") == 0)
        rc = set_path(p->compose_rules, key, value, err);
    else if (strcmp(key, "rules-dir") == 0)
        rc = set_rules_dir(p, value, err);
    else if (strcmp(key, "area-map") == 0)
        rc = set_map_name(p->area_map, sizeof p->area_map, key, value, err);
    else if (strcmp(key, "weight-map") == 0)
        rc = set_map_name(p->weight_map, sizeof p->weight_map, key, value, err);
    else if (strcmp(key, "area-weight") == 0)
        rc = set_area_weight(p, value, err);
    else if (!(strcmp(key, "measure") == 0 || strcmp(key, "owa") == 0))
        *handled = 0;
    return rc;
}

int fface_profile_set(fface_profile *p, const char *key, const char *value, fface_error *err)
{
    if (!p || !key || !value)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "fface_profile_set: NULL argument");
    fface_profile tmp = *p;   /* p is unchanged on failure */
    int handled = 0;
    int rc = set_number_field(&tmp, key, value, &handled, err);
    if (!handled)
        rc = set_choice_field(&tmp, key, value, &handled, err);
    if (!handled)
        rc = set_text_field(&tmp, key, value, &handled, err);
    if (!handled)
        return fface_error_set(err, FFACE_ENOTFOUND, NULL, 0, 0, "unknown profile field '%.100s'", key);
    if (!rc)
        *p = tmp;
    return rc;
}

/* ---- what the computations take ---- */

int fface_profile_fuzzifier(const fface_profile *p, const fface_library *const *libs, size_t n,
                            fface_fuzzifier *fz, fface_error *err)
{
    if (!p || !fz)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "fface_profile_fuzzifier: NULL argument");
    fface_ranges r;
    int rc;
    if (strcmp(p->ranges, "library") == 0) {
        rc = n ? fface_ranges_from_libraries(libs, n, &r) : FFACE_EINVAL;
        if (rc)
            return fface_error_set(err, rc, n && libs && libs[0] ? libs[0]->path : NULL, 0, 0,
                                   "cannot take the FAP ranges from the libraries loaded");
    } else if ((rc = fface_ranges_load(p->ranges, &r, err)) != FFACE_OK) {
        return rc;
    }
    fface_fuzzifier_init(fz, &r, p->divisor);
    fz->integer_arithmetic = p->integer_arithmetic;
    return FFACE_OK;
}

/* Per-FAP importances from the area weights: a FAP weighs what its area of the weight map does. */
static int importances(const fface_profile *p, fface_simopts *opts, fface_error *err)
{
    fface_areamap m;
    int rc = fface_areamap_load_bundled(p->weight_map, &m, err);
    if (rc)
        return rc;
    double of_area[FFACE_MAX_AREAS];
    for (int a = 0; a < m.n_areas; a++)
        of_area[a] = 1.0;
    for (size_t k = 0; k < p->n_weights; k++) {
        long a = fface_areamap_index(&m, p->weight_area[k]);
        if (a < 0)
            return fface_error_set(err, FFACE_ENOTFOUND, p->path[0] ? p->path : NULL, 0, 0,
                                   "area weight for '%s': the map '%s' has no such area", p->weight_area[k], m.name);
        of_area[a] = p->weight[k];
    }
    for (int f = 0; f <= FFACE_NFAPS; f++) {
        int a = fface_areamap_area_of(&m, f);
        opts->importance[f] = a < 0 ? p->weight_other : of_area[a];
    }
    opts->weighted = 1;
    return FFACE_OK;
}

int fface_profile_simopts(const fface_profile *p, const fface_fuzzifier *fz, fface_simopts *opts, fface_error *err)
{
    if (!p || !opts)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "fface_profile_simopts: NULL argument");
    fface_simopts o;
    fface_simopts_default(&o);
    int rc = fface_simopts_set_measure(&o, p->measure, err);
    if (!rc)
        rc = fface_owa_parse(p->owa, &o.owa, err);
    if (!rc && p->weighted)
        rc = importances(p, &o, err);
    if (rc)
        return rc;
    o.skip_neutral = p->skip_neutral;
    o.skip_unused = p->skip_unused;
    memcpy(o.unused, p->unused, sizeof o.unused);
    o.one_fap_shortcut = p->one_fap_shortcut;
    o.truncate_decimals = p->rounding == FFACE_PROFILE_ROUND_NONE ? 0 : p->decimals;
    o.round_nearest = p->rounding == FFACE_PROFILE_ROUND_NEAREST;
    o.fuzzifier = fz;
    *opts = o;
    return FFACE_OK;
}

void fface_profile_complex(const fface_profile *p, const fface_fuzzifier *fz, const fface_simopts *sim,
                           const char **tie_names, fface_complex_config *cfg, fface_complex_opts *opts)
{
    if (cfg) {
        fface_complex_config_default(cfg);
        cfg->felt_rules = p->felt_rules[0] ? p->felt_rules : NULL;
        cfg->fake_rules = p->fake_rules[0] ? p->fake_rules : NULL;
        cfg->compose_rules = p->compose_rules[0] ? p->compose_rules : NULL;
        cfg->area_map = p->area_map;
        cfg->fuzzifier = fz;
        cfg->sim = sim;
        cfg->aggregation = p->aggregation;
        cfg->outside = p->outside;
        cfg->basic_as_reference = p->basic_as_reference;
        if (tie_names && p->n_tie_order) {
            for (size_t k = 0; k < p->n_tie_order; k++)
                tie_names[k] = p->tie_order[k];
            tie_names[p->n_tie_order] = NULL;
            cfg->wta_order = tie_names;
        }
    }
    if (opts) {
        fface_complex_opts_default(opts);
        opts->winner_take_all = p->winner_take_all;
        opts->undecided = p->undecided;
        opts->seed = p->seed;
        opts->threshold = p->threshold;
    }
}
