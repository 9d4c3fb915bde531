#!/usr/bin/python3
# A generated study run end to end in headless Chromium (Debian's chromium + chromium-driver, driven by
# python3-selenium): scripted participants with fixed answers go through consent, instructions,
# practice and every block; the CSV each one saves (jsPsych localSave) is checked, `fuzzyface study
# results` is run on them and its tables are compared with counts made here from the answers, and
# with scipy's beta quantiles for the intervals. Screenshots of each task kind are checked by size
# and content against tests/web/goldens.json (looked at by a person, see docs/study.md).
# Usage: study_browser.py FUZZYFACE SRC OUTDIR. Exit 77 (skip) only when Chromium cannot start.
# SPDX-License-Identifier: GPL-3.0-or-later
import csv
import json
import os
import shutil
import subprocess
import sys
import time

from webbrowser_common import Browser, BrowserUnavailable, check_screenshot, load_goldens

FF, SRC, OUT = sys.argv[1], sys.argv[2], sys.argv[3]
SPEC = os.path.join(SRC, "datasets/examples/study-paper.xml")
STUDY = os.path.join(OUT, "study")
DOWNLOADS = os.path.join(OUT, "downloads")

# The answers of three scripted participants, by trial id: (answer, confidence) for felt-fake.
# P2 fails the recognition check and must be dropped.
ANSWERS = {
    "P0": {"practice:1": "anger",
           "recognition:1": "joy", "recognition:2": "disgust", "recognition:3": "sadness",
           "recognition:4": "joy", "recognition:5": "surprise", "recognition:6": "surprise",
           "deception:1": ("fake", 5), "deception:2": ("fake", 6), "deception:3": ("felt", 4),
           "deception:4": ("fake", 3), "deception:5": ("fake", 7),
           "similarity:1": "5", "similarity:2": "2", "similarity:3": "6", "similarity:4": "3", "similarity:5": "7",
           "naturalness:1": "4", "naturalness:2": "6", "naturalness:3": "2"},
    "P1": {"practice:1": "other",
           "recognition:1": "joy", "recognition:2": "contempt", "recognition:3": "fear",
           "recognition:4": "sadness", "recognition:5": "fear", "recognition:6": "surprise",
           "deception:1": ("felt", 2), "deception:2": ("fake", 7), "deception:3": ("felt", 6),
           "deception:4": ("felt", 5), "deception:5": ("fake", 1),
           "similarity:1": "4", "similarity:2": "1", "similarity:3": "7", "similarity:4": "2", "similarity:5": "7",
           "naturalness:1": "3", "naturalness:2": "7", "naturalness:3": "2"},
    "P2": {"practice:1": "joy",
           "recognition:1": "other", "recognition:2": "other", "recognition:3": "other",
           "recognition:4": "other", "recognition:5": "other", "recognition:6": "joy",
           "deception:1": ("felt", 1), "deception:2": ("felt", 1), "deception:3": ("felt", 1),
           "deception:4": ("felt", 1), "deception:5": ("fake", 1),
           "similarity:1": "1", "similarity:2": "1", "similarity:3": "1", "similarity:4": "1", "similarity:5": "7",
           "naturalness:1": "1", "naturalness:2": "1", "naturalness:3": "2"},
}
ORDERS = {"P0": 0, "P1": 5, "P2": 2}

# What the spec's stimuli are (from stimuli-paper.xml, by hand): the label each one shows on its
# surface and whether it is felt or faked (docs/study.md's defaults).
EXPECTED = {"figure5": "joy", "figure6-inhibited-contempt": "contempt", "figure6-fake-sadness": "sadness",
            "sadness-with-smile": "sadness", "fake-fear": "fear"}
TRUTH = {"figure5": "fake", "fake-joy": "fake", "sadness-with-smile": "felt", "figure6-inhibited-contempt": "felt"}
LABEL_ITEMS = ["figure5", "figure6-inhibited-contempt", "figure6-fake-sadness", "sadness-with-smile", "fake-fear"]
FELTFAKE_ITEMS = ["figure5", "fake-joy", "sadness-with-smile", "figure6-inhibited-contempt"]
PAIRS = [("masked-anger-joy", "masked-sadness-joy"), ("masked-anger-joy", "masked-joy-anger"),
         ("masked-sadness-joy", "masked-joy-sadness"), ("fake-joy", "figure5")]
NATURAL_ITEMS = ["figure5", "fake-joy"]
LABELS = ["anger", "disgust", "fear", "joy", "sadness", "surprise", "contempt", "other"]


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def run(*args, expect=0):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != expect:
        fail("%s: exit %d (expected %d)\n%s%s" % (" ".join(args), p.returncode, expect, p.stdout, p.stderr))
    return p


def participant(browser, pid, shots, study=None, answers=None, order=None, name=None):
    """Go through the study as participant pid; returns the saved CSV's path."""
    study, answers = study or STUDY, answers or ANSWERS[pid]
    order = ORDERS[pid] if order is None else order
    url = "file://%s/index.html?participant=%s&order=%d" % (study, pid, order)
    b = browser
    b.open(url)
    last = None
    while True:
        state = b.wait_step(last)
        last = state["step"]
        part, trial = state["part"], state["trial"]
        if part == "saved":
            break
        if part == "consent":
            b.shot_once(shots, "consent")
            b.click_button("I agree")
        elif part == "instructions":
            b.shot_once(shots, "instructions")
            b.finish_instructions()
        elif part in ("practice-intro", "practice-end", "block-intro"):
            b.click_only_button()
        elif part == "end":
            b.click_only_button()
            b.wait_saved()
            break
        elif part == "label":
            b.wait_media()
            b.shot_once(shots, "check" if trial == "recognition:6" else "label")
            b.click_button(answers[trial].capitalize())
        elif part == "felt-fake":
            b.wait_media()
            b.shot_once(shots, "felt-fake")
            b.click_button(answers[trial][0].capitalize())
        elif part == "confidence":
            b.shot_once(shots, "confidence")
            b.likert(answers[trial][1] - 1)
        elif part == "slider":
            b.wait_media()
            b.shot_once(shots, "check-slider" if trial == "sim:3" else "slider")
            b.slider(answers[trial])
        elif part == "rating":
            b.wait_media()
            b.shot_once(shots, "similarity" if trial.startswith("similarity") and trial != "similarity:5" else
                        "naturalness" if trial != "naturalness:3" and trial.startswith("naturalness") else "check-rating")
            b.click_button(answers[trial])
        else:
            fail("unexpected screen part=%r trial=%r" % (part, trial))
    name = "fuzzyface-%s-%s.csv" % (name or "paper-figures-perception", pid)
    path = os.path.join(DOWNLOADS, name)
    for _ in range(100):
        if os.path.exists(path) and os.path.getsize(path) > 0:
            return path
        time.sleep(0.1)
    fail("%s: the CSV was not saved (%s)" % (pid, path))


def check_csv(path, pid):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    trials = [r for r in rows if r.get("ff_trial")]
    if len(trials) != 20:
        fail("%s: %d trial rows, expected 20" % (path, len(trials)))
    for r in trials:
        if r["ff_participant"] != pid or r["ff_order"] != str(ORDERS[pid]):
            fail("%s: participant/order %s/%s" % (path, r["ff_participant"], r["ff_order"]))
        want = ANSWERS[pid][r["ff_trial"]]
        if isinstance(want, tuple):
            if r["ff_answer"] != want[0] or r["ff_confidence"] != str(want[1]):
                fail("%s: %s answered %s/%s, scripted %s" % (path, r["ff_trial"], r["ff_answer"], r["ff_confidence"], want))
        elif r["ff_answer"] != want:
            fail("%s: %s answered %s, scripted %s" % (path, r["ff_trial"], r["ff_answer"], want))
    if trials[0]["ff_trial"] != "practice:1":
        fail("%s: the practice trial is not first" % path)
    consent = [r for r in rows if r.get("ff_consent")]
    if not consent or consent[0]["ff_consent"] != "yes":
        fail("%s: no consent row" % path)
    return rows


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def close(a, b, tol=1e-5):
    return abs(float(a) - float(b)) <= tol * max(1.0, abs(float(b)))


def check_results(res):
    """The tables against counts made here from the answers of the kept participants P0, P1."""
    from scipy.stats import beta, t as student
    kept = ["P0", "P1"]
    labels = {r["stimulus"]: r for r in read_table(os.path.join(res, "labels.csv"))}
    for i, stim in enumerate(LABEL_ITEMS):
        row = labels[stim]
        if row["expected"] != EXPECTED[stim] or row["n"] != "2":
            fail("labels.csv %s: %s" % (stim, row))
        for lab in LABELS:
            n = sum(ANSWERS[p]["recognition:%d" % (i + 1)] == lab for p in kept)
            if int(row[lab]) != n:
                fail("labels.csv %s %s: %s, counted %d" % (stim, lab, row[lab], n))
    conf = {r["expected"]: r for r in read_table(os.path.join(res, "confusion.csv"))}
    for exp in set(EXPECTED.values()):
        for lab in LABELS:
            n = sum(ANSWERS[p]["recognition:%d" % (i + 1)] == lab
                    for p in kept for i, s in enumerate(LABEL_ITEMS) if EXPECTED[s] == exp)
            if int(conf[exp][lab]) != n:
                fail("confusion.csv %s/%s: %s, counted %d" % (exp, lab, conf[exp][lab], n))
    ff = {r["stimulus"]: r for r in read_table(os.path.join(res, "feltfake.csv"))}
    total_k = 0
    for i, stim in enumerate(FELTFAKE_ITEMS):
        k = sum(ANSWERS[p]["deception:%d" % (i + 1)][0] == TRUTH[stim] for p in kept)
        total_k += k
        row = ff[stim]
        if row["truth"] != TRUTH[stim] or int(row["correct"]) != k or row["n"] != "2":
            fail("feltfake.csv %s: %s, counted %d of 2" % (stim, row, k))
    n = 2 * len(FELTFAKE_ITEMS)
    lo = 0.0 if total_k == 0 else beta.ppf(0.025, total_k, n - total_k + 1)
    hi = 1.0 if total_k == n else beta.ppf(0.975, total_k + 1, n - total_k)
    row = ff["all"]
    if int(row["correct"]) != total_k or not close(row["ci_low"], lo) or not close(row["ci_high"], hi):
        fail("feltfake.csv all: %s; expected %d/%d in [%g, %g]" % (row, total_k, n, lo, hi))
    sim = {(r["a"], r["b"]): float(r["similarity"]) for r in read_table(os.path.join(res, "similarity.csv"))}
    for i, pair in enumerate(PAIRS):
        mean = sum(int(ANSWERS[p]["similarity:%d" % (i + 1)]) for p in kept) / 2
        if not close(sim[pair], (mean - 1) / 6, 1e-12):
            fail("similarity.csv %s: %g, expected %g" % (pair, sim[pair], (mean - 1) / 6))
    ratings = [r for r in read_table(os.path.join(res, "ratings.csv")) if r["task"] == "naturalness"]
    for i, stim in enumerate(NATURAL_ITEMS):
        v = [int(ANSWERS[p]["naturalness:%d" % (i + 1)]) for p in kept]
        mean = sum(v) / 2
        sd = abs(v[0] - v[1]) / 2 ** 0.5
        h = student.ppf(0.975, 1) * sd / 2 ** 0.5
        row = [r for r in ratings if r["a"] == stim][0]
        if not close(row["mean"], mean) or not close(row["ci_low"], mean - h) or not close(row["ci_high"], mean + h):
            fail("ratings.csv %s: %s; expected mean %g -+ %g" % (stim, row, mean, h))
    parts = {r["participant"]: r for r in read_table(os.path.join(res, "participants.csv"))}
    if parts["P2"]["kept"] != "no" or parts["P0"]["kept"] != "yes" or parts["P1"]["kept"] != "yes":
        fail("participants.csv: %s" % parts)


SLIDER_SPEC = """<study name="slider-check" stimuli="%s" seed="3" orders="2" media="picture">
  <consent><p>A check of the slider scale.</p></consent>
  <instructions><page><p>Move the slider.</p></page></instructions>
  <block name="sim" task="similarity" scale="slider">
    <pair a="figure5" b="fake-joy"/><pair a="fake-fear" b="figure5"/><attention answer="100"/>
  </block>
</study>
"""
SLIDER_ANSWERS = {"sim:1": 30, "sim:2": 80, "sim:3": 100}


def slider_study(browser, shots):
    """A similarity block on the slider (0..100): its answers, and their scaling to [0, 1] for fit."""
    spec = os.path.join(OUT, "slider.xml")
    with open(spec, "w") as f:
        f.write(SLIDER_SPEC % os.path.join(SRC, "datasets/examples/stimuli-paper.xml"))
    study = os.path.join(OUT, "slider-study")
    run(FF, "study", spec, "-o", study, "--size", "256x256", "--quiet")
    path = participant(browser, "S0", shots, study, SLIDER_ANSWERS, 1, "slider-check")
    with open(path, newline="") as f:
        got = {r["ff_trial"]: r["ff_answer"] for r in csv.DictReader(f) if r.get("ff_trial")}
    if got != {k: str(v) for k, v in SLIDER_ANSWERS.items()}:
        fail("%s: slider answers %s, given %s" % (path, got, SLIDER_ANSWERS))
    res = os.path.join(OUT, "slider-results")
    run(FF, "study", "results", path, "--study", study, "-o", res)
    sim = {(r["a"], r["b"]): float(r["similarity"]) for r in read_table(os.path.join(res, "similarity.csv"))}
    if sim != {("figure5", "fake-joy"): 0.3, ("fake-fear", "figure5"): 0.8}:
        fail("slider similarity.csv: %s" % sim)


PLAYER_SPEC = """<study name="player-check" stimuli="%s" seed="4" orders="1" media="player">
  <consent><p>A check of the face player as study media.</p></consent>
  <instructions><page><p>Rate the faces.</p></page></instructions>
  <block name="nat" task="naturalness" shuffle="false">
    <item stimulus="figure5"/><item stimulus="fake-joy"/>
  </block>
</study>
"""
PLAYER_ANSWERS = {"nat:1": "3", "nat:2": "6"}


def player_study(browser, shots):
    """media="player": the faces drawn in the page by the face player from the stimuli's .fap files
    (no video), playing by themselves; the answers recorded as with any other media."""
    spec = os.path.join(OUT, "player.xml")
    with open(spec, "w") as f:
        f.write(PLAYER_SPEC % os.path.join(SRC, "datasets/examples/stimuli-paper.xml"))
    study = os.path.join(OUT, "player-study")
    run(FF, "study", spec, "-o", study, "--size", "256x256", "--gain", "2", "--quiet")
    if any(n.endswith((".mp4", ".png")) for n in os.listdir(os.path.join(study, "stimuli"))):
        fail("a player study has video or picture files")
    b = browser
    b.open("file://%s/index.html?participant=Q0" % study)
    last = None
    while True:
        state = b.wait_step(last)
        last = state["step"]
        if state["part"] == "consent":
            b.click_button("I agree")
        elif state["part"] == "instructions":
            b.finish_instructions()
        elif state["part"] in ("block-intro",):
            b.click_only_button()
        elif state["part"] == "rating":
            b.wait_media()
            # the face plays: its mouth moves away from its first look (polled: on a loaded machine
            # the browser may draw no new frame for a while, so a fixed 0.6 s wait was flaky)
            look = "return [...document.querySelectorAll('.ff-player path')].map(p => p.getAttribute('d')).join()"
            d0 = b.js(look)
            try:
                b.wait(lambda: b.js(look) != d0, "the face to move")
            except AssertionError:
                fail("the face player does not play (%s)" % state["trial"])
            b.shot_once(shots, "player-face")
            b.click_button(PLAYER_ANSWERS[state["trial"]])
        elif state["part"] == "end":
            b.click_only_button()
            b.wait_saved()
            break
    path = os.path.join(DOWNLOADS, "fuzzyface-player-check-Q0.csv")
    for _ in range(100):
        if os.path.exists(path) and os.path.getsize(path) > 0:
            break
        time.sleep(0.1)
    with open(path, newline="") as f:
        got = {r["ff_trial"]: r["ff_answer"] for r in csv.DictReader(f) if r.get("ff_trial")}
    if got != PLAYER_ANSWERS:
        fail("%s: answers %s, given %s" % (path, got, PLAYER_ANSWERS))


def main():
    if os.path.exists(OUT):
        shutil.rmtree(OUT)
    os.makedirs(DOWNLOADS)
    t0 = time.time()
    run(FF, "study", SPEC, "-o", STUDY, "--gain", "2", "--size", "256x256", "--quiet")
    t_build = time.time() - t0
    try:
        browser = Browser(DOWNLOADS)
    except BrowserUnavailable as e:
        print("SKIP: Chromium cannot start here: %s" % e)
        sys.exit(77)
    shots = {}
    goldens = load_goldens(os.path.join(SRC, "tests/web/goldens.json"))
    try:
        t1 = time.time()
        paths = {pid: participant(browser, pid, shots) for pid in ANSWERS}
        t_run = time.time() - t1
        slider_study(browser, shots)
        player_study(browser, shots)
        for name, png in shots.items():
            check_screenshot(png, goldens["study"].get(name, {}), name)
    finally:
        browser.quit()
    for pid, path in paths.items():
        check_csv(path, pid)
        shutil.copy(path, os.path.join(STUDY, "data"))
    res = os.path.join(OUT, "results")
    data = [os.path.join(STUDY, "data", os.path.basename(p)) for p in sorted(paths.values())]
    run(FF, "study", "results", *data, "-o", res)
    check_results(res)
    with open(os.path.join(OUT, "figures.json"), "w") as f:
        json.dump({"build_seconds": round(t_build, 2), "three_participants_seconds": round(t_run, 2),
                   "screenshots": sorted(shots.values())}, f, indent=1)
    print("study built in %.1f s, three participants in %.1f s; screenshots in %s" % (t_build, t_run, OUT))


main()
