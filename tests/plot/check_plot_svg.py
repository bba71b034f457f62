#!/usr/bin/env python3
"""Checks a picture `fapgen plot` drew against the inputs it was drawn from.

    check_plot_svg.py SVG STREAM [--pw PW --timing TIMING] --panels 48,3,closure,1

Reads the stream (the ASCII .fap form), the annotation and the Audacity label timing itself and
checks what a reader of the picture relies on: the SVG parses, has no external references, the
preview's data- attributes, the panels in the order asked for, axis labels with units, a legend;
with the annotation, every PW's text (in the CJK font list) and (P,A) as written, one S mark per
stressed syllable and one F per falling-tone one (Cantonese tone 4), one peak marker per PW at
the frame of the highest FAP 48 value within the PW's span; without it, no PW marks at all.
Python 3 standard library only.
"""

import argparse
import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"
HIGH_LEVEL_FIELDS = {1: 4, 2: 6}
PAUSE_LABELS = {"", "sil", "sp", "pau", "_"}
# The stress lexicon's defaults (docs/pw-format.md, "Stress").
STRESS_LEXICON = ["最", "極", "极", "很", "非常"]
FALLING_TONES = "4"  # Jyutping tone 4 (docs/model.md)


def fail(message):
    print(f"check_plot_svg: {message}", file=sys.stderr)
    sys.exit(1)


def read_stream(path):
    """Returns (fps, {frame: head_pitch}) for the frames that animate FAP 48."""
    lines = [l for l in open(path, encoding="utf-8").read().split("\n")
             if l.strip() and not l.lstrip().startswith("#")]
    fps = float(lines[0].split()[-2])
    pitch = {}
    for mask_line, data_line in zip(lines[1::2], lines[2::2]):
        mask = mask_line.split()
        data = data_line.split()
        k = 1
        for fap in range(1, 69):
            if mask[fap - 1] != "1":
                continue
            if fap == 48:
                pitch[int(data[0])] = float(data[k])
            k += HIGH_LEVEL_FIELDS.get(fap, 1)
    return fps, pitch


def read_pw(path):
    """Returns [(text, P, A, [syllables])] with P and A as written."""
    out = []
    for line in open(path, encoding="utf-8"):
        line = line.split("#", 1)[0].split()
        if line:
            out.append((line[0], line[1], line[2], line[3:]))
    return out


def stressed(text, syllables):
    marks = [s.endswith("*") for s in syllables]
    if len(text) == len(syllables):
        for word in STRESS_LEXICON:
            at = text.find(word)
            while at >= 0:
                for i in range(at, at + len(word)):
                    marks[i] = True
                at = text.find(word, at + 1)
    return marks


def read_timing(path):
    """The non-pause labels' (start, end) in order."""
    out = []
    for line in open(path, encoding="utf-8"):
        parts = line.rstrip("\n").split("\t")
        if len(parts) >= 2 and (len(parts) < 3 or parts[2].strip() not in PAUSE_LABELS):
            out.append((float(parts[0]), float(parts[1])))
    return out


def peak_frame(pitch, fps, start, end):
    """The frame of the highest head_pitch in [start, end): the middle of the first run of
    equal maxima."""
    frames = [k for k in sorted(pitch) if start <= k / fps < end]
    if not frames:
        return None
    best = max(pitch[k] for k in frames)
    run = []
    for k in frames:
        if pitch[k] == best and (not run or k == run[-1] + 1):
            run.append(k)
        elif run:
            break
    return run[(len(run) - 1) // 2]


def texts(root, cls):
    return [e for e in root.iter(SVG + "text") if e.get("class") == cls]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("svg")
    ap.add_argument("stream")
    ap.add_argument("--pw")
    ap.add_argument("--timing")
    ap.add_argument("--panels", required=True)
    args = ap.parse_args()

    raw = open(args.svg, encoding="utf-8").read()
    try:
        root = ET.fromstring(raw)
    except ET.ParseError as e:
        fail(f"{args.svg} does not parse: {e}")
    if root.tag != SVG + "svg":
        fail(f"the root is {root.tag}, not an SVG element")
    for e in root.iter():
        for name, value in e.attrib.items():
            if name.endswith("href") or "url(" in value:
                fail(f"external reference {name}={value!r}")
    if "@import" in raw:
        fail("a CSS import")

    t0, t1 = float(root.get("data-time-start")), float(root.get("data-time-end"))
    left, right = float(root.get("data-plot-left")), float(root.get("data-plot-right"))
    if not (t1 > t0 and right > left):
        fail(f"time {t0}..{t1} s drawn over x {left}..{right}")
    x_of = lambda t: left + (right - left) * (t - t0) / (t1 - t0)

    panels = [g for g in root.iter(SVG + "g") if g.get("class") == "panel"]
    keys = [g.get("data-fap") for g in panels]
    if keys != args.panels.split(","):
        fail(f"panels {keys}, expected {args.panels.split(',')}")
    previous = 0
    for g in panels:
        top, bottom = float(g.get("data-top")), float(g.get("data-bottom"))
        if not previous <= top < bottom:
            fail(f"panel {g.get('data-fap')} spans {top}..{bottom} after {previous}")
        previous = bottom

    labels = " | ".join("".join(e.itertext()) for e in texts(root, "axis-label"))
    for unit in ["time (s)"] + (["face heights", "degrees"] if "48" in keys else []):
        if unit not in labels:
            fail(f"no axis label with '{unit}' among: {labels}")
    legend = [g for g in root.iter(SVG + "g") if g.get("class") == "legend"]
    if "48" in keys and (not legend or not list(legend[0].iter(SVG + "text"))):
        fail("no legend")

    pw_texts = texts(root, "pw")
    peaks = [c for c in root.iter(SVG + "circle") if c.get("class") == "peak"]
    s_marks = [g for g in root.iter(SVG + "g") if g.get("class") == "mark-s"]
    f_marks = [g for g in root.iter(SVG + "g") if g.get("class") == "mark-f"]
    if not args.pw:
        if pw_texts or peaks or s_marks or f_marks or texts(root, "pa"):
            fail("PW marks drawn without an annotation")
        print(f"{args.svg}: panels {','.join(keys)}, no PW marks")
        return

    words = read_pw(args.pw)
    if [e.text for e in pw_texts] != [w[0] for w in words]:
        fail(f"PW texts {[e.text for e in pw_texts]}, expected {[w[0] for w in words]}")
    for e in pw_texts:
        family = e.get("font-family") or ""
        if "Noto Sans CJK SC" not in family or not family.rstrip().endswith("sans-serif"):
            fail(f"PW text font-family {family!r} is not the CJK list")
    pa = [e.text for e in texts(root, "pa")]
    if pa != [f"({p},{a})" for _, p, a, _ in words]:
        fail(f"(P,A) labels {pa}")

    want_s = [s.rstrip("*") for text, _, _, syl in words
              for s, st in zip(syl, stressed(text, syl)) if st]
    want_f = [s.rstrip("*") for _, _, _, syl in words for s in syl
              if s.rstrip("*")[-1] in FALLING_TONES]
    got_s = [g.get("data-syllable") for g in s_marks]
    got_f = [g.get("data-syllable") for g in f_marks]
    if got_s != want_s:
        fail(f"S marks on {got_s}, expected {want_s}")
    if got_f != want_f:
        fail(f"F marks on {got_f}, expected {want_f}")
    for g in s_marks + f_marks:
        letter = "".join(g.itertext()).strip()
        if letter != ("S" if g in s_marks else "F"):
            fail(f"mark labelled {letter!r}")

    fps, pitch = read_stream(args.stream)
    times = read_timing(args.timing)
    if len(peaks) != len(words):
        fail(f"{len(peaks)} peak markers for {len(words)} PWs")
    i = 0
    for (text, _, _, syl), circle in zip(words, peaks):
        start, end = times[i][0], times[i + len(syl) - 1][1]
        i += len(syl)
        k = peak_frame(pitch, fps, start, end)
        x = float(circle.get("cx"))
        if k is None or abs(x - x_of(k / fps)) > 0.01:
            fail(f"{text}: peak marker at x {x}, the highest FAP 48 in {start}..{end} s is "
                 f"frame {k} at x {x_of(k / fps) if k is not None else None}")
    print(f"{args.svg}: panels {','.join(keys)}, {len(words)} PWs, {len(got_s)} S, "
          f"{len(got_f)} F, peaks at their frames")


if __name__ == "__main__":
    main()
