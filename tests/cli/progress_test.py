#!/usr/bin/env python3
"""The progress line of `fapgen synth` and `fapgen validate` on long runs.

    progress_test.py FAPGEN EXAMPLES_DIR WORK_DIR COMMAND CASE

COMMAND is synth (hours of speech made from the bundled example, repeated) or validate (a large
stream written here). CASE:
  terminal  stderr a pseudo-terminal: a progress line is drawn (a carriage-return redraw with a
            percent), in colour, no wider than the terminal, and erased at the end; the output is
            byte for byte the output of a run with stderr a pipe
  pipe      stderr a pipe: nothing on it at all
  quiet     --quiet on a pseudo-terminal: nothing on stderr
  no-color  NO_COLOR=1 on a pseudo-terminal: a progress line without any SGR escape

Inputs are made long enough that the run lasts well over the delay before a line is drawn: they
start small (for a sanitizer build, many times slower) and, while a run takes less than
LONG_ENOUGH seconds, grow and the run is repeated.
"""
import fcntl
import os
import pty
import re
import select
import shutil
import struct
import subprocess
import sys
import termios
import time
import tty

LONG_ENOUGH = 0.8  # seconds: the delay (0.3 s) and several redraws (every 0.1 s)
COLUMNS = 100
SGR = re.compile(rb"\x1b\[[0-9;]*m")
ERASE = b"\x1b[K"


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def example_lines(path):
    with open(path, encoding="utf-8") as f:
        return [line.rstrip("\n") for line in f if line.strip() and not line.startswith("#")]


def make_speech(examples, work, hours):
    """The example annotation and its Audacity timing repeated for `hours` hours."""
    words = example_lines(os.path.join(examples, "victoria-peak.pw"))
    timing_lines = example_lines(os.path.join(examples, "victoria-peak.txt"))
    timing = [line.split("\t") for line in timing_lines]
    length = float(timing[-1][1])
    copies = int(hours * 3600 / length) + 1
    pw, txt = os.path.join(work, "long.pw"), os.path.join(work, "long.txt")
    with open(pw, "w", encoding="utf-8") as f:
        f.write("\n".join(words * copies) + "\n")
    with open(txt, "w", encoding="utf-8") as f:
        for i in range(copies):
            shift = i * length
            f.writelines(
                f"{float(s) + shift:.6f}\t{float(e) + shift:.6f}\t{label}\n"
                for s, e, label in timing
            )
    return pw, txt


def make_stream(work, frames):
    """A stream of `frames` frames nodding the head and opening the jaw (FAPs 3 and 48)."""
    mask = " ".join("1" if fap in (3, 48) else "0" for fap in range(1, 69))
    path = os.path.join(work, "large.fap")
    with open(path, "w", encoding="ascii") as f:
        f.write(f"2.1 large 25 {frames}\n")
        step = 10000
        for start in range(0, frames, step):
            f.write(
                "".join(
                    f"{mask}\n{i} {i % 300} {i % 2000 - 1000}\n"
                    for i in range(start, min(frames, start + step))
                )
            )
    return path


def run(argv, terminal, env, work):
    """Runs argv with stderr a pseudo-terminal (raw, COLUMNS wide) or a pipe; returns
    (status, stdout, stderr, seconds)."""
    start = time.monotonic()
    if not terminal:
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
        return p.returncode, p.stdout, p.stderr, time.monotonic() - start
    master, slave = pty.openpty()
    tty.setraw(slave)  # no output processing: the bytes arrive as written
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, COLUMNS, 0, 0))
    out_path = os.path.join(work, "stdout")
    with open(out_path, "w+b") as out:
        p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=slave, env=env)
        os.close(slave)
        err = bytearray()
        while True:
            ready, _, _ = select.select([master], [], [], 60)
            if not ready:
                p.kill()
                fail(f"{argv[1]} wrote nothing for 60 s")
            try:
                chunk = os.read(master, 65536)
            except OSError:  # EIO: the last holder of the terminal closed it
                break
            if not chunk:
                break
            err += chunk
        status = p.wait()
        os.close(master)
        out.seek(0)
        stdout = out.read()
    os.unlink(out_path)
    return status, stdout, bytes(err), time.monotonic() - start


def main():
    if len(sys.argv) != 6:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    fapgen, examples, work, command, case = sys.argv[1:]
    cases = ("terminal", "pipe", "quiet", "no-color")
    if command not in ("synth", "validate") or case not in cases:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    env = dict(os.environ)
    env.pop("NO_COLOR", None)
    if case == "no-color":
        env["NO_COLOR"] = "1"
    terminal = case != "pipe"

    # Hours of speech, or frames: a size a sanitizer build takes long enough over, grown for
    # faster builds.
    size = 0.25 if command == "synth" else 10000
    for _ in range(6):
        if command == "synth":
            pw, txt = make_speech(examples, work, size)
            out = os.path.join(work, "out.fap")
            argv = [fapgen, "synth", "--pw", pw, "--timing", txt, "--timing-format", "audacity"]
            argv += ["-o", out, "--name", "long.fap"]
        else:
            # Past 65535 frames VREng cannot count the stream, which validate warns about:
            # only the progress line is at stake here.
            argv = [fapgen, "validate", "--target", "xface", make_stream(work, int(size))]
        if case == "quiet":
            argv.append("--quiet")
        status, stdout, stderr, seconds = run(argv, terminal, env, work)
        if status != 0:
            fail(f"{' '.join(argv)} exited {status}:\n{stderr.decode(errors='replace')}")
        if seconds >= LONG_ENOUGH:
            break
        size *= min(50, 1.5 * LONG_ENOUGH / max(seconds, 0.01))
    else:
        fail(f"runs stay under {LONG_ENOUGH} s however long the input")
    unit = "hours" if command == "synth" else "frames"
    what = f"{command} of {size:.4g} {unit} ({seconds:.2f} s)"
    result = read_bytes(out) if command == "synth" else stdout

    if case in ("pipe", "quiet"):
        if stderr:
            fail(f"{what}, {case}: expected nothing on stderr, found {stderr[:200]!r}")
        print(f"{what}: stderr empty")
        return

    draws = [line for line in stderr.split(b"\r") if line]
    percents = [d for d in draws if re.search(rb"\d+%", SGR.sub(b"", d))]
    if not percents:
        fail(f"{what}: expected a progress line with a percent after a carriage return, "
             f"found {stderr[:300]!r}")
    for d in draws:
        visible = SGR.sub(b"", d).replace(ERASE, b"")
        if len(visible.decode("utf-8")) > COLUMNS - 1:
            fail(f"{what}: a line wider than the {COLUMNS}-column terminal: {visible!r}")
    if not stderr.endswith(b"\r" + ERASE):
        fail(f"{what}: expected the line erased at the end, found {stderr[-80:]!r}")
    coloured = SGR.search(stderr) is not None
    if case == "no-color" and coloured:
        fail(f"{what}: SGR escapes with NO_COLOR=1: {stderr[:200]!r}")
    if case == "terminal" and not coloured:
        fail(f"{what}: no colour on a terminal without NO_COLOR: {stderr[:200]!r}")

    if case != "terminal":
        print(f"{what}: {len(percents)} progress lines without colour")
        return
    # The same command with stderr a pipe writes the same bytes.
    status, piped_stdout, piped_stderr, _ = run(argv, False, env, work)
    piped = read_bytes(out) if command == "synth" else piped_stdout
    if status != 0 or piped_stderr:
        fail(f"{what} with stderr a pipe: exit {status}, stderr {piped_stderr[:200]!r}")
    if piped != result:
        fail(f"{what}: output under a terminal ({len(result)} bytes) differs from the output "
             f"with stderr a pipe ({len(piped)} bytes)")
    last = SGR.sub(b"", percents[-1]).replace(ERASE, b"").decode()
    print(f"{what}: {len(percents)} progress lines, the last {last!r}; output the same as with "
          f"a pipe ({len(result)} bytes)")


if __name__ == "__main__":
    main()
    shutil.rmtree(sys.argv[3])  # hundreds of MB; kept only when a check fails
