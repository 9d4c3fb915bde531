/* Benchmark of the hot path of expression similarity: the exact M-measure of resemblance of two
 * trapezoids, single thread, against a sampled baseline measured in the same run (1001 points over
 * the joint support, sum of min over sum of max), with the ratio and the largest difference.
 *   bench_fuzzy [-n SETS] [-r PASSES] [-s SAMPLED_PAIRS] [--seed S]
 * As in a similarity matrix, every ordered pair of a pool of SETS sets is compared (default 2048
 * sets, so 4.2 million pairs per pass, 10 passes); the pool stays in cache, so the figure is the
 * cost of the measure, not of memory. Times are this thread's CPU time (other processes on the
 * machine do not count). Two workloads: "fuzzified" (trapezoids as the fuzzifier makes them,
 * MODEL.md §2: core and slopes of width w/15, centres uniform over a range of width w) and "mixed"
 * (random shapes, triangles, crisp intervals, heights below 1). The sampled baseline runs on the
 * first 20,000 pairs; the general polyline path (the same trapezoids with a redundant point) on
 * one pass.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <gsl/gsl_rng.h>

#include "fuzzyface/fuzzy.h"

enum { SAMPLES = 1001 };

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void die(const char *what)
{
    fprintf(stderr, "bench_fuzzy: %s\n", what);
    exit(1);
}

static fface_set fuzzified(gsl_rng *r)
{
    const double w = 1.0;   /* range width; the divisor 15 of the original implementation */
    double x = w * gsl_rng_uniform(r), core = w / 30, slope = w / 15;
    fface_set s;
    fface_set_trapezoid(&s, x - core - slope, x - core, x + core, x + core + slope, 1, NULL);
    return s;
}

static fface_set mixed(gsl_rng *r)
{
    double a = 4 * gsl_rng_uniform(r);
    double gaps[3];
    for (int i = 0; i < 3; i++)
        gaps[i] = gsl_rng_uniform(r) < 0.1 ? 0 : gsl_rng_uniform(r);
    double h = gsl_rng_uniform(r) < 0.5 ? 1 : 0.1 + 0.9 * gsl_rng_uniform(r);
    fface_set s;
    fface_set_trapezoid(&s, a, a + gaps[0], a + gaps[0] + gaps[1], a + gaps[0] + gaps[1] + gaps[2], h, NULL);
    return s;
}

/* The baseline: the membership of a trapezoid written out (no library call), sampled. */
static inline double trapezoid_mu(const fface_set *s, double x)
{
    const fface_point *p = s->p;
    if (x < p[0].x || x > p[3].x)
        return 0;
    if (x < p[1].x)
        return p[1].mu * (x - p[0].x) / (p[1].x - p[0].x);
    if (x <= p[2].x)
        return p[1].mu;
    return p[1].mu * (p[3].x - x) / (p[3].x - p[2].x);
}

static double sampled_resemblance(const fface_set *a, const fface_set *b)
{
    double lo = fmin(a->p[0].x, b->p[0].x), hi = fmax(a->p[3].x, b->p[3].x), smin = 0, smax = 0;
    for (int k = 0; k < SAMPLES; k++) {
        double x = lo + (hi - lo) * k / (SAMPLES - 1);
        double ma = trapezoid_mu(a, x), mb = trapezoid_mu(b, x);
        smin += fmin(ma, mb);
        smax += fmax(ma, mb);
    }
    return smax > 0 ? smin / smax : 1;
}

/* The same trapezoid with a redundant midpoint on its core: a 5-point polyline (general path). */
static fface_set as_polyline(const fface_set *t)
{
    fface_point p[5] = {t->p[0], t->p[1], {0.5 * (t->p[1].x + t->p[2].x), t->p[1].mu}, t->p[2], t->p[3]};
    fface_set s;
    fface_set_polyline(&s, p, 5, NULL);
    return s;
}

struct options {
    size_t sets, repeats, sampled;
    unsigned long seed;
};

/* Sum of the exact resemblance over every ordered pair of a[0..n-1] x b[0..n-1]. */
static double all_pairs(const fface_set *a, const fface_set *b, size_t n)
{
    double sum = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++)
            sum += fface_resemblance(&a[i], &b[j]);
    return sum;
}

static void run(const char *label, fface_set (*make)(gsl_rng *), const struct options *o)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    size_t n = o->sets, npairs = n * n;
    fface_set *pool = malloc(n * sizeof *pool), *general = malloc(n * sizeof *general);
    if (!pool || !general || !r)
        die("out of memory");
    gsl_rng_set(r, o->seed);
    for (size_t i = 0; i < n; i++) {
        pool[i] = make(r);
        general[i] = as_polyline(&pool[i]);
    }
    /* Exact, closed form (the sum keeps the work observable). */
    double sum = 0, t0 = now();
    for (size_t rep = 0; rep < o->repeats; rep++)
        sum += all_pairs(pool, pool, n);
    double exact_time = now() - t0;
    double exact_rate = (double)(npairs * o->repeats) / exact_time;
    /* Exact, general polyline path: one pass. */
    t0 = now();
    double gsum = all_pairs(general, pool, n);
    double general_rate = (double)npairs / (now() - t0);
    double maxgen = 0;
    for (size_t k = 0; k < npairs && k < 200000; k++)
        maxgen = fmax(maxgen, fabs(fface_resemblance(&general[k / n], &pool[k % n]) -
                                   fface_resemblance(&pool[k / n], &pool[k % n])));
    /* Sampled baseline on the first pairs, in the same order. */
    size_t ns = o->sampled < npairs ? o->sampled : npairs;
    double ssum = 0, maxdiff = 0;
    t0 = now();
    for (size_t k = 0; k < ns; k++)
        ssum += sampled_resemblance(&pool[k / n], &pool[k % n]);
    double sampled_rate = (double)ns / (now() - t0);
    for (size_t k = 0; k < ns; k++)
        maxdiff = fmax(maxdiff, fabs(sampled_resemblance(&pool[k / n], &pool[k % n]) -
                                     fface_resemblance(&pool[k / n], &pool[k % n])));
    printf("%-10s exact: %zu pairs x %zu passes in %.3f s CPU: %.1f M pairs/s (%.1f ns/pair)\n", label, npairs,
           o->repeats, exact_time, exact_rate / 1e6, 1e9 / exact_rate);
    printf("%-10s general polyline path: %.1f M pairs/s; largest |general - closed form| = %.3g\n", label,
           general_rate / 1e6, maxgen);
    printf("%-10s sampled (%d points), %zu pairs: %.3f M pairs/s\n", label, SAMPLES, ns, sampled_rate / 1e6);
    printf("%-10s ratio exact / sampled: %.0f x; largest |exact - sampled| = %.3g\n", label,
           exact_rate / sampled_rate, maxdiff);
    printf("%-10s (mean S: exact %.6f, general %.6f; sampled pairs %.6f)\n\n", label,
           sum / (double)(npairs * o->repeats), gsum / (double)npairs, ssum / (double)ns);
    free(general);
    free(pool);
    gsl_rng_free(r);
}

static size_t positive(const char *text, const char *what)
{
    char *end;
    unsigned long long v = strtoull(text, &end, 10);
    if (*end || v == 0 || text[0] == '-') {
        fprintf(stderr, "bench_fuzzy: %s must be a positive integer, not '%s'\n", what, text);
        exit(2);
    }
    return (size_t)v;
}

int main(int argc, char **argv)
{
    struct options o = {2048, 10, 20000, 20261213};
    static const struct option opts[] = {{"seed", required_argument, NULL, 'S'}, {"help", no_argument, NULL, 'h'},
                                         {NULL, 0, NULL, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "n:r:s:h", opts, NULL)) != -1) {
        switch (c) {
        case 'n': o.sets = positive(optarg, "-n"); break;
        case 'r': o.repeats = positive(optarg, "-r"); break;
        case 's': o.sampled = positive(optarg, "-s"); break;
        case 'S': o.seed = (unsigned long)positive(optarg, "--seed"); break;
        case 'h':
            printf("Usage: bench_fuzzy [-n SETS] [-r PASSES] [-s SAMPLED_PAIRS] [--seed S]\n");
            return 0;
        default: return 2;
        }
    }
#ifndef __OPTIMIZE__
    printf("warning: built without optimisation; configure with -DCMAKE_BUILD_TYPE=Release\n\n");
#endif
    run("fuzzified", fuzzified, &o);
    run("mixed", mixed, &o);
    return 0;
}
