"""Shared by the Python binding tests: the fuzzyface program to compare with, the source tree.

ctest runs each test_*.py with PYTHONPATH=<build>/python and the environment of the CLI tests
(FFACE_BIN, FFACE_SRC, FUZZYFACE_DATADIR, FFACE_BUILD).
SPDX-License-Identifier: GPL-3.0-or-later
"""
import json
import os
import subprocess

import pytest

SRC = os.environ.get("FFACE_SRC", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BIN = os.environ.get("FFACE_BIN", os.path.join(SRC, "build", "tools", "fuzzyface"))
os.environ.setdefault("FUZZYFACE_DATADIR", SRC)
# Without profile= the bindings compute the paper's model: the program they are compared
# with runs under the paper's profile, not the fitted default one (docs/python.md).
os.environ["FUZZYFACE_PROFILE"] = "paper"


def cli(*args, status=0):
    """Run the fuzzyface program; return stdout (bytes decoded); check its exit status."""
    p = subprocess.run([BIN] + [str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=SRC)
    assert p.returncode == status, "fuzzyface %s: exit %d\n%s" % (" ".join(map(str, args)), p.returncode,
                                                                   p.stderr.decode())
    return p.stdout.decode()


def cli_json(*args):
    return json.loads(cli(*args))


def src(*parts):
    return os.path.join(SRC, *parts)


@pytest.fixture(scope="session")
def bundled():
    import fuzzyface
    return fuzzyface.Library.load()
