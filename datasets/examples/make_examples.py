#!/usr/bin/env python3
# Writes the example .fap animations of this folder (authored for fuzzyface, not taken from any
# corpus). Run from anywhere: python3 datasets/examples/make_examples.py
# SPDX-License-Identifier: GPL-3.0-or-later
"""Example FAP animations.

smile.fap     2 s at 25 fps: a smile (lip corners up and out, cheeks lifted, lower lids up) with
              the brows raised; onset 0.4 s, apex 0.8 s, offset 0.8 s. Integer values, 68 flags.
nod-greta.fap 0.4 s at 25 fps in the Greta 2.0 layout (69 flags) with decimal values: a head
              nod (head_pitch) while the eyes look down.
visemes.fap   5 frames at 10 fps using the high-level FAP 1 (viseme) and FAP 2 (expression)
              token groups next to open_jaw.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def envelope(t, onset, apex, offset):
    """0 -> 1 over onset (cosine ease), 1 during apex, 1 -> 0 over offset."""
    if t < onset:
        return 0.5 - 0.5 * math.cos(math.pi * t / onset)
    t -= onset
    if t < apex:
        return 1.0
    t -= apex
    if t < offset:
        return 0.5 + 0.5 * math.cos(math.pi * t / offset)
    return 0.0


def mask_line(values, nflags=68):
    return " ".join("1" if k in values else "0" for k in range(1, nflags + 1))


def values_line(number, values, fmt):
    return " ".join([str(number)] + [fmt(values[k]) for k in sorted(values)])


def write(name, header, frames, nflags=68, fmt=lambda v: str(int(round(v))), comment=None):
    with open(os.path.join(HERE, name), "w", newline="\n") as fp:
        if comment:
            fp.write("# %s\n" % comment)
        fp.write("2.1 %s %d\n" % (header, len(frames)))
        for number, values in enumerate(frames):
            fp.write(mask_line(values, nflags) + "\n")
            fp.write(values_line(number, values, fmt) + "\n")


# Apex values in FAPU, within the ranges of the 2007 Greta library (MODEL.md section 6).
SMILE_APEX = {
    12: 150, 13: 150,     # raise_l/r_cornerlip (MNS)
    6: 60, 7: 60,         # stretch_l/r_cornerlip (MW)
    59: 160, 60: 160,     # raise_l/r_cornerlip_o (MNS)
    53: 40, 54: 40,       # stretch_l/r_cornerlip_o (MW)
    41: 80, 42: 80,       # lift_l/r_cheek (ENS)
    21: 60, 22: 60,       # close_b_l/r_eyelid (IRISD): the lower lids rise
    31: 90, 32: 90,       # raise_l/r_i_eyebrow (ENS)
    33: 120, 34: 120,     # raise_l/r_m_eyebrow (ENS)
    35: 60, 36: 60,       # raise_l/r_o_eyebrow (ENS)
}


def smile():
    fps, n = 25, 50
    frames = []
    for i in range(n):
        e = envelope(i / fps, 0.4, 0.8, 0.8)
        frames.append({k: v * e for k, v in SMILE_APEX.items()})
    write("smile.fap", "smile with raised brows %d" % fps, frames,
          comment="fuzzyface example: 2 s smile with raised brows (datasets/examples/make_examples.py)")


def nod():
    fps, n = 25, 10
    frames = []
    for i in range(n):
        s = math.sin(math.pi * i / (n - 1))
        frames.append({48: 12000.5 * s, 25: 1500.25 * s, 26: 1500.25 * s})
    write("nod-greta.fap", "nod.fap %d" % fps, frames, nflags=69, fmt=lambda v: "%.2f" % v)


def visemes():
    # FAP 1: viseme_select1 viseme_select2 viseme_blend viseme_def; FAP 2: expression_select1
    # expression_intensity1 expression_select2 expression_intensity2 init_face expression_def.
    rows = [
        (None, None, 0),
        ((1, 4, 0, 0), None, 120),
        ((4, 10, 32, 0), (1, 63, 0, 0, 0, 0), 310),
        ((10, 10, 63, 0), (1, 40, 3, 20, 0, 0), 200),
        (None, (1, 10, 0, 0, 0, 0), 0),
    ]
    with open(os.path.join(HERE, "visemes.fap"), "w", newline="\n") as fp:
        fp.write("2.1 visemes and expressions 10 %d\n" % len(rows))
        for number, (vis, expr, jaw) in enumerate(rows):
            flags = {3}
            if vis:
                flags.add(1)
            if expr:
                flags.add(2)
            fp.write(mask_line(flags) + "\n")
            tokens = [str(number)]
            tokens += [str(x) for x in vis or ()]
            tokens += [str(x) for x in expr or ()]
            tokens.append(str(jaw))
            fp.write(" ".join(tokens) + "\n")


if __name__ == "__main__":
    smile()
    nod()
    visemes()
