#!/usr/bin/env python3
"""fapgen synth as a stream, from outside the program.

  streaming_cli_test.py live FAPGEN PW TIMING [audacity|htk]
      Feeds `fapgen synth --live --timing -` through a pipe one PW at a time (the segments of
      a PW per write, waiting between writes) and checks that frames come out on standard
      output before the last PW has been written, that the header announces 1000000000 frames,
      and that the frames are those `fapgen synth -o FILE` writes for the whole input. Prints
      after which PW the first frames came out, and how long after that PW was written. With
      htk, the labels go as HTK labels (integer 100 ns) instead.

  streaming_cli_test.py late-error FAPGEN PW TIMING
      A malformed timing line after some PWs: `-o FILE` writes no file, `--live -o FILE` keeps
      the frames made before it (the whole stream's first frames); both exit with status 1.

  streaming_cli_test.py memory TIME FAPGEN PW TIMING SHORT_MINUTES LONG_MINUTES
      Repeats the example into a short and a long utterance, runs `fapgen synth -o FILE` on
      each under GNU time (TIME, /usr/bin/time), and checks that the long one's peak resident memory is within 10 % of the short
      one's (memory does not grow with the input) and at most 32 MB.
"""
import os
import select
import subprocess
import sys
import tempfile
import time

SILENCES = {"", "sil", "sp", "pau", "_"}


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def pw_syllable_counts(pw_path):
    counts = []
    with open(pw_path, encoding="utf-8") as f:
        for line in f:
            fields = line.split()
            if not fields or fields[0].startswith("#"):
                continue
            counts.append(len(fields) - 3)
    return counts


def timing_lines(timing_path):
    with open(timing_path, encoding="utf-8") as f:
        return [line for line in f if line.strip()]


def label(line):
    parts = line.rstrip("\n").split("\t")
    return parts[2].strip() if len(parts) > 2 else ""


def writes_per_pw(counts, lines):
    """The timing lines in one chunk per PW: the silences before it and its syllables; the
    silences after the last PW go with it."""
    chunks, chunk, pw, left = [], [], 0, counts[0]
    for line in lines:
        chunk.append(line)
        if label(line) in SILENCES:
            continue
        left -= 1
        if left == 0:
            chunks.append(chunk)
            chunk = []
            pw += 1
            left = counts[pw] if pw < len(counts) else 0
    if chunk:
        chunks[-1].extend(chunk)
    if len(chunks) != len(counts):
        fail(f"expected {len(counts)} PWs in the timing, found {len(chunks)}")
    return chunks


def as_htk(line):
    """An Audacity label line as an HTK label line (integer 100 ns)."""
    start, end, text = (line.rstrip("\n").split("\t") + [""])[:3]
    return f"{round(float(start) * 1e7)} {round(float(end) * 1e7)} {text.strip() or 'sil'}\n"


def live(fapgen, pw_path, timing_path, timing_format="audacity"):
    chunks = writes_per_pw(pw_syllable_counts(pw_path), timing_lines(timing_path))
    if timing_format == "htk":
        chunks = [[as_htk(line) for line in chunk] for chunk in chunks]
    with tempfile.TemporaryDirectory() as work:
        whole = os.path.join(work, "whole.txt")
        with open(whole, "w", encoding="utf-8") as f:
            f.write("".join("".join(chunk) for chunk in chunks))
        whole_fap = os.path.join(work, "whole.fap")
        subprocess.run([fapgen, "synth", "--pw", pw_path, "--timing", whole, "--timing-format",
                        timing_format, "-o", whole_fap, "--name", "live.fap"], check=True,
                       stderr=subprocess.DEVNULL)
        with open(whole_fap, "rb") as f:
            expected = f.read()
    process = subprocess.Popen(
        [fapgen, "synth", "--pw", pw_path, "--timing", "-", "--timing-format", timing_format,
         "--live", "--name", "live.fap"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    out = b""
    frames_before = None  # the PWs written when the first frame came out
    first_frame_at = None  # when it came out

    def collect(wait):
        nonlocal out
        deadline = time.monotonic() + wait
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return
            ready, _, _ = select.select([process.stdout], [], [], left)
            if not ready:
                return
            data = os.read(process.stdout.fileno(), 65536)
            if not data:
                return
            out += data
            nonlocal first_frame_at
            if first_frame_at is None and out.count(b"\n") >= 3:
                first_frame_at = time.monotonic()

    written_at = []
    for written, chunk in enumerate(chunks, start=1):
        try:
            process.stdin.write("".join(chunk).encode("utf-8"))
            process.stdin.flush()
        except BrokenPipeError:
            fail(f"fapgen synth --live stopped reading its timing (exit {process.wait()})")
        written_at.append(time.monotonic())
        collect(0.3)
        # A frame is a mask line and a values line after the header line.
        if frames_before is None and out.count(b"\n") >= 3:
            frames_before = written
    process.stdin.close()
    while True:
        data = process.stdout.read()
        if not data:
            break
        out += data
    rc = process.wait()
    if rc != 0:
        fail(f"fapgen synth --live exited with {rc}")
    if frames_before is None or frames_before >= len(chunks):
        fail(f"expected frames on standard output before the last of {len(chunks)} PWs was "
             f"written, found the first after {frames_before} PWs")
    header, _, body = out.partition(b"\n")
    if header != b"2.1 live.fap 25 1000000000":
        fail(f"expected the header '2.1 live.fap 25 1000000000', found {header!r}")
    if body != expected.partition(b"\n")[2]:
        fail("expected the frames fapgen synth -o FILE writes for the whole input")
    latency = (first_frame_at - written_at[frames_before - 1]) * 1000
    print(f"first frames out after {frames_before} of {len(chunks)} PWs, {latency:.1f} ms "
          f"after that PW was written")


def late_error(fapgen, pw_path, timing_path):
    """A malformed line after some PWs: with -o FILE no file is written; with --live the frames
    made before it stay written, the first frames of the whole stream; both exit with 1."""
    lines = timing_lines(timing_path)
    cut = len(lines) * 2 // 3
    with tempfile.TemporaryDirectory() as work:
        whole = os.path.join(work, "whole.fap")
        subprocess.run([fapgen, "synth", "--pw", pw_path, "--timing", timing_path, "-o", whole,
                        "--name", "late.fap"], check=True, stderr=subprocess.DEVNULL)
        with open(whole, "rb") as f:
            expected = f.read().partition(b"\n")[2]
        timing = os.path.join(work, "late.txt")
        with open(timing, "w", encoding="utf-8") as f:
            f.write("".join(lines[:cut]) + "99.0\tlater\tsik6\n")
        where = f"late.txt:{cut + 1}:6: error:"
        for live in (False, True):
            out = os.path.join(work, "late.fap")
            command = [fapgen, "synth", "--pw", pw_path, "--timing", timing, "-o", out,
                       "--name", "late.fap"] + (["--live"] if live else [])
            result = subprocess.run(command, stderr=subprocess.PIPE, text=True)
            what = "--live" if live else "-o FILE"
            if result.returncode != 1:
                fail(f"{what}: expected exit status 1, found {result.returncode}")
            if where not in result.stderr:
                fail(f"{what}: expected the error at {where}, found: {result.stderr}")
            if not live:
                if os.path.exists(out):
                    fail("-o FILE: expected no file after an input error, found one")
                continue
            with open(out, "rb") as f:
                header, _, body = f.read().partition(b"\n")
            if header != b"2.1 late.fap 25 1000000000":
                fail(f"--live: expected the live header, found {header!r}")
            if not body or not expected.startswith(body) or body.count(b"\n") < 2:
                fail("--live: expected the first frames of the whole stream before the error")
            kept = body.count(b"\n") // 2
            print(f"--live kept {kept} frames before the error")


def repeat(pw_path, timing_path, minutes, work):
    """The example repeated until it lasts `minutes`, each copy's times shifted by its length."""
    pws = [line for line in open(pw_path, encoding="utf-8")
           if line.strip() and not line.startswith("#")]
    rows = [line.rstrip("\n").split("\t") for line in timing_lines(timing_path)]
    length = float(rows[-1][1])
    copies = int(minutes * 60 / length) + 1
    pw_out = os.path.join(work, f"{minutes}.pw")
    timing_out = os.path.join(work, f"{minutes}.txt")
    with open(pw_out, "w", encoding="utf-8") as f:
        f.write("".join(pws) * copies)
    with open(timing_out, "w", encoding="utf-8") as f:
        for i in range(copies):
            shift = i * length
            for start, end, text in rows:
                f.write(f"{float(start) + shift:.6f}\t{float(end) + shift:.6f}\t{text}\n")
    return pw_out, timing_out


def peak_rss_mb(time_program, command, work):
    """Peak resident memory of `command` as GNU time reports it (a child forked from this
    Python process would count the interpreter's pages too)."""
    report = os.path.join(work, "time.txt")
    result = subprocess.run([time_program, "-f", "%M", "-o", report] + command,
                            stderr=subprocess.DEVNULL)
    if result.returncode != 0:
        fail(f"{' '.join(command)} exited with {result.returncode}")
    with open(report, encoding="utf-8") as f:
        return int(f.read().split()[-1]) / 1024  # KiB


def memory(time_program, fapgen, pw_path, timing_path, short_minutes, long_minutes):
    with tempfile.TemporaryDirectory() as work:
        peaks = []
        for minutes in (short_minutes, long_minutes):
            pw, timing = repeat(pw_path, timing_path, minutes, work)
            out = os.path.join(work, f"{minutes}.fap")
            peaks.append(peak_rss_mb(time_program, [fapgen, "synth", "--pw", pw, "--timing",
                                                    timing, "-o", out], work))
            with open(out, "rb") as f:
                frames = int(f.readline().split()[3])
            if frames < minutes * 60 * 25:
                fail(f"expected at least {minutes * 60 * 25} frames, found {frames}")
        short, long = peaks
        print(f"peak memory: {short:.1f} MB for {short_minutes} min, {long:.1f} MB for "
              f"{long_minutes} min")
        if long > 32:
            fail(f"expected at most 32 MB for {long_minutes} min, found {long:.1f} MB")
        if long > short * 1.10:
            fail(f"expected the peak for {long_minutes} min within 10 % of {short_minutes} "
                 f"min's {short:.1f} MB, found {long:.1f} MB")


def main():
    if len(sys.argv) >= 5 and sys.argv[1] == "live":
        live(*sys.argv[2:6])
    elif len(sys.argv) >= 5 and sys.argv[1] == "late-error":
        late_error(*sys.argv[2:5])
    elif len(sys.argv) >= 8 and sys.argv[1] == "memory":
        memory(*sys.argv[2:6], float(sys.argv[6]), float(sys.argv[7]))
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
