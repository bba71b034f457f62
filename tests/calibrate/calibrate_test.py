#!/usr/bin/env python3
"""Tests of `fapgen calibrate` from outside: the track formats read as their own definitions
say (checked through --dump-track and the JSON statistics), every malformed track a located
error with its code and nothing written, and round trips through `fapgen synth --model`: a
model synthesised over a generated utterance and calibrated back from the stream's FAP 48.

    calibrate_test.py CASE FAPGEN DATA_DIR WORK_DIR
"""

import json
import math
import os
import shutil
import subprocess
import sys
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
GAIN = 50000.0


def run(fapgen, *args, expect=0):
    p = subprocess.run([fapgen, *args], capture_output=True, text=True)
    if p.returncode != expect:
        sys.exit(f"fapgen {' '.join(args)}: exit {p.returncode}, expected {expect}\n"
                 f"stdout: {p.stdout[-2000:]}\nstderr: {p.stderr[-2000:]}")
    return p


def read_dump(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    assert lines[0] == "time,pitch_face_heights", lines[0]
    assert lines[-1] == "", "the dump ends in a newline"
    rows = []
    for line in lines[1:-1]:
        t, p = line.split(",")
        assert len(t.split(".")[1]) == 6, line
        if p:
            assert len(p.split(".")[1]) == 6, line
        rows.append((float(t), float(p) if p else None))
    return rows


def check(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)


# ------------------------------------------------------------------------------- formats

# The pitch of data/track.csv, face heights; None is a gap. The other formats hold the same
# track in their own units.
TRACK = [0.0, 0.001, -0.01, 0.02, 0.03, None, -0.02, 0.04, 0.05, 0.01, -0.005, 0.0, 0.002]
DEGREES = [0, 0.5, -1, 1.5, 2, None, -1.25, 2.5, 3, 0.75, -0.5, 0, 0.25]
RADIANS = TRACK  # OpenFace's pose_Rx of face 0
AU = [0, 50, -500, 1000, 1500, None, -1000, 2000, 2500, 500, -250, 0, 100]


def expected_face_heights(name):
    if name == "track.csv":
        return TRACK
    if name == "degrees.csv":
        return [None if d is None else d * math.pi / 180 * 1e5 / GAIN for d in DEGREES]
    if name == "openface.csv":
        return [None if r is None else r * 1e5 / GAIN for r in RADIANS]
    return [None if a is None else a / GAIN for a in AU]


def case_formats(fapgen, data, work):
    for name, fmt in [("track.csv", "track"), ("degrees.csv", "degrees"),
                      ("openface.csv", "openface"), ("track.fap", "fap")]:
        dump = os.path.join(work, name + ".dump.csv")
        p = run(fapgen, "calibrate", "--track", os.path.join(data, name), "--pw",
                os.path.join(data, "short.pw"), "--timing", os.path.join(data, "short.txt"),
                "--dump-track", dump, "--format", "json")
        report = json.loads(p.stdout)
        check(report["format"] == fmt, f"{name}: format {report['format']}, expected {fmt}")
        check(report["fps"] == 10, f"{name}: measured at {report['fps']} fps, expected 10")
        rows = read_dump(dump)
        want = expected_face_heights(name)
        check(len(rows) == len(want), f"{name}: {len(rows)} samples, expected {len(want)}")
        for k, ((t, y), w) in enumerate(zip(rows, want)):
            check(abs(t - k / 10) < 1e-9, f"{name}: sample {k} at {t} s")
            if w is None:
                check(y is None, f"{name}: sample {k} should be a gap, is {y}")
            else:
                check(y is not None and abs(y - w) <= 5e-7, f"{name}: sample {k} {y}, want {w}")
        # Per PW as analyze measures it: frames 2-5 and 6-9 (10 fps, syllables of 0.2 s),
        # the gap at frame 5 left out.
        for i, frames in enumerate([(2, 3, 4), (6, 7, 8, 9)]):
            values = [want[k] for k in frames]
            word = report["words"][i]
            check(word["frames"] == len(values), f"{name}: PW {i + 1} frames {word['frames']}")
            check(abs(word["lowest"] - max(values)) < 1e-6, f"{name}: PW {i + 1} lowest")
            check(abs(word["average"] - sum(values) / len(values)) < 1e-6,
                  f"{name}: PW {i + 1} average {word['average']}")
        # Two PWs: fewer than the minimum, so every point keeps the defaults, said on stderr.
        check(all(not pt["calibrated"] for pt in report["points"]), f"{name}: no point fitted")
        check("point-kept" in p.stderr or "keeps the base model" in p.stderr,
              f"{name}: the kept points are not noted: {p.stderr}")
    # Forcing the format: track.csv read as degrees lacks its pitch column.
    p = run(fapgen, "calibrate", "--track", os.path.join(data, "track.csv"), "--track-format",
            "degrees", "--pw", os.path.join(data, "short.pw"), "--timing",
            os.path.join(data, "short.txt"), expect=1)
    check(f"{os.path.join(data, 'track.csv')}:1:24: error: expected a column 'pitch'" in p.stderr,
          p.stderr)
    # The gain converts angles: at 100000 AU per face height, degrees give half as much.
    dump = os.path.join(work, "gain.dump.csv")
    run(fapgen, "calibrate", "--track", os.path.join(data, "degrees.csv"), "--gain", "100000",
        "--pw", os.path.join(data, "short.pw"), "--timing", os.path.join(data, "short.txt"),
        "--dump-track", dump)
    rows = read_dump(dump)
    check(abs(rows[8][1] - 3 * math.pi / 180) < 5e-7, f"--gain: {rows[8][1]}")
    print("formats: track, degrees, openface (face 0 of 2, a failed row a gap), fap; forced "
          "format; --gain")


# -------------------------------------------------------------------------------- errors

ERRORS = [
    # file, code (checked by track_test.cpp), line:column, exit
    ("err-number.csv", "track-number", "3:5", 1),
    ("err-backwards.csv", "track-time-order", "4:1", 1),
    ("err-empty.csv", "track-empty", "1:1", 1),
    ("err-no-samples.csv", "track-no-samples", "4:1", 1),
    ("err-short-row.csv", "track-cell", "3:4", 1),
    ("err-header.csv", "track-format", "1:1", 1),
    ("err-openface-column.csv", "track-column", "1:65", 1),
    ("err-openface-success.csv", "track-number", "3:20", 1),
]


def case_errors(fapgen, data, work):
    pw, timing = os.path.join(data, "short.pw"), os.path.join(data, "short.txt")
    for name, code, where, status in ERRORS:
        out = os.path.join(work, name + ".toml")
        dump = os.path.join(work, name + ".dump")
        path = os.path.join(data, name)
        p = run(fapgen, "calibrate", "--track", path, "--pw", pw, "--timing", timing, "-o", out,
                "--dump-track", dump, expect=status)
        check(f"{path}:{where}: error:" in p.stderr, f"{name}: expected {path}:{where}, got "
              f"{p.stderr}")
        check(not os.path.exists(out) and not os.path.exists(dump), f"{name}: output written")
    # Coverage: a track that stops before the speech ends, and one that runs 1.8 s past the
    # timing, both name the two files.
    for name in ["short-track.csv", "long-track.csv"]:
        path = os.path.join(data, name)
        out = os.path.join(work, name + ".toml")
        p = run(fapgen, "calibrate", "--track", path, "--pw", pw, "--timing", timing, "-o", out,
                expect=1)
        check("to cover" in p.stderr and path in p.stderr and timing in p.stderr,
              f"{name}: {p.stderr}")
        check(not os.path.exists(out), f"{name}: output written")
    # An --offset moves the timing's time 0 on the track: 0.1 s still covers, 1 s does not.
    run(fapgen, "calibrate", "--track", os.path.join(data, "track.csv"), "--offset", "0.1",
        "--pw", pw, "--timing", timing)
    run(fapgen, "calibrate", "--track", os.path.join(data, "track.csv"), "--offset", "1",
        "--pw", pw, "--timing", timing, expect=1)
    # I/O and usage: exit 2.
    p = run(fapgen, "calibrate", "--track", os.path.join(work, "missing.csv"), "--pw", pw,
            "--timing", timing, expect=2)
    p = run(fapgen, "calibrate", "--pw", pw, "--timing", timing, expect=2)
    p = run(fapgen, "calibrate", "--track", os.path.join(data, "track.csv"), "--track-format",
            "csv", "--pw", pw, expect=2)
    print(f"errors: {len(ERRORS)} malformed tracks located with their codes, 2 coverage "
          "errors naming both files, offsets, exit 2 for I/O and usage; nothing written")


def case_no_video(fapgen, data, work):
    p = run(fapgen, "calibrate", "--help")
    if "--video" not in p.stdout:
        sys.exit("--help does not mention --video")
    p = subprocess.run([fapgen, "calibrate", "--video", os.path.join(data, "track.csv"), "--pw",
                        os.path.join(data, "short.pw")], capture_output=True, text=True)
    if "FAPGEN_BUILD_VIDEO" in p.stderr:
        check(p.returncode == 2, f"exit {p.returncode}")
        print("no-video: exit 2, the message says how to build the video component")
    else:
        print("no-video: the video component is built; nothing to check")


# --------------------------------------------------------------------------- round trips

def write_model(path, points):
    with open(path, "w", encoding="utf-8") as f:
        for i, (p, a, lo, hi, avg) in enumerate(points):
            f.write(f"[head.point{i + 1}]\npleasure = {p}\narousal = {a}\n"
                    f"amp_min = {lo}\namp_max = {hi}\navg = {avg}\n\n")


def round_trip(fapgen, work, points, words, seed):
    model = os.path.join(work, "true.toml")
    write_model(model, points)
    prefix = os.path.join(work, "utterance")
    subprocess.run([sys.executable, os.path.join(HERE, "make_utterance.py"), prefix, "--words",
                    str(words), "--seed", str(seed), "--fps", "25"], check=True)
    stream = os.path.join(work, "synth.fap")
    run(fapgen, "synth", "--pw", prefix + ".pw", "--timing", prefix + ".txt", "--model", model,
        "--lips", "none", "-o", stream)
    fitted = os.path.join(work, "fitted.toml")
    p = run(fapgen, "calibrate", "--track", stream, "--pw", prefix + ".pw", "--timing",
            prefix + ".txt", "-o", fitted, "--format", "json")
    report = json.loads(p.stdout)
    with open(fitted, "rb") as f:
        fit = tomllib.load(f)["head"]
    # The fitted model synthesises a valid stream.
    again = os.path.join(work, "again.fap")
    run(fapgen, "synth", "--pw", prefix + ".pw", "--timing", prefix + ".txt", "--model", fitted,
        "-o", again)
    run(fapgen, "validate", "--strict", again)
    return fit, report


def case_roundtrip_exact(fapgen, data, work):
    points = [(0, 0, 0.04, 0.04, 0.01), (0, 0.5, 0.06, 0.06, -0.03),
              (1, 0.5, 0.05, 0.05, 0.02), (1, 1, 0.09, 0.09, -0.006)]
    fit, report = round_trip(fapgen, work, points, 240, 3)
    bound = 0.5 / GAIN  # half an AU of FAP 48's rounding, in face heights
    for i, (p, a, lo, hi, avg) in enumerate(points):
        f = fit[f"point{i + 1}"]
        check(f["pleasure"] == p and f["arousal"] == a, f"point {i + 1}: (P,A) moved")
        for key, true in [("amp_min", lo), ("amp_max", hi), ("avg", avg)]:
            err = f[key] - true
            check(abs(err) <= bound, f"point {i + 1} {key}: {f[key]} against {true} "
                  f"({err / bound * 0.5:+.2f} AU)")
            print(f"point {i + 1} {key}: {f[key]:.7f} (true {true}, {err * GAIN:+.3f} AU)")
    check(report["peaks_on_rule_syllable"] == len(report["words"]), "peaks off the rule")


def case_roundtrip_range(fapgen, data, work):
    points = [(0, 0, 0.02, 0.045, 0.008), (0, 0.5, 0.04, 0.09, -0.03),
              (1, 0.5, 0.025, 0.07, 0.015), (1, 1, 0.05, 0.13, -0.02)]
    fit, report = round_trip(fapgen, work, points, 240, 5)
    tolerance = 0.005
    for i, (p, a, lo, hi, avg) in enumerate(points):
        f = fit[f"point{i + 1}"]
        for key, true in [("amp_min", lo), ("amp_max", hi), ("avg", avg)]:
            err = f[key] - true
            print(f"point {i + 1} {key}: {f[key]:.4f} (true {true}, {err:+.4f})")
            check(abs(err) <= tolerance, f"point {i + 1} {key}: {f[key]} against {true}")
    words = report["words"]
    on_rule = sum(1 for w in words if w["peak_on_rule_syllable"])
    print(f"peaks on the rule's syllable: {on_rule} of {len(words)}")
    check(on_rule >= 0.9 * len(words), "fewer than 90 % of the peaks on the rule's syllable")


def case_determinism(fapgen, data, work):
    outs = []
    for k in range(2):
        out = os.path.join(work, f"model-{k}.toml")
        run(fapgen, "calibrate", "--track", os.path.join(data, "track.fap"), "--pw",
            os.path.join(data, "short.pw"), "--timing", os.path.join(data, "short.txt"),
            "--min-words", "2", "-o", out)
        with open(out, "rb") as f:
            outs.append(f.read())
    check(outs[0] == outs[1], "two runs wrote different model files")
    print("determinism: the same bytes twice")


CASES = {
    "formats": case_formats,
    "errors": case_errors,
    "no-video": case_no_video,
    "roundtrip-exact": case_roundtrip_exact,
    "roundtrip-range": case_roundtrip_range,
    "determinism": case_determinism,
}


def main():
    case, fapgen, data, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    CASES[case](fapgen, data, work)


if __name__ == "__main__":
    main()
