/* A JSON file read and dumped again by jansson in the layout of `fuzzyface animate --timeline`
 * (JSON_INDENT(1), JSON_REAL_PRECISION(10), a final newline), to stdout. The timeline is written a
 * piece at a time; cli/animate.sh checks that it is exactly what jansson gives of the whole tree.
 * Usage: json_redump FILE.json
 * SPDX-License-Identifier: GPL-3.0-or-later */
#include <stdio.h>

#include <jansson.h>

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: json_redump FILE.json\n");
        return 2;
    }
    json_error_t e;
    json_t *root = json_load_file(argv[1], 0, &e);
    if (!root) {
        fprintf(stderr, "json_redump: %s:%d: %s\n", argv[1], e.line, e.text);
        return 1;
    }
    int rc = json_dumpf(root, stdout, JSON_INDENT(1) | JSON_REAL_PRECISION(10)) == 0 && fputc('\n', stdout) != EOF;
    json_decref(root);
    return rc ? 0 : 1;
}
