/* `fuzzyface rules`: check, evaluate, explain and export FLL rule engines (the library's rules
 * module does the work; this file parses options and prints).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <getopt.h>
#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "common/cli.h"
#include "fuzzyface/rules.h"
#include "fuzzyface/number.h"

const char fface_usage_rules[] =
    "Usage: fuzzyface rules check FILE... [--strict] [--format text|json] [-o OUT]\n"
    "       fuzzyface rules eval FILE (--input NAME=VALUE... | --data IN.fld)\n"
    "                                 [--format fld|json] [--decimals N] [-o OUT]\n"
    "       fuzzyface rules explain FILE --input NAME=VALUE... [--format text|json]\n"
    "                                 [--precision N] [-o OUT]\n"
    "       fuzzyface rules export FILE [--format fll] [-o OUT]\n"
    "Fuzzy rule engines in FLL, the text format of fuzzylite (subset: rules/README.md).\n\n"
    "  check    parse and lint each FILE: one line per problem, 'FILE:LINE:COLUMN: error: ...'\n"
    "           or '... warning: ...', then 'FILE: N errors, M warnings'. Errors: outputs no\n"
    "           rule reaches, an engine without inputs, outputs or rule blocks. Warnings: inputs\n"
    "           and terms no rule uses, input ranges no term covers, terms fully true together,\n"
    "           empty or disabled blocks and variables, weights outside [0, 1].\n"
    "  eval     evaluate the engine: once with --input (every input NAME=VALUE), or on every\n"
    "           row of an FLD file with --data ('-' = stdin). Output FLD, as fuzzylite writes\n"
    "           it: a header of the variable names, then the inputs and the outputs per row.\n"
    "  explain  evaluate once and show each rule's activation degree, which rules fired, the\n"
    "           aggregated degree of every output term and the crisp outputs\n"
    "  export   write the engine as normalised FLL (fuzzylite's key order, exact numbers)\n\n"
    "Options:\n"
    "  -i, --input NAME=VALUE  value of one input variable (repeat for each input)\n"
    "  -d, --data FILE         eval: FLD rows of input values\n"
    "  --format F              check: text|json; eval: fld|json (json: --input only);\n"
    "                          explain: text|json; export: fll\n"
    "  --decimals N            eval: fixed N decimals, as 'fuzzylite -decimals N' (default:\n"
    "                          shortest exact form)\n"
    "  --precision N           explain: significant digits of the text output (default 6)\n"
    "  --strict                check: warnings count as errors for the exit status\n"
    "  -o, --output OUT        output file ('-' = stdout, the default); written only when the\n"
    "                          command succeeds\n"
    "  -h, --help              show this help\n\n"
    "Exit status: 0 success (check: no errors), 1 bad input, a file that does not parse, a\n"
    "check with errors (or, with --strict, warnings), 2 usage error.\n";

static int usage(void)
{
    fputs(fface_usage_rules, stdout);
    return CLI_OK;
}

#define MAX_INPUTS 256

typedef struct options {
    const char *cmd;
    const char *format;
    const char *output;
    const char *data;
    const char *assign[MAX_INPUTS];
    int nassign;
    int decimals;
    int precision;
    bool strict;
} options;

enum { OPT_FORMAT = 256, OPT_DECIMALS, OPT_PRECISION, OPT_STRICT };

/* -h asks for the help: CLI_HELP. */
static int take_option(void *ctx, int c, const char *arg)
{
    options *o = ctx;
    long v;
    switch (c) {
    case 'i':
        if (o->nassign == MAX_INPUTS)
            return cli_usage_error(o->cmd, "more than %d --input options", MAX_INPUTS);
        o->assign[o->nassign++] = arg;
        break;
    case OPT_DECIMALS:
    case OPT_PRECISION:
        if (!cli_parse_long(arg, &v) || v < (c == OPT_DECIMALS ? 0 : 1) || v > 40)
            return cli_usage_error(o->cmd, "--%s expects a number of digits, not '%s'",
                                   c == OPT_DECIMALS ? "decimals" : "precision", arg);
        *(c == OPT_DECIMALS ? &o->decimals : &o->precision) = (int)v;
        break;
    case 'h': return CLI_HELP;
    default: return cli_bad_option(o->cmd, c, arg);
    }
    return CLI_OK;
}

static int parse_options(int argc, char **argv, options *o)
{
    const cli_opt opts[] = {
        CLI_OPT("input", required_argument, 'i'), CLI_VALUE("data", 'd', &o->data),
        CLI_VALUE("format", OPT_FORMAT, &o->format), CLI_OPT("decimals", required_argument, OPT_DECIMALS),
        CLI_OPT("precision", required_argument, OPT_PRECISION), CLI_FLAG("strict", OPT_STRICT, &o->strict),
        CLI_VALUE("output", 'o', &o->output), CLI_OPT("help", no_argument, 'h'), CLI_OPTS_END};
    return cli_options(argc, argv, ":i:d:o:h", opts, take_option, o);
}

static int load(const char *path, fface_engine **e)
{
    fface_error err;
    if (fface_engine_load(path, e, &err))
        return cli_report(&err);
    return CLI_OK;
}

/* ---- check ---- */

typedef struct check_ctx {
    const char *path;
    FILE *fp;
    json_t *list;
    size_t warnings;
} check_ctx;

static void on_issue(void *ctx, const fface_lint_issue *is)
{
    check_ctx *c = ctx;
    const char *sev = is->severity == FFACE_LINT_ERROR ? "error" : "warning";
    c->warnings += is->severity == FFACE_LINT_WARNING;
    if (c->list) {
        json_array_append_new(c->list, json_pack("{s:s, s:s, s:I, s:I, s:s}", "file", c->path, "severity", sev,
                                                 "line", (json_int_t)is->line, "column", (json_int_t)is->column,
                                                 "message", is->message));
        return;
    }
    if (is->line > 0)
        fprintf(c->fp, "%s:%ld:%ld: %s: %s\n", c->path, is->line, is->column, sev, is->message);
    else
        fprintf(c->fp, "%s: %s: %s\n", c->path, sev, is->message);
}

static int check_one(const char *path, FILE *fp, json_t *files, bool strict)
{
    fface_engine *e = NULL;
    fface_error err;
    json_t *entry = files ? json_object() : NULL;
    check_ctx c = {path, fp, entry ? json_array() : NULL, 0};
    size_t errors;
    int status = CLI_OK;
    if (fface_engine_load(path, &e, &err)) {
        char buf[1200];
        fface_error_format(&err, buf, sizeof buf);
        if (entry)
            json_object_set_new(entry, "parse_error", json_string(buf));
        else
            fprintf(fp, "%s\n", buf);
        errors = 1;
    } else {
        errors = fface_engine_lint(e, on_issue, &c);
        if (!entry)
            fprintf(fp, "%s: %zu error%s, %zu warning%s\n", path, errors, errors == 1 ? "" : "s", c.warnings,
                    c.warnings == 1 ? "" : "s");
    }
    if (errors || (strict && c.warnings))
        status = CLI_FAIL;
    if (entry) {
        json_object_set_new(entry, "file", json_string(path));
        json_object_set_new(entry, "errors", json_integer((json_int_t)errors));
        json_object_set_new(entry, "warnings", json_integer((json_int_t)c.warnings));
        json_object_set_new(entry, "issues", c.list ? c.list : json_array());
        json_array_append_new(files, entry);
    }
    fface_engine_free(e);
    return status;
}

static int cmd_check(int argc, char **argv, options *o)
{
    bool json = o->format && strcmp(o->format, "json") == 0;
    if (o->format && !json && strcmp(o->format, "text") != 0)
        return cli_usage_error(o->cmd, "--format must be text or json for check");
    if (optind >= argc)
        return cli_usage_error(o->cmd, "expected at least one FILE");
    cli_out out;
    if (cli_out_open(&out, o->output) != CLI_OK)
        return CLI_FAIL;
    json_t *files = json ? json_array() : NULL;
    int status = CLI_OK;
    for (int i = optind; i < argc; i++)
        if (check_one(argv[i], out.fp, files, o->strict) != CLI_OK)
            status = CLI_FAIL;
    if (files) {
        int bad = json_dumpf(files, out.fp, JSON_INDENT(2)) != 0;
        fputc('\n', out.fp);
        json_decref(files);
        if (bad) {
            cli_out_abort(&out);
            return CLI_FAIL;
        }
    }
    /* The report is the product of check, so it is written even when problems were found. */
    int wrote = cli_out_commit(&out);
    return status != CLI_OK ? status : wrote;
}

/* ---- inputs ---- */

static int read_inputs(const fface_engine *e, const options *o, double *in)
{
    size_t n = fface_engine_input_count(e);
    bool *given = calloc(n + 1, sizeof *given);
    if (!given) {
        cli_error("out of memory");
        return CLI_FAIL;
    }
    int status = CLI_OK;
    for (int k = 0; k < o->nassign && status == CLI_OK; k++) {
        const char *eq = strchr(o->assign[k], '=');
        char name[256];
        size_t len = eq ? (size_t)(eq - o->assign[k]) : 0;
        if (!eq || len == 0 || len >= sizeof name) {
            status = cli_usage_error(o->cmd, "--input expects NAME=VALUE, not '%s'", o->assign[k]);
            break;
        }
        memcpy(name, o->assign[k], len);
        name[len] = '\0';
        long i = fface_engine_input_index(e, name);
        if (i < 0) {
            cli_error("--input %s: the engine has no input variable '%s'", o->assign[k], name);
            status = CLI_FAIL;
        } else if (given[i]) {
            cli_error("--input %s: input '%s' is given twice", o->assign[k], name);
            status = CLI_FAIL;
        } else if (!cli_parse_double(eq + 1, &in[i])) {
            cli_error("--input %s: expected a finite number for '%s', found '%s'", o->assign[k], name, eq + 1);
            status = CLI_FAIL;
        } else {
            given[i] = true;
        }
    }
    for (size_t i = 0; i < n && status == CLI_OK; i++)
        if (!given[i]) {
            cli_error("missing --input %s=VALUE (every input needs a value)", fface_engine_input_name(e, i));
            status = CLI_FAIL;
        }
    free(given);
    return status;
}

/* One evaluation with the --input values, into outputs (allocated by the caller). */
static int eval_once(const fface_engine *e, const options *o, double *in, double *outputs, fface_engine_workspace *ws)
{
    int rc = read_inputs(e, o, in);
    if (rc != CLI_OK)
        return rc;
    fface_error err;
    if (fface_engine_eval(e, in, outputs, ws, &err))
        return cli_report(&err);
    return CLI_OK;
}

/* ---- eval ---- */

static void put_number(FILE *fp, double x, int decimals)
{
    if (isnan(x))
        fputs("nan", fp);
    else if (isinf(x))
        fputs(x < 0 ? "-inf" : "inf", fp);
    else if (decimals >= 0)
        fprintf(fp, "%.*f", decimals, fabs(x) < pow(10.0, -decimals) ? 0.0 : x);
    else {
        /* the exact form, as the --data rows */
        char buf[32];
        fface_number_format(x, 0, buf, sizeof buf);
        fputs(buf, fp);
    }
}

static json_t *json_number(double x)
{
    return isfinite(x) ? json_real(x) : json_null();
}

static int write_eval(FILE *fp, const fface_engine *e, const double *in, const double *out, const options *o)
{
    size_t ni = fface_engine_input_count(e), no = fface_engine_output_count(e);
    if (o->format && strcmp(o->format, "json") == 0) {
        json_t *root = json_object(), *ji = json_object(), *jo = json_object();
        for (size_t i = 0; i < ni; i++)
            json_object_set_new(ji, fface_engine_input_name(e, i), json_number(in[i]));
        for (size_t j = 0; j < no; j++)
            json_object_set_new(jo, fface_engine_output_name(e, j), json_number(out[j]));
        json_object_set_new(root, "inputs", ji);
        json_object_set_new(root, "outputs", jo);
        int rc = json_dumpf(root, fp, JSON_INDENT(2) | JSON_REAL_PRECISION(17));
        fputc('\n', fp);
        json_decref(root);
        return rc ? CLI_FAIL : CLI_OK;
    }
    for (size_t i = 0; i < ni + no; i++)
        fprintf(fp, "%s%s", i ? " " : "", i < ni ? fface_engine_input_name(e, i) : fface_engine_output_name(e, i - ni));
    fputc('\n', fp);
    for (size_t i = 0; i < ni + no; i++) {
        if (i)
            fputc(' ', fp);
        put_number(fp, i < ni ? in[i] : out[i - ni], o->decimals);
    }
    fputc('\n', fp);
    return CLI_OK;
}

static int eval_data(const fface_engine *e, const options *o, FILE *fp, fface_engine_workspace *ws)
{
    bool std_in = strcmp(o->data, "-") == 0;
    FILE *in = std_in ? stdin : fopen(o->data, "r");
    if (!in) {
        cli_error("%s: cannot open", o->data);
        return CLI_FAIL;
    }
    static char buffer[1 << 16];   /* 64 KiB reads, not 4 KiB ones (glibc ignores a size without a buffer) */
    setvbuf(in, buffer, _IOFBF, sizeof buffer);
    fface_error err;
    int rc = fface_engine_eval_fld(e, in, std_in ? "<stdin>" : o->data, fp, o->decimals, ws, NULL, &err);
    if (!std_in)
        fclose(in);
    return rc ? cli_report(&err) : CLI_OK;
}

static int run_eval(const fface_engine *e, const options *o, FILE *fp, fface_engine_workspace *ws)
{
    if (o->data)
        return eval_data(e, o, fp, ws);
    size_t ni = fface_engine_input_count(e), no = fface_engine_output_count(e);
    double *in = calloc(ni + 1, sizeof *in), *out = calloc(no + 1, sizeof *out);
    int rc = !in || !out ? CLI_FAIL : eval_once(e, o, in, out, ws);
    if (rc == CLI_OK)
        rc = write_eval(fp, e, in, out, o);
    free(in);
    free(out);
    return rc;
}

/* ---- explain ---- */

static void explain_text(FILE *fp, const fface_engine *e, const fface_engine_workspace *ws, const double *out,
                         int prec)
{
    size_t ni = fface_engine_input_count(e), no = fface_engine_output_count(e), nr = fface_engine_rule_count(e);
    fprintf(fp, "engine: %s\ninputs:\n", fface_engine_name(e));
    for (size_t i = 0; i < ni; i++)
        fprintf(fp, "  %s = %.*g\n", fface_engine_input_name(e, i), prec, fface_engine_input_value(ws, i));
    fprintf(fp, "rules (activation degree; * = fired):\n");
    for (size_t r = 0; r < nr; r++)
        fprintf(fp, "  %c %-*.*g line %-4ld [%s] %s\n", fface_engine_rule_fired(ws, r) ? '*' : ' ', prec + 6, prec,
                fface_engine_rule_activation(ws, r), fface_engine_rule_line(e, r),
                fface_engine_block_name(e, fface_engine_rule_block(e, r)), fface_engine_rule_text(e, r));
    fprintf(fp, "outputs (aggregated degree/term):\n");
    for (size_t j = 0; j < no; j++) {
        fprintf(fp, "  %s = %.*g  (", fface_engine_output_name(e, j), prec, out[j]);
        for (size_t t = 0; t < fface_engine_term_count(e, true, j); t++)
            fprintf(fp, "%s%.*g/%s", t ? " + " : "", prec, fface_engine_output_term_degree(ws, j, t),
                    fface_engine_term_name(e, true, j, t));
        fputs(")\n", fp);
    }
}

static json_t *explain_json(const fface_engine *e, const fface_engine_workspace *ws, const double *out)
{
    json_t *root = json_object(), *ji = json_object(), *jr = json_array(), *jo = json_object();
    for (size_t i = 0; i < fface_engine_input_count(e); i++)
        json_object_set_new(ji, fface_engine_input_name(e, i), json_number(fface_engine_input_value(ws, i)));
    for (size_t r = 0; r < fface_engine_rule_count(e); r++)
        json_array_append_new(jr, json_pack("{s:I, s:s, s:s, s:o, s:b}", "line", (json_int_t)fface_engine_rule_line(e, r),
                                            "block", fface_engine_block_name(e, fface_engine_rule_block(e, r)), "text",
                                            fface_engine_rule_text(e, r), "activation",
                                            json_number(fface_engine_rule_activation(ws, r)), "fired",
                                            fface_engine_rule_fired(ws, r)));
    for (size_t j = 0; j < fface_engine_output_count(e); j++) {
        json_t *terms = json_object();
        for (size_t t = 0; t < fface_engine_term_count(e, true, j); t++)
            json_object_set_new(terms, fface_engine_term_name(e, true, j, t),
                                json_number(fface_engine_output_term_degree(ws, j, t)));
        json_object_set_new(jo, fface_engine_output_name(e, j), json_pack("{s:o, s:o}", "value", json_number(out[j]),
                                                                         "terms", terms));
    }
    json_object_set_new(root, "engine", json_string(fface_engine_name(e)));
    json_object_set_new(root, "inputs", ji);
    json_object_set_new(root, "rules", jr);
    json_object_set_new(root, "outputs", jo);
    return root;
}

static int run_explain(const fface_engine *e, const options *o, FILE *fp, fface_engine_workspace *ws)
{
    size_t ni = fface_engine_input_count(e), no = fface_engine_output_count(e);
    double *in = calloc(ni + 1, sizeof *in), *out = calloc(no + 1, sizeof *out);
    int rc = !in || !out ? CLI_FAIL : eval_once(e, o, in, out, ws);
    if (rc == CLI_OK && o->format && strcmp(o->format, "json") == 0) {
        json_t *root = explain_json(e, ws, out);
        rc = json_dumpf(root, fp, JSON_INDENT(2) | JSON_REAL_PRECISION(17)) ? CLI_FAIL : CLI_OK;
        fputc('\n', fp);
        json_decref(root);
    } else if (rc == CLI_OK) {
        explain_text(fp, e, ws, out, o->precision);
    }
    free(in);
    free(out);
    return rc;
}

/* ---- eval, explain, export: one FILE, one output ---- */

static int check_format(const options *o, const char *action)
{
    const char *allowed = strcmp(action, "eval") == 0 ? "fld json" : strcmp(action, "explain") == 0 ? "text json" : "fll";
    if (!o->format)
        return CLI_OK;
    char list[32];
    snprintf(list, sizeof list, " %s ", allowed);
    char want[40];
    snprintf(want, sizeof want, " %s ", o->format);
    if (strstr(list, want) && strlen(o->format) > 0)
        return CLI_OK;
    return cli_usage_error(o->cmd, "--format for %s must be one of: %s", action, allowed);
}

static int check_action_options(const options *o, const char *action)
{
    bool eval = strcmp(action, "eval") == 0, explain = strcmp(action, "explain") == 0;
    if (o->data && !eval)
        return cli_usage_error(o->cmd, "--data is for eval only");
    if (o->data && o->nassign)
        return cli_usage_error(o->cmd, "give --input or --data, not both");
    if (eval && o->data && o->format && strcmp(o->format, "json") == 0)
        return cli_usage_error(o->cmd, "--format json needs --input (use fld for --data)");
    if ((eval && !o->data && !o->nassign) || (explain && !o->nassign))
        return cli_usage_error(o->cmd, "expected --input NAME=VALUE%s", eval ? " or --data FILE" : "");
    if (!eval && !explain && o->nassign)
        return cli_usage_error(o->cmd, "--input is for eval and explain");
    return check_format(o, action);
}

static int cmd_engine(int argc, char **argv, options *o, const char *action)
{
    int rc = check_action_options(o, action);
    if (rc != CLI_OK)
        return rc;
    if (optind != argc - 1)
        return cli_usage_error(o->cmd, "expected one FILE");
    fface_engine *e = NULL;
    if (load(argv[optind], &e) != CLI_OK)
        return CLI_FAIL;
    fface_engine_workspace *ws = fface_engine_workspace_alloc(e);
    cli_out out;
    if (!ws || cli_out_open(&out, o->output) != CLI_OK) {
        fface_engine_workspace_free(ws);
        fface_engine_free(e);
        return CLI_FAIL;
    }
    if (strcmp(action, "eval") == 0)
        rc = run_eval(e, o, out.fp, ws);
    else if (strcmp(action, "explain") == 0)
        rc = run_explain(e, o, out.fp, ws);
    else
        rc = fface_engine_write_fll(e, out.fp) ? CLI_FAIL : CLI_OK;
    fface_engine_workspace_free(ws);
    fface_engine_free(e);
    if (rc != CLI_OK) {
        cli_out_abort(&out);
        return rc;
    }
    return cli_out_commit(&out);
}

int fface_cmd_rules(int argc, char **argv)
{
    static const char *const actions[] = {"check", "eval", "explain", "export", NULL};
    size_t a;
    int rc = cli_action("rules", argc, argv, actions, &a);
    if (rc != CLI_OK)
        return rc == CLI_HELP ? usage() : rc;
    char cmd[32];
    snprintf(cmd, sizeof cmd, "rules %s", actions[a]);
    options o = {.cmd = cmd, .decimals = -1, .precision = 6};
    rc = parse_options(argc - 1, argv + 1, &o);
    if (rc != CLI_OK)
        return rc == CLI_HELP ? usage() : rc;
    return a == 0 ? cmd_check(argc - 1, argv + 1, &o) : cmd_engine(argc - 1, argv + 1, &o, actions[a]);
}
