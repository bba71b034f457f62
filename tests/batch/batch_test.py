#!/usr/bin/env python3
"""`fapgen batch` against `fapgen synth` run one utterance at a time.

    batch_test.py FAPGEN EXAMPLES_DIR DATA_DIR WORK_DIR CASE [PARALLEL]

The corpus: 200 utterances made from the bundled example (the example's annotation with its
timing and with nominal timing, its text read in Cantonese and in Mandarin from the characters,
different seeds, head and lip modes, frame rates and stream names, outputs in folders with
spaces), in a manifest with comments and blank lines between the utterances, whose relative
paths are relative to its folder (the commands run elsewhere). CASE:
  singles          the corpus through `fapgen synth`, one utterance at a time, into
                   WORK_DIR/../synth-outputs: what the cases below compare with (a CTest
                   fixture)
  same-as-synth    batch -j 2: every output byte for byte what `fapgen synth` writes for the
                   same options, exit 0, the summary, nothing else left in the output folders
  shards-parallel  the manifest as two shards run by GNU parallel (PARALLEL): the same outputs;
                   a shard run alone writes exactly its utterances (every second one)
  failures         a bad annotation, a missing timing file and a timing that does not match,
                   among good lines: exit 1, the good outputs written as synth writes them, the
                   failed ones absent, each failure after its manifest line with synth's error
  manifest-error   errors in the manifest: exit 2 before anything runs, each at its line and
                   column; usage errors exit 2
  deterministic    the manifest run twice with -j 2 and once with -j 1: the same bytes
  progress         a progress line of utterances on a pseudo-terminal, erased before the
                   summary; none with stderr a pipe or with --quiet
  docs-examples    docs/batch.md's Slurm job array script (run by bash once per task, as Slurm
                   would) and its local GNU parallel line (PARALLEL) on a corpus of 40: the
                   outputs of synth
"""
import concurrent.futures
import fcntl
import hashlib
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

UTTERANCES = 200
HEADS = ("prosodic", "random", "none")
LIPS = ("fap", "viseme", "both", "none")


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def quote(field):
    """A manifest field: quoted, with \\" and \\\\, when it holds a space or a quote."""
    if not any(c in field for c in ' \t"\\#') and field:
        return field
    return '"' + field.replace("\\", "\\\\").replace('"', '\\"') + '"'


def example_words(examples):
    with open(os.path.join(examples, "victoria-peak.pw"), encoding="utf-8") as f:
        return [line.split() for line in f if line.strip() and not line.startswith("#")]


def make_inputs(examples, inputs):
    """The example's text without its syllables: read from the characters, in either language."""
    os.makedirs(inputs, exist_ok=True)
    path = os.path.join(inputs, "text only.pw")
    with open(path, "w", encoding="utf-8") as f:
        f.write("# The example's PWs without syllables: readings from the characters.\n")
        f.writelines(f"{w[0]} {w[1]} {w[2]}\n" for w in example_words(examples))
    return path


def utterance(i, examples):
    """The options of utterance i: what the manifest line says and what synth is given."""
    pw = os.path.join(examples, "victoria-peak.pw")
    timing = os.path.join(examples, "victoria-peak.txt")
    kind = i % 4
    u = {"pw": pw, "timing": None, "manifest_pw": pw, "options": {}}
    if kind == 0:
        u["timing"] = timing
        if i % 8 == 0:
            u["options"]["timing-format"] = "audacity"
    elif kind == 2:  # relative to the manifest's folder
        u["pw"], u["manifest_pw"] = None, os.path.join("..", "inputs", "text only.pw")
        u["options"]["lang"] = "cmn"
    elif kind == 3:
        u["pw"], u["manifest_pw"] = None, os.path.join("..", "inputs", "text only.pw")
        if i % 3 == 0:
            u["options"]["lang"] = "yue"
    if i % 5 != 0:
        u["options"]["seed"] = str(18446744073709551615 if i == 7 else i * 7919)
    head, lips = HEADS[i % 3], LIPS[(i // 3) % 4]
    if head != "prosodic" or i % 2:
        u["options"]["head"] = head
    if lips != "fap" or i % 2:
        u["options"]["lips"] = lips
    if i % 7 == 3:
        u["options"]["fps"] = "30"
    elif i % 11 == 5:
        u["options"]["fps"] = "50"
    if i % 13 == 0:
        u["options"]["name"] = f"utterance {i}"  # spaces: the header keeps one token
    elif i % 17 == 1:
        u["options"]["name"] = f"named-{i}.fap"
    folder = "sub dir" if i % 9 == 4 else ""
    u["output"] = os.path.join("out", folder, f"u{i:03}.fap")
    return u


def make_manifest(folder, examples, count=UTTERANCES):
    """The corpus' manifest in `folder`; returns its path and the utterances."""
    os.makedirs(os.path.join(folder, "out", "sub dir"), exist_ok=True)
    utterances = [utterance(i, examples) for i in range(count)]
    lines = ["# A corpus made from the bundled example.", ""]
    for i, u in enumerate(utterances):
        if i % 10 == 9:
            lines += ["", f"# after utterance {i}"]
        fields = [u["manifest_pw"], u["timing"] or "-", u["output"]]
        fields += [f"{k}={v}" for k, v in u["options"].items()]
        lines.append("\t".join(quote(f) for f in fields) if i % 6 == 1 else
                     " ".join(quote(f) for f in fields))
    path = os.path.join(folder, "corpus.txt")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return path, utterances


def synth_argv(fapgen, u, manifest_folder, output):
    pw = u["pw"] or os.path.normpath(os.path.join(manifest_folder, u["manifest_pw"]))
    argv = [fapgen, "synth", "--pw", pw, "-o", output]
    if u["timing"]:
        argv += ["--timing", u["timing"]]
    for k, v in u["options"].items():
        argv += [f"--{k}", v]
    return argv


def run_singles(fapgen, utterances, manifest_folder, single):
    """Each utterance through `fapgen synth`, into `single` with the same relative paths (the
    header's name is the output's file name); returns {relative output: bytes}."""
    def one(u):
        out = os.path.join(single, u["output"])
        os.makedirs(os.path.dirname(out), exist_ok=True)
        p = subprocess.run(synth_argv(fapgen, u, manifest_folder, out), capture_output=True)
        if p.returncode != 0:
            fail(f"synth of {u} exited {p.returncode}: {p.stderr.decode(errors='replace')}")
        return u["output"], read_bytes(out)

    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        return dict(pool.map(one, utterances))


def singles_folder(work):
    return os.path.join(os.path.dirname(work), "synth-outputs")


def case_singles(fapgen, examples, work):
    make_inputs(examples, os.path.join(work, "inputs"))
    folder = os.path.join(work, "corpus")
    _, utterances = make_manifest(folder, examples)
    single = singles_folder(work)
    shutil.rmtree(single, ignore_errors=True)
    run_singles(fapgen, utterances, folder, single)
    print(f"{UTTERANCES} utterances through fapgen synth into {single}")


def load_singles(work, utterances):
    """synth's outputs of the `singles` case for these utterances."""
    found = outputs_in(singles_folder(work))
    missing = [u["output"] for u in utterances if u["output"] not in found]
    if missing:
        fail(f"synth's outputs missing from {singles_folder(work)} (run the singles case "
             f"first): {missing[:5]}")
    return {u["output"]: found[u["output"]] for u in utterances}


def outputs_in(folder):
    found = {}
    for root, _, files in os.walk(os.path.join(folder, "out")):
        for name in files:
            path = os.path.join(root, name)
            found[os.path.relpath(path, folder)] = read_bytes(path)
    return found


def expect_same_outputs(what, found, expected):
    missing = sorted(set(expected) - set(found))
    extra = sorted(set(found) - set(expected))
    if missing or extra:
        fail(f"{what}: missing {missing[:5]}, unexpected files {extra[:5]}")
    differ = [k for k in sorted(expected) if found[k] != expected[k]]
    if differ:
        fail(f"{what}: {len(differ)} outputs differ from synth's, the first {differ[0]}")
    # The comparison means something: the utterances' streams are not all alike.
    distinct = len({hashlib.sha256(b).digest() for b in expected.values()})
    if len(expected) >= 100 and distinct < len(expected) // 2:
        fail(f"{what}: only {distinct} distinct streams among {len(expected)}")


def batch(fapgen, args, cwd):
    return subprocess.run([fapgen, "batch", *args], capture_output=True, cwd=cwd)


def expect_status(what, p, status):
    if p.returncode != status:
        fail(f"{what}: expected exit {status}, found {p.returncode}\n"
             f"stderr: {p.stderr.decode(errors='replace')[-3000:]}")


def case_same_as_synth(fapgen, examples, work):
    folder = os.path.join(work, "corpus")
    manifest, utterances = make_manifest(folder, examples)
    make_inputs(examples, os.path.join(work, "inputs"))
    p = batch(fapgen, [manifest, "-j", "2"], cwd=work)  # not the manifest's folder
    expect_status("batch -j 2", p, 0)
    err = p.stderr.decode()
    if f"{UTTERANCES} utterances: {UTTERANCES} written, 0 failed\n" not in err:
        fail(f"batch: no summary in {err[-500:]!r}")
    expected = load_singles(work, utterances)
    expect_same_outputs("batch -j 2", outputs_in(folder), expected)
    print(f"{UTTERANCES} outputs of batch -j 2 equal synth's, one by one")


def case_shards_parallel(fapgen, examples, work, parallel):
    folder = os.path.join(work, "corpus")
    manifest, utterances = make_manifest(folder, examples)
    make_inputs(examples, os.path.join(work, "inputs"))
    argv = [parallel, "--will-cite", "-q", fapgen, "batch", manifest, "--shard", "{}/2", "-j",
            "1", ":::", "1", "2"]
    p = subprocess.run(argv, capture_output=True, cwd=work)
    expect_status("parallel of two shards", p, 0)
    err = p.stderr.decode()
    half = UTTERANCES // 2
    for k in (1, 2):
        summary = f"{half} utterances: {half} written, 0 failed (shard {k}/2 of {UTTERANCES})"
        if summary not in err:
            fail(f"parallel: expected '{summary}' in {err[-500:]!r}")
    expected = load_singles(work, utterances)
    expect_same_outputs("two shards under parallel", outputs_in(folder), expected)

    # A shard alone: every second utterance from the second, comments not counted.
    alone = os.path.join(work, "second")
    os.makedirs(os.path.join(alone, "out", "sub dir"))
    shutil.copy(manifest, alone)
    p = batch(fapgen, [os.path.join(alone, "corpus.txt"), "--shard", "2/2"], cwd=work)
    expect_status("shard 2/2", p, 0)
    second = {u["output"]: expected[u["output"]] for i, u in enumerate(utterances) if i % 2 == 1}
    expect_same_outputs("shard 2/2 alone", outputs_in(alone), second)
    print(f"two shards under GNU parallel wrote the {UTTERANCES} outputs of synth; shard 2/2 "
          f"alone wrote its {len(second)}")


def case_failures(fapgen, examples, data, work):
    folder = os.path.join(work, "corpus")
    os.makedirs(os.path.join(folder, "out"))
    pw, timing = os.path.join(examples, "victoria-peak.pw"), os.path.join(examples,
                                                                         "victoria-peak.txt")
    lines = [
        ("good", [pw, timing, "out/good1.fap"]),
        ("bad annotation", [os.path.join(data, "bad-pa.pw"), "-", "out/bad-pa.fap"]),
        ("good", [pw, "-", "out/good2.fap", "seed=5", "head=random"]),
        ("missing timing", [pw, "no such timing.txt", "out/missing.fap"]),
        ("timing mismatch", [pw, os.path.join(data, "timing-label.txt"), "out/label.fap"]),
        ("good", [pw, timing, "out/good3.fap", "lips=viseme"]),
    ]
    text = "# good and bad lines\n" + "".join(" ".join(quote(f) for f in fields) + "\n"
                                              for _, fields in lines)
    manifest = os.path.join(folder, "m.txt")
    with open(manifest, "w", encoding="utf-8") as f:
        f.write(text)
    p = batch(fapgen, [manifest, "-j", "2"], cwd=work)
    expect_status("batch with failing lines", p, 1)
    err = p.stderr.decode()
    shown = os.path.join(folder, "m.txt")
    if "6 utterances: 3 written, 3 failed\n" not in err:
        fail(f"expected the summary '6 utterances: 3 written, 3 failed', found {err!r}")
    # Each job's report: the lines after its manifest line, up to the next report or the summary.
    blocks, current = {}, None
    for line in err.split("\n"):
        m = re.fullmatch(rf"{re.escape(shown)}:(\d+): in this job:", line)
        if m:
            current = int(m.group(1))
            blocks[current] = []
        elif re.fullmatch(r"\d+ utterances: .*", line):
            current = None
        elif current is not None:
            blocks[current].append(line)
    failed_lines = []
    for n, (what, fields) in enumerate(lines, start=2):
        out = os.path.join(folder, fields[2])
        single = os.path.join(work, "single", os.path.basename(fields[2]))
        os.makedirs(os.path.dirname(single), exist_ok=True)
        argv = [fapgen, "synth", "--pw", fields[0], "-o", single]
        if fields[1] != "-":
            argv += ["--timing", os.path.join(folder, fields[1])]
        for kv in fields[3:]:
            k, v = kv.split("=")
            argv += [f"--{k}", v]
        s = subprocess.run(argv, capture_output=True)
        if what == "good":
            if s.returncode != 0 or not os.path.exists(out) or read_bytes(out) != read_bytes(single):
                fail(f"line {n}: the good output {out} is not synth's")
            continue
        failed_lines.append(n)
        if os.path.exists(out):
            fail(f"line {n} ({what}) failed but {out} was written")
        if n not in blocks:
            fail(f"line {n} ({what}): expected '{shown}:{n}: in this job:' on stderr, found {err!r}")
        # What synth says of the same input, but its notes (a batch shows them with verbose=true).
        said = [l for l in s.stderr.decode().split("\n") if l and ": note: " not in l]
        if s.returncode == 1:  # an input error, located
            if not re.match(r".+:\d+:\d+: error: expected", said[0]):
                fail(f"line {n} ({what}): synth's error is not located: {said!r}")
        elif s.returncode == 2:  # a file that cannot be opened
            said = [l.replace("fapgen synth: ", "error: ", 1) for l in said]
        else:
            fail(f"line {n} ({what}): synth exited {s.returncode}")
        if blocks[n] != said:
            fail(f"line {n} ({what}): expected synth's {said!r} after its manifest line, found "
                 f"{blocks[n]!r}")
    listed = [int(m.group(1)) for m in re.finditer(rf"  failed: {re.escape(shown)}:(\d+): ", err)]
    if listed != failed_lines:
        fail(f"expected the failed lines {failed_lines} in the summary, found {listed}")
    leftovers = [f for f in os.listdir(os.path.join(folder, "out")) if ".tmp." in f]
    if leftovers:
        fail(f"temporaries left behind: {leftovers}")
    print(f"exit 1; lines {failed_lines} failed with synth's errors and wrote nothing; the good "
          f"outputs are synth's")


def case_manifest_error(fapgen, examples, work):
    folder = os.path.join(work, "corpus")
    os.makedirs(os.path.join(folder, "out"))
    pw = os.path.join(examples, "victoria-peak.pw")
    manifest = os.path.join(folder, "m.txt")
    with open(manifest, "w", encoding="utf-8") as f:
        f.write(f"{pw} - out/a.fap\n# a comment\n{pw} - out/b.fap seed=x\n"
                f"{pw} - out/./a.fap\n{pw} \"- out/c.fap\n")
    p = batch(fapgen, [manifest], cwd=work)
    expect_status("a manifest with errors", p, 2)
    err = p.stderr.decode()
    col = len(pw) + 1 + len("- out/b.fap ") + 1
    expect = [
        f"{manifest}:3:{col}: error: seed: expected a whole number from 0 to "
        f"18446744073709551615, found 'x'\n    {pw} - out/b.fap seed=x\n    "
        f"{' ' * (col - 1)}^~~~~~\n",
        f"{manifest}:4:{len(pw) + 4}: error: expected an OUTPUT no other line writes, found "
        "'out/./a.fap', which line 1 writes too\n",
        f"{manifest}:5:{len(pw) + 2}: error: expected a closing '\"'",
        f"fapgen batch: {manifest}: 3 errors in the manifest; nothing was run\n",
    ]
    for e in expect:
        if e not in err:
            fail(f"expected {e!r} on stderr, found {err!r}")
    if os.listdir(os.path.join(folder, "out")):
        fail("a manifest with errors ran its good lines")
    for args, message in [
        ([manifest, "--shard", "0/2"], "--shard: expected K/N"),
        ([manifest, "--shard", "3/2"], "--shard: expected K/N"),
        ([manifest, "-j", "0"], "--jobs: expected 1 or more, found 0"),
        ([], "expected a MANIFEST"),
        ([os.path.join(folder, "none.txt")], "cannot open"),
    ]:
        p = batch(fapgen, args, cwd=work)
        expect_status(f"batch {args}", p, 2)
        if message not in p.stderr.decode():
            fail(f"batch {args}: expected '{message}', found {p.stderr.decode()!r}")
    # A manifest on standard input: its paths are relative to the current folder.
    p = subprocess.run([fapgen, "batch", "-"], input=f"{pw} - out/stdin.fap\n".encode(),
                       capture_output=True, cwd=folder)
    expect_status("batch -", p, 0)
    if not os.path.exists(os.path.join(folder, "out", "stdin.fap")):
        fail("batch -: the output is not below the current folder")
    p = batch(fapgen, ["--help"], cwd=work)
    expect_status("batch --help", p, 0)
    if not p.stdout.startswith(b"Usage: fapgen batch MANIFEST"):
        fail(f"batch --help: {p.stdout[:200]!r}")
    print("manifest errors located, nothing run, exit 2; usage errors exit 2")


def case_deterministic(fapgen, examples, work):
    make_inputs(examples, os.path.join(work, "inputs"))
    runs = []
    for name, jobs in (("first", "2"), ("second", "2"), ("one thread", "1")):
        folder = os.path.join(work, name)
        manifest, _ = make_manifest(folder, examples)
        p = batch(fapgen, [manifest, "-j", jobs], cwd=work)
        expect_status(f"batch -j {jobs}", p, 0)
        runs.append(outputs_in(folder))
    if len(runs[0]) != UTTERANCES:
        fail(f"expected {UTTERANCES} outputs, found {len(runs[0])}")
    for other in runs[1:]:
        if other != runs[0]:
            differ = [k for k in runs[0] if runs[0][k] != other.get(k)]
            fail(f"two runs of the same manifest differ: {differ[:5]}")
    print(f"the same {UTTERANCES} outputs from two runs with -j 2 and one with -j 1")


def run_terminal(argv, cwd):
    """argv with stderr a pseudo-terminal; returns (status, stderr, seconds)."""
    start = time.monotonic()
    master, slave = pty.openpty()
    tty.setraw(slave)
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))
    p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                         stderr=slave, cwd=cwd)
    os.close(slave)
    err = bytearray()
    while True:
        ready, _, _ = select.select([master], [], [], 60)
        if not ready:
            p.kill()
            fail("batch wrote nothing for 60 s")
        try:
            chunk = os.read(master, 65536)
        except OSError:
            break
        if not chunk:
            break
        err += chunk
    status = p.wait()
    os.close(master)
    return status, bytes(err), time.monotonic() - start


def case_progress(fapgen, examples, work):
    # Utterances of the example repeated, made longer until a run lasts well past the delay.
    words = [" ".join(w) for w in example_words(examples)]
    count, copies = 40, 4
    for _ in range(6):
        shutil.rmtree(os.path.join(work, "corpus"), ignore_errors=True)
        folder = os.path.join(work, "corpus")
        os.makedirs(os.path.join(folder, "out"))
        with open(os.path.join(folder, "long.pw"), "w", encoding="utf-8") as f:
            f.write("\n".join(words * copies) + "\n")
        manifest = os.path.join(folder, "m.txt")
        with open(manifest, "w", encoding="utf-8") as f:
            f.writelines(f"long.pw - out/{i}.fap seed={i}\n" for i in range(count))
        argv = [fapgen, "batch", manifest, "-j", "1"]
        status, err, seconds = run_terminal(argv, work)
        if status != 0:
            fail(f"batch exited {status}: {err[-500:]!r}")
        if seconds >= 0.8:
            break
        copies = int(copies * min(50, 1.5 * 0.8 / max(seconds, 0.01))) + 1
    else:
        fail("runs stay under 0.8 s however long the utterances")
    visible = re.sub(rb"\x1b\[[0-9;]*m", b"", err)
    draws = re.findall(rb"\r([^\r\n]*?/40 utterances[^\r\n]*)", visible)
    if not draws:
        fail(f"expected a progress line of utterances on a terminal, found {err[:300]!r}")
    if not visible.endswith(b"\r\x1b[K40 utterances: 40 written, 0 failed\n"):
        fail(f"expected the line erased before the summary, found {visible[-120:]!r}")
    p = subprocess.run(argv, capture_output=True, cwd=work)
    if p.returncode != 0 or p.stderr != b"40 utterances: 40 written, 0 failed\n":
        fail(f"with stderr a pipe: expected the summary alone, found {p.stderr[:300]!r}")
    status, quiet, _ = run_terminal(argv + ["--quiet"], work)
    if status != 0 or b"\r" in quiet or quiet != b"40 utterances: 40 written, 0 failed\n":
        fail(f"--quiet on a terminal: expected the summary alone, found {quiet[:300]!r}")
    last = draws[-1].replace(b"\x1b[K", b"").decode()
    print(f"{len(draws)} progress lines in {seconds:.2f} s, the last {last!r}; none in a pipe "
          f"or with --quiet")


def docs_blocks(path):
    """The indented code blocks of a Markdown file, without their indent."""
    blocks, current = [], []
    with open(path, encoding="utf-8") as f:
        for line in f.read().split("\n"):
            if line.startswith("    "):
                current.append(line[4:])
            elif current and not line.strip():
                current.append("")
            elif current:
                blocks.append("\n".join(current).strip("\n") + "\n")
                current = []
    if current:
        blocks.append("\n".join(current).strip("\n") + "\n")
    return blocks


def case_docs_examples(fapgen, examples, work, parallel):
    docs = os.path.join(os.path.dirname(examples), "docs", "batch.md")
    blocks = docs_blocks(docs)
    slurm = [b for b in blocks if b.startswith("#!/bin/bash\n#SBATCH")]
    local = [b for b in blocks if b.startswith("parallel fapgen batch corpus.txt")]
    if len(slurm) != 1 or len(local) != 1:
        fail(f"expected one Slurm script and one local parallel line in {docs}")
    tasks = re.search(r"#SBATCH --array=1-(\d+)", slurm[0])
    if not tasks:
        fail("the Slurm script has no --array=1-N")
    # `fapgen` and `parallel` as the examples name them.
    bin_dir = os.path.join(work, "bin")
    os.makedirs(bin_dir)
    os.symlink(fapgen, os.path.join(bin_dir, "fapgen"))
    os.symlink(parallel, os.path.join(bin_dir, "parallel"))
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))
    make_inputs(examples, os.path.join(work, "inputs"))
    count = 40
    expected = None
    for name, runs in (("slurm", range(1, int(tasks.group(1)) + 1)), ("parallel", [None])):
        folder = os.path.join(work, name)
        _, utterances = make_manifest(folder, examples, count)
        if expected is None:
            expected = load_singles(work, utterances)
        for task in runs:
            script = slurm[0] if task else local[0]
            task_env = dict(env, SLURM_ARRAY_TASK_ID=str(task), SLURM_CPUS_PER_TASK="1") \
                if task else dict(env, PARALLEL="--will-cite")
            p = subprocess.run(["bash", "-c", script], capture_output=True, cwd=folder,
                               env=task_env)
            expect_status(f"{name} example (task {task})", p, 0)
        expect_same_outputs(f"the {name} example of docs/batch.md", outputs_in(folder), expected)
    print(f"docs/batch.md: the Slurm array ({tasks.group(1)} tasks) and the local parallel line "
          f"wrote the {count} outputs of synth")


def main():
    if len(sys.argv) not in (6, 7):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    fapgen, examples, data, work, case = sys.argv[1:6]
    fapgen, examples, data = (os.path.abspath(p) for p in (fapgen, examples, data))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    work = os.path.abspath(work)
    if case == "singles":
        case_singles(fapgen, examples, work)
    elif case == "same-as-synth":
        case_same_as_synth(fapgen, examples, work)
    elif case == "shards-parallel" and len(sys.argv) == 7:
        case_shards_parallel(fapgen, examples, work, sys.argv[6])
    elif case == "failures":
        case_failures(fapgen, examples, data, work)
    elif case == "manifest-error":
        case_manifest_error(fapgen, examples, work)
    elif case == "deterministic":
        case_deterministic(fapgen, examples, work)
    elif case == "docs-examples" and len(sys.argv) == 7:
        case_docs_examples(fapgen, examples, work, sys.argv[6])
    elif case == "progress":
        case_progress(fapgen, examples, work)
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    shutil.rmtree(work)  # kept only when a check fails


if __name__ == "__main__":
    main()
