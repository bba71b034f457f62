#!/usr/bin/env python3
"""Checks a picture docs/tools/plot-lips.py drew against the stream and timing it was drawn from.

    python3 check_lips_svg.py PICTURE.svg STREAM.fap TIMING.txt

The oracle is read here, independently of the script: the frames whose mask animates FAP 3, 4,
5, 6, 16 and 17 and their values, and the timing's labels. The picture must be well-formed XML
with the four panels (jaw, closure, width, protrusion), one line per curve with one point per
frame that carries its FAPs, each point on linear axes (x rising with the frame, y falling
with the value, to the drawing's 0.01 px); the closure margin line in the closure panel; the syllable labels of
the timing in order; a pause band per pause of the timing; and a time axis in seconds.
"""

import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"
PAUSES = {"", "sil", "sp", "pau", "_"}


def fail(message):
    print(f"check_lips_svg: {message}", file=sys.stderr)
    sys.exit(1)


def stream_values(path):
    """{fap: {frame: value}} for the low-level FAPs of an ASCII .fap without comments."""
    lines = [line.split() for line in open(path, encoding="utf-8").read().splitlines()
             if line.strip()]
    values = {}
    for mask, data in zip(lines[1::2], lines[2::2]):
        frame, fields = int(data[0]), data[1:]
        i = 0
        for fap, bit in enumerate(mask[:68], 1):
            if bit != "1":
                continue
            width = {1: 4, 2: 6}.get(fap, 1)
            if width == 1:
                values.setdefault(fap, {})[frame] = float(fields[i])
            i += width
    return float(lines[0][-2]), values


def points(polyline):
    return [tuple(float(c) for c in p.split(",")) for p in polyline.get("points").split()]


def main(picture, stream, timing):
    try:
        root = ET.parse(picture).getroot()
    except ET.ParseError as e:
        fail(f"{picture} is not well-formed XML: {e}")
    if root.tag != SVG + "svg":
        fail(f"the root element is {root.tag}, not an SVG")
    fps, values = stream_values(stream)
    groups = {g.get("id"): g for g in root.iter(SVG + "g") if g.get("id")}

    def closure():
        f3, f4, f5 = values.get(3, {}), values.get(4, {}), values.get(5, {})
        return {k: f4[k] + f5[k] - f3[k] for k in f3 if k in f4 and k in f5}

    expected = {
        "panel-jaw": [values.get(3, {})],
        "panel-closure": [closure()],
        "panel-width": [values.get(6, {})],
        "panel-protrusion": [values.get(17, {}), values.get(16, {})],
    }
    for pid, curves in expected.items():
        if pid not in groups:
            fail(f"no panel {pid}")
        lines = [p for p in groups[pid].iter(SVG + "polyline") if p.get("class") == "track"]
        if len(lines) != len(curves):
            fail(f"{pid} has {len(lines)} curves, expected {len(curves)}")
        for line, curve in zip(lines, curves):
            pts = points(line)
            if len(pts) != len(curve):
                fail(f"{pid}: {len(pts)} points for {len(curve)} frames carrying the FAPs")
            frames = sorted(curve)
            # Time and value axes are linear: x rises with the frame, y falls with the value,
            # within the drawing's rounding to 0.01 px.
            for axis, key, coords, sign in (("time", lambda k: k, [x for x, _ in pts], 1),
                                            ("value", lambda k: curve[k], [y for _, y in pts],
                                             -1)):
                keys = [key(k) for k in frames]
                lo, hi = keys.index(min(keys)), keys.index(max(keys))
                if keys[hi] == keys[lo]:
                    continue
                slope = (coords[hi] - coords[lo]) / (keys[hi] - keys[lo])
                if slope * sign <= 0:
                    fail(f"{pid}: the {axis} axis runs the wrong way")
                for k, c, q in zip(frames, coords, keys):
                    if abs(c - (coords[lo] + slope * (q - keys[lo]))) > 0.02:
                        fail(f"{pid}: frame {k} is drawn at {c}, off the {axis} axis")
    if not any(l.get("class") == "margin" for l in groups["panel-closure"].iter(SVG + "line")):
        fail("no closure margin line in panel-closure")

    labels = [l.rstrip("\r").split("\t") for l in open(timing, encoding="utf-8")
              if l.strip()]
    syllables = [l[2].strip() for l in labels if len(l) > 2 and l[2].strip() not in PAUSES]
    pauses = [l for l in labels if len(l) < 3 or l[2].strip() in PAUSES]
    drawn = [t.text for t in root.iter(SVG + "text") if t.get("class") == "syllable"]
    if drawn != syllables:
        fail(f"syllable labels {drawn} differ from the timing's {syllables}")
    bands = [r for r in groups["panel-jaw"].iter(SVG + "rect") if r.get("class") == "pause"]
    if len(bands) < len(pauses):
        fail(f"{len(bands)} pause bands for the timing's {len(pauses)} pauses")
    axis = " ".join("".join(t.itertext()) for t in groups.get("time-axis", root).iter(SVG + "text"))
    if "time (s)" not in axis:
        fail("no time axis in seconds")
    units = " ".join("".join(t.itertext()) for t in root.iter(SVG + "text"))
    for unit in ("MNS/1024", "MW/1024"):
        if unit not in units:
            fail(f"no axis in {unit}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        fail("usage: check_lips_svg.py PICTURE.svg STREAM.fap TIMING.txt")
    sys.exit(main(*sys.argv[1:]))
