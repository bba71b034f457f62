#!/usr/bin/env python3
"""Time to the first frame out of `fapgen synth --live --timing -` fed one PW at a time.

    python3 tests/bench/first_frame.py FAPGEN EXAMPLES_DIR [--pause SECONDS] [--copies N]

Writes the example's Audacity labels (examples/victoria-peak.txt, repeated N times with
shifted times) to synth's standard input one prosodic word at a time, with a pause between
words as a TTS engine speaking in real time would leave, and reads its standard output.
Prints when the first frame line came out, counted from the first word's labels, and how many
words had been written by then; then the same for the last frame, against the end of the
input. Prints figures; asserts nothing.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import threading
import time


def words_and_labels(examples, copies):
    """The annotation text and, per PW, its timing lines (a pause before it goes with it)."""
    pw_lines = [l for l in open(os.path.join(examples, "victoria-peak.pw"), encoding="utf-8")
                if l.strip() and not l.startswith("#")]
    rows = [l.rstrip("\n").split("\t")
            for l in open(os.path.join(examples, "victoria-peak.txt"), encoding="utf-8")]
    length = float(rows[-1][1])
    counts = [len(l.split()) - 3 for l in pw_lines]
    groups = []
    for c in range(copies):
        shift = c * length
        it = iter(rows)
        pending = []
        for n in counts:
            taken = 0
            group = pending
            pending = []
            while taken < n:
                start, end, label = next(it)
                group.append("{:.6f}\t{:.6f}\t{}\n".format(float(start) + shift,
                                                           float(end) + shift, label))
                if label not in ("sil", "sp", ""):
                    taken += 1
            groups.append(group)
        for start, end, label in it:  # a final pause
            groups[-1].append("{:.6f}\t{:.6f}\t{}\n".format(float(start) + shift,
                                                            float(end) + shift, label))
    return "".join(pw_lines) * copies, groups


def main():
    p = argparse.ArgumentParser()
    p.add_argument("fapgen")
    p.add_argument("examples")
    p.add_argument("--pause", type=float, default=0.2)
    p.add_argument("--copies", type=int, default=2)
    args = p.parse_args()
    pw_text, groups = words_and_labels(args.examples, args.copies)
    with tempfile.TemporaryDirectory() as work:
        pw = os.path.join(work, "live.pw")
        with open(pw, "w", encoding="utf-8") as f:
            f.write(pw_text)
        proc = subprocess.Popen([args.fapgen, "synth", "--live", "--pw", pw, "--timing", "-",
                                 "--timing-format", "audacity", "-o", "-"],
                                stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                stderr=subprocess.DEVNULL, bufsize=0)
        written = [0]
        t0 = [None]
        first = {}
        last = [None]

        def reader():
            # Line 1 is the header, then a mask line and a data line per frame: line 3 ends
            # the first frame.
            for number, _ in enumerate(proc.stdout, start=1):
                now = time.monotonic()
                if number == 3:
                    first["frame"] = (now, written[0])
                last[0] = now

        thread = threading.Thread(target=reader)
        thread.start()
        for group in groups:
            if t0[0] is None:
                t0[0] = time.monotonic()
            proc.stdin.write("".join(group).encode())
            proc.stdin.flush()
            written[0] += 1
            time.sleep(args.pause)
        end_of_input = time.monotonic()
        proc.stdin.close()
        thread.join()
        proc.wait()
    if "frame" not in first:
        print("no frame came out (exit {})".format(proc.returncode))
        return 1
    at, words = first["frame"]
    print("{} PWs written {:.1f} s apart; first frame out {:.3f} s after the first PW's "
          "labels, with {} of {} PWs written".format(len(groups), args.pause, at - t0[0], words,
                                                     len(groups)))
    print("last frame out {:.3f} s after the end of the input (exit {})".format(
        last[0] - end_of_input, proc.returncode))
    return 0


if __name__ == "__main__":
    sys.exit(main())
