#!/usr/bin/env python3
"""The video round trip of `fapgen calibrate`: a model whose ranges and averages are moved from
the defaults is synthesised over a generated utterance of 200 PWs, the stream's FAP 48 moves a
real portrait in a video (make_face_video) that starts with a second of the head at rest, as a
recording should, and `fapgen calibrate --video` must recover each
model point's Amp range and Avg within 0.005 face heights, with at least 90 % of the measured
peaks on the rule's syllable. The paper's literal box method is then run on the same video and
its figures reported beside them.

    video_roundtrip.py FAPGEN MAKE_FACE_VIDEO PORTRAIT CASCADE MAKE_UTTERANCE WORK_DIR
"""

import json
import os
import shutil
import subprocess
import sys
import tomllib

# The true model: every range and average moved from Table 5's.
POINTS = [(0, 0, 0.02, 0.045, 0.008), (0, 0.5, 0.04, 0.09, -0.03),
          (1, 0.5, 0.025, 0.07, 0.015), (1, 1, 0.05, 0.13, -0.02)]
WORDS = 200
SEED = 11
TOLERANCE = 0.005  # face heights, for the refined method
PEAKS_ON_RULE = 0.9
LEAD_IN = 25  # frames at rest before the speech: 1 s at 25 fps, calibrate's --offset


def run(*args):
    p = subprocess.run(list(args), capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}\nstdout: {p.stdout[-2000:]}\n"
                 f"stderr: {p.stderr[-2000:]}")
    return p


def calibrate(fapgen, video, prefix, method, work):
    fitted = os.path.join(work, f"fitted-{method}.toml")
    p = run(fapgen, "calibrate", "--video", video, "--method", method, "--pw", prefix + ".pw",
            "--timing", prefix + ".txt", "--offset", str(LEAD_IN / 25), "-o", fitted, "--format",
            "json", "--quiet")
    with open(fitted, "rb") as f:
        return tomllib.load(f)["head"], json.loads(p.stdout)


def report(method, fit, result):
    worst = 0.0
    for i, (p, a, lo, hi, avg) in enumerate(POINTS):
        f = fit[f"point{i + 1}"]
        cells = []
        for key, true in [("amp_min", lo), ("amp_max", hi), ("avg", avg)]:
            err = f[key] - true
            worst = max(worst, abs(err))
            cells.append(f"{key} {f[key]:.4f} (true {true}, {err:+.4f})")
        print(f"{method}: point {i + 1} ({p},{a}): " + ", ".join(cells))
    words = result["words"]
    on_rule = sum(1 for w in words if w["peak_on_rule_syllable"])
    print(f"{method}: worst error {worst:.4f} face heights; peaks on the rule's syllable: "
          f"{on_rule} of {len(words)} ({100.0 * on_rule / len(words):.1f} %)")
    return worst, on_rule, len(words)


def main():
    fapgen, make_video, portrait, cascade, make_utterance, work = sys.argv[1:7]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    model = os.path.join(work, "true.toml")
    with open(model, "w", encoding="utf-8") as f:
        for i, (p, a, lo, hi, avg) in enumerate(POINTS):
            f.write(f"[head.point{i + 1}]\npleasure = {p}\narousal = {a}\n"
                    f"amp_min = {lo}\namp_max = {hi}\navg = {avg}\n\n")
    prefix = os.path.join(work, "utterance")
    run(sys.executable, make_utterance, prefix, "--words", str(WORDS), "--seed", str(SEED),
        "--fps", "25")
    stream = os.path.join(work, "synth.fap")
    run(fapgen, "synth", "--pw", prefix + ".pw", "--timing", prefix + ".txt", "--model", model,
        "--lips", "none", "-o", stream)
    video = os.path.join(work, "speaker.avi")
    print(run(make_video, "--portrait", portrait, "--cascade", cascade, "--fap", stream,
              "--face-height", "80", "--size", "320x240", "--lead-in", str(LEAD_IN), "-o",
              video).stdout.strip())

    fit, result = calibrate(fapgen, video, prefix, "refined", work)
    worst, on_rule, words = report("refined", fit, result)
    box_fit, box_result = calibrate(fapgen, video, prefix, "box", work)
    report("box", box_fit, box_result)

    failures = []
    if worst > TOLERANCE:
        failures.append(f"refined: an Amp range end or Avg is {worst:.4f} face heights off, "
                        f"more than {TOLERANCE}")
    if on_rule < PEAKS_ON_RULE * words:
        failures.append(f"refined: {on_rule} of {words} peaks on the rule's syllable, fewer "
                        f"than {PEAKS_ON_RULE:.0%}")
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))


if __name__ == "__main__":
    main()
