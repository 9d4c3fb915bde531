/* `fuzzyface owa`: aggregate numbers with an OWA operator (Yager) or a weighted OWA (Torra), and
 * show the weights, their orness and their dispersion.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <getopt.h>
#include <jansson.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "common/cli.h"
#include "common/number.h"
#include "fuzzyface/fuzzy.h"

const char fface_usage_owa[] =
    "Usage: fuzzyface owa [OPERATOR] [--importance p1,p2,...] [OPTIONS] V1 V2 ...\n"
    "Aggregate the values V1 V2 ... with an OWA operator: sorted in decreasing order, the i-th\n"
    "largest value gets weight w_i. Prints the value, the weights, their orness\n"
    "(1/(n-1)) sum (n-i) w_i and their dispersion -sum w_i ln w_i.\n\n"
    "Operator (one of them; default --mean):\n"
    "  --mean               w_i = 1/n\n"
    "  --max | --min        w = (1, 0, ..., 0) | (0, ..., 0, 1)\n"
    "  --quantifier A       RIM quantifier Q(r) = r^A (A > 0): w_i = Q(i/n) - Q((i-1)/n)\n"
    "  --orness X           maximum-entropy weights of orness X in [0, 1] (O'Hagan)\n"
    "  --weights w1,w2,...  explicit weights, one per value, >= 0, summing to 1\n"
    "  --spec SPEC          the same as a spec: mean, max, min, quantifier:A, orness:X,\n"
    "                       weights:w1,w2,...\n\n"
    "Options:\n"
    "  --importance p1,...  weighted OWA (Torra's WOWA): importance of each value (>= 0,\n"
    "                       not all 0; normalised)\n"
    "  -p, --precision P    significant digits (1-17); default: the shortest exact form\n"
    "  --format text|json   output format (default text)\n"
    "  -o, --output OUT     output file ('-' = stdout, the default); written only on success\n"
    "  -h, --help           show this help\n"
    "Put '--' before the values when the first one is negative.\n\n"
    "Exit status: 0 success, 1 bad value, 2 usage error.\n";

enum { MAX_VALUES = FFACE_OWA_MAX_WEIGHTS };

struct request {
    const char *prefix, *arg; /* the operator as a spec: prefix + arg, e.g. "quantifier:" "2" */
    const char *importance;
    const char *output;
    int noperators;
    int precision;
    int json;
};

enum { OPT_MEAN = 256, OPT_MAX, OPT_MIN, OPT_QUANTIFIER, OPT_ORNESS, OPT_WEIGHTS, OPT_SPEC, OPT_IMPORTANCE,
       OPT_FORMAT };

static void set_operator(struct request *r, const char *prefix, const char *arg)
{
    r->noperators++;
    r->prefix = prefix;
    r->arg = arg;
}

static int take_option(void *ctx, int c, const char *arg)
{
    struct request *r = ctx;
    switch (c) {
    case OPT_MEAN: set_operator(r, "mean", ""); break;
    case OPT_MAX: set_operator(r, "max", ""); break;
    case OPT_MIN: set_operator(r, "min", ""); break;
    case OPT_QUANTIFIER: set_operator(r, "quantifier:", arg); break;
    case OPT_ORNESS: set_operator(r, "orness:", arg); break;
    case OPT_WEIGHTS: set_operator(r, "weights:", arg); break;
    case OPT_SPEC: set_operator(r, "", arg); break;
    case OPT_FORMAT:
        if (strcmp(arg, "json") != 0 && strcmp(arg, "text") != 0)
            return cli_usage_error("owa", "--format must be text or json, not '%s'", arg);
        r->json = strcmp(arg, "json") == 0;
        break;
    case 'p':
        if (!number_parse_precision(arg, &r->precision))
            return cli_usage_error("owa", "--precision needs an integer from 1 to 17, not '%s'", arg);
        break;
    default: return cli_usage_error("owa", "unknown option or missing argument '%s'", arg);
    }
    return CLI_OK;
}

static int parse_args(int argc, char **argv, struct request *r)
{
    memset(r, 0, sizeof *r);
    r->prefix = "mean";
    r->arg = "";
    const cli_opt opts[] = {
        CLI_OPT("mean", no_argument, OPT_MEAN), CLI_OPT("max", no_argument, OPT_MAX),
        CLI_OPT("min", no_argument, OPT_MIN), CLI_OPT("quantifier", required_argument, OPT_QUANTIFIER),
        CLI_OPT("orness", required_argument, OPT_ORNESS), CLI_OPT("weights", required_argument, OPT_WEIGHTS),
        CLI_OPT("spec", required_argument, OPT_SPEC), CLI_VALUE("importance", OPT_IMPORTANCE, &r->importance),
        CLI_OPT("precision", required_argument, 'p'), CLI_OPT("format", required_argument, OPT_FORMAT),
        CLI_VALUE("output", 'o', &r->output), CLI_OPT("help", no_argument, 'h'), CLI_OPTS_END};
    int rc = cli_options(argc, argv, "p:o:h", opts, take_option, r);
    if (rc != CLI_OK)
        return rc;
    if (r->noperators > 1)
        return cli_usage_error("owa", "choose one operator (--mean, --max, --min, --quantifier, --orness, "
                                      "--weights or --spec)");
    if (optind == argc)
        return cli_usage_error("owa", "expected at least one value");
    if (argc - optind > MAX_VALUES)
        return cli_usage_error("owa", "at most %d values", MAX_VALUES);
    return CLI_OK;
}

/* The operator, through the library's spec parser (so that its messages and checks are the same
 * as everywhere); columns are reported within the option's own argument. */
static int read_operator(const struct request *r, fface_owa *owa)
{
    size_t skip = strlen(r->prefix), n = skip + strlen(r->arg) + 1;
    char *spec = malloc(n);
    if (!spec) {
        cli_error("out of memory");
        return CLI_FAIL;
    }
    snprintf(spec, n, "%s%s", r->prefix, r->arg);
    fface_error err;
    int status = fface_owa_parse(spec, owa, &err);
    free(spec);
    if (status == FFACE_OK)
        return CLI_OK;
    if (skip > 0 && err.column > (long)skip)
        cli_error("owa: '%s', column %ld: %s", r->arg, err.column - (long)skip, err.message);
    else
        cli_error("owa: '%s%s': %s", r->prefix, r->arg, err.message);
    return CLI_FAIL;
}

/* The --importance list: exactly `want` comma-separated non-negative numbers (empty items are
 * errors, not skipped). */
static int read_list(const char *text, double *v, size_t want)
{
    size_t n = 0;
    for (const char *s = text;; n++) {
        const char *comma = strchr(s, ',');
        size_t len = comma ? (size_t)(comma - s) : strlen(s);
        char item[64];
        if (n == want) {
            cli_error("owa: --importance has more than %zu numbers", want);
            return CLI_FAIL;
        }
        snprintf(item, sizeof item, "%.*s", (int)(len < sizeof item ? len : sizeof item - 1), s);
        if (len >= sizeof item || !cli_parse_double(item, &v[n]) || v[n] < 0) {
            cli_error("owa: --importance: item %zu ('%.*s') is not a non-negative number", n + 1,
                      (int)(len > 40 ? 40 : len), s);
            return CLI_FAIL;
        }
        if (!comma)
            break;
        s = comma + 1;
    }
    if (n + 1 != want) {
        cli_error("owa: --importance has %zu numbers for %zu values", n + 1, want);
        return CLI_FAIL;
    }
    return CLI_OK;
}

static void put_list(FILE *fp, const double *v, size_t n, int precision)
{
    char buf[40];
    for (size_t i = 0; i < n; i++)
        fprintf(fp, "%s%s", i ? " " : "", number_format(v[i], precision, buf, sizeof buf));
    fputc('\n', fp);
}

static int write_result(const struct request *r, double value, const double *w, size_t n)
{
    cli_out out;
    double orness = fface_owa_orness(w, n), dispersion = fface_owa_dispersion(w, n);
    if (r->json) {
        json_t *weights = json_array();
        for (size_t i = 0; i < n; i++)
            json_array_append_new(weights, json_real(w[i]));
        json_t *doc = json_pack("{s:f, s:o, s:f, s:f, s:b}", "value", value, "weights", weights, "orness", orness,
                                "dispersion", dispersion, "weighted", r->importance != NULL);
        if (!doc || cli_out_open(&out, r->output) != CLI_OK) {
            json_decref(doc);
            return CLI_FAIL;
        }
        size_t flags = JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(r->precision ? r->precision : 17);
        json_dumpf(doc, out.fp, flags);
        fputc('\n', out.fp);
        json_decref(doc);
        return cli_out_commit(&out);
    }
    if (cli_out_open(&out, r->output) != CLI_OK)
        return CLI_FAIL;
    char buf[40];
    fprintf(out.fp, "value\t%s\nweights\t", number_format(value, r->precision, buf, sizeof buf));
    put_list(out.fp, w, n, r->precision);
    fprintf(out.fp, "orness\t%s\n", number_format(orness, r->precision, buf, sizeof buf));
    fprintf(out.fp, "dispersion\t%s\n", number_format(dispersion, r->precision, buf, sizeof buf));
    return cli_out_commit(&out);
}

int fface_cmd_owa(int argc, char **argv)
{
    struct request r;
    int status = parse_args(argc, argv, &r);
    if (status != CLI_OK)
        return status;
    fface_owa owa;
    if (read_operator(&r, &owa) != CLI_OK)
        return CLI_FAIL;
    size_t n = (size_t)(argc - optind);
    double v[MAX_VALUES], p[MAX_VALUES], w[MAX_VALUES], value;
    for (size_t i = 0; i < n; i++)
        if (!cli_parse_double(argv[optind + (int)i], &v[i])) {
            cli_error("owa: value %zu ('%s') is not a finite number", i + 1, argv[optind + (int)i]);
            return CLI_FAIL;
        }
    if (r.importance && read_list(r.importance, p, n) != CLI_OK)
        return CLI_FAIL;
    fface_error err;
    if (fface_owa_weights(&owa, n, w, &err) != FFACE_OK) {
        cli_error("owa: %s", err.message);
        return CLI_FAIL;
    }
    fface_owa_workspace *ws = fface_owa_workspace_alloc(n);
    if (!ws) {
        cli_error("out of memory");
        return CLI_FAIL;
    }
    status = r.importance ? fface_owa_apply_weighted(&owa, v, p, n, ws, &value)
                          : fface_owa_apply(&owa, v, n, ws, &value);
    fface_owa_workspace_free(ws);
    if (status != FFACE_OK) {
        cli_error("owa: %s", r.importance ? "every importance is 0" : fface_strerror(status));
        return CLI_FAIL;
    }
    return write_result(&r, value, w, n);
}
