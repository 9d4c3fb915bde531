/* Unit tests of the streaming .fap reader and writer (file.c): the layouts real files use
 * (Xface 68 flags, Greta 2.0 69 flags, comments, CRLF, decimals, FAP 1/2 token groups), every
 * error of the reader with its line, the writer's exact output and errors, and round trips on
 * the bundled examples and the shared corpus.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include "testutil.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzzyface/fap.h"

/* A mask line of nflags flags with the FAPs listed in `set` (0-terminated) on. */
static const char *mask(int nflags, const int *set, char *buf)
{
    char *p = buf;
    for (int k = 1; k <= nflags; k++) {
        int on = 0;
        for (const int *s = set; *s; s++)
            on |= *s == k;
        p += sprintf(p, k == 1 ? "%d" : " %d", on);
    }
    return buf;
}

/* Read a whole animation from text. */
static int read_text(const char *text, fface_fap_anim **a, fface_error *err)
{
    FILE *fp = fmemopen((void *)(uintptr_t)text, strlen(text), "r");
    assert_non_null(fp);
    int rc = fface_fap_anim_read(fp, "t.fap", a, err);
    fclose(fp);
    return rc;
}

/* Build "2.1 <name> <fps> <n>\n" + for each frame a mask of FAPs 3, 19 and a values line. */
static char *two_fap_file(const char *header, const char *const *values, int nvalues)
{
    static const int set[] = {3, 19, 0};
    char m[200];
    mask(68, set, m);
    size_t cap = 4096;
    char *buf = malloc(cap);
    size_t len = (size_t)snprintf(buf, cap, "%s\n", header);
    for (int i = 0; i < nvalues; i++)
        len += (size_t)snprintf(buf + len, cap - len, "%s\n%s\n", m, values[i]);
    return buf;
}

/* Expect text to fail with FFACE_EPARSE at `line` with `what` in the message. */
static void expect_error(const char *text, long line, const char *what)
{
    fface_fap_anim *a = NULL;
    fface_error err;
    int rc = read_text(text, &a, &err);
    if (rc != FFACE_EPARSE || err.line != line || !strstr(err.message, what)) {
        print_error("got status %d at line %ld: '%s'; expected line %ld with '%s'\n", rc, err.line,
                    err.message, line, what);
        fail();
    }
    assert_null(a);
    assert_string_equal(err.file, "t.fap");
}

/* ---- reading ---- */

static void test_read_basic(void **state)
{
    (void)state;
    const char *values[] = {"0 120 -35", "1 130.5 0"};
    char *text = two_fap_file("2.1 my anim 25 2", values, 2);
    fface_fap_anim *a;
    fface_error err;
    assert_int_equal(read_text(text, &a, &err), FFACE_OK);
    assert_string_equal(a->header.name, "my anim");
    assert_close(a->header.fps, 25, 0);
    assert_int_equal(a->nframes, 2);
    assert_int_equal(a->header.nflags, 68);
    assert_int_equal(a->frames[0].number, 0);
    assert_int_equal(fface_fap_frame_count_active(&a->frames[0]), 2);
    assert_close(a->frames[0].value[3], 120, 0);
    assert_close(a->frames[0].value[19], -35, 0);
    assert_close(a->frames[1].value[3], 130.5, 0);
    assert_int_equal(a->frames[1].number, 1);
    fface_fap_anim_free(a);
    free(text);
}

/* NAME keeps its inner spaces and backslashes; FPS may be decimal; CRLF and comments pass. */
static void test_read_name_path_crlf_comments(void **state)
{
    (void)state;
    static const int set[] = {48, 0};
    char m[200], text[1024];
    snprintf(text, sizeof text,
             "# made by hand\r\n\r\n2.1 C:\\My Files\\take  2.fap 29.97 1\r\n  # a comment\r\n%s\r\n"
             "5\t-1.25e3\r\n",
             mask(68, set, m));
    fface_fap_anim *a;
    fface_error err;
    assert_int_equal(read_text(text, &a, &err), FFACE_OK);
    assert_string_equal(a->header.name, "C:\\My Files\\take  2.fap");
    assert_close(a->header.fps, 29.97, 0);
    assert_int_equal(a->frames[0].number, 5);
    assert_close(a->frames[0].value[48], -1250, 0);
    fface_fap_anim_free(a);
}

/* A name of many words: only FPS and NFRAMES, the last two fields, are special. */
static void test_read_long_name(void **state)
{
    (void)state;
    char text[4096];
    size_t n = (size_t)sprintf(text, "2.1");
    for (int i = 0; i < 300; i++)
        n += (size_t)sprintf(text + n, " w");
    sprintf(text + n, " 12 0\n");
    fface_fap_anim *a;
    fface_error err;
    assert_int_equal(read_text(text, &a, &err), FFACE_OK);
    assert_int_equal(strlen(a->header.name), 599);
    assert_memory_equal(a->header.name, "w w w", 5);
    assert_close(a->header.fps, 12, 0);
    fface_fap_anim_free(a);
}

/* Greta 2.0 writes 69 flags; the 69th slot's value is read and dropped. An empty name is fine. */
static void test_read_69_flags(void **state)
{
    (void)state;
    static const int set[] = {21, 69, 0};
    char m[200], text[1024];
    snprintf(text, sizeof text, "2.1 25 1\n%s\n0 -40 777 \n", mask(69, set, m));
    fface_fap_anim *a;
    fface_error err;
    assert_int_equal(read_text(text, &a, &err), FFACE_OK);
    assert_string_equal(a->header.name, "");
    assert_int_equal(a->header.nflags, 69);
    assert_int_equal(fface_fap_frame_count_active(&a->frames[0]), 1);
    assert_close(a->frames[0].value[21], -40, 0);
    fface_fap_anim_free(a);
}

/* FAP 1 takes 4 tokens and FAP 2 takes 6, before the low-level FAPs. */
static void test_read_viseme_expression(void **state)
{
    (void)state;
    static const int set[] = {1, 2, 3, 0};
    char m[200], text[1024];
    snprintf(text, sizeof text, "2.1 v 10 1\n%s\n0 4 10 32 1 2 60 5 3 1 0 -310\n", mask(68, set, m));
    fface_fap_anim *a;
    fface_error err;
    assert_int_equal(read_text(text, &a, &err), FFACE_OK);
    const fface_fap_frame *f = &a->frames[0];
    assert_int_equal(f->viseme.select1, 4);
    assert_int_equal(f->viseme.select2, 10);
    assert_int_equal(f->viseme.blend, 32);
    assert_int_equal(f->viseme.def, 1);
    assert_int_equal(f->expression.select1, 2);
    assert_int_equal(f->expression.intensity1, 60);
    assert_int_equal(f->expression.select2, 5);
    assert_int_equal(f->expression.intensity2, 3);
    assert_int_equal(f->expression.init_face, 1);
    assert_int_equal(f->expression.def, 0);
    assert_close(f->value[3], -310, 0);
    fface_fap_anim_free(a);
}

static void test_streaming_reader_on_file(void **state)
{
    (void)state;
    const char *values[] = {"0 1 2", "1 3 4", "2 5 6"};
    char *text = two_fap_file("2.1 s 50 3", values, 3);
    char path[256];
    assert_non_null(fface_test_tmpfile(text, strlen(text), path, sizeof path));
    fface_fap_reader *r;
    fface_error err;
    assert_int_equal(fface_fap_reader_open(path, &r, &err), FFACE_OK);
    const fface_fap_header *h = fface_fap_reader_header(r);
    assert_string_equal(h->name, "s");
    assert_int_equal(h->nframes, 3);
    assert_int_equal(h->nflags, 0); /* no mask read yet */
    assert_int_equal(fface_fap_reader_line(r), 1);
    fface_fap_frame f;
    int got, n = 0;
    double sum = 0;
    while (fface_fap_reader_next(r, &f, &got, &err) == FFACE_OK && got) {
        sum += f.value[3] * 10 + f.value[19];
        n++;
    }
    assert_int_equal(n, 3);
    assert_close(sum, 10 + 2 + 30 + 4 + 50 + 6, 0);
    assert_int_equal(h->nflags, 68);
    assert_int_equal(fface_fap_reader_line(r), 7);
    /* At the end it keeps answering "no more frames". */
    assert_int_equal(fface_fap_reader_next(r, &f, &got, &err), FFACE_OK);
    assert_int_equal(got, 0);
    fface_fap_reader_close(r);
    fface_fap_reader_close(NULL);
    unlink(path);
    free(text);
}

static void test_open_missing_file(void **state)
{
    (void)state;
    fface_fap_reader *r = (fface_fap_reader *)&r;
    fface_error err;
    assert_int_equal(fface_fap_reader_open("/nonexistent/x.fap", &r, &err), FFACE_EIO);
    assert_null(r);
    assert_string_equal(err.file, "/nonexistent/x.fap");
    assert_non_null(strstr(err.message, "cannot open"));
}

/* ---- every reader error, with its line ---- */

static void test_error_empty_file(void **state)
{
    (void)state;
    char path[256];
    assert_non_null(fface_test_tmpfile("", 0, path, sizeof path));
    fface_fap_reader *r;
    fface_error err;
    assert_int_equal(fface_fap_reader_open(path, &r, &err), FFACE_EPARSE);
    assert_int_equal(err.line, 1);
    assert_non_null(strstr(err.message, "empty file"));
    unlink(path);
    expect_error("# only\n#comments\n\n", 4, "empty file");
    /* Found by fuzzing: a line of separators only (CRs inside) is blank, not a header. */
    expect_error("\r \r ", 2, "empty file");
}

static void test_error_binary(void **state)
{
    (void)state;
    char path[256];
    static const char bin[] = "2.1 x 25 1\n\x7f" "ELF\x02\x01\x01\x00\x00";
    assert_non_null(fface_test_tmpfile(bin, sizeof bin - 1, path, sizeof path));
    fface_fap_anim *a;
    fface_error err;
    assert_int_equal(fface_fap_anim_load(path, &a, &err), FFACE_EPARSE);
    assert_int_equal(err.line, 2);
    assert_int_equal(err.column, 1);
    assert_non_null(strstr(err.message, "binary data (byte 0x7f)"));
    unlink(path);
    expect_error("\x01\x02", 1, "binary data (byte 0x01)");
}

static void test_error_header(void **state)
{
    (void)state;
    expect_error("2.0 x 25 1\n", 1, "not a .fap file");
    expect_error("0 0 1 0\n", 1, "not a .fap file");
    expect_error("2.1 25\n", 1, "FPS or NFRAMES missing");
    expect_error("2.1 x abc 3\n", 1, "frame rate (FPS");
    expect_error("2.1 x 0 3\n", 1, "frame rate (FPS");
    expect_error("2.1 x 25 -1\n", 1, "frame count (NFRAMES");
    expect_error("2.1 x 25 3.5\n", 1, "frame count (NFRAMES");
    fface_fap_anim *a;
    fface_error err;
    assert_int_equal(read_text("2.1 x nan 3\n", &a, &err), FFACE_EPARSE);
    assert_int_equal(err.column, 7);
}

static void test_error_mask(void **state)
{
    (void)state;
    static const int set[] = {3, 0};
    char m[200], text[1024];
    mask(68, set, m);
    m[4] = '2'; /* flag 3 */
    snprintf(text, sizeof text, "2.1 x 25 1\n%s\n0 5\n", m);
    expect_error(text, 2, "mask flag 3 is '2', expected 0 or 1");
    fface_fap_anim *a;
    fface_error err;
    assert_int_equal(read_text(text, &a, &err), FFACE_EPARSE);
    assert_int_equal(err.column, 5);

    mask(67, set, m);
    snprintf(text, sizeof text, "2.1 x 25 1\n%s\n0 5\n", m);
    expect_error(text, 2, "mask line has 67 flags");

    char m69[200];
    mask(68, set, m);
    mask(69, set, m69);
    snprintf(text, sizeof text, "2.1 x 25 2\n%s\n0 5\n%s\n1 6\n", m, m69);
    expect_error(text, 4, "mask line has 69 flags, the earlier masks have 68");
}

static void test_error_value_counts(void **state)
{
    (void)state;
    const char *few[] = {"0 1 2", "1 3"};
    char *text = two_fap_file("2.1 x 25 2", few, 2);
    expect_error(text, 5, "too few values");
    free(text);
    const char *many[] = {"0 1 2 3"};
    text = two_fap_file("2.1 x 25 1", many, 1);
    expect_error(text, 3, "too many values");
    free(text);
}

static void test_error_not_a_number(void **state)
{
    (void)state;
    static const char *const bad[] = {"0 abc 2", "0 1 1e999", "0 nan 2", "0 0x10 2", "0 1 --5",
                                      "0 1 5.", "0 1 .e3"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        const char *values[] = {bad[i]};
        char *text = two_fap_file("2.1 x 25 1", values, 1);
        if (i == 5) { /* "5." is a decimal without fraction digits: accepted */
            fface_fap_anim *a;
            fface_error err;
            assert_int_equal(read_text(text, &a, &err), FFACE_OK);
            assert_close(a->frames[0].value[19], 5, 0);
            fface_fap_anim_free(a);
        } else {
            expect_error(text, 3, "must be a finite number");
        }
        free(text);
    }
    fface_fap_anim *a;
    fface_error err;
    const char *values[] = {"0 zz 1"};
    char *text = two_fap_file("2.1 x 25 1", values, 1);
    assert_int_equal(read_text(text, &a, &err), FFACE_EPARSE);
    assert_int_equal(err.column, 3);
    assert_non_null(strstr(err.message, "FAP 3"));
    assert_non_null(strstr(err.message, "'zz'"));
    free(text);
}

static void test_error_token_groups(void **state)
{
    (void)state;
    static const int set[] = {1, 0};
    char m[200], text[1024];
    snprintf(text, sizeof text, "2.1 x 25 1\n%s\n0 1 2 3.5 0\n", mask(68, set, m));
    expect_error(text, 3, "viseme (FAP 1) tokens must be integers");
    static const int set2[] = {2, 0};
    snprintf(text, sizeof text, "2.1 x 25 1\n%s\n0 1 2 3 4 x 0\n", mask(68, set2, m));
    expect_error(text, 3, "expression (FAP 2) tokens must be integers");
    static const int set69[] = {69, 0};
    snprintf(text, sizeof text, "2.1 x 25 1\n%s\n0 y\n", mask(69, set69, m));
    expect_error(text, 3, "69th mask slot");
}

static void test_error_frame_numbers(void **state)
{
    (void)state;
    const char *repeat[] = {"4 1 2", "4 3 4"};
    char *text = two_fap_file("2.1 x 25 2", repeat, 2);
    expect_error(text, 5, "frame number 4 does not follow frame 4");
    free(text);
    const char *negative[] = {"-1 1 2"};
    text = two_fap_file("2.1 x 25 1", negative, 1);
    expect_error(text, 3, "frame number (an integer >= 0)");
    free(text);
    const char *decimal[] = {"0.5 1 2"};
    text = two_fap_file("2.1 x 25 1", decimal, 1);
    expect_error(text, 3, "found '0.5'");
    free(text);
}

static void test_error_frame_count(void **state)
{
    (void)state;
    const char *values[] = {"0 1 2", "1 3 4"};
    char *text = two_fap_file("2.1 x 25 3", values, 2);
    expect_error(text, 1, "the header announces 3 frames, the file has 2 (truncated file?)");
    free(text);
    text = two_fap_file("2.1 x 25 1", values, 2);
    expect_error(text, 4, "more frames than the 1 the header announces");
    free(text);
}

static void test_error_truncated(void **state)
{
    (void)state;
    /* Cut after a mask line. */
    const char *values[] = {"0 1 2", "1 3 4"};
    char *text = two_fap_file("2.1 x 25 2", values, 2);
    char *last = strrchr(text, '\n');
    *last = '\0';
    last = strrchr(text, '\n');
    last[1] = '\0';
    expect_error(text, 4, "values line is missing (truncated file?)");
    /* Cut inside the last values line: no final newline, too few values. */
    free(text);
    text = two_fap_file("2.1 x 25 2", values, 2);
    text[strlen(text) - 3] = '\0'; /* "1 3 4\n" -> "1 3" */
    expect_error(text, 5, "too few values");
    expect_error(text, 5, "(truncated file?)");
    free(text);
}

static void test_error_is_sticky(void **state)
{
    (void)state;
    const char *values[] = {"0 1 x", "1 3 4"};
    char *text = two_fap_file("2.1 x 25 2", values, 2);
    FILE *fp = fmemopen(text, strlen(text), "r");
    fface_fap_reader *r;
    fface_error err;
    assert_int_equal(fface_fap_reader_open_stream(fp, NULL, &r, &err), FFACE_OK);
    fface_fap_frame f;
    int got = 1;
    assert_int_equal(fface_fap_reader_next(r, &f, &got, &err), FFACE_EPARSE);
    assert_int_equal(got, 0);
    assert_string_equal(err.file, "<stream>");
    fface_error again;
    assert_int_equal(fface_fap_reader_next(r, &f, &got, &again), FFACE_EPARSE);
    assert_int_equal(again.line, err.line);
    assert_string_equal(again.message, err.message);
    fface_fap_reader_close(r);
    fclose(fp);
    free(text);
}

static void test_error_long_line(void **state)
{
    (void)state;
    size_t n = 70000;
    char *text = malloc(n + 16);
    memcpy(text, "2.1 x 25 1\n", 11);
    memset(text + 11, '0', n);
    text[11 + n] = '\0';
    expect_error(text, 2, "line longer than");
    free(text);
}

/* ---- writing ---- */

static char *write_frames(const char *name, double fps, long announced, const fface_fap_frame *f,
                          int n, int *status, fface_error *err)
{
    char *out = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&out, &len);
    fface_fap_writer *w;
    *status = fface_fap_writer_open(fp, name, fps, announced, &w, err);
    for (int i = 0; *status == FFACE_OK && i < n; i++)
        *status = fface_fap_writer_frame(w, &f[i], err);
    int rc = fface_fap_writer_close(*status == FFACE_OK ? w : NULL, err);
    if (*status != FFACE_OK)
        fface_fap_writer_close(w, NULL);
    if (*status == FFACE_OK)
        *status = rc;
    fclose(fp);
    return out;
}

static void test_writer_output(void **state)
{
    (void)state;
    fface_fap_frame f[2];
    fface_fap_frame_clear(&f[0]);
    f[0].active[3] = 1;
    f[0].value[3] = 12.5; /* halves round away from zero */
    f[0].active[68] = 1;
    f[0].value[68] = -12.5;
    f[0].active[1] = 1;
    f[0].viseme = (fface_fap_viseme){3, 7, 40, 1};
    f[1] = f[0];
    f[1].number = 1;
    f[1].active[1] = 0;
    f[1].active[2] = 1;
    f[1].expression = (fface_fap_expression){1, 63, 2, 10, 0, 1};
    f[1].value[3] = 0.49;
    int rc;
    fface_error err;
    char *out = write_frames("C:\\a b.fap", 29.97, 2, f, 2, &rc, &err);
    assert_int_equal(rc, FFACE_OK);
    static const int set0[] = {1, 3, 68, 0}, set1[] = {2, 3, 68, 0};
    char m0[200], m1[200], want[1024];
    snprintf(want, sizeof want, "2.1 C:\\a b.fap 29.97 2\n%s\n0 3 7 40 1 13 -13\n%s\n1 1 63 2 10 0 1 0 -13\n",
             mask(68, set0, m0), mask(68, set1, m1));
    assert_string_equal(out, want);
    free(out);
}

static void test_writer_empty_name(void **state)
{
    (void)state;
    int rc;
    fface_error err;
    char *out = write_frames(NULL, 25, 0, NULL, 0, &rc, &err);
    assert_int_equal(rc, FFACE_OK);
    assert_string_equal(out, "2.1 25 0\n");
    fface_fap_anim *a;
    assert_int_equal(read_text(out, &a, &err), FFACE_OK);
    assert_string_equal(a->header.name, "");
    assert_int_equal(a->nframes, 0);
    fface_fap_anim_free(a);
    free(out);
}

static void test_writer_errors(void **state)
{
    (void)state;
    fface_fap_frame f[2];
    fface_fap_frame_clear(&f[0]);
    f[0].active[5] = 1;
    f[0].value[5] = 3;
    f[1] = f[0];
    int rc;
    fface_error err;
    free(write_frames("x", 0, 1, f, 1, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    free(write_frames("x", NAN, 1, f, 1, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    free(write_frames("x", 25, -2, f, 0, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    free(write_frames("two\nlines", 25, 1, f, 1, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    assert_non_null(strstr(err.message, "line break"));
    /* Same number twice. */
    free(write_frames("x", 25, 2, f, 2, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    assert_non_null(strstr(err.message, "above the previous"));
    /* More frames than announced. */
    f[1].number = 1;
    free(write_frames("x", 25, 1, f, 2, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    assert_non_null(strstr(err.message, "more frames than the 1"));
    /* Fewer. */
    free(write_frames("x", 25, 3, f, 2, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    assert_non_null(strstr(err.message, "announces 3 frames but 2 were written"));
    /* Values that do not round to an int. */
    f[1].value[5] = INFINITY;
    free(write_frames("x", 25, 2, f, 2, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    f[1].value[5] = 3e9;
    free(write_frames("x", 25, 2, f, 2, &rc, &err));
    assert_int_equal(rc, FFACE_EINVAL);
    assert_non_null(strstr(err.message, "FAP 5"));
    assert_int_equal(fface_fap_writer_close(NULL, &err), FFACE_OK);
}

static void test_writer_io_error(void **state)
{
    (void)state;
    FILE *fp = fopen("/dev/full", "w");
    if (!fp)
        skip();
    setvbuf(fp, NULL, _IONBF, 0);
    fface_fap_writer *w;
    fface_error err;
    assert_int_equal(fface_fap_writer_open(fp, "x", 25, 0, &w, &err), FFACE_EIO);
    assert_null(w);
    fclose(fp);
    /* fewer frames than the header announced: closing says so */
    char *buf = NULL;
    size_t len = 0;
    fp = open_memstream(&buf, &len);
    assert_int_equal(fface_fap_writer_open(fp, NULL, 25, 2, &w, &err), FFACE_OK);
    fflush(fp);
    assert_string_equal(buf, "2.1 25 2\n");   /* no name: none written */
    fface_fap_frame f;
    fface_fap_frame_clear(&f);
    f.number = 0;
    assert_int_equal(fface_fap_writer_frame(w, &f, &err), FFACE_OK);
    assert_int_equal(fface_fap_writer_close(w, &err), FFACE_EINVAL);   /* 1 of the 2 announced */
    assert_non_null(strstr(err.message, "the header announces 2 frames but 1 were written"));
    fclose(fp);
    free(buf);
    /* refusals: no stream, rates out of range, a negative count, a name with a line break */
    assert_int_equal(fface_fap_writer_open(NULL, "x", 25, 0, &w, &err), FFACE_EINVAL);
    assert_int_equal(fface_fap_writer_open(stdout, "x", 0, 0, &w, &err), FFACE_EINVAL);
    assert_int_equal(fface_fap_writer_open(stdout, "x", 2000, 0, &w, &err), FFACE_EINVAL);
    assert_int_equal(fface_fap_writer_open(stdout, "x", 25, -1, &w, &err), FFACE_EINVAL);
    assert_non_null(strstr(err.message, "a .fap stream needs fps in [0.001, 1000]"));
    assert_int_equal(fface_fap_writer_open(stdout, "a\rb", 25, 0, &w, &err), FFACE_EINVAL);
    assert_string_equal(err.message, "a .fap name cannot hold a line break");
}

/* ---- round trips ---- */

/* Read path, write it, read it back: the frames must be the same (values rounded to integers,
 * which is the identity on integer files). */
static void round_trip(const char *path, int integer_values)
{
    fface_fap_anim *a, *b;
    fface_error err;
    assert_int_equal(fface_fap_anim_load(path, &a, &err), FFACE_OK);
    char *out = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&out, &len);
    assert_int_equal(fface_fap_anim_write(a, fp, &err), FFACE_OK);
    fclose(fp);
    assert_int_equal(read_text(out, &b, &err), FFACE_OK);
    assert_string_equal(b->header.name, a->header.name);
    assert_close(b->header.fps, a->header.fps, 0);
    assert_int_equal(b->nframes, a->nframes);
    assert_int_equal(b->header.nflags, 68);
    for (long i = 0; i < a->nframes; i++) {
        if (!integer_values)
            for (int k = 3; k <= FFACE_NFAPS; k++)
                a->frames[i].value[k] = round(a->frames[i].value[k]);
        if (!fface_fap_frame_equal(&a->frames[i], &b->frames[i])) {
            print_error("%s: frame %ld differs after the round trip\n", path, i);
            fail();
        }
    }
    fface_fap_anim_free(a);
    fface_fap_anim_free(b);
    free(out);
}

static void test_round_trip_examples(void **state)
{
    (void)state;
    char path[1024];
    round_trip(fface_test_src("datasets/examples/smile.fap", path, sizeof path), 1);
    round_trip(fface_test_src("datasets/examples/visemes.fap", path, sizeof path), 1);
    round_trip(fface_test_src("datasets/examples/nod-greta.fap", path, sizeof path), 0);
}

static void test_round_trip_corpus(void **state)
{
    (void)state;
    static const char *const files[] = {"fap/xface-joy.fap", "fap/xface-anger.fap", "fap/xface-fear.fap",
                                        "fap/greta-au-interpolation-1111.fap"};
    char path[1024];
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        if (!fface_test_corpus(files[i], path, sizeof path))
            skip();
        round_trip(path, 1);
    }
}

/* ---- the shared corpus is read correctly ---- */

static fface_fap_anim *load_corpus(const char *relative)
{
    char path[1024];
    if (!fface_test_corpus(relative, path, sizeof path))
        return NULL;
    fface_fap_anim *a;
    fface_error err;
    int rc = fface_fap_anim_load(path, &a, &err);
    if (rc != FFACE_OK) {
        char buf[1200];
        print_error("%s\n", fface_error_format(&err, buf, sizeof buf));
        fail();
    }
    return a;
}

/* The FAPs an Xface file sets in every frame, as inclusive ranges (lo, hi), 0-terminated; read
 * off the files with awk, independently of this reader. */
static const int joy_faps[] = {3, 26, 39, 42, 48, 60, 63, 63, 0};
static const int anger_faps[] = {3, 20, 23, 26, 31, 42, 48, 60, 63, 63, 0};
static const int fear_faps[] = {3, 26, 31, 42, 48, 60, 63, 63, 0};

static void check_mask(const fface_fap_frame *f, const int *ranges)
{
    for (int k = 1; k <= FFACE_NFAPS; k++) {
        int want = 0;
        for (const int *r = ranges; *r; r += 2)
            want |= k >= r[0] && k <= r[1];
        assert_int_equal(f->active[k], want);
    }
}

static void test_corpus_xface_joy(void **state)
{
    (void)state;
    fface_fap_anim *a = load_corpus("fap/xface-joy.fap");
    if (!a)
        skip();
    assert_string_equal(a->header.name, "C:\\Users\\balci\\Work\\FACE\\exml2fap\\files\\TempFile");
    assert_close(a->header.fps, 25, 0);
    assert_int_equal(a->nframes, 108);
    assert_int_equal(a->header.nflags, 68);
    for (long i = 0; i < a->nframes; i++) {
        assert_int_equal(a->frames[i].number, i);
        check_mask(&a->frames[i], joy_faps);
    }
    /* Values read off the file: line 9 is frame 3, "3 0 -10 10 10 10 -10 -10 10 10 30 30 ...". */
    const fface_fap_frame *f3 = &a->frames[3];
    assert_close(f3->value[3], 0, 0);
    assert_close(f3->value[4], -10, 0);
    assert_close(f3->value[5], 10, 0);
    assert_close(f3->value[8], -10, 0);
    assert_close(f3->value[12], 30, 0);
    fface_fap_anim_free(a);
}

static void test_corpus_xface_anger_fear(void **state)
{
    (void)state;
    fface_fap_anim *a = load_corpus("fap/xface-anger.fap");
    if (!a)
        skip();
    assert_int_equal(a->nframes, 108);
    for (long i = 0; i < a->nframes; i++)
        check_mask(&a->frames[i], anger_faps);
    fface_fap_anim_free(a);
    a = load_corpus("fap/xface-fear.fap");
    assert_non_null(a);
    assert_int_equal(a->nframes, 107);
    assert_close(a->header.fps, 25, 0);
    for (long i = 0; i < a->nframes; i++)
        check_mask(&a->frames[i], fear_faps);
    fface_fap_anim_free(a);
}

static void test_corpus_greta(void **state)
{
    (void)state;
    fface_fap_anim *a = load_corpus("fap/greta-au-interpolation-1111.fap");
    if (!a)
        skip();
    assert_string_equal(a->header.name, "AU Interpolation_1111.fap");
    assert_int_equal(a->nframes, 1);
    assert_int_equal(a->header.nflags, 69);
    for (int k = 1; k <= FFACE_NFAPS; k++)
        assert_int_equal(a->frames[0].active[k], k >= 19 && k <= 22);
    fface_fap_anim_free(a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_read_basic),
        cmocka_unit_test(test_read_name_path_crlf_comments),
        cmocka_unit_test(test_read_long_name),
        cmocka_unit_test(test_read_69_flags),
        cmocka_unit_test(test_read_viseme_expression),
        cmocka_unit_test(test_streaming_reader_on_file),
        cmocka_unit_test(test_open_missing_file),
        cmocka_unit_test(test_error_empty_file),
        cmocka_unit_test(test_error_binary),
        cmocka_unit_test(test_error_header),
        cmocka_unit_test(test_error_mask),
        cmocka_unit_test(test_error_value_counts),
        cmocka_unit_test(test_error_not_a_number),
        cmocka_unit_test(test_error_token_groups),
        cmocka_unit_test(test_error_frame_numbers),
        cmocka_unit_test(test_error_frame_count),
        cmocka_unit_test(test_error_truncated),
        cmocka_unit_test(test_error_is_sticky),
        cmocka_unit_test(test_error_long_line),
        cmocka_unit_test(test_writer_output),
        cmocka_unit_test(test_writer_empty_name),
        cmocka_unit_test(test_writer_errors),
        cmocka_unit_test(test_writer_io_error),
        cmocka_unit_test(test_round_trip_examples),
        cmocka_unit_test(test_round_trip_corpus),
        cmocka_unit_test(test_corpus_xface_joy),
        cmocka_unit_test(test_corpus_xface_anger_fear),
        cmocka_unit_test(test_corpus_greta),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
