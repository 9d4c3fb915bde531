"""Similarity of facial expressions (``fuzzyface/similarity.h``): a measure per FAP, OWA over FAPs;
per facial area; whole matrices computed by the C library (in parallel, rows streamed into a numpy
array: no Python call per pair).
SPDX-License-Identifier: GPL-3.0-or-later
"""
import os

import numpy as np

from ._lib import check, cstr, error_struct, ffi, lib, pystr
from .face import AreaMap, Expression, Fuzzifier, Library, Ranges
from .fap import NFAPS
from .fuzzy import OWA

__all__ = ["Similarity", "SimilarityTable", "similarity", "format_number"]


def format_number(x, decimals=4):
    """x with that many decimals, exactly as the command's tables print it (fface_similarity_format)."""
    buf = ffi.new("char[]", 512)
    lib.fface_similarity_format(float(x), int(decimals), buf, 512)
    return pystr(buf)


class Similarity:
    """A similarity model: the options of ``fuzzyface similarity`` bound to the FAP ranges.

    libraries: the libraries whose extremes give the FAP ranges when ranges="library" (the
    command's default: the libraries it loaded). measure: resemblance (default), satisfiability,
    inclusion, consistency, hamming, alphacut or greta2007; owa: an :class:`OWA` spec; ranges:
    "library", "greta2007" or a ranges file; divisor: the fuzzification's width divisor;
    keep_neutral / keep_unused: also compare FAPs 0 in both / the never-used FAPs; unused_faps: the
    file of never-used FAPs (default datasets/unused-faps.txt); truncate: round results down to that
    many decimals (0 = exact). A Similarity holds one workspace for pairs: use one per thread
    (matrices are parallel inside the C library).
    """

    def __init__(self, *libraries, measure=None, owa=None, ranges="library", divisor=15.0, keep_neutral=False,
                 keep_unused=False, unused_faps=None, truncate=0):
        self._opts = ffi.new("fface_simopts *")
        lib.fface_simopts_default(self._opts)
        err = error_struct()
        if measure is not None:
            check(lib.fface_simopts_set_measure(self._opts, cstr(measure), err), err)
        if owa is not None:
            self._opts.owa = OWA(owa)._o[0]
        self._opts.skip_neutral = 0 if keep_neutral else 1
        self._opts.skip_unused = 0 if keep_unused else 1
        self._opts.truncate_decimals = int(truncate)
        if unused_faps is None:
            unused_faps = os.path.join(pystr(lib.fface_data_dir()), "datasets", "unused-faps.txt")
        if not keep_unused:
            check(lib.fface_simopts_load_unused(self._opts, cstr(unused_faps), err), err)
        if isinstance(ranges, Ranges):
            self.ranges = ranges
        elif ranges == "library":
            if not libraries:
                raise ValueError('ranges="library" needs the libraries the ranges come from')
            self.ranges = Ranges.from_libraries(*libraries)
        else:
            self.ranges = Ranges.load(ranges)
        self.fuzzifier = self.ranges.fuzzifier(divisor)
        self._opts.fuzzifier = self.fuzzifier._fz
        self.measure = measure or "resemblance"
        self.owa = str(OWA(owa or "mean"))
        ws = lib.fface_sim_workspace_alloc()
        if ws == ffi.NULL:
            raise MemoryError("cannot allocate a similarity workspace")
        self._ws = ffi.gc(ws, lib.fface_sim_workspace_free)

    @classmethod
    def _from_profile(cls, profile, libraries):
        """The model of a :class:`Profile` (its fuzzifier on libraries, its similarity options)."""
        self = cls.__new__(cls)
        fz = profile._fuzzifier(list(libraries))
        self.fuzzifier = Fuzzifier.__new__(Fuzzifier)
        self.fuzzifier._fz = fz
        self.fuzzifier.ranges = None
        self.ranges = None
        self._opts = profile._simopts(fz)
        self.profile = profile
        self.measure = "greta2007" if self._opts.greta2007 else profile.measure or "resemblance"
        self.owa = profile.owa or "mean"
        ws = lib.fface_sim_workspace_alloc()
        if ws == ffi.NULL:
            raise MemoryError("cannot allocate a similarity workspace")
        self._ws = ffi.gc(ws, lib.fface_sim_workspace_free)
        return self

    def _fail(self, status):
        check(status, message=pystr(lib.fface_sim_workspace_error(self._ws)))

    def __call__(self, a, b):
        """The similarity of expressions a and b, in [0, 1]."""
        out = ffi.new("double *")
        self._fail(lib.fface_similarity(a._ptr, b._ptr, self._opts, self._ws, out))
        return out[0]

    pair = __call__

    def faps(self, a, b):
        """{FAP: degree}: the per-FAP degrees the OWA aggregates, FAPs in increasing order."""
        faps = ffi.new("int[]", NFAPS)
        values = ffi.new("double[]", NFAPS)
        n = ffi.new("size_t *")
        self._fail(lib.fface_similarity_faps(a._ptr, b._ptr, self._opts, self._ws, faps, values, n))
        return {faps[i]: values[i] for i in range(n[0])}

    def areas(self, a, b, area_map="masking"):
        """{area: similarity restricted to its FAPs} (an :class:`AreaMap` or a map name)."""
        m = area_map if isinstance(area_map, AreaMap) else AreaMap(area_map)
        out = ffi.new("double[]", lib.FFACE_MAX_AREAS)
        self._fail(lib.fface_similarity_areas(a._ptr, b._ptr, self._opts, m._m, self._ws, out))
        return {name: out[k] for k, name in enumerate(m.names)}

    def matrix(self, rows, columns=None, areas=None, threads=0):
        """The similarity of every row expression to every column expression: a
        :class:`SimilarityTable`. rows / columns: a Library or a list of expressions (columns
        default to rows); areas: an area map (or its name) for the per-area values too; threads:
        0 = all cores, as the command."""
        rows = list(rows)
        columns = rows if columns is None else list(columns)
        m = None if areas is None else (areas if isinstance(areas, AreaMap) else AreaMap(areas))
        rp = ffi.new("fface_expr *[]", [e._ptr for e in rows] or 1)
        cp = ffi.new("fface_expr *[]", [e._ptr for e in columns] or 1)
        nr, nc = len(rows), len(columns)
        na = len(m) if m else 0
        values = np.empty((nr, nc))
        per_area = np.empty((nr, nc, na)) if m else None

        @ffi.callback("int(const fface_sim_row *, void *)", error=-1)
        def take_row(row, user):
            ffi.memmove(values[row.row], row.sim, nc * 8)
            if na:
                ffi.memmove(per_area[row.row], row.areas, nc * na * 8)
            return 0

        err = error_struct()
        status = lib.fface_similarity_matrix(rp, nr, cp, nc, self._opts, m._m if m else ffi.NULL, int(threads),
                                             take_row, ffi.NULL, err)
        check(status, err)
        return SimilarityTable(values, [e.name for e in rows], [e.name for e in columns], per_area,
                               m.names if m else None, _self_columns(rows, columns), self.measure, self.owa)


def _identity(e):
    return ("view", id(e._owner), e._index) if e._owner is not None else ("own", id(e))


def _self_columns(rows, columns):
    where = {_identity(c): j for j, c in enumerate(columns)}
    return [where.get(_identity(r), -1) for r in rows]


class SimilarityTable:
    """A similarity matrix with names: ``values`` (rows x columns), ``rows``, ``columns``; with
    areas, ``areas`` (rows x columns x areas) and ``area_names``. ``table["joy", "fear"]`` is one
    value; ``to_frame()`` a pandas DataFrame; ``to_csv()`` the command's CSV."""

    def __init__(self, values, rows, columns, areas=None, area_names=None, self_columns=None, measure="resemblance",
                 owa="mean"):
        self.values = values
        self.rows = list(rows)
        self.columns = list(columns)
        self.areas = areas
        self.area_names = area_names
        self._self = self_columns if self_columns is not None else [-1] * len(self.rows)
        self.measure = measure
        self.owa = owa

    @property
    def shape(self):
        return self.values.shape

    def __array__(self, dtype=None):
        return self.values if dtype is None else self.values.astype(dtype)

    def __getitem__(self, key):
        r, c = key
        i = self.rows.index(r) if isinstance(r, str) else r
        j = self.columns.index(c) if isinstance(c, str) else c
        return self.values[i, j]

    def area(self, name):
        """The rows x columns matrix of one area."""
        if self.areas is None:
            raise ValueError("this table was computed without areas")
        return self.areas[:, :, self.area_names.index(name)]

    def nearest(self, k=3):
        """[(expression, rank, neighbour, similarity)]: the k most similar columns of each row, never
        the row itself (``fuzzyface similarity --nearest K``)."""
        out = []
        idx = ffi.new("size_t[]", max(k, 1))
        for i, name in enumerate(self.rows):
            row = np.ascontiguousarray(self.values[i])
            excl = self._self[i] if self._self[i] >= 0 else ffi.cast("size_t", -1)
            m = lib.fface_similarity_nearest(ffi.from_buffer("double[]", row), len(row), k, excl, idx)
            out += [(name, r + 1, self.columns[idx[r]], row[idx[r]]) for r in range(m)]
        return out

    def to_csv(self, precision=4):
        """The matrix as ``fuzzyface similarity`` writes it: an empty corner cell, the column names,
        then one row per expression, values with `precision` decimals."""
        lines = ["," + ",".join(_csv_name(c) for c in self.columns)]
        for name, row in zip(self.rows, self.values):
            lines.append(",".join([_csv_name(name)] + [format_number(x, precision) for x in row]))
        return "\n".join(lines) + "\n"

    def areas_csv(self, precision=4):
        """``fuzzyface similarity --areas``: one line per pair, overall then each area."""
        if self.areas is None:
            raise ValueError("this table was computed without areas")
        lines = [",".join(["expression", "other", "similarity"] + [_csv_name(a) for a in self.area_names])]
        for i, r in enumerate(self.rows):
            for j, c in enumerate(self.columns):
                cells = [_csv_name(r), _csv_name(c), format_number(self.values[i, j], precision)]
                lines.append(",".join(cells + [format_number(x, precision) for x in self.areas[i, j]]))
        return "\n".join(lines) + "\n"

    def to_frame(self):
        """A pandas DataFrame (rows x columns, labelled by the names); pandas must be installed."""
        import pandas as pd
        return pd.DataFrame(self.values, index=pd.Index(self.rows, name="expression"), columns=self.columns)

    def __repr__(self):
        return "<SimilarityTable %dx%d, %s / %s%s>" % (self.values.shape[0], self.values.shape[1], self.measure,
                                                       self.owa, ", areas" if self.areas is not None else "")


def _csv_name(name):
    if any(ch in name for ch in ',"\r\n'):
        return '"' + name.replace('"', '""') + '"'
    return name


def _library_of(x):
    if x is None:
        return Library.load()
    if isinstance(x, Library):
        return x
    if isinstance(x, (str, os.PathLike)):
        return Library.load(x)
    return None


def _model(libs, profile, model):
    """A Similarity from keyword options, or from a profile with the options that override it."""
    if profile is None:
        return Similarity(*libs, **model)
    from .profile import Profile
    return Profile.of(profile).with_overrides(**model).similarity(*libs)


def similarity(a=None, b=None, *, rows=None, columns=None, areas=False, area_map="masking", threads=0, fill="auto",
               profile=None, **model):
    """Similarity as ``fuzzyface similarity`` computes it.

    * ``similarity()``: the bundled library against itself with the paper's model (the command's
      ``--profile paper``; ``profile="default"`` gives the command's fitted default table);
    * ``similarity(lib)``, ``similarity(lib, lib2)``: libraries (Library objects or paths); rows /
      columns restrict to lists of names;
    * ``similarity(e1, e2)``: two expressions, a number (``areas=True``: a dict per area); with
      ranges="library" the ranges are those of the libraries the expressions belong to.

    Tables are :class:`SimilarityTable` (with ``areas=True`` also per area). The model options
    (measure, owa, ranges, divisor, keep_neutral, keep_unused, unused_faps, truncate) are those of
    :class:`Similarity`; fill (auto, on, off) fills libraries of different conventions as the
    command's ``--fill`` does (:meth:`Library.filled`); ``profile`` (a :class:`Profile`, a bundled
    name or a file) takes the whole model from a profile, as ``--profile``, with measure, owa, ranges
    and divisor overriding it.
    """
    if isinstance(a, Expression) and isinstance(b, Expression):
        owners = []
        for e in (a, b):
            if e._owner is not None and not any(o is e._owner for o in owners):
                owners.append(e._owner)
        standalone = [e for e in (a, b) if e._owner is None]
        if standalone:
            holder = Library()
            for e in standalone:
                if e.name not in holder:
                    holder.add(e)
            owners.append(holder)
        sim = _model(owners, profile, model)
        return sim.areas(a, b, area_map) if areas else sim(a, b)
    lib1 = _library_of(a)
    lib2 = _library_of(b) if b is not None else None
    if lib1 is None or (b is not None and lib2 is None):
        raise TypeError("similarity() takes two expressions, or up to two libraries (objects or paths)")
    if fill != "off" and (lib2 is not None or fill == "on"):
        lib1, lib2 = lib1.filled(lib2, fill), (lib2.filled(lib1, fill) if lib2 is not None else None)
    libs = (lib1,) if lib2 is None else (lib1, lib2)
    sim = _model(libs, profile, model)
    row_exprs = [lib1[n] for n in rows] if rows else list(lib1)
    col_lib = lib2 if lib2 is not None else lib1
    col_exprs = [col_lib[n] for n in columns] if columns else list(col_lib)
    return sim.matrix(row_exprs, col_exprs, areas=area_map if areas else None, threads=threads)
