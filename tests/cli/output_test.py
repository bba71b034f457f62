#!/usr/bin/env python3
"""What fapgen guarantees about its outputs (docs/output.md), as a user sees it.

    output_test.py FAPGEN EXAMPLES_DIR WORK_DIR CASE

CASE is one of:
  signal-COMMAND-SIG  COMMAND (synth, convert, batch) stopped mid-run by SIG (int, term, hup):
                      once while it reads its input (-o FILE over a previous file, the input
                      held back through a pipe or FIFO), once while it writes a stream nobody
                      reads (standard output or a FIFO); each time it dies by SIG, as the
                      parent sees it, and neither the output folder nor $TMPDIR holds anything
                      new, the previous file untouched
  head                `convert | head -c 100` and `synth | head -c 100`: the run ends by
                      SIGPIPE, silently, leaving nothing in $TMPDIR
  progress            a signal erases the progress line on a terminal
  symlink             -o LINK writes the file the link names; the link stays a link
  dangling-symlink    -o LINK to a missing file creates that file; the link stays
  symlink-chain       links to links across folders
  dev-stdout          -o /dev/stdout, /dev/fd/1 and /proc/self/fd/1 with stdout a file: the file
                      gets the stream, /dev/stdout stays a link
  dev-full            -o /dev/full, and standard output on /dev/full: exit 2, the error names
                      it and says why; nothing left in $TMPDIR
  full-disk           a 64 kB tmpfs filled mid-write: exit 2, the error names the output, the
                      previous file stays, no temporary (skipped when mount is refused)
  read-only-file      an existing 0444 output is refused (exit 2, named), left as it was
  read-only-dir       a 0555 folder is refused (exit 2, named), nothing written in it
  directory           a folder as the output, and a missing folder: exit 2, named
  no-tmpdir           TMPDIR missing or unwritable: convert and synth to standard output work
  memory-spool        no temporary directory at all ($TMPDIR missing, /tmp and /dev/shm
                      read-only, in a private mount namespace): the same, the stream kept in
                      memory (skipped when unshare(1) is refused)

Every case runs as root too (the test machines run it as root): read-only files and folders
are refused by their permission bits, which root's access(2) ignores.
"""
import os
import pty
import select
import shutil
import signal
import stat
import subprocess
import sys
import threading
import time
import tty

SIGNALS = {"int": signal.SIGINT, "term": signal.SIGTERM, "hup": signal.SIGHUP}
SKIP = 77
M48 = " ".join("1" if fap in (3, 48) else "0" for fap in range(1, 69))


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def example_lines(path):
    with open(path, encoding="utf-8") as f:
        return [line.rstrip("\n") for line in f if line.strip() and not line.startswith("#")]


def make_speech(examples, folder, minutes):
    """The example annotation and its Audacity timing repeated for `minutes` minutes."""
    words = example_lines(os.path.join(examples, "victoria-peak.pw"))
    timing = [line.split("\t") for line in example_lines(os.path.join(examples, "victoria-peak.txt"))]
    length = float(timing[-1][1])
    copies = int(minutes * 60 / length) + 1
    pw, txt = os.path.join(folder, "long.pw"), os.path.join(folder, "long.txt")
    with open(pw, "w", encoding="utf-8") as f:
        f.write("\n".join(words * copies) + "\n")
    lines = []
    for i in range(copies):
        lines += [f"{float(s) + i * length:.6f}\t{float(e) + i * length:.6f}\t{p}\n" for s, e, p in timing]
    with open(txt, "w", encoding="utf-8") as f:
        f.writelines(lines)
    return pw, txt, "".join(lines).encode()


def make_stream(folder, frames, name="large.fap"):
    path = os.path.join(folder, name)
    with open(path, "w", encoding="ascii") as f:
        f.write(f"2.1 large 25 {frames}\n")
        f.write("".join(f"{M48}\n{i} {i % 300} {i % 2000 - 1000}\n" for i in range(frames)))
    return path


def read(path):
    with open(path, "rb") as f:
        return f.read()


def snapshot(folder):
    """Every entry of `folder`: a link's target, a file's mode and bytes, a FIFO."""
    out = {}
    for name in sorted(os.listdir(folder)):
        p = os.path.join(folder, name)
        st = os.lstat(p)
        if stat.S_ISLNK(st.st_mode):
            out[name] = ("link", os.readlink(p))
        elif stat.S_ISREG(st.st_mode):
            out[name] = ("file", stat.S_IMODE(st.st_mode), read(p))
        else:
            out[name] = ("other", stat.S_IFMT(st.st_mode))
    return out


def holds_file_in(pid, folders):
    """Whether process `pid` has a file open in one of `folders` (unnamed ones included:
    an O_TMPFILE file shows as FOLDER/#INODE (deleted))."""
    try:
        fds = os.listdir(f"/proc/{pid}/fd")
    except OSError:
        return False
    for fd in fds:
        try:
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
        except OSError:
            continue
        if any(target.startswith(folder + "/") for folder in folders):
            return True
    return False


def wait_until(condition, what, process, seconds=60):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if condition():
            return
        if process.poll() is not None:
            fail(f"the run ended ({process.returncode}) before {what}: "
                 f"{process.stderr.read().decode(errors='replace') if process.stderr else ''}")
        time.sleep(0.005)
    process.kill()
    fail(f"waited {seconds} s for {what}")


class Setup:
    def __init__(self, fapgen, examples, work):
        self.fapgen = fapgen
        self.examples = examples
        shutil.rmtree(work, ignore_errors=True)
        self.work = work
        self.inputs = os.path.join(work, "in")
        self.out = os.path.join(work, "out")
        self.tmp = os.path.join(work, "tmp")
        for d in (self.inputs, self.out, self.tmp):
            os.makedirs(d)
        self.env = dict(os.environ, TMPDIR=self.tmp)

    def run(self, args, **kw):
        kw.setdefault("stdout", subprocess.PIPE)
        kw.setdefault("stderr", subprocess.PIPE)
        kw.setdefault("env", self.env)
        return subprocess.run([self.fapgen] + args, **kw)

    def popen(self, args, **kw):
        kw.setdefault("stderr", subprocess.PIPE)
        kw.setdefault("env", self.env)
        return subprocess.Popen([self.fapgen] + args, **kw)

    def expect_clean(self, before, what):
        after = snapshot(self.out)
        check(after == before, f"{what}: the output folder changed: {sorted(before)} -> {sorted(after)}"
              + (f"; {after.get('out.fap', '')!r:.80}" if after.keys() == before.keys() else ""))
        left = os.listdir(self.tmp)
        check(not left, f"{what}: left in $TMPDIR: {left}")


def expect_death(p, sig, what):
    status = p.wait(timeout=60)
    err = p.stderr.read().decode(errors="replace") if p.stderr else ""
    check(status == -sig, f"{what}: expected death by signal {sig} (returncode {-sig}), found "
          f"{status}; stderr: {err[-400:]}")


def signal_case(s, command, sig):
    """A run stopped while reading its input, and one stopped while writing its output."""
    pw, txt, timing = make_speech(s.examples, s.inputs, 2)
    previous = os.path.join(s.out, "out.fap")
    with open(previous, "w") as f:
        f.write("previous contents\n")
    before = snapshot(s.out)
    what = f"{command} stopped by {signal.Signals(sig).name}"

    # 1. While reading: the input comes through a pipe (a FIFO for batch) and stops halfway.
    if command == "synth":
        p = s.popen(["synth", "--pw", pw, "--timing", "-", "--timing-format", "audacity", "-o",
                     previous], stdin=subprocess.PIPE)
        feed = p.stdin
    elif command == "convert":
        stream = make_stream(s.inputs, 3000)
        p = s.popen(["convert", "-", "-o", previous], stdin=subprocess.PIPE)
        feed = p.stdin
        timing = read(stream)
    else:
        fifo = os.path.join(s.inputs, "timing.fifo")
        os.mkfifo(fifo)
        manifest = os.path.join(s.inputs, "m.txt")
        with open(manifest, "w") as f:
            f.write(f"{pw} {fifo} {previous} timing-format=audacity\n"
                    f"{pw} {txt} {os.path.join(s.out, 'second.fap')}\n")
        p = s.popen(["batch", manifest, "-j", "1", "--quiet"])
        feed = open(fifo, "wb")  # returns once the job opens it
    feed.write(timing[: len(timing) // 2])
    feed.flush()
    wait_until(lambda: holds_file_in(p.pid, [s.out, s.tmp]) or snapshot(s.out) != before,
               f"{command} to open its output", p)
    time.sleep(0.05)
    p.send_signal(sig)
    expect_death(p, sig, what + " while reading")
    try:
        feed.close()
    except BrokenPipeError:
        pass
    s.expect_clean(before, what + " while reading")

    # 2. While writing: standard output (a FIFO for batch) that nobody reads past the header.
    if command == "batch":
        fifo = os.path.join(s.out, "stream.fifo")
        os.mkfifo(fifo)
        before = snapshot(s.out)
        manifest = os.path.join(s.inputs, "m2.txt")
        with open(manifest, "w") as f:
            f.write(f"{pw} {txt} {fifo}\n")
        p = s.popen(["batch", manifest, "-j", "1", "--quiet"])
        # Opened for reading but not read past the header: the job blocks writing into it.
        reader = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
        header = b""
        end = time.monotonic() + 60
        while len(header) < 100 and time.monotonic() < end and p.poll() is None:
            select.select([reader], [], [], 0.1)
            try:
                header += os.read(reader, 100 - len(header))
            except BlockingIOError:
                pass
        check(header.startswith(b"2.1 "), f"batch: expected a stream in the FIFO, found {header!r}")
    else:
        args = (["synth", "--pw", pw, "--timing", txt] if command == "synth"
                else ["convert", make_stream(s.inputs, 20000, "big.fap")])
        p = s.popen(args, stdout=subprocess.PIPE)
        header = p.stdout.read(100)
        check(header.startswith(b"2.1 "), f"{command}: expected a stream, found {header!r}")
    p.send_signal(sig)
    expect_death(p, sig, what + " while writing")
    if command == "batch":
        os.close(reader)
    s.expect_clean(before, what + " while writing")
    print(f"{what}: died by the signal twice, nothing left")


def head_case(s):
    pw, txt, _ = make_speech(s.examples, s.inputs, 2)
    stream = make_stream(s.inputs, 20000)
    for args in (["convert", stream], ["synth", "--pw", pw, "--timing", txt, "--timing-format", "audacity"]):
        p = s.popen(args, stdout=subprocess.PIPE)
        got = p.stdout.read(100)
        p.stdout.close()  # as `head -c 100` does
        status = p.wait(timeout=60)
        err = p.stderr.read()
        check(len(got) == 100, f"{args[0]}: expected 100 bytes, found {len(got)}")
        check(status in (-signal.SIGPIPE, 141), f"{args[0]} | head: expected SIGPIPE, found {status}")
        check(err == b"", f"{args[0]} | head: expected nothing on stderr, found {err[:300]!r}")
        check(not os.listdir(s.tmp), f"{args[0]} | head: left in $TMPDIR: {os.listdir(s.tmp)}")
    # Through a shell, as a user types it.
    p = subprocess.run(["sh", "-c", f'"{s.fapgen}" convert "{stream}" | head -c 100 >/dev/null'],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=s.env)
    check(p.stderr == b"", f"sh: convert | head -c 100: stderr {p.stderr[:300]!r}")
    check(not os.listdir(s.tmp), f"sh: convert | head: left in $TMPDIR: {os.listdir(s.tmp)}")
    print("convert | head and synth | head: silent deaths by SIGPIPE, nothing left")


def progress_case(s):
    pw, txt, timing = make_speech(s.examples, s.inputs, 30)
    master, slave = pty.openpty()
    tty.setraw(slave)
    p = s.popen(["synth", "--pw", pw, "--timing", "-", "--timing-format", "audacity", "-o",
                 os.path.join(s.out, "out.fap")], stdin=subprocess.PIPE, stderr=slave)
    os.close(slave)
    err = bytearray()
    lock = threading.Lock()

    def drain():
        while True:
            try:
                chunk = os.read(master, 65536)
            except OSError:
                return
            if not chunk:
                return
            with lock:
                err.extend(chunk)

    reader = threading.Thread(target=drain, daemon=True)
    reader.start()
    # Fed in pieces until a line is drawn, then held back: the run waits mid-input.
    step = max(1, len(timing) // 400)
    at = 0
    end = time.monotonic() + 60
    while at < len(timing) - step:
        with lock:
            drawn = b"%" in err
        if drawn or time.monotonic() > end:
            break
        p.stdin.write(timing[at:at + step])
        p.stdin.flush()
        at += step
        time.sleep(0.01)
    with lock:
        check(b"%" in err, f"no progress line drawn: {bytes(err)[:200]!r}")
    p.send_signal(signal.SIGTERM)
    status = p.wait(timeout=60)
    reader.join(timeout=10)
    os.close(master)
    check(status == -signal.SIGTERM, f"expected death by SIGTERM, found {status}")
    last = bytes(err).split(b"\r")[-1]
    check(last == b"\x1b[K", f"expected the line erased (\\r\\e[K) at the end, found {bytes(err)[-120:]!r}")
    print("a signal erases the progress line")


def convert_to(s, out_path, stream=None, **kw):
    stream = stream or make_stream(s.inputs, 50, "small.fap")
    return s.run(["convert", stream, "-o", out_path], **kw), read(stream)


def links_case(s, kind):
    real_dir = os.path.join(s.out, "real")
    os.makedirs(real_dir)
    if kind == "symlink":
        target = os.path.join(real_dir, "target.fap")
        with open(target, "w") as f:
            f.write("previous\n")
        os.chmod(target, 0o640)
        link = os.path.join(s.out, "link.fap")
        os.symlink("real/target.fap", link)
        links = {link: "real/target.fap"}
    elif kind == "dangling-symlink":
        target = os.path.join(real_dir, "new.fap")
        link = os.path.join(s.out, "link.fap")
        os.symlink(target, link)
        links = {link: target}
    else:  # out/l1 -> l2 (relative) -> real/sub/l3 -> ../target.fap (relative to its folder)
        os.makedirs(os.path.join(real_dir, "sub"))
        target = os.path.join(real_dir, "target.fap")
        link = os.path.join(s.out, "l1")
        links = {link: "l2", os.path.join(s.out, "l2"): "real/sub/l3",
                 os.path.join(real_dir, "sub", "l3"): "../target.fap"}
        for l, t in links.items():
            os.symlink(t, l)
    r, expected = convert_to(s, link)
    check(r.returncode == 0, f"{kind}: exit {r.returncode}: {r.stderr.decode(errors='replace')}")
    for l, t in links.items():
        check(os.path.islink(l) and os.readlink(l) == t, f"{kind}: {l} is no longer a link to {t}")
    check(read(target) == expected, f"{kind}: {target} does not hold the stream")
    if kind == "symlink":
        check(stat.S_IMODE(os.stat(target).st_mode) == 0o640,
              f"{kind}: the replaced file lost its mode: {oct(os.stat(target).st_mode)}")
    leftovers = [n for d in (s.out, real_dir, os.path.join(real_dir, "sub")) if os.path.isdir(d)
                 for n in os.listdir(d) if ".tmp" in n]
    check(not leftovers and not os.listdir(s.tmp), f"{kind}: temporaries left: {leftovers}")
    print(f"{kind}: the target written, the links kept")


def dev_stdout_case(s):
    stream = make_stream(s.inputs, 50, "small.fap")
    expected = read(stream)
    try:
        for path in ("/dev/stdout", "/dev/fd/1", "/proc/self/fd/1"):
            out = os.path.join(s.out, "captured.fap")
            with open(out, "wb") as f:
                r = s.run(["convert", stream, "-o", path], stdout=f)
            check(r.returncode == 0, f"-o {path} > file: exit {r.returncode}: "
                  f"{r.stderr.decode(errors='replace')}")
            check(read(out) == expected, f"-o {path} > file: the file holds {read(out)[:80]!r}")
            check(os.path.islink("/dev/stdout"), "/dev/stdout is no longer a link")
            # Appended where the shell's descriptor stands (>>), not over what is there.
            with open(out, "ab") as f:
                r = s.run(["convert", stream, "-o", path], stdout=f)
            check(r.returncode == 0 and read(out) == expected * 2,
                  f"-o {path} >> file: expected the stream twice")
            os.unlink(out)
        # A pipe as standard output.
        r = s.run(["convert", stream, "-o", "/dev/stdout"])
        check(r.returncode == 0 and r.stdout == expected, "-o /dev/stdout | ...: not the stream")
        check(not os.listdir(s.tmp) and not os.listdir(s.out), "temporaries left")
    finally:
        if not os.path.islink("/dev/stdout"):  # repair what a broken build did to the machine
            try:
                os.unlink("/dev/stdout")
            except OSError:
                pass
            os.symlink("/proc/self/fd/1", "/dev/stdout")
    print("-o /dev/stdout, /dev/fd/1 and /proc/self/fd/1 write the shell's file")


def dev_full_case(s):
    if not os.path.exists("/dev/full"):
        print("no /dev/full here")
        sys.exit(SKIP)
    r, _ = convert_to(s, "/dev/full")
    err = r.stderr.decode(errors="replace")
    check(r.returncode == 2, f"-o /dev/full: expected exit 2, found {r.returncode}")
    check("/dev/full" in err and "No space left on device" in err,
          f"-o /dev/full: expected an error naming it and saying why, found {err!r}")
    stream = make_stream(s.inputs, 50, "small.fap")
    pw, txt, _ = make_speech(s.examples, s.inputs, 0.2)
    for args in (["convert", stream], ["synth", "--pw", pw, "--timing", txt, "--timing-format", "audacity"]):
        with open("/dev/full", "wb") as full:
            r = s.run(args, stdout=full)
        err = r.stderr.decode(errors="replace")
        check(r.returncode == 2, f"{args[0]} > /dev/full: expected exit 2, found {r.returncode}")
        check("standard output" in err and "No space left on device" in err,
              f"{args[0]} > /dev/full: expected an error naming standard output, found {err!r}")
    check(not os.listdir(s.tmp) and not os.listdir(s.out), "temporaries left")
    print("/dev/full: exit 2 with the reason, nothing left")


def full_disk_case(s):
    small = os.path.join(s.work, "small-disk")
    os.makedirs(small)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", small],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if r.returncode != 0:
        print(f"cannot mount a small tmpfs here: {r.stderr.decode(errors='replace').strip()}")
        sys.exit(SKIP)
    try:
        out = os.path.join(small, "out.fap")
        with open(out, "w") as f:
            f.write("previous\n")
        stream = make_stream(s.inputs, 2000)
        r, _ = convert_to(s, out, stream)
        err = r.stderr.decode(errors="replace")
        check(r.returncode == 2, f"full tmpfs: expected exit 2, found {r.returncode}: {err}")
        check(out in err and "No space left on device" in err,
              f"full tmpfs: expected an error naming {out}, found {err!r}")
        check(os.listdir(small) == ["out.fap"] and read(out) == b"previous\n",
              f"full tmpfs: expected the previous file alone, found {os.listdir(small)}")
        pw, txt, _ = make_speech(s.examples, s.inputs, 2)
        r = s.run(["synth", "--pw", pw, "--timing", txt, "-o", out])
        check(r.returncode == 2 and out in r.stderr.decode(errors="replace"),
              f"synth on a full tmpfs: exit {r.returncode}: {r.stderr!r}")
        check(os.listdir(small) == ["out.fap"] and read(out) == b"previous\n",
              "synth on a full tmpfs: the previous file changed or a temporary was left")
    finally:
        subprocess.run(["umount", small])
    print("a full file system: exit 2 naming the output, the previous file kept")


def read_only_file_case(s):
    out = os.path.join(s.out, "out.fap")
    with open(out, "w") as f:
        f.write("keep me\n")
    os.chmod(out, 0o444)
    link = os.path.join(s.out, "link.fap")
    os.symlink("out.fap", link)
    before = snapshot(s.out)
    pw, txt, _ = make_speech(s.examples, s.inputs, 0.2)
    for args in (["convert", make_stream(s.inputs, 50, "small.fap"), "-o", out],
                 ["convert", os.path.join(s.inputs, "small.fap"), "-o", link],
                 ["synth", "--pw", pw, "--timing", txt, "-o", out],
                 ["synth", "--pw", pw, "--timing", txt, "--live", "-o", out]):
        r = s.run(args)
        err = r.stderr.decode(errors="replace")
        check(r.returncode == 2, f"{' '.join(args[:1] + args[-2:])}: expected exit 2, found "
              f"{r.returncode}: {err}")
        check(args[-1] in err and "read-only" in err,
              f"{args[0]} -o {args[-1]}: expected an error naming the read-only file, found {err!r}")
        check(snapshot(s.out) == before, f"{args[0]}: the read-only file was touched")
    print("a read-only output file is refused and kept")


def read_only_dir_case(s):
    ro = os.path.join(s.out, "locked")
    os.makedirs(ro)
    os.chmod(ro, 0o555)
    try:
        out = os.path.join(ro, "out.fap")
        pw, txt, _ = make_speech(s.examples, s.inputs, 0.2)
        for args in (["convert", make_stream(s.inputs, 50, "small.fap"), "-o", out],
                     ["synth", "--pw", pw, "--timing", txt, "-o", out]):
            r = s.run(args)
            err = r.stderr.decode(errors="replace")
            check(r.returncode == 2, f"{args[0]} into a 0555 folder: expected exit 2, found "
                  f"{r.returncode}: {err}")
            check(out in err and ro in err and "not writable" in err,
                  f"{args[0]}: expected an error naming the folder, found {err!r}")
            check(os.listdir(ro) == [], f"{args[0]}: written into a read-only folder: {os.listdir(ro)}")
    finally:
        os.chmod(ro, 0o755)
    print("a read-only folder is refused")


def directory_case(s):
    folder = os.path.join(s.out, "folder")
    os.makedirs(folder)
    link = os.path.join(s.out, "to-folder")
    os.symlink("folder", link)
    before = snapshot(s.out)
    for path in (folder, folder + "/", link):
        r, _ = convert_to(s, path)
        err = r.stderr.decode(errors="replace")
        check(r.returncode == 2 and path in err and "is a directory" in err,
              f"-o {path}: expected exit 2 and 'is a directory', found {r.returncode}: {err!r}")
        check(snapshot(s.out) == before and os.listdir(folder) == [], f"-o {path}: something written")
    missing = os.path.join(s.out, "no", "such", "out.fap")
    r, _ = convert_to(s, missing)
    err = r.stderr.decode(errors="replace")
    check(r.returncode == 2 and missing in err and "No such file or directory" in err,
          f"-o into a missing folder: expected exit 2 naming it, found {r.returncode}: {err!r}")
    check(snapshot(s.out) == before, "a missing folder: something written")
    print("folders and missing folders refused")


def no_tmpdir_case(s):
    stream = make_stream(s.inputs, 3000)
    pw, txt, _ = make_speech(s.examples, s.inputs, 1)
    reference = s.run(["synth", "--pw", pw, "--timing", txt]).stdout
    locked = os.path.join(s.work, "locked")
    os.makedirs(locked)
    os.chmod(locked, 0o555)
    try:
        for tmpdir in ("/nonexistent", locked, os.path.join(s.inputs, "long.pw")):
            env = dict(s.env, TMPDIR=tmpdir)
            for args, expected in ((["convert", stream], read(stream)),
                                   (["synth", "--pw", pw, "--timing", txt], reference)):
                out = os.path.join(s.out, "captured")
                with open(out, "wb") as f:
                    r = s.run(args, stdout=f, env=env)
                err = r.stderr.decode(errors="replace")
                check(r.returncode == 0, f"TMPDIR={tmpdir} {args[0]} > file: exit {r.returncode}: {err}")
                check(read(out) == expected, f"TMPDIR={tmpdir} {args[0]} > file: not the stream")
                os.unlink(out)
            check(os.listdir(locked) == [], "written into the unwritable TMPDIR")
    finally:
        os.chmod(locked, 0o755)
    print("standard output without a usable TMPDIR works")


def memory_spool_case(s):
    if any(s.work.startswith(d) for d in ("/tmp/", "/dev/shm/")):
        print("the work folder is under /tmp or /dev/shm, which this case mounts over")
        sys.exit(SKIP)
    probe = subprocess.run(["unshare", "-m", "sh", "-c", "mount -t tmpfs -o ro tmpfs /dev/shm"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if probe.returncode != 0:
        print(f"no private mount namespace here: {probe.stderr.decode(errors='replace').strip()}")
        sys.exit(SKIP)
    stream = make_stream(s.inputs, 3000)
    pw, txt, _ = make_speech(s.examples, s.inputs, 1)
    reference = s.run(["synth", "--pw", pw, "--timing", txt, "--timing-format", "audacity"]).stdout
    converted, synthesized = os.path.join(s.out, "converted"), os.path.join(s.out, "synthesized")
    script = ('mount -t tmpfs -o ro tmpfs /tmp && mount -t tmpfs -o ro tmpfs /dev/shm && '
              'export TMPDIR=/nonexistent && "$0" convert "$1" > "$2" && '
              '"$0" synth --pw "$3" --timing "$4" --timing-format audacity > "$5"')
    r = subprocess.run(["unshare", "-m", "sh", "-c", script, s.fapgen, stream, converted, pw, txt,
                        synthesized], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=s.env)
    err = r.stderr.decode(errors="replace")
    check(r.returncode == 0, f"without any temporary directory: exit {r.returncode}: {err}")
    check(read(converted) == read(stream), "convert without a temporary directory: not the stream")
    check(read(synthesized) == reference, "synth without a temporary directory: not the stream")
    print("no temporary directory at all: the streams kept in memory")


def main():
    if len(sys.argv) != 5:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    fapgen, examples, work, case = sys.argv[1:]
    s = Setup(fapgen, os.path.abspath(examples), os.path.abspath(work))
    if case.startswith("signal-"):
        _, command, name = case.split("-")
        signal_case(s, command, SIGNALS[name])
    elif case in ("symlink", "dangling-symlink", "symlink-chain"):
        links_case(s, case)
    else:
        cases = {"head": head_case, "progress": progress_case, "dev-stdout": dev_stdout_case,
                 "dev-full": dev_full_case, "full-disk": full_disk_case,
                 "read-only-file": read_only_file_case, "read-only-dir": read_only_dir_case,
                 "directory": directory_case, "no-tmpdir": no_tmpdir_case,
                 "memory-spool": memory_spool_case}
        if case not in cases:
            print(__doc__, file=sys.stderr)
            sys.exit(2)
        cases[case](s)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
