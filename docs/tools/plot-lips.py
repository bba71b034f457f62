#!/usr/bin/env python3
"""Draws the lip tracks of a fapgen stream as an SVG picture (docs/lips.md).

    python3 docs/tools/plot-lips.py STREAM.fap [--timing LABELS.txt] -o OUT.svg

Reads the ASCII .fap form fapgen writes (docs/fap-format.md: a header line, then a mask line
and a data line per frame; '#' comment lines and blank lines are skipped) and, optionally, the
utterance's Audacity label timing (start, end, label per line, tab-separated, seconds). Draws,
against time in seconds (frame k at k / fps):

  - the jaw opening, FAP 3 (MNS/1024);
  - the inner-lip closure FAP 4 + FAP 5 - FAP 3 (MNS/1024), with the closure margin: at or
    above it the lips meet however a player reads the lip FAPs;
  - the lip width, FAP 6 (MW/1024);
  - the lip protrusion, FAP 17 (upper lip) and FAP 16 (lower lip) (MNS/1024);

with the timing's syllables (boundaries and labels) and pauses (shaded). Each line joins the
frames that carry its FAPs, so frames that do not (the FAP 1 frames of --lips both) are bridged,
as a player that holds a FAP between the frames carrying it shows them. Python 3
standard library only; the same input gives the same bytes out.

Bad input stops the script with FILE:LINE:COL: error: expected ..., found ... (exit 1).
"""

import argparse
import math
import sys
from xml.sax.saxutils import escape

FAP_COUNT = 68
HIGH_LEVEL_FIELDS = {1: 4, 2: 6}  # FAP 1 (viseme) and FAP 2 (expression) in the 4- and 6-field form
PAUSE_LABELS = {"", "sil", "sp", "pau", "_", "_:", "_|", "SIL", "SP", "PAU", "h#"}


class InputError(Exception):
    pass


def fail(path, line, col, expected, found):
    raise InputError(f"{path}:{line}:{col}: error: expected {expected}, found {found}")


def tokens_with_columns(text):
    """The whitespace-separated tokens of a line with their 1-based columns."""
    out = []
    i = 0
    while i < len(text):
        if text[i] in " \t":
            i += 1
            continue
        j = i
        while j < len(text) and text[j] not in " \t":
            j += 1
        out.append((text[i:j], i + 1))
        i = j
    return out


def describe(token):
    return f"'{token}'" if token else "the end of the line"


def read_fap(path):
    """Returns (fps, frame count, {frame: {fap: value}}) for the low-level FAPs 3-68."""
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: error: cannot read the stream: {e}")
    rows = [(n + 1, line.rstrip("\r")) for n, line in enumerate(lines)]
    rows = [(n, line) for n, line in rows if line.strip() and not line.lstrip().startswith("#")]
    if not rows:
        fail(path, 1, 1, "a header 'VERSION NAME FPS NFRAMES'", "an empty file")
    n, header = rows[0]
    fields = tokens_with_columns(header)
    if len(fields) < 4:
        fail(path, n, len(header) + 1, "a header 'VERSION NAME FPS NFRAMES'",
             f"{len(fields)} fields")
    fps_text, fps_col = fields[-2]
    count_text, count_col = fields[-1]
    try:
        fps = float(fps_text)
    except ValueError:
        fps = float("nan")
    if not (fps >= 0.01 and fps <= 1000):
        fail(path, n, fps_col, "a frame rate from 0.01 to 1000 frames per second",
             describe(fps_text))
    if not count_text.isdigit():
        fail(path, n, count_col, "a frame count (a whole number)", describe(count_text))
    frames = {}
    body = rows[1:]
    if len(body) % 2:
        n, _ = body[-1]
        fail(path, n + 1, 1, "the data line of the mask line above", "the end of the file")
    previous = -1
    for i in range(0, len(body), 2):
        (mask_n, mask_line), (data_n, data_line) = body[i], body[i + 1]
        mask = tokens_with_columns(mask_line)
        if len(mask) not in (FAP_COUNT, FAP_COUNT + 1):
            fail(path, mask_n, 1, f"a mask of {FAP_COUNT} tokens", f"{len(mask)} tokens")
        for token, col in mask:
            if token not in ("0", "1"):
                fail(path, mask_n, col, "a mask token 0 or 1", describe(token))
        data = tokens_with_columns(data_line)
        if not data or not data[0][0].isdigit():
            token, col = data[0] if data else ("", 1)
            fail(path, data_n, col, "a frame number (a whole number from 0)", describe(token))
        frame = int(data[0][0])
        if frame <= previous:
            fail(path, data_n, data[0][1], f"a frame number after {previous}", str(frame))
        previous = frame
        values = {}
        k = 1
        for fap in range(1, FAP_COUNT + 1):
            if mask[fap - 1][0] != "1":
                continue
            width = HIGH_LEVEL_FIELDS.get(fap, 1)
            if k + width > len(data):
                fail(path, data_n, len(data_line) + 1, f"a value for FAP {fap}",
                     "the end of the line")
            if width == 1:
                token, col = data[k]
                try:
                    value = float(token)
                except ValueError:
                    value = float("nan")
                if not math.isfinite(value):
                    fail(path, data_n, col, f"a number for FAP {fap}", describe(token))
                values[fap] = value
            k += width
        if k != len(data):
            fail(path, data_n, data[k][1], "the end of the line (one value per masked FAP)",
                 describe(data[k][0]))
        frames[frame] = values
    return fps, int(count_text), frames


def read_timing(path):
    """Returns [(start, end, label)] of an Audacity label file, in seconds."""
    try:
        with open(path, encoding="utf-8-sig") as f:
            lines = f.read().split("\n")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: error: cannot read the timing: {e}")
    out = []
    for n, line in enumerate(lines, 1):
        line = line.rstrip("\r")
        if not line.strip():
            continue
        parts = line.split("\t")
        col = 1
        times = []
        for part in parts[:2]:
            try:
                times.append(float(part))
            except ValueError:
                fail(path, n, col, "a time in seconds", describe(part))
            col += len(part) + 1
        if len(times) < 2:
            fail(path, n, len(line) + 1, "'START<tab>END<tab>LABEL'", "the end of the line")
        start, end = times
        if not (math.isfinite(start) and math.isfinite(end)) or end < start:
            fail(path, n, len(parts[0]) + 2, f"an end time at or after {parts[0]}",
                 describe(parts[1]))
        label = parts[2].strip() if len(parts) > 2 else ""
        out.append((start, end, label))
    return out


def nice_step(span, count):
    """A step of 1, 2 or 5 times a power of ten giving about `count` intervals over `span`."""
    raw = span / max(count, 1)
    power = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if m * power >= raw:
            return m * power
    return 10 * power


def fmt(x):
    """Coordinates with at most two decimals, without trailing zeros (stable output)."""
    s = f"{x:.2f}".rstrip("0").rstrip(".")
    return "0" if s == "-0" else s


def tick_label(x, step):
    decimals = max(0, -int(math.floor(math.log10(step)))) if step < 1 else 0
    s = f"{x:.{decimals}f}"
    return "0" if float(s) == 0 else s.replace("-", "\u2212")


# Panels: id, title, unit, curves (legend, colour, dash, value of a frame's FAPs or None).
def closure(v):
    if 3 in v and 4 in v and 5 in v:
        return v[4] + v[5] - v[3]
    return None


PANELS = [
    ("jaw", "Jaw opening", "FAP 3, MNS/1024", [
        ("FAP 3 open_jaw", "#1f5fa8", None, lambda v: v.get(3)),
    ]),
    ("closure", "Inner-lip closure", "FAP 4 + FAP 5 \u2212 FAP 3, MNS/1024", [
        ("FAP 4 + FAP 5 \u2212 FAP 3 (lips meet at or above the margin)", "#b03020", None,
         closure),
    ]),
    ("width", "Lip width", "FAP 6, MW/1024", [
        ("FAP 6 stretch_l_cornerlip (+ wider, \u2212 rounded)", "#2f8a3a", None, lambda v: v.get(6)),
    ]),
    ("protrusion", "Lip protrusion", "FAPs 17 and 16, MNS/1024", [
        ("FAP 17 push_t_lip (upper lip forward)", "#7a3fa0", None, lambda v: v.get(17)),
        ("FAP 16 push_b_lip (lower lip; \u2212 under the teeth for f, v)", "#c07a10", "6 3",
         lambda v: v.get(16)),
    ]),
]


def draw(fps, count, frames, timing, margin, title):
    width, left, right = 1500, 78, 20
    top = 100 if timing else 50
    panel_h, gap = 150, 44
    plot_w = width - left - right
    bottom = 70
    height = top + len(PANELS) * panel_h + (len(PANELS) - 1) * gap + bottom
    end = max(count / fps, max((e for _, e, _ in timing), default=0.0))
    end = max(end, 1 / fps)

    def x_of(t):
        return left + plot_w * t / end

    out = []
    w = out.append
    w('<?xml version="1.0" encoding="UTF-8"?>')
    w(f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
      f'viewBox="0 0 {width} {height}" font-family="DejaVu Sans, Arial, sans-serif" '
      f'font-size="12">')
    w(f"<title>{escape(title)}</title>")
    w(f'<rect x="0" y="0" width="{width}" height="{height}" fill="#ffffff"/>')
    w(f'<text x="{left}" y="22" font-size="16" font-weight="bold">{escape(title)}</text>')

    syllables = [(s, e, lab) for s, e, lab in timing if lab not in PAUSE_LABELS]
    pauses = [(s, e) for s, e, lab in timing if lab in PAUSE_LABELS]
    # The gaps between labels are pauses too.
    ordered = sorted(timing)
    for (s0, e0, _), (s1, _, _) in zip(ordered, ordered[1:]):
        if s1 > e0:
            pauses.append((e0, s1))
    pauses.sort()
    plot_top = top
    plot_bottom = top + len(PANELS) * panel_h + (len(PANELS) - 1) * gap

    if timing:
        w('<g id="syllables">')
        for i, (s, e, lab) in enumerate(syllables):
            y = top - 48 if i % 2 == 0 else top - 32
            w(f'<text class="syllable" x="{fmt((x_of(s) + x_of(e)) / 2)}" y="{y}" '
              f'text-anchor="middle" font-size="12">{escape(lab)}</text>')
        w("</g>")

    for index, (pid, name, unit, curves) in enumerate(PANELS):
        y0 = top + index * (panel_h + gap)
        series = []
        for legend, colour, dash, value in curves:
            points = []
            for k in range(count):
                v = frames.get(k)
                points.append(None if v is None else value(v))
            series.append(points)
        values = [p for pts in series for p in pts if p is not None]
        lo, hi = (min(values), max(values)) if values else (0.0, 1.0)
        lo, hi = min(lo, 0.0), max(hi, 0.0)
        if pid == "closure":
            lo, hi = min(lo, margin), max(hi, margin)
        if hi - lo < 1:
            hi = lo + 1
        step = nice_step(hi - lo, 4)
        lo = math.floor(lo / step) * step
        hi = math.ceil(hi / step) * step

        def y_of(v, y0=y0, lo=lo, hi=hi):
            return y0 + panel_h * (hi - v) / (hi - lo)

        w(f'<g id="panel-{pid}" class="panel">')
        w(f'<text x="{left}" y="{y0 - 8}" font-size="13" font-weight="bold">{escape(name)}'
          f'<tspan dx="6" font-weight="normal" fill="#444444">({escape(unit)})</tspan></text>')
        for s, e in pauses:
            w(f'<rect class="pause" x="{fmt(x_of(s))}" y="{y0}" '
              f'width="{fmt(x_of(e) - x_of(s))}" height="{panel_h}" fill="#d8d8d8" '
              f'fill-opacity="0.6"/>')
        for s, e, _ in syllables:
            for t in (s, e):
                w(f'<line class="boundary" x1="{fmt(x_of(t))}" y1="{y0}" x2="{fmt(x_of(t))}" '
                  f'y2="{y0 + panel_h}" stroke="#9a9a9a" stroke-width="0.6" '
                  f'stroke-dasharray="2 2"/>')
        v = lo
        while v <= hi + step / 2:
            y = fmt(y_of(v))
            colour = "#555555" if abs(v) < step / 2 else "#e4e4e4"
            w(f'<line x1="{left}" y1="{y}" x2="{left + plot_w}" y2="{y}" stroke="{colour}" '
              f'stroke-width="{0.8 if abs(v) < step / 2 else 0.6}"/>')
            w(f'<text x="{left - 6}" y="{fmt(y_of(v) + 4)}" text-anchor="end">'
              f'{tick_label(v, step)}</text>')
            v += step
        if pid == "closure":
            y = fmt(y_of(margin))
            w(f'<line class="margin" x1="{left}" y1="{y}" x2="{left + plot_w}" y2="{y}" '
              f'stroke="#b03020" stroke-width="1" stroke-dasharray="8 4"/>')
        for (legend, colour, dash, _), points in zip(curves, series):
            # One line through the frames that carry the FAP: a player holds or interpolates a
            # FAP over the frames that do not.
            run = [f"{fmt(x_of(k / fps))},{fmt(y_of(p))}" for k, p in enumerate(points)
                   if p is not None]
            extra = f' stroke-dasharray="{dash}"' if dash else ""
            if run:
                w(f'<polyline class="track" fill="none" stroke="{colour}" stroke-width="1.6"'
                  f'{extra} points="{" ".join(run)}"/>')
        w(f'<rect x="{left}" y="{y0}" width="{plot_w}" height="{panel_h}" fill="none" '
          f'stroke="#333333" stroke-width="1"/>')
        # Legend, in a row on the panel's title line, right of the title.
        entries = [(legend, colour, dash) for legend, colour, dash, _ in curves]
        if pid == "closure":
            entries.append((f"closure margin {tick_label(margin, 1)}", "#b03020", "8 4"))
        if pauses and index == 0:
            entries.append(("pause (from the timing)", None, None))
        lx = left + 440
        ly = y0 - 8
        w('<g class="legend">')
        for legend, colour, dash in entries:
            if colour is None:
                w(f'<rect x="{lx}" y="{ly - 9}" width="26" height="11" fill="#d8d8d8"/>')
            else:
                extra = f' stroke-dasharray="{dash}"' if dash else ""
                w(f'<line x1="{lx}" y1="{ly - 4}" x2="{lx + 26}" y2="{ly - 4}" '
                  f'stroke="{colour}" stroke-width="1.6"{extra}/>')
            w(f'<text x="{lx + 32}" y="{ly}">{escape(legend)}</text>')
            lx += 32 + 7 * len(legend) + 24
        w("</g>")
        w("</g>")

    # The time axis, under the last panel.
    w('<g id="time-axis">')
    step = nice_step(end, 15)
    t = 0.0
    i = 0
    while t <= end + 1e-9:
        x = fmt(x_of(t))
        w(f'<line x1="{x}" y1="{plot_bottom}" x2="{x}" y2="{plot_bottom + 5}" stroke="#333333"/>')
        w(f'<text x="{x}" y="{plot_bottom + 19}" text-anchor="middle">'
          f'{tick_label(t, step)}</text>')
        i += 1
        t = i * step
    w(f'<text x="{left + plot_w / 2}" y="{plot_bottom + 40}" text-anchor="middle" '
      f'font-size="13">time (s); frame k at k / {tick_label(fps, 1)} s</text>')
    w("</g>")
    w("</svg>")
    return "\n".join(out) + "\n"


def main(argv):
    parser = argparse.ArgumentParser(description="Draws a fapgen stream's lip tracks as SVG.")
    parser.add_argument("stream", help="the .fap stream")
    parser.add_argument("--timing", help="the utterance's Audacity label timing")
    parser.add_argument("--margin", type=float, default=20.0,
                        help="the closure margin in MNS/1024 (lips.closure.margin; default 20)")
    parser.add_argument("--title", help="the picture's title (default: the stream's file name)")
    parser.add_argument("-o", "--output", required=True, help="the SVG to write")
    args = parser.parse_args(argv)
    try:
        fps, count, frames = read_fap(args.stream)
        timing = read_timing(args.timing) if args.timing else []
    except InputError as e:
        print(e, file=sys.stderr)
        return 1
    title = args.title or args.stream.replace("\\", "/").rsplit("/", 1)[-1]
    svg = draw(fps, count, frames, timing, args.margin, title)
    with open(args.output, "w", encoding="utf-8", newline="\n") as f:
        f.write(svg)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
