/* Unit tests of the face-tracker CSV readers (fuzzyface/aucsv.h): the corpus files of OpenFace and
 * py-feat, OpenFace's comma-space full header, the plain format, missing frames, and every error path
 * with a hostile input. Expected corpus values were read from the files with awk (see each test).
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "fuzzyface/aucsv.h"

static int read_text(const char *text, const fface_aucsv_opts *opts, fface_au_series **s, fface_error *err)
{
    FILE *fp = fmemopen((void *)(uintptr_t)text, strlen(text), "r");
    assert_non_null(fp);
    int rc = fface_aucsv_read(fp, "t.csv", opts, s, err);
    fclose(fp);
    return rc;
}

static fface_au_series *read_ok(const char *text, const fface_aucsv_opts *opts)
{
    fface_aucsv_opts d;
    fface_aucsv_opts_default(&d);
    fface_au_series *s = NULL;
    fface_error err;
    int rc = read_text(text, opts ? opts : &d, &s, &err);
    if (rc != FFACE_OK)
        fail_msg("unexpected error %d at line %ld: %s", rc, err.line, err.message);
    return s;
}

/* The input must fail with code at line:column (column 0: not checked) and a message holding `part`. */
static void expect_error(const char *text, const fface_aucsv_opts *opts, int code, long line, long column,
                         const char *part)
{
    fface_aucsv_opts d;
    fface_aucsv_opts_default(&d);
    fface_au_series *s = (fface_au_series *)1;
    fface_error err;
    int rc = read_text(text, opts ? opts : &d, &s, &err);
    if (rc != code || err.line != line || (column && err.column != column) || !strstr(err.message, part))
        fail_msg("expected code %d at %ld:%ld with \"%s\"; got %d at %ld:%ld: %s", code, line, column, part, rc,
                 err.line, err.column, err.message);
    assert_null(s);
    assert_string_equal(err.file, "t.csv");
}

/* OpenFace's sample video: 288 frames at 15 fps (timestamps 0.000, 0.067, ... 19.133), 17 intensity
 * columns AU01_r..AU45_r, every frame success 1 with confidence 0.98 (awk over the file), AU01_r of the
 * first frame 1.45, largest intensity in the file 3.43. */
static void test_openface_corpus(void **state)
{
    (void)state;
    char path[1024];
    if (!fface_test_corpus("openface/openface_sample_default_wmv.csv", path, sizeof path))
        skip();
    fface_aucsv_opts o;
    fface_aucsv_opts_default(&o);
    fface_au_series *s = NULL;
    fface_error err;
    assert_int_equal(fface_aucsv_load(path, &o, &s, &err), FFACE_OK);
    assert_int_equal(s->format, FFACE_AUCSV_OPENFACE);
    assert_int_equal(s->n_frames, 288);
    assert_int_equal(s->n_aus, 17);
    assert_int_equal(s->n_missing, 0);
    const int aus[17] = {1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 17, 20, 23, 25, 26, 45};
    for (int j = 0; j < 17; j++)
        assert_int_equal(s->au[j], aus[j]);
    assert_close(s->scale, 5.0, 0);
    assert_close(s->intensity[0], 1.45 / 5, 1e-15);
    assert_close(s->time[1], 0.067, 0);
    assert_close(s->time[287], 19.133, 0);
    assert_int_equal(s->frame[287], 288);
    assert_close(s->fps, 15.0, 0.05);
    double mx = 0;
    for (size_t k = 0; k < s->n_frames * s->n_aus; k++)
        mx = fmax(mx, s->intensity[k]);
    assert_close(mx, 3.43 / 5, 1e-15);
    fface_au_series_free(s);
}

/* py-feat's fixture: 40 frames numbered 0..39, 20 AU columns AU01..AU43 on 0..1, first frame AU01
 * 0.5463019, AU12 0.50937074, AU43 0.017959228; no time column, so the frame rate must be given. */
static void test_pyfeat_corpus(void **state)
{
    (void)state;
    char path[1024];
    if (!fface_test_corpus("pyfeat/tests_001_input001mp4.csv", path, sizeof path))
        skip();
    fface_aucsv_opts o;
    fface_aucsv_opts_default(&o);
    fface_au_series *s = NULL;
    fface_error err;
    assert_int_equal(fface_aucsv_load(path, &o, &s, &err), FFACE_ENOTFOUND);
    assert_non_null(strstr(err.message, "frame rate"));
    o.fps = 25;
    assert_int_equal(fface_aucsv_load(path, &o, &s, &err), FFACE_OK);
    assert_int_equal(s->format, FFACE_AUCSV_PYFEAT);
    assert_int_equal(s->n_frames, 40);
    assert_int_equal(s->n_aus, 20);
    assert_int_equal(s->au[19], 43);
    assert_close(s->intensity[0], 0.5463019, 0);
    assert_close(s->intensity[fface_au_series_column(s, 12)], 0.50937074, 0);
    assert_close(s->intensity[19], 0.017959228, 0);
    assert_close(s->time[39], 39.0 / 25, 1e-15);
    assert_close(s->fps, 25, 0);
    fface_au_series_free(s);
}

/* FeatureExtraction's full output: ", " between header names and between cells, extra columns
 * (gaze, landmarks) ignored, presence columns checked. */
static const char full_header[] =
    "frame, face_id, timestamp, confidence, success, gaze_0_x, x_0, AU01_r, AU12_r, AU45_r, AU01_c, AU12_c, AU28_c\n"
    "1, 0, 0.000, 0.98, 1, 0.1, 300.5, 1.25, 0.00, 5.00, 1, 0, 0\n"
    "2, 0, 0.033, 0.975, 1, 0.1, 300.1, 2.50, 4.00, 0.00, 1, 1, 1\n"
    "3, 0, 0.067, 0.40, 1, 0.1, 299.0, 1.00, 1.00, 1.00, 1, 1, 0\n"
    "4, 0, 0.100, 0.00, 0, 0, 0, 0, 0, 0, 0, 0, 0\n"
    "5, 0, 0.133, 0.98, 1, 0.1, 301.0, 0.50, 3.75, 0.25, 0, 1, 0\n";

static void test_openface_full_header(void **state)
{
    (void)state;
    fface_au_series *s = read_ok(full_header, NULL);
    assert_int_equal(s->format, FFACE_AUCSV_OPENFACE);
    assert_int_equal(s->n_aus, 3);
    assert_int_equal(s->au[0], 1);
    assert_int_equal(s->au[2], 45);
    assert_int_equal(s->n_frames, 5);
    assert_close(s->intensity[0], 0.25, 0);
    assert_close(s->intensity[2], 1.0, 0);
    assert_close(s->intensity[1 * 3 + 1], 0.8, 1e-15);
    assert_int_equal(s->status[2], FFACE_AU_FRAME_LOW_CONFIDENCE);
    assert_int_equal(s->status[3], FFACE_AU_FRAME_FAILED);
    assert_true(isnan(s->intensity[2 * 3]) && isnan(s->intensity[3 * 3 + 2]));
    assert_int_equal(s->n_missing, 2);
    assert_close(s->intensity[4 * 3 + 1], 0.75, 0);
    /* 4 frames over 0.133 s: the median frame step is 0.033 or 0.034 s. */
    assert_true(s->fps > 29.4 && s->fps < 30.4);
    fface_au_series_free(s);

    /* A lower threshold keeps frame 3. */
    fface_aucsv_opts o;
    fface_aucsv_opts_default(&o);
    o.min_confidence = 0.3;
    s = read_ok(full_header, &o);
    assert_int_equal(s->n_missing, 1);
    assert_close(s->intensity[2 * 3], 0.2, 1e-15);
    fface_au_series_free(s);
}

/* Several faces (FaceLandmarkVidMulti): the rows of the chosen face_id only. */
static void test_openface_face_id(void **state)
{
    (void)state;
    const char *text = "frame,face_id,timestamp,confidence,success,AU12_r\n"
                       "1,0,0.0,0.9,1,1.0\n1,1,0.0,0.9,1,2.0\n2,0,0.1,0.9,1,3.0\n2,1,0.1,0.9,1,4.0\n";
    fface_aucsv_opts o;
    fface_aucsv_opts_default(&o);
    o.face_id = 1;
    fface_au_series *s = read_ok(text, &o);
    assert_int_equal(s->n_frames, 2);
    assert_close(s->intensity[0], 0.4, 1e-15);
    assert_close(s->intensity[1], 0.8, 1e-15);
    fface_au_series_free(s);
    /* Face 0 by default; without face_id the repeated frame numbers are an error. */
    s = read_ok(text, NULL);
    assert_close(s->intensity[1], 0.6, 1e-15);
    fface_au_series_free(s);
    expect_error("frame,timestamp,AU12_r\n1,0.0,1\n1,0.0,2\n", NULL, FFACE_ERANGE, 3, 1, "does not follow frame 1");
}

/* py-feat rows without a face (every cell empty but frame), quoted cells holding commas, approx_time. */
static void test_pyfeat_rows(void **state)
{
    (void)state;
    const char *text = "FaceRectX,FaceScore,AU01,AU06,AU12,anger,input,frame,approx_time\n"
                       "10.5,0.99,0.25,0.5,0.75,0.1,\"clips/a,b.mp4\",0,0.00\n"
                       ",,,,,,\"clips/a,b.mp4\",1,0.04\n"
                       "11.0,NaN,nan,NaN,,,x,2,0.08\n"
                       "11.0,0.95,0,1,1.0,0.2,\"say \"\"hi\"\"\",3,0.12\n";
    fface_au_series *s = read_ok(text, NULL);
    assert_int_equal(s->format, FFACE_AUCSV_PYFEAT);
    assert_int_equal(s->n_frames, 4);
    assert_int_equal(s->status[1], FFACE_AU_FRAME_NO_FACE);
    assert_int_equal(s->status[2], FFACE_AU_FRAME_NO_FACE);
    assert_int_equal(s->n_missing, 2);
    assert_close(s->intensity[2], 0.75, 0);
    assert_close(s->intensity[3 * 3 + 1], 1.0, 0);
    assert_close(s->time[3], 0.12, 0);
    assert_close(s->fps, 25, 1e-9);
    fface_au_series_free(s);
}

static void test_plain_and_roundtrip(void **state)
{
    (void)state;
    const char *text = "\xEF\xBB\xBF" "frame,time,AU6,AU12,note\n"
                       "\n"
                       "0,0,0.125,0.3,\"a, b\"\n"
                       "1,0.04,0.5,0.1,x\n"
                       "2,0.08,1,0,\n";
    fface_au_series *s = read_ok(text, NULL);
    assert_int_equal(s->format, FFACE_AUCSV_PLAIN);
    assert_int_equal(s->n_frames, 3);
    assert_int_equal(s->au[0], 6);
    assert_close(s->intensity[1], 0.3, 0);
    assert_int_equal(fface_au_series_column(s, 12), 1);
    assert_int_equal(fface_au_series_column(s, 7), -1);
    assert_int_equal(fface_au_series_column(NULL, 7), -1);

    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    fface_error err;
    assert_int_equal(fface_au_series_write_plain(s, fp, &err), FFACE_OK);
    fclose(fp);
    assert_string_equal(buf, "frame,time,success,AU06,AU12\n0,0,1,0.125,0.3\n1,0.04,1,0.5,0.1\n2,0.08,1,1,0\n");
    fface_au_series *b = read_ok(buf, NULL);
    assert_int_equal(b->n_frames, 3);
    assert_memory_equal(b->intensity, s->intensity, 6 * sizeof(double));
    assert_memory_equal(b->time, s->time, 3 * sizeof(double));
    free(buf);
    fface_au_series_free(b);
    fface_au_series_free(s);
    assert_int_equal(fface_au_series_write_plain(NULL, stdout, &err), FFACE_EINVAL);

    /* Missing frames go out with success 0 and empty cells, and come back missing. */
    s = read_ok(full_header, NULL);
    fp = open_memstream(&buf, &len);
    assert_int_equal(fface_au_series_write_plain(s, fp, &err), FFACE_OK);
    fclose(fp);
    assert_non_null(strstr(buf, "\n3,0.067,0,,,\n4,0.1,0,,,\n"));
    b = read_ok(buf, NULL);
    assert_int_equal(b->n_missing, 2);
    assert_close(b->intensity[4 * 3 + 1], 0.75, 0);
    free(buf);
    fface_au_series_free(b);
    fface_au_series_free(s);
}

static void test_format_names(void **state)
{
    (void)state;
    fface_aucsv_format f;
    assert_string_equal(fface_aucsv_format_name(FFACE_AUCSV_PYFEAT), "pyfeat");
    assert_null(fface_aucsv_format_name((fface_aucsv_format)9));
    assert_int_equal(fface_aucsv_format_parse("openface", &f), FFACE_OK);
    assert_int_equal(f, FFACE_AUCSV_OPENFACE);
    assert_int_equal(fface_aucsv_format_parse("OpenFace", &f), FFACE_ENOTFOUND);
    assert_int_equal(fface_aucsv_format_parse(NULL, &f), FFACE_ENOTFOUND);
    /* A format forced on a file: AU01_r is not a py-feat AU column. */
    fface_aucsv_opts o;
    fface_aucsv_opts_default(&o);
    o.format = FFACE_AUCSV_PLAIN;
    expect_error("frame,time,AU01_r\n0,0,1\n", &o, FFACE_ENOTFOUND, 1, 0, "no action-unit column");
}

/* Every error path of the reader, each by a hostile input. */
static void test_errors(void **state)
{
    (void)state;
    const char *h = "frame,timestamp,confidence,success,AU01_r,AU12_r\n";
    char text[512];
#define ROW(r) (snprintf(text, sizeof text, "%s%s", h, r), text)
    expect_error(ROW("1,0.0,0.9,1,1.0\n"), NULL, FFACE_EPARSE, 2, 0, "5 cells where the header has 6 (truncated");
    expect_error(ROW("1,0.0,0.9,1,1.0,2,3\n"), NULL, FFACE_EPARSE, 2, 0, "7 cells where the header has 6");
    expect_error(ROW("1,0.0,0.9,1,abc,2\n"), NULL, FFACE_EPARSE, 2, 13, "AU01 intensity: not a number: \"abc\"");
    expect_error(ROW("1,0.0,0.9,1,NaN,2\n"), NULL, FFACE_EPARSE, 2, 13, "NaN in a frame that is not missing");
    expect_error(ROW("1,0.0,0.9,1,inf,2\n"), NULL, FFACE_EPARSE, 2, 13, "not a number");
    expect_error(ROW("1,0.0,0.9,1,,2\n"), NULL, FFACE_EPARSE, 2, 13, "empty cell");
    expect_error(ROW("1,0.0,0.9,1,5.2,2\n"), NULL, FFACE_ERANGE, 2, 13, "5.2 is outside 0..5");
    expect_error(ROW("1,0.0,0.9,1,-0.1,2\n"), NULL, FFACE_ERANGE, 2, 13, "outside 0..5");
    expect_error(ROW("1,0.0,1.5,1,1,2\n"), NULL, FFACE_ERANGE, 2, 7, "confidence: 1.5 is outside 0..1");
    expect_error(ROW("1,0.0,0.9,0.5,1,2\n"), NULL, FFACE_ERANGE, 2, 11, "success: must be 0 or 1");
    expect_error(ROW("1.5,0.0,0.9,1,1,2\n"), NULL, FFACE_EPARSE, 2, 1, "frame: not a whole number");
    expect_error(ROW("1,0.1,0.9,1,1,2\n2,0.1,0.9,1,1,2\n"), NULL, FFACE_ERANGE, 3, 3, "does not follow 0.1");
    expect_error(ROW("1,\"0.1,0.9,1,1,2\n"), NULL, FFACE_EPARSE, 2, 3, "malformed quoted cell");
    expect_error(ROW("1,\"0.1\"x,0.9,1,1,2\n"), NULL, FFACE_EPARSE, 2, 8, "malformed quoted cell");
    /* Missing frames accept empty, NaN and in-range cells, never text or out-of-range values. */
    expect_error(ROW("1,0.0,0.9,0,junk,2\n"), NULL, FFACE_EPARSE, 2, 0, "not a number");
    expect_error(ROW("1,0.0,0.9,0,9,2\n"), NULL, FFACE_ERANGE, 2, 0, "outside 0..5");
#undef ROW
    expect_error("frame,timestamp,AU01_r,AU01_r\n", NULL, FFACE_EDUP, 1, 24, "AU 1 is given by two columns");
    expect_error("frame,timestamp,AU1_r,AU01_r\n", NULL, FFACE_EDUP, 1, 23, "AU 1 is given by two columns");
    expect_error("frame,timestamp,timestamp,AU01_r\n", NULL, FFACE_EDUP, 1, 17, "column timestamp is given twice");
    expect_error("frame,timestamp,AU01_r,AU01_c,AU01_c\n", NULL, FFACE_EDUP, 1, 31, "column AU01_c is given twice");
    expect_error("frame,timestamp,AU01_r,AU01_c\n1,0,1,0.5\n", NULL, FFACE_ERANGE, 2, 0, "AU01 presence: must be 0 or 1");
    expect_error("frame,confidence,AU01_r\n1,0.9,1\n", NULL, FFACE_ENOTFOUND, 1, 0, "no time column (timestamp)");
    expect_error("frame,AU01\n1,0.5\n", NULL, FFACE_ENOTFOUND, 1, 0, "no `time` column");
    expect_error("time,AU01\n0,0.5\n", NULL, FFACE_ENOTFOUND, 1, 0, "no `frame` column");
    expect_error("frame,time,AU01\n0,0,1.5\n", NULL, FFACE_ERANGE, 2, 0, "outside 0..1");
    /* Files of other tools: a .fap animation, a FAP CSV, a library. */
    expect_error("2.1 smile 25 2\n0 0 1\n", NULL, FFACE_ENOTFOUND, 1, 0, "no action-unit column");
    expect_error("frame,fap3,fap4\n0,1,2\n", NULL, FFACE_ENOTFOUND, 1, 0, "no action-unit column");
    expect_error("<library name=\"x\"/>\n", NULL, FFACE_ENOTFOUND, 1, 0, "not an OpenFace, py-feat or plain");
    expect_error("", NULL, FFACE_EPARSE, 1, 0, "empty file");
    expect_error("\n  \n", NULL, FFACE_EPARSE, 1, 0, "empty file");
    expect_error("frame,time,AU01\n0,0,\x01\n", NULL, FFACE_EPARSE, 2, 0, "binary data");
    expect_error("\"frame,time,AU01\n", NULL, FFACE_EPARSE, 1, 1, "malformed quoted header");
    /* Bad options. */
    fface_aucsv_opts o;
    fface_aucsv_opts_default(&o);
    o.min_confidence = 1.5;
    expect_error("frame,time,AU01\n", &o, FFACE_EINVAL, 0, 0, "invalid arguments");
    fface_aucsv_opts_default(&o);
    o.fps = NAN;
    expect_error("frame,time,AU01\n", &o, FFACE_EINVAL, 0, 0, "invalid arguments");
    fface_au_series *s = NULL;
    fface_error err;
    assert_int_equal(fface_aucsv_load("/nonexistent/x.csv", &o, &s, &err), FFACE_EIO);
    assert_int_equal(fface_aucsv_read(NULL, NULL, &o, &s, &err), FFACE_EINVAL);
    assert_string_equal(err.file, "<stream>");
    fface_au_series_free(NULL);
}

/* A header alone is a valid, empty series; one frame has no measured rate. */
static void test_edges(void **state)
{
    (void)state;
    fface_au_series *s = read_ok("frame,time,AU01\n", NULL);
    assert_int_equal(s->n_frames, 0);
    assert_close(s->fps, 0, 0);
    fface_au_series_free(s);
    s = read_ok("frame,time,AU01\r\n7,2.5,0.5\r\n", NULL);
    assert_int_equal(s->frame[0], 7);
    assert_close(s->fps, 0, 0);
    fface_au_series_free(s);
    /* An over-long line. */
    size_t n = 70000;
    char *big = malloc(n + 32);
    strcpy(big, "frame,time,AU01\n");
    memset(big + 16, '1', n);
    big[16 + n] = '\0';
    expect_error(big, NULL, FFACE_EPARSE, 2, 0, "line longer than");
    free(big);
}

/* Header cells that only look like AU columns, a byte-order mark, blank lines of tabs, a frame
 * count that a low frame rate puts beyond 1e9 s, a face_id that is not whole, a bad format option,
 * and the writer's refusals. */
static void test_more_edges(void **state)
{
    (void)state;
    /* AUx1, AU00 and AU123 are not AU columns: the file has none */
    expect_error("frame,time,AUx1,AU00,AU123,au01\n0,0,1,1,1,1\n", NULL, FFACE_ENOTFOUND, 1, 0,
                 "no action-unit column (AUnn_r, or AUnn)");
    fface_aucsv_opts of;
    fface_aucsv_opts_default(&of);
    of.format = FFACE_AUCSV_OPENFACE;   /* without a valid AUnn_r the format is not detected */
    expect_error("frame,timestamp,AU1x_r,AU00_r,AU0x_c,AU1_c\n", &of, FFACE_ENOTFOUND, 1, 0,
                 "no action-unit column (AUnn_r):");
    /* a byte-order mark before the header, blank lines of spaces and tabs before and between */
    fface_au_series *s = read_ok("\t \n\xEF\xBB\xBF" "frame,time,AU99\n\t\n3,0.5,0.25\n \t \n4,0.75,1\n", NULL);
    assert_int_equal(s->n_aus, 1);
    assert_int_equal(s->au[0], 99);
    assert_int_equal(s->n_frames, 2);
    assert_int_equal(s->frame[1], 4);
    assert_close(s->intensity[1], 1, 0);
    assert_close(s->fps, 4, 1e-12);
    fface_au_series_free(s);
    /* no time column: frame / fps, which must stay within 1e9 s */
    fface_aucsv_opts o;
    fface_aucsv_opts_default(&o);
    o.fps = 0.001;
    expect_error("frame,confidence,AU01_r\n2000000000000,0.9,1\n", &o, FFACE_ERANGE, 2, 1,
                 "frame 2000000000000 at 0.001 fps is beyond 1e9 s");
    o.fps = 10;
    s = read_ok("frame,confidence,AU01_r\n5,0.9,1\n6,0.9,2\n", &o);
    assert_close(s->time[0], 0.5, 1e-15);
    assert_close(s->time[1], 0.6, 1e-15);
    fface_au_series_free(s);
    expect_error("frame,face_id,timestamp,AU01_r\n1,0.5,0,1\n", NULL, FFACE_EPARSE, 2, 3, "face_id: not a whole number");
    expect_error("frame,face_id,timestamp,AU01_r\n1,x,0,1\n", NULL, FFACE_EPARSE, 2, 3, "face_id: not a number");
    expect_error("frame,timestamp,AU01_r\nx,0,1\n", NULL, FFACE_EPARSE, 2, 1, "frame: not a number");
    expect_error("frame,timestamp,success,AU01_r\n1,0,,1\n", NULL, FFACE_EPARSE, 2, 5, "success: empty cell");
    fface_aucsv_opts_default(&o);
    o.format = (fface_aucsv_format)(FFACE_AUCSV_PLAIN + 1);
    expect_error("frame,time,AU01\n", &o, FFACE_EINVAL, 0, 0, "invalid arguments");
    fface_aucsv_opts_default(&o);
    o.fps = 2e6;
    expect_error("frame,time,AU01\n", &o, FFACE_EINVAL, 0, 0, "invalid arguments");
    o.fps = 0;
    o.min_confidence = -0.5;
    expect_error("frame,time,AU01\n", &o, FFACE_EINVAL, 0, 0, "invalid arguments");
    fface_aucsv_opts_default(&o);
    fface_error err;
    assert_int_equal(fface_aucsv_read(stdin, NULL, &o, NULL, &err), FFACE_EINVAL);
    assert_int_equal(fface_aucsv_read(stdin, NULL, NULL, &s, &err), FFACE_EINVAL);
    assert_int_equal(fface_aucsv_load(NULL, &o, &s, &err), FFACE_EIO);
    assert_null(s);
    /* the writer */
    s = read_ok("frame,time,AU01\n0,0,0.5\n", NULL);
    assert_int_equal(fface_au_series_write_plain(NULL, stdout, &err), FFACE_EINVAL);
    assert_int_equal(fface_au_series_write_plain(s, NULL, &err), FFACE_EINVAL);
    FILE *full = fopen("/dev/full", "w");
    if (full) {
        assert_int_equal(fface_au_series_write_plain(s, full, &err), FFACE_EIO);
        assert_string_equal(err.message, "write error");
        fclose(full);
    }
    fface_au_series_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_openface_corpus), cmocka_unit_test(test_pyfeat_corpus),
        cmocka_unit_test(test_openface_full_header), cmocka_unit_test(test_openface_face_id),
        cmocka_unit_test(test_pyfeat_rows), cmocka_unit_test(test_plain_and_roundtrip),
        cmocka_unit_test(test_format_names), cmocka_unit_test(test_errors), cmocka_unit_test(test_edges),
        cmocka_unit_test(test_more_edges),
    };
    return cmocka_run_group_tests_name("aucsv", tests, NULL, NULL);
}
