/* What the BML reader's test programs share (test_anim_bml.c, test_anim_bml_branches.c): the
 * namespaces of a block, and reading a block that must load or must fail with a given status, line
 * and message. Included by one test program each, so its functions are static.
 * SPDX-License-Identifier: GPL-3.0-or-later */
#ifndef FFACE_TEST_BML_CHECK_H
#define FFACE_TEST_BML_CHECK_H

#include <stdio.h>
#include <string.h>

#include "fuzzyface/anim/bml.h"
#include "testutil.h"

#define NS "xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" xmlns:ff=\"urn:fuzzyface:bml:1.0\""
#define BLOCK "<bml " NS " id=\"b\">"

/* The document xml reads as (named t.bml), the test failing with the reader's message otherwise. */
static fface_bml_doc *read_ok(const char *xml)
{
    fface_bml_doc *doc = NULL;
    fface_error err;
    fface_error_clear(&err);
    int rc = fface_bml_read_memory(xml, strlen(xml), "t.bml", &doc, &err);
    if (rc)
        fprintf(stderr, "unexpected: %s:%ld: %s\n", err.file, err.line, err.message);
    assert_int_equal(rc, FFACE_OK);
    return doc;
}

/* xml (named bad.bml) is refused with status code at line, the message holding msg; no document. */
static void read_fails(const char *xml, int code, long line, const char *msg)
{
    fface_bml_doc *doc = (fface_bml_doc *)1;
    fface_error err;
    fface_error_clear(&err);
    int rc = fface_bml_read_memory(xml, strlen(xml), "bad.bml", &doc, &err);
    if (rc != code || err.line != line || !strstr(err.message, msg))
        fprintf(stderr, "got %d %s:%ld: %s (wanted %d at line %ld, '%s')\n", rc, err.file, err.line, err.message, code,
                line, msg);
    assert_int_equal(rc, code);
    assert_null(doc);
    assert_string_equal(err.file, "bad.bml");
    assert_int_equal(err.line, line);
    assert_non_null(strstr(err.message, msg));
}

#endif
