/* `fuzzyface plot`: load the input of one plot kind, have the library write the gnuplot script,
 * and run gnuplot on it (found as $GNUPLOT or on PATH), or stop at the script (--script-only).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "common/cli.h"
#include "common/gnuplot.h"
#include "common/plot_input.h"
#include "fuzzyface/plot.h"

const char fface_usage_plot[] =
    "Usage: fuzzyface plot KIND [OPTIONS] INPUT... -o IMAGE\n"
    "       fuzzyface plot KIND [OPTIONS] INPUT... --script-only [-o SCRIPT.gp]\n"
    "Draw a figure with gnuplot. The image format follows IMAGE's extension: .png (pngcairo),\n"
    ".svg or .pdf (pdfcairo).\n\n"
    "Kinds:\n"
    "  membership LIB EXPR [EXPR2]  the fuzzy set of each FAP of one or two expressions, side by\n"
    "                               side, the overlap min(A, B) shaded (what the M-measure sees)\n"
    "  heatmap MATRIX.csv | LIB     a similarity heatmap, rows and columns ordered by\n"
    "                               average-linkage clustering, with a colour bar\n"
    "  rules FILE.fll               the terms of every variable of a rule base\n"
    "  fap FILE.fap [FILE2.fap...]  FAP curves over time (seconds); several files (up to 8) on\n"
    "                               the same axes, e.g. before and after a change\n"
    "  areas RESULT.json            the facial areas of a complex expression coloured by source\n"
    "                               (felt / fake / neutral), from `fuzzyface complex --format json`\n"
    "  analysis RESULT.json         similarity of the top expressions over time (gaps at missing\n"
    "                               frames), episodes shaded, the threshold dashed, from\n"
    "                               `fuzzyface analyze --format json`\n\n"
    "Options:\n"
    "  -o, --output FILE     the image; with --script-only the script (default: stdout)\n"
    "      --script-only     write the gnuplot script and do not run gnuplot\n"
    "      --terminal T      with --script-only: png, svg, pdf or none (default png; with -o\n"
    "                        NAME.gp the script writes NAME.png, NAME.svg or NAME.pdf)\n"
    "      --size W,H        image size in pixels (PDF: 100 pixels per inch)\n"
    "      --title TEXT      the figure's title\n"
    "      --faps LIST       membership, fap: the FAPs to draw (\"31,32,48-50\")\n"
    "      --ranges R        membership, heatmap LIB: FAP ranges for fuzzification: library\n"
    "                        (default: the extremes of LIB), greta2007 or a ranges file\n"
    "      --divisor D       membership, heatmap LIB: width divisor of fuzzification (default: the\n"
    "                        default profile's, 15); the other model options are the default profile's\n"
    "      --measure NAME    heatmap LIB: per-FAP measure (default resemblance)\n"
    "      --owa SPEC        heatmap LIB: aggregation over FAPs (default mean)\n"
    "      --range LO,HI     heatmap: colour bar range (default 0,1)\n"
    "      --no-cluster      heatmap: keep the input order\n"
    "      --samples N       rules: points per term (default 201)\n"
    "      --top N           analysis: the expressions drawn (default 4): those of the episodes,\n"
    "                        then those nearest in the most frames\n"
    "  -h, --help            show this help\n\n"
    "gnuplot: $GNUPLOT if set, else `gnuplot` on PATH (Debian: apt-get install gnuplot-nox).\n"
    "When it is missing or fails, the script is kept beside the image as NAME.gp.\n\n"
    "Exit status: 0 success, 1 bad input, gnuplot missing or failing, 2 usage error.\n";

enum { OPT_SCRIPT_ONLY = 256, OPT_TERMINAL, OPT_SIZE, OPT_TITLE, OPT_FAPS, OPT_RANGES, OPT_DIVISOR,
       OPT_MEASURE, OPT_OWA, OPT_RANGE, OPT_NO_CLUSTER, OPT_SAMPLES, OPT_TOP };

/* "A,B" (or "AxB" when x_too) split into buf (size n): buf holds A, *second points at B. 0 when s
 * is too long or has no separator. */
static int split_pair(const char *s, int x_too, char *buf, size_t n, char **second)
{
    if (strlen(s) >= n)
        return 0;
    strcpy(buf, s);
    char *sep = strchr(buf, ',');
    if (!sep && x_too)
        sep = strchr(buf, 'x');
    if (!sep)
        return 0;
    *sep = '\0';
    *second = sep + 1;
    return 1;
}

static int parse_size(const char *s, int *w, int *h)
{
    char buf[64], *second;
    long a, b;
    if (!split_pair(s, 1, buf, sizeof buf, &second) || !cli_parse_long(buf, &a) || !cli_parse_long(second, &b) ||
        a < 50 || b < 50 || a > 20000 || b > 20000)
        return 0;
    *w = (int)a;
    *h = (int)b;
    return 1;
}

static int parse_range(const char *s, double *lo, double *hi)
{
    char buf[128], *second;
    return split_pair(s, 0, buf, sizeof buf, &second) && cli_parse_double(buf, lo) &&
           cli_parse_double(second, hi) && *lo < *hi;
}

static int parse_terminal(const char *s, fface_plot_terminal *t)
{
    static const char *const names[] = {"none", "png", "svg", "pdf"};
    for (int i = 0; i < 4; i++)
        if (strcmp(s, names[i]) == 0) {
            *t = (fface_plot_terminal)i;
            return 1;
        }
    return 0;
}

/* Whether option opt applies to this kind (the common options apply to all). */
static int option_allowed(const char *kind, int opt)
{
    switch (opt) {
    case OPT_FAPS: return strcmp(kind, "membership") == 0 || strcmp(kind, "fap") == 0;
    case OPT_RANGES:
    case OPT_DIVISOR: return strcmp(kind, "membership") == 0 || strcmp(kind, "heatmap") == 0;
    case OPT_MEASURE:
    case OPT_OWA:
    case OPT_RANGE:
    case OPT_NO_CLUSTER: return strcmp(kind, "heatmap") == 0;
    case OPT_SAMPLES: return strcmp(kind, "rules") == 0;
    case OPT_TOP: return strcmp(kind, "analysis") == 0;
    default: return 1;
    }
}

/* Every option goes through take_option, which first checks that it applies to the kind of plot. */
static const cli_opt longopts[] = {
    CLI_OPT("output", required_argument, 'o'), CLI_OPT("script-only", no_argument, OPT_SCRIPT_ONLY),
    CLI_OPT("terminal", required_argument, OPT_TERMINAL), CLI_OPT("size", required_argument, OPT_SIZE),
    CLI_OPT("title", required_argument, OPT_TITLE), CLI_OPT("faps", required_argument, OPT_FAPS),
    CLI_OPT("ranges", required_argument, OPT_RANGES), CLI_OPT("divisor", required_argument, OPT_DIVISOR),
    CLI_OPT("measure", required_argument, OPT_MEASURE), CLI_OPT("owa", required_argument, OPT_OWA),
    CLI_OPT("range", required_argument, OPT_RANGE), CLI_OPT("no-cluster", no_argument, OPT_NO_CLUSTER),
    CLI_OPT("samples", required_argument, OPT_SAMPLES), CLI_OPT("top", required_argument, OPT_TOP),
    CLI_OPT("help", no_argument, 'h'), CLI_OPTS_END};

/* The long name of option c, for messages. */
static const char *option_name(int c)
{
    for (const cli_opt *o = longopts; o->name; o++)
        if (o->c == c)
            return o->name;
    return "?";
}

/* A count option: a whole number in lo..hi into *n, else the usage error naming the option. */
static int take_count(const char *opt, const char *arg, long lo, long hi, size_t *n)
{
    long v;
    if (!cli_parse_long(arg, &v) || v < lo || v > hi)
        return cli_usage_error("plot", "%s: '%s' is not a count in %ld..%ld", opt, arg, lo, hi);
    *n = (size_t)v;
    return CLI_OK;
}

static int take_option(void *ctx, int c, const char *arg)
{
    plot_args *pa = ctx;
    const char *kind = pa->kind;
    if (c == '?' || c == ':')
        return cli_usage_error("plot", "%s: unknown option or missing argument '%s'", kind, arg);
    if (!option_allowed(kind, c))
        return cli_usage_error("plot", "%s: option '--%s' does not apply to this kind", kind, option_name(c));
    switch (c) {
    case 'o': pa->output = arg; break;
    case OPT_SCRIPT_ONLY: pa->script_only = true; break;
    case OPT_TITLE: pa->title = arg; break;
    case OPT_RANGES: pa->ranges = arg; break;
    case OPT_MEASURE: pa->measure = arg; break;
    case OPT_OWA: pa->owa = arg; break;
    case OPT_NO_CLUSTER: pa->no_cluster = true; break;
    case OPT_TERMINAL:
        if (!parse_terminal(arg, &pa->terminal))
            return cli_usage_error("plot", "--terminal: '%s' is not png, svg, pdf or none", arg);
        pa->terminal_given = 1;
        break;
    case OPT_SIZE:
        if (!parse_size(arg, &pa->width, &pa->height))
            return cli_usage_error("plot", "--size: '%s' is not W,H (50..20000 pixels each)", arg);
        break;
    case OPT_FAPS:
        if (!plot_parse_faps(arg, pa->faps, &pa->nfaps))
            return cli_usage_error("plot", "--faps: '%s' is not a list of FAP numbers 1..68 (\"31,32,48-50\")", arg);
        break;
    case OPT_DIVISOR:
        if (!cli_parse_double(arg, &pa->divisor) || !(pa->divisor > 0))
            return cli_usage_error("plot", "--divisor: '%s' is not a number > 0", arg);
        break;
    case OPT_RANGE:
        if (!parse_range(arg, &pa->lo, &pa->hi))
            return cli_usage_error("plot", "--range: '%s' is not LO,HI with LO < HI", arg);
        break;
    case OPT_SAMPLES: return take_count("--samples", arg, 2, 100000, &pa->samples);
    case OPT_TOP: return take_count("--top", arg, 1, 8, &pa->top);
    case 'h': return CLI_HELP;
    }
    return CLI_OK;
}

static int parse_options(int argc, char **argv, plot_args *pa)
{
    const char *kind = pa->kind;
    int rc = cli_options(argc, argv, "o:h", longopts, take_option, pa);
    if (rc != CLI_OK)
        return rc;
    pa->args = argv + optind;
    pa->nargs = argc - optind;
    if (pa->terminal_given && !pa->script_only)
        return cli_usage_error("plot", "--terminal goes with --script-only; otherwise the image name decides");
    if (!pa->script_only && !pa->output)
        return cli_usage_error("plot", "%s: give the image to write with -o FILE.png|.svg|.pdf (or --script-only)", kind);
    return CLI_OK;
}

/* ---- Writing scripts ---- */

static void base_opts(const plot_args *pa, fface_plot_opts *o)
{
    fface_plot_opts_default(o);
    o->width = pa->width;
    o->height = pa->height;
    o->title = pa->title;
}

/* What the gnuplot runner's writer needs: the input and the options of the figure. */
typedef struct figure {
    const plot_input *in;
    const fface_plot_opts *opts;
} figure;

static int write_figure(FILE *fp, const char *image, const void *data, fface_error *err)
{
    const figure *f = data;
    fface_plot_opts o = *f->opts;
    o.output = image;
    return plot_input_write(f->in, fp, &o, err);
}

static int script_only(const plot_args *pa, const plot_input *in)
{
    fface_plot_opts o;
    base_opts(pa, &o);
    o.terminal = pa->terminal_given ? pa->terminal : FFACE_PLOT_TERM_PNG;
    char *image = NULL;
    static const char *const ext[] = {"", ".png", ".svg", ".pdf"};
    size_t len = pa->output ? strlen(pa->output) : 0;
    /* NAME.gp draws NAME.<ext>; on stdout the image goes to gnuplot's stdout. */
    if (o.terminal != FFACE_PLOT_TERM_NONE && len > 3 && strcmp(pa->output + len - 3, ".gp") == 0) {
        image = malloc(len + 2);
        if (!image) {
            cli_error("out of memory");
            return CLI_FAIL;
        }
        snprintf(image, len + 2, "%.*s%s", (int)(len - 3), pa->output, ext[o.terminal]);
    }
    figure f = {in, &o};
    int rc = cli_gnuplot_script(write_figure, &f, image, pa->output);
    free(image);
    return rc;
}

static int render(const plot_args *pa, const plot_input *in)
{
    fface_plot_opts o;
    base_opts(pa, &o);
    fface_error err;
    fface_error_clear(&err);
    if (fface_plot_terminal_from_path(pa->output, &o.terminal, &err) != FFACE_OK)
        return cli_usage_error("plot", "%s", err.message);
    figure f = {in, &o};
    return cli_gnuplot_image(write_figure, &f, pa->output);
}

int fface_cmd_plot(int argc, char **argv)
{
    if (argc < 2 || (argv[1][0] == '-' && strcmp(argv[1], "-h") != 0 && strcmp(argv[1], "--help") != 0))
        return cli_usage_error("plot", "which kind of plot? membership, heatmap, rules, fap, areas or analysis");
    if (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0) {
        fputs(fface_usage_plot, stdout);
        return CLI_OK;
    }
    plot_args pa;
    plot_args_default(&pa);
    pa.kind = argv[1];
    if (!plot_kind_known(pa.kind))
        return cli_usage_error("plot", "unknown kind '%s' (membership, heatmap, rules, fap, areas or analysis)", pa.kind);
    int rc = parse_options(argc - 1, argv + 1, &pa);
    if (rc == CLI_HELP)
        fputs(fface_usage_plot, stdout);
    if (rc != CLI_OK)
        return rc == CLI_HELP ? CLI_OK : rc;
    plot_input in;
    if ((rc = plot_input_load(&pa, &in)) != CLI_OK)
        return rc;
    rc = pa.script_only ? script_only(&pa, &in) : render(&pa, &in);
    plot_input_free(&in);
    return rc;
}
