/* Benchmark of the similarity matrix: a synthetic library of N expressions (fixed seed, 10-25
 * active FAPs each, crisp values drawn within the greta2007 FAP ranges) against itself. Measures a
 * single-thread baseline on the first rows, then the full N x N matrix on all cores streamed as CSV
 * to a file: pairs/s, FAP-pairs/s, wall time, the ratio to the baseline, peak memory (maxrss).
 *   bench_similarity [-n N] [-j THREADS] [-b BASELINE_ROWS] [-o FILE] [--save-library FILE [--save-only]]
 * Defaults: N 10000, all cores, 200 baseline rows, a temporary file (removed at the end).
 * --save-only writes the library and stops (bench_similarity_cli.sh times the command on it).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <getopt.h>
#include <gsl/gsl_rng.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#ifdef FFACE_HAVE_OPENMP
#include <omp.h>
#endif

#include "bench_clock.h"
#include "fuzzyface/face.h"
#include "fuzzyface/similarity.h"

static double maxrss_mb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_maxrss / 1024.0;   /* Linux: kilobytes */
}

/* The 1-minute load average: figures on a shared machine mean little without it. */
static double load_average(void)
{
    double l = -1;
    FILE *fp = fopen("/proc/loadavg", "r");
    if (fp) {
        if (fscanf(fp, "%lf", &l) != 1)
            l = -1;
        fclose(fp);
    }
    return l;
}

static void die(const char *what)
{
    fprintf(stderr, "bench_similarity: %s\n", what);
    exit(1);
}

/* The synthetic library: FAPs of nonzero greta2007 range (30 of them) are the pool; each expression
 * carries 10..25 of them with values uniform in the range, so every value is a plausible apex. */
static fface_library *synthetic(size_t n, const fface_ranges *greta, uint64_t *masks)
{
    int pool[FFACE_NFAPS];
    size_t np = 0;
    for (int k = FFACE_FAP_FIRST; k <= FFACE_NFAPS; k++)
        if (greta->hi[k] > greta->lo[k])
            pool[np++] = k;
    if (np < 25)
        die("the greta2007 profile has fewer than 25 FAPs");
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 20070425);
    fface_library *lib = fface_library_alloc();
    if (!lib)
        die("out of memory");
    for (size_t i = 0; i < n; i++) {
        fface_expr e;
        char name[32];
        snprintf(name, sizeof name, "x%05zu", i);
        if (fface_expr_init(&e, name) != FFACE_OK)
            die("expression init");
        size_t want = 10 + gsl_rng_uniform_int(rng, 16);
        masks[i] = 0;
        for (size_t k = 0; k < want; k++) {
            size_t pick = k + gsl_rng_uniform_int(rng, np - k);
            int fap = pool[pick];
            pool[pick] = pool[k];
            pool[k] = fap;
            double x = greta->lo[fap] + (greta->hi[fap] - greta->lo[fap]) * gsl_rng_uniform(rng);
            x = (double)(long)x;   /* Greta's values are integers (FAPU) */
            if (x == 0)
                x = 1;
            if (fface_expr_set_crisp(&e, fap, x) != FFACE_OK)
                die("set crisp");
            masks[i] |= (uint64_t)1 << (fap - 1);   /* FAPs 3..64 fit in 64 bits */
        }
        if (fface_library_add(lib, &e) != FFACE_OK)
            die("library add");
        fface_expr_free(&e);
    }
    gsl_rng_free(rng);
    return lib;
}

/* FAPs compared over all pairs: with nonzero values and skip_neutral, the union of the two sets. */
static double fap_pairs(const uint64_t *masks, size_t nrows, size_t ncols)
{
    double total = 0;
    for (size_t i = 0; i < nrows; i++)
        for (size_t j = 0; j < ncols; j++)
            total += __builtin_popcountll(masks[i] | masks[j]);
    return total;
}

typedef struct sink {
    FILE *fp;              /* NULL: values are only summed */
    const fface_library *lib;
    char *buf;
    size_t cap;
    double checksum;
} sink;

/* The CSV row the CLI would write ("name,0.1234,..."), formatted and written in one go. */
static int on_row(const fface_sim_row *row, void *user)
{
    sink *s = user;
    size_t len = 0;
    if (s->fp)
        len = (size_t)snprintf(s->buf, s->cap, "%s", s->lib->expr[row->row].name);
    for (size_t j = 0; j < row->ncols; j++) {
        s->checksum += row->sim[j];
        if (s->fp) {
            s->buf[len++] = ',';
            len += (size_t)fface_similarity_format(row->sim[j], 4, s->buf + len, s->cap - len);
        }
    }
    if (s->fp) {
        s->buf[len++] = '\n';
        if (fwrite(s->buf, 1, len, s->fp) != len)
            return FFACE_EIO;
    }
    return FFACE_OK;
}

/* Wall time of one matrix; its CPU time in *cpu. */
static double run(const fface_library *lib, const fface_expr **ptr, size_t nrows, const fface_simopts *o, int threads,
                  sink *s, double *cpu)
{
    fface_error err;
    double t0 = bench_wall_seconds(), c0 = bench_cpu_seconds();
    int status = fface_similarity_matrix(ptr, nrows, ptr, lib->n, o, NULL, threads, on_row, s, &err);
    if (status != FFACE_OK)
        die(err.message);
    *cpu = bench_cpu_seconds() - c0;
    return bench_wall_seconds() - t0;
}

int main(int argc, char **argv)
{
    long n = 10000, threads = 0, baseline_rows = 200;
    const char *out = NULL, *save = NULL;
    int save_only = 0;
    static const struct option opts[] = {{"save-library", required_argument, NULL, 's'},
                                         {"save-only", no_argument, NULL, 'S'}, {NULL, 0, NULL, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "n:j:b:o:", opts, NULL)) != -1) {
        switch (c) {
        case 'n': n = atol(optarg); break;
        case 'j': threads = atol(optarg); break;
        case 'b': baseline_rows = atol(optarg); break;
        case 'o': out = optarg; break;
        case 's': save = optarg; break;
        case 'S': save_only = 1; break;
        default:
            fprintf(stderr, "usage: bench_similarity [-n N] [-j THREADS] [-b BASELINE_ROWS] [-o FILE] "
                            "[--save-library FILE [--save-only]]\n");
            return 2;
        }
    }
    if (n < 2 || baseline_rows < 1)
        die("N must be >= 2 and the baseline at least 1 row");
    if (baseline_rows > n)
        baseline_rows = n;

    fface_ranges greta;
    fface_error err;
    if (fface_ranges_load("greta2007", &greta, &err) != FFACE_OK)
        die(err.message);
    uint64_t *masks = malloc((size_t)n * sizeof *masks);
    double t0 = bench_wall_seconds();
    fface_library *lib = synthetic((size_t)n, &greta, masks);
    double t_build = bench_wall_seconds() - t0;
    double rss_lib = maxrss_mb();
    if (save) {
        FILE *fp = fopen(save, "w");
        if (!fp || fface_library_save(lib, fp, &err) != FFACE_OK || fclose(fp) != 0)
            die("cannot save the library");
    }
    if (save_only) {
        free(masks);
        fface_library_free(lib);
        return save ? 0 : 2;
    }

    /* As the CLI does by default: ranges of the library loaded, divisor 15, MODEL.md §3 options. */
    fface_ranges r;
    const fface_library *libs[1] = {lib};
    fface_ranges_from_libraries(libs, 1, &r);
    fface_fuzzifier fz;
    fface_fuzzifier_init(&fz, &r, 15);
    fface_simopts o;
    fface_simopts_default(&o);
    o.fuzzifier = &fz;
    const fface_expr **ptr = malloc((size_t)n * sizeof *ptr);
    for (long i = 0; i < n; i++)
        ptr[i] = &lib->expr[i];
    int nthreads = 1;
#ifdef FFACE_HAVE_OPENMP
    nthreads = threads > 0 ? (int)threads : omp_get_max_threads();
#endif

    size_t N = (size_t)n;
    double avg_faps = 0;
    for (size_t i = 0; i < N; i++)
        avg_faps += lib->expr[i].n;
    avg_faps /= (double)N;
    printf("library: %zu expressions, %.1f active FAPs on average, built in %.2f s, maxrss %.1f MB; "
           "load average %.2f, %d threads\n", N, avg_faps, t_build, rss_lib, load_average(), nthreads);

    sink quiet = {NULL, lib, NULL, 0, 0};
    double c_base, c_full;
    double t_base = run(lib, ptr, (size_t)baseline_rows, &o, 1, &quiet, &c_base);
    double base_pairs = (double)baseline_rows * (double)N;
    double base_fp = fap_pairs(masks, (size_t)baseline_rows, N);
    printf("baseline, 1 thread, %ld rows x %zu: %.3f s (CPU %.3f s), %.0f pairs/s, %.0f FAP-pairs/s "
           "(%.1f FAPs per pair)\n", baseline_rows, N, t_base, c_base, base_pairs / t_base, base_fp / t_base,
           base_fp / base_pairs);

    char tmpl[] = "/tmp/bench_similarity_XXXXXX";
    FILE *fp = NULL;
    if (out) {
        fp = fopen(out, "w");
    } else {
        int fd = mkstemp(tmpl);
        fp = fd >= 0 ? fdopen(fd, "w") : NULL;
    }
    if (!fp)
        die("cannot open the output file");
    sink file = {fp, lib, malloc(N * 8 + 64), N * 8 + 64, 0};
    double t_full = run(lib, ptr, N, &o, nthreads, &file, &c_full);
    long size = ftell(fp);
    if (fclose(fp) != 0)
        die("write error");
    if (!out)
        unlink(tmpl);
    double pairs = (double)N * (double)N;
    double fp_all = fap_pairs(masks, N, N);
    double rate = pairs / t_full, base_rate = base_pairs / t_base;
    printf("full matrix, %d threads, %zu x %zu streamed as CSV (%.1f MB): %.2f s wall, %.0f pairs/s, "
           "%.0f FAP-pairs/s\n", nthreads, N, N, (double)size / 1e6, t_full, rate, fp_all / t_full);
    printf("speed-up over the 1-thread baseline: %.2fx; extrapolated 1-thread time %.1f s\n", rate / base_rate,
           pairs / base_rate);
    printf("CPU: %.1f s, %.0f pairs per CPU-second (baseline %.0f), %.2f cores busy on average\n", c_full,
           pairs / c_full, base_pairs / c_base, c_full / t_full);
    printf("peak memory (maxrss): %.1f MB (library alone %.1f MB)\n", maxrss_mb(), rss_lib);
    printf("load average at the end: %.2f\n", load_average());
    printf("checksum %.6f (mean similarity %.6f)\n", file.checksum, file.checksum / pairs);

    free(file.buf);
    free(ptr);
    free(masks);
    fface_library_free(lib);
    return 0;
}
