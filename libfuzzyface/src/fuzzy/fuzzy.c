/* Piecewise-linear fuzzy sets: construction and validation, FLL term syntax, membership, cuts, and
 * the exact areas of a set, of min(A,B) and of max(A,B) that every measure is built on.
 * SPDX-License-Identifier: GPL-3.0-or-later
 *
 * Areas are exact for polylines: on each interval between two consecutive merged breakpoints both
 * sets are linear, so min and max are linear except at one possible crossing, which is added; the
 * interval is integrated from the one-sided values at its ends, so vertical edges need no special
 * case. Two trapezoids (the hot path) go through a closed form over alpha instead. */
#include "fuzzyface/fuzzy.h"
#include "fuzzy/trapezoid.h"
#include "fuzzyface/number.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- Validation and constructors ---- */

int fface_set_validate(const fface_set *s, fface_error *err)
{
    if (s->n < 1 || s->n > FFACE_SET_MAX_POINTS)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "a set needs 1 to %d points, got %u",
                               FFACE_SET_MAX_POINTS, s->n);
    int positive = 0;
    for (unsigned i = 0; i < s->n; i++) {
        const fface_point *q = &s->p[i];
        if (!isfinite(q->x) || !isfinite(q->mu))
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "point %u is not finite", i + 1);
        if (fabs(q->x) > FFACE_SET_MAX_X)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "point %u: x = %.17g is beyond +-1e300",
                                   i + 1, q->x);
        if (q->mu < 0 || q->mu > 1)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                                   "point %u: membership %.17g is outside [0, 1]", i + 1, q->mu);
        if (i > 0 && q->x < s->p[i - 1].x)
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                                   "point %u: x = %.17g is less than the previous x = %.17g", i + 1,
                                   q->x, s->p[i - 1].x);
        positive |= q->mu > 0;
    }
    if (!positive)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "every membership is 0 (empty set)");
    return FFACE_OK;
}

int fface_set_polyline(fface_set *s, const fface_point *pts, size_t n, fface_error *err)
{
    if (n < 1 || n > FFACE_SET_MAX_POINTS)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "a set needs 1 to %d points, got %zu",
                               FFACE_SET_MAX_POINTS, n);
    fface_set t;
    t.n = (unsigned)n;
    memcpy(t.p, pts, n * sizeof *pts);
    int status = fface_set_validate(&t, err);
    if (status == FFACE_OK)
        *s = t;
    return status;
}

int fface_set_trapezoid(fface_set *s, double a, double b, double c, double d, double h, fface_error *err)
{
    if (!isfinite(a) || !isfinite(b) || !isfinite(c) || !isfinite(d) || !isfinite(h))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "trapezoid parameters must be finite");
    if (!(a <= b && b <= c && c <= d))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "trapezoid needs a <= b <= c <= d, got %.17g %.17g %.17g %.17g", a, b, c, d);
    if (fabs(a) > FFACE_SET_MAX_X || fabs(d) > FFACE_SET_MAX_X)
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "abscissae beyond +-1e300 (%.17g, %.17g)", a, d);
    if (!(h > 0 && h <= 1))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "height must be in (0, 1], got %.17g", h);
    s->n = 4;
    s->p[0] = (fface_point){a, 0};
    s->p[1] = (fface_point){b, h};
    s->p[2] = (fface_point){c, h};
    s->p[3] = (fface_point){d, 0};
    return FFACE_OK;
}

int fface_set_triangle(fface_set *s, double a, double b, double c, double h, fface_error *err)
{
    if (isfinite(a) && isfinite(b) && isfinite(c) && !(a <= b && b <= c))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                               "triangle needs a <= b <= c, got %.17g %.17g %.17g", a, b, c);
    return fface_set_trapezoid(s, a, b, b, c, h, err);
}

int fface_set_interval(fface_set *s, double a, double b, fface_error *err)
{
    if (isfinite(a) && isfinite(b) && !(a <= b))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "interval needs a <= b, got %.17g %.17g", a, b);
    return fface_set_trapezoid(s, a, a, b, b, 1, err);
}

int fface_set_singleton(fface_set *s, double x, fface_error *err)
{
    if (!isfinite(x))
        return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "singleton position must be finite");
    return fface_set_trapezoid(s, x, x, x, x, 1, err);
}

int fface_set_as_trapezoid(const fface_set *s, double *a, double *b, double *c, double *d, double *h)
{
    const fface_point *p = s->p;
    if (s->n != 4 || p[0].mu != 0 || p[3].mu != 0 || p[1].mu != p[2].mu || !(p[1].mu > 0))
        return 0;
    if (a) *a = p[0].x;
    if (b) *b = p[1].x;
    if (c) *c = p[2].x;
    if (d) *d = p[3].x;
    if (h) *h = p[1].mu;
    return 1;
}

int fface_set_equal(const fface_set *a, const fface_set *b)
{
    if (a->n != b->n)
        return 0;
    for (unsigned i = 0; i < a->n; i++)
        if (a->p[i].x != b->p[i].x || a->p[i].mu != b->p[i].mu)
            return 0;
    return 1;
}

/* ---- Membership ---- */

/* The values of s at x: the left and right limits and the largest value at x itself (which differs
 * from both limits only at a spike). *j is where the search for x starts (0, or the index left by
 * the previous call for a smaller x), so a sweep over increasing abscissae is linear. */
static void values_from(const fface_set *s, double x, unsigned *j, double *left, double *right, double *peak)
{
    const fface_point *p = s->p;
    unsigned n = s->n, k = *j;
    while (k < n && p[k].x < x)
        k++;
    *j = k;
    if (k == n || (k == 0 && p[0].x > x)) {
        *left = *right = *peak = 0;
        return;
    }
    if (p[k].x > x) {
        double t = (x - p[k - 1].x) / (p[k].x - p[k - 1].x);
        *left = *right = *peak = p[k - 1].mu + (p[k].mu - p[k - 1].mu) * t;
        return;
    }
    unsigned e = k;
    double top = p[k].mu;
    while (e + 1 < n && p[e + 1].x == x)
        top = max2(top, p[++e].mu);
    *left = k > 0 ? p[k].mu : 0;
    *right = e + 1 < n ? p[e].mu : 0;
    *peak = top;
}

static void values_at(const fface_set *s, double x, double *left, double *right, double *peak)
{
    unsigned j = 0;
    values_from(s, x, &j, left, right, peak);
}

double fface_set_membership(const fface_set *s, double x)
{
    double l, r, v;
    values_at(s, x, &l, &r, &v);
    return v;
}

double fface_set_membership_left(const fface_set *s, double x)
{
    double l, r, v;
    values_at(s, x, &l, &r, &v);
    return l;
}

double fface_set_membership_right(const fface_set *s, double x)
{
    double l, r, v;
    values_at(s, x, &l, &r, &v);
    return r;
}

/* ---- Shape: height, support, core, cuts ---- */

double fface_set_height(const fface_set *s)
{
    double h = 0;
    for (unsigned i = 0; i < s->n; i++)
        h = max2(h, s->p[i].mu);
    return h;
}

void fface_set_support(const fface_set *s, double *lo, double *hi)
{
    unsigned n = s->n, i = 0, k = n - 1;
    while (i < n - 1 && s->p[i].mu == 0)
        i++;
    while (k > 0 && s->p[k].mu == 0)
        k--;
    /* A rising edge from a zero point is in the closure of the support. */
    *lo = i > 0 ? s->p[i - 1].x : s->p[0].x;
    *hi = k + 1 < n ? s->p[k + 1].x : s->p[n - 1].x;
}

void fface_set_core(const fface_set *s, double *lo, double *hi)
{
    double h = fface_set_height(s);
    unsigned n = s->n, i = 0, k = n - 1;
    while (s->p[i].mu != h)
        i++;
    while (s->p[k].mu != h)
        k--;
    *lo = s->p[i].x;
    *hi = s->p[k].x;
}

/* Abscissa where the segment p -> q reaches level alpha (between their memberships); the ends are
 * returned exactly so that a cut at a breakpoint's level lands on the breakpoint. */
static double level_x(const fface_point *p, const fface_point *q, double alpha)
{
    if (alpha == p->mu)
        return p->x;
    if (alpha == q->mu)
        return q->x;
    return p->x + (alpha - p->mu) / (q->mu - p->mu) * (q->x - p->x);
}

int fface_set_alpha_cut(const fface_set *s, double alpha, double *lo, double *hi)
{
    if (!(alpha > 0 && alpha <= 1))
        return FFACE_EINVAL;
    const fface_point *p = s->p;
    unsigned n = s->n, i = 0, k = n - 1;
    while (i < n && p[i].mu < alpha)
        i++;
    if (i == n)
        return FFACE_ENOTFOUND;
    while (p[k].mu < alpha)
        k--;
    *lo = i > 0 ? level_x(&p[i - 1], &p[i], alpha) : p[0].x;
    *hi = k + 1 < n ? level_x(&p[k + 1], &p[k], alpha) : p[n - 1].x;
    return FFACE_OK;
}

/* ---- Transformations ---- */

int fface_set_scale(fface_set *s, double factor)
{
    if (!isfinite(factor))
        return FFACE_EINVAL;
    fface_set t = *s;
    unsigned n = s->n;
    for (unsigned i = 0; i < n; i++) {
        /* A negative factor reverses the order of the abscissae: write the points back to front. */
        const fface_point *q = &s->p[factor < 0 ? n - 1 - i : i];
        t.p[i] = (fface_point){q->x * factor, q->mu};
        if (!(fabs(t.p[i].x) <= FFACE_SET_MAX_X))
            return FFACE_EINVAL;
        if (t.p[i].x == 0)
            t.p[i].x = 0;   /* no -0 from a mirror */
    }
    *s = t;
    return FFACE_OK;
}

int fface_set_shift(fface_set *s, double dx)
{
    if (!isfinite(dx))
        return FFACE_EINVAL;
    fface_set t = *s;
    for (unsigned i = 0; i < s->n; i++) {
        t.p[i].x = s->p[i].x + dx;
        if (!(fabs(t.p[i].x) <= FFACE_SET_MAX_X))
            return FFACE_EINVAL;
    }
    *s = t;
    return FFACE_OK;
}

/* ---- FLL term syntax ---- */

enum { MAX_NUMBERS = 2 * FFACE_SET_MAX_POINTS + 1 };   /* Discrete: the pairs and a height */

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* Length of a decimal number at s ([+-]digits[.digits][e[+-]digits], digits on at least one side of
 * the point), 0 if s does not start with one. strtod alone would also take hex, inf and nan. */
static size_t decimal_length(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    for (; isdigit((unsigned char)s[i]); i++)
        digits++;
    if (s[i] == '.')
        for (i++; isdigit((unsigned char)s[i]); i++)
            digits++;
    if (digits == 0)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (!isdigit((unsigned char)s[j]))
            return 0;
        while (isdigit((unsigned char)s[j]))
            j++;
        i = j;
    }
    return i;
}

enum shape_kind { SHAPE_TRAPEZOID, SHAPE_TRIANGLE, SHAPE_RECTANGLE, SHAPE_SINGLETON, SHAPE_DISCRETE };

struct shape {
    enum shape_kind kind;
    const char *name;   /* as written by fface_set_format */
    int min, max;       /* count of numbers */
    const char *args;   /* for messages */
};

static const struct shape shapes[] = {
    {SHAPE_TRAPEZOID, "Trapezoid", 4, 5, "a b c d [height]"},
    {SHAPE_TRIANGLE, "Triangle", 3, 4, "a b c [height]"},
    {SHAPE_RECTANGLE, "Rectangle", 2, 3, "a b [height]"},
    {SHAPE_SINGLETON, "Singleton", 1, 1, "x"},
    {SHAPE_SINGLETON, "Constant", 1, 1, "x"},
    {SHAPE_DISCRETE, "Discrete", 2, MAX_NUMBERS, "pairs x1 mu1 x2 mu2 ... [height]"},
};

static const struct shape *find_shape(const char *word, size_t len)
{
    for (size_t i = 0; i < sizeof shapes / sizeof shapes[0]; i++) {
        const char *name = shapes[i].name;
        size_t k = 0;
        while (k < len && name[k] && tolower((unsigned char)word[k]) == tolower((unsigned char)name[k]))
            k++;
        if (k == len && name[k] == '\0')
            return &shapes[i];
    }
    return NULL;
}

static long column_of(const char *text, const char *at)
{
    return (long)(at - text) + 1;
}

/* Read the blank-separated numbers after the shape name. */
static int parse_numbers(const char *text, const char *s, double *v, int *count, long *first_col,
                         fface_error *err)
{
    *count = 0;
    *first_col = 0;
    for (;;) {
        while (is_blank(*s))
            s++;
        if (*s == '\0')
            return FFACE_OK;
        size_t tok = 0;
        while (s[tok] && !is_blank(s[tok]))
            tok++;
        long col = column_of(text, s);
        if (*count == MAX_NUMBERS)
            return fface_error_set(err, FFACE_EPARSE, NULL, 1, col, "too many numbers (at most %d)",
                                   MAX_NUMBERS);
        if (decimal_length(s) != tok)
            return fface_error_set(err, FFACE_EPARSE, NULL, 1, col, "expected a number, got '%.*s'",
                                   (int)(tok > 40 ? 40 : tok), s);
        double x = strtod(s, NULL);
        if (!isfinite(x))
            return fface_error_set(err, FFACE_EINVAL, NULL, 1, col, "number '%.*s' is out of range",
                                   (int)(tok > 40 ? 40 : tok), s);
        if (*count == 0)
            *first_col = col;
        v[(*count)++] = x;
        s += tok;
    }
}

static int build_shape(const struct shape *sh, const double *v, int count, fface_set *s, fface_error *err)
{
    switch (sh->kind) {
    case SHAPE_TRAPEZOID:
        return fface_set_trapezoid(s, v[0], v[1], v[2], v[3], count == 5 ? v[4] : 1, err);
    case SHAPE_TRIANGLE:
        return fface_set_triangle(s, v[0], v[1], v[2], count == 4 ? v[3] : 1, err);
    case SHAPE_RECTANGLE: /* a crisp interval, of the given height (parse_numbers took finite ones only) */
        if (v[0] > v[1])
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0,
                                   "rectangle needs a <= b, got %.17g %.17g", v[0], v[1]);
        return fface_set_trapezoid(s, v[0], v[0], v[1], v[1], count == 3 ? v[2] : 1, err);
    case SHAPE_SINGLETON:
        return fface_set_singleton(s, v[0], err);
    case SHAPE_DISCRETE:
    default: {
        /* As in fuzzylite, an odd count ends with a height that scales every membership. */
        double h = count % 2 ? v[count - 1] : 1;
        if (!(h > 0 && h <= 1))
            return fface_error_set(err, FFACE_EINVAL, NULL, 0, 0, "height must be in (0, 1], got %.17g", h);
        fface_point pts[FFACE_SET_MAX_POINTS];
        for (int i = 0; i < count / 2; i++)
            pts[i] = (fface_point){v[2 * i], h * v[2 * i + 1]};
        return fface_set_polyline(s, pts, (size_t)count / 2, err);
    }
    }
}

int fface_set_parse(const char *text, fface_set *s, fface_error *err)
{
    if (!text)
        text = "";
    const char *w = text;
    while (is_blank(*w))
        w++;
    size_t len = 0;
    while (w[len] && !is_blank(w[len]))
        len++;
    if (len == 0)
        return fface_error_set(err, FFACE_EPARSE, NULL, 1, column_of(text, w), "empty set description");
    const struct shape *sh = find_shape(w, len);
    if (!sh)
        return fface_error_set(err, FFACE_EPARSE, NULL, 1, column_of(text, w),
                               "unknown set type '%.*s' (expected Trapezoid, Triangle, Rectangle, "
                               "Singleton, Constant or Discrete)", (int)(len > 40 ? 40 : len), w);
    double v[MAX_NUMBERS];
    int count;
    long first_col;
    int status = parse_numbers(text, w + len, v, &count, &first_col, err);
    if (status != FFACE_OK)
        return status;
    if (count < sh->min || count > sh->max)
        return fface_error_set(err, FFACE_EPARSE, NULL, 1, column_of(text, w),
                               "%s takes %s, got %d number%s", sh->name, sh->args, count,
                               count == 1 ? "" : "s");
    status = build_shape(sh, v, count, s, err);
    if (status != FFACE_OK && err) {
        err->line = 1;
        err->column = first_col;
    }
    return status;
}

/* Append " x" in the exact form of fface_number_format. */
static void put_number(char *buf, size_t n, size_t *used, double x)
{
    char tmp[40];
    fface_number_format(x, 0, tmp, sizeof tmp);
    int k = snprintf(*used < n ? buf + *used : NULL, *used < n ? n - *used : 0, " %s", tmp);
    *used += (size_t)k;
}

int fface_set_format(const fface_set *s, char *buf, size_t n)
{
    double a, b, c, d, h;
    size_t used = 0;
    double args[MAX_NUMBERS];
    int count = 0;
    const char *name;
    if (fface_set_as_trapezoid(s, &a, &b, &c, &d, &h)) {
        if (a == d && h == 1) {
            name = "Singleton";
            args[count++] = a;
        } else if (a == b && c == d) {
            name = "Rectangle";
            args[count++] = a;
            args[count++] = c;
        } else if (b == c) {
            name = "Triangle";
            args[count++] = a;
            args[count++] = b;
            args[count++] = d;
        } else {
            name = "Trapezoid";
            args[count++] = a;
            args[count++] = b;
            args[count++] = c;
            args[count++] = d;
        }
        if (h != 1 && count > 1)
            args[count++] = h;
    } else {
        name = "Discrete";
        for (unsigned i = 0; i < s->n; i++) {
            args[count++] = s->p[i].x;
            args[count++] = s->p[i].mu;
        }
    }
    used = (size_t)snprintf(buf, n, "%s", name);
    for (int i = 0; i < count; i++)
        put_number(buf, n, &used, args[i]);
    return used < n ? FFACE_OK : FFACE_ERANGE;
}

/* ---- Exact areas ---- */

double fface_set_area(const fface_set *s)
{
    double m = 0;
    for (unsigned i = 0; i + 1 < s->n; i++)   /* the mean height first: no overflow for huge widths */
        m += (s->p[i + 1].x - s->p[i].x) * (0.5 * (s->p[i].mu + s->p[i + 1].mu));
    return m;
}

enum { MAX_MERGED = 2 * FFACE_SET_MAX_POINTS };

/* The distinct abscissae of both sets, increasing. */
static unsigned merge_abscissae(const fface_set *a, const fface_set *b, double *u)
{
    unsigned i = 0, j = 0, m = 0;
    while (i < a->n || j < b->n) {
        double x;
        if (j == b->n || (i < a->n && a->p[i].x <= b->p[j].x))
            x = a->p[i++].x;
        else
            x = b->p[j++].x;
        if (m == 0 || x != u[m - 1])
            u[m++] = x;
    }
    return m;
}

/* One-sided values and peaks of s at the increasing abscissae u[0..m-1], in one pass. */
static void sample_sides(const fface_set *s, const double *u, unsigned m, double *left, double *right,
                         double *peak)
{
    unsigned j = 0;
    for (unsigned k = 0; k < m; k++)
        values_from(s, u[k], &j, &left[k], &right[k], &peak[k]);
}

/* The general path: M(A∩B), M(A∪B) and sup min(A,B) for any two polylines. */
static void sweep(const fface_set *a, const fface_set *b, double *inter, double *uni, double *height)
{
    double u[MAX_MERGED], al[MAX_MERGED], ar[MAX_MERGED], ap[MAX_MERGED];
    double bl[MAX_MERGED], br[MAX_MERGED], bp[MAX_MERGED];
    unsigned m = merge_abscissae(a, b, u);
    sample_sides(a, u, m, al, ar, ap);
    sample_sides(b, u, m, bl, br, bp);
    double lo = 0, hi = 0, top = 0;
    for (unsigned k = 0; k < m; k++)
        top = max2(top, min2(ap[k], bp[k]));
    for (unsigned k = 0; k + 1 < m; k++) {
        double w = u[k + 1] - u[k];
        double a0 = ar[k], a1 = al[k + 1], b0 = br[k], b1 = bl[k + 1];
        double d0 = a0 - b0, d1 = a1 - b1;
        if ((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0)) {
            /* The edges cross at fraction t of the interval, at height c. */
            double t = d0 / (d0 - d1);
            double c = min2(a0 + t * (a1 - a0), min2(max2(a0, a1), max2(b0, b1)));   /* no rounding above */
            lo += w * (0.5 * (t * (min2(a0, b0) + c) + (1 - t) * (c + min2(a1, b1))));
            hi += w * (0.5 * (t * (max2(a0, b0) + c) + (1 - t) * (c + max2(a1, b1))));
            top = max2(top, c);
        } else {   /* mean heights first, as in fface_set_area */
            lo += w * (0.5 * (min2(a0, b0) + min2(a1, b1)));
            hi += w * (0.5 * (max2(a0, b0) + max2(a1, b1)));
        }
    }
    if (inter)
        *inter = lo;
    if (uni)
        *uni = hi;
    if (height)
        *height = top;
}

void fface_set_areas(const fface_set *a, const fface_set *b, double *inter, double *uni)
{
    double i, u;
    if (is_trapezoid(a) & is_trapezoid(b))
        trapezoid_areas(a->p, b->p, &i, &u);
    else
        sweep(a, b, &i, &u, NULL);
    if (inter)
        *inter = i;
    if (uni)
        *uni = u;
}

double fface_set_area_min(const fface_set *a, const fface_set *b)
{
    double i;
    fface_set_areas(a, b, &i, NULL);
    return i;
}

double fface_set_area_max(const fface_set *a, const fface_set *b)
{
    double u;
    fface_set_areas(a, b, NULL, &u);
    return u;
}

double fface_set_height_min(const fface_set *a, const fface_set *b)
{
    double h;
    sweep(a, b, NULL, NULL, &h);
    return h;
}
