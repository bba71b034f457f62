#!/usr/bin/env python3
"""Writes docs/lips.md's settings tables from fapgen itself (docs/lips.md, "Settings").

    python3 docs/tools/lip-settings-table.py path/to/fapgen --write docs/lips.md
    python3 docs/tools/lip-settings-table.py path/to/fapgen --check docs/lips.md

Every [lips.*] key, its default and its source come from `fapgen model`; its range, unit and
the reason for the range from the message `fapgen model --model FILE` gives for a value far out
of range. The page holds three tables (targets, dominance, settings), each between the
markers "<!-- NAME: written by ... -->" and "<!-- end of NAME -->"; --write rewrites them,
--check exits 1 with a unified diff when one differs from what fapgen gives. Python 3 standard library only; the same fapgen gives the same bytes out.
"""

import argparse
import difflib
import os
import re
import subprocess
import sys
import tempfile



def model_rows(fapgen):
    """[(table, key, default text, source)] of the [lips.*] tables, in fapgen's order."""
    text = subprocess.run([fapgen, "model"], check=True, capture_output=True,
                          text=True).stdout
    rows, table = [], None
    for line in text.splitlines():
        m = re.fullmatch(r"\[(.+)\]", line.strip())
        if m:
            table = m.group(1)
            continue
        if not table or not table.startswith("lips.") or "=" not in line:
            continue
        assignment, _, source = line.partition(" # ")
        key, _, value = assignment.partition("=")
        rows.append((table, key.strip(), value.strip(), source.strip()))
    if not rows:
        sys.exit(f"{fapgen} model printed no [lips.*] table")
    return rows


def probe_range(fapgen, table, key, default, work):
    """(range with unit, reason) from the message for a value far above any range."""
    big = "1000000000" if re.fullmatch(r"-?\d+", default) else "1.0e9"
    path = os.path.join(work, "probe.toml")
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"[{table}]\n{key} = {big}\n")
    run = subprocess.run([fapgen, "model", "--model", path], capture_output=True, text=True)
    m = re.search(r"error: expected (\S+) in (.*), found (\S+)$", run.stderr.splitlines()[0]
                  if run.stderr else "")
    if run.returncode == 0 or not m or m.group(1) != f"{table}.{key}":
        sys.exit(f"no range message for {table}.{key}: {run.stderr.strip()!r}")
    text = m.group(2)
    # The reason is the last parenthesised part, which may hold parentheses of its own.
    depth = 0
    for i in range(len(text) - 1, -1, -1):
        depth += {")": 1, "(": -1}.get(text[i], 0)
        if depth == 0:
            return text[:i].strip(), text[i + 1:-1]
    sys.exit(f"cannot read the range of {table}.{key}: {text!r}")


def cell(text):
    return text.replace("|", "\\|")


def tables(fapgen):
    rows = model_rows(fapgen)
    with tempfile.TemporaryDirectory() as work:
        ranges = {(t, k): probe_range(fapgen, t, k, d, work) for t, k, d, _ in rows}
    out = []
    w = out.append

    # Targets: one row per viseme, one column per parameter.
    targets = [r for r in rows if r[0].startswith("lips.targets.")]
    params = list(dict.fromkeys(k for _, k, _, _ in targets))
    visemes = list(dict.fromkeys(t.split(".")[2] for t, _, _, _ in targets))
    value = {(t.split(".")[2], k): d for t, k, d, _ in targets}
    phones = {}
    fap_of = {}
    for t, k, _, src in targets:
        m = re.search(r"\(FAPs? ([\d ]+), (.+)\)$", src)
        if not m:
            sys.exit(f"cannot read the FAPs and phones of {t}.{k}: {src!r}")
        fap_of.setdefault(k, m.group(1).replace(" ", " = F"))
        phones.setdefault(t.split(".")[2], m.group(2))
    unit = {k: ranges[(t, k)][0].split()[-1] for t, k, _, _ in targets}
    w("| MPEG-4 viseme | phones | " + " | ".join(f"`{p}` F{fap_of[p]} ({unit[p]}/1024)"
                                             for p in params) + " |")
    w("|---|---|" + "---|" * len(params))
    for number, v in enumerate(visemes):
        w(f"| {number} `{v}` | {cell(phones[v])} | "
          + " | ".join(value[(v, p)].replace("-", "−") for p in params) + " |")
    w("")
    w("| parameter | range | source (the phones of each viseme are named in `fapgen model`) |")
    w("|---|---|---|")
    for p in params:
        keyed = [(t, k) for t, k, _, _ in targets if k == p]
        span = {ranges[x] for x in keyed}
        if len(span) != 1:
            sys.exit(f"the {p} targets have different ranges: {sorted(span)}")
        (text, reason), = span
        source = next(s for t, k, _, s in targets if k == p)
        source = re.sub(r", [^,()]*\)$", ")", source)  # the viseme's phones differ per row
        w(f"| `{p}` | {cell(text)}: {cell(reason)} | {cell(source)} |")
    w("")

    blocks = {"targets": "\n".join(out) + "\n"}
    out.clear()

    # Dominance: one row per phone class, one column per group, alpha and the two thetas.
    dominance = [r for r in rows if re.fullmatch(r"lips\.dominance\.[^.]+\.[^.]+", r[0])]
    classes = list(dict.fromkeys(t.split(".")[2] for t, _, _, _ in dominance))
    groups = list(dict.fromkeys(t.split(".")[3] for t, _, _, _ in dominance))
    keys = list(dict.fromkeys(k for _, k, _, _ in dominance))
    dv = {(t.split(".")[2], t.split(".")[3], k): d for t, k, d, _ in dominance}
    # The class's phones and the group's FAPs, as the sources name them.
    src = {(t.split(".")[2], t.split(".")[3], k): s for t, k, _, s in dominance}
    pattern = re.compile(r"(?:how strongly|rate of) (.+) on (\w+) \(FAPs ([\d ]+)\)")
    phones, faps, general = {}, {}, {}
    for (c, g, k), s in src.items():
        m = pattern.search(s)
        if not m or m.group(2) != g:
            sys.exit(f"cannot read the class and group of lips.dominance.{c}.{g}.{k}: {s!r}")
        phones.setdefault(c, m.group(1))
        faps.setdefault(g, m.group(3).replace(" ", ", "))
        general.setdefault(k, set()).add(
            s[:m.start(1)] + "the class" + s[m.start(2) - 4:m.start(2)] + "the group"
            + s[m.end():])
    w("**Dominance**, `[lips.dominance.<class>.<group>]`: each cell is "
      + ", ".join(f"`{k}`" for k in keys) + ".")
    w("")
    w("| class (phones) | " + " | ".join(f"`{g}` (FAPs {faps[g]})" for g in groups) + " |")
    w("|---|" + "---|" * len(groups))
    for c in classes:
        w(f"| `{c}` ({cell(phones[c])}) | "
          + " | ".join(", ".join(dv[(c, g, k)] for k in keys) for g in groups) + " |")
    w("")
    w("| key | range | source |")
    w("|---|---|---|")
    for k in keys:
        keyed = [(t, kk) for t, kk, _, _ in dominance if kk == k]
        span = {ranges[x] for x in keyed}
        if len(span) != 1:
            sys.exit(f"the dominance {k} values have different ranges: {sorted(span)}")
        (text, reason), = span
        w(f"| `{k}` | {cell(text)}: {cell(reason)} | "
          + "; ".join(cell(s) for s in sorted(general[k])) + " |")
    w("")

    blocks["dominance"] = "\n".join(out) + "\n"
    out.clear()

    # Everything else, one row per key.
    rest = [r for r in rows if r not in targets and r not in dominance]
    w("| key | default | range | source |")
    w("|---|---|---|---|")
    for t, k, d, s in rest:
        text, reason = ranges[(t, k)]
        w(f"| `{t}.{k}` | {cell(d.replace('-', '−'))} | {cell(text)}: {cell(reason)} | "
          f"{cell(s)} |")
    blocks["settings"] = "\n".join(out) + "\n"
    return blocks


def marker(name):
    return (f"<!-- {name}: written by docs/tools/lip-settings-table.py from fapgen model -->",
            f"<!-- end of {name} -->")


def replace_blocks(page, blocks, path):
    """The page with each block between its markers, and the blocks that differed."""
    changed = []
    for name, text in blocks.items():
        begin, end = marker(name)
        if page.count(begin) != 1 or page.count(end) != 1:
            raise SystemExit(f"{path}:1:1: error: expected the markers {begin} and {end} once "
                             "each, found otherwise")
        start = page.index(begin) + len(begin) + 1
        stop = page.index(end)
        if page[start:stop] != text:
            changed.append((name, page.count("\n", 0, start) + 1, page[start:stop], text))
            page = page[:start] + text + page[stop:]
    return page, changed


def main(argv):
    parser = argparse.ArgumentParser(description="docs/lips.md's settings tables")
    parser.add_argument("fapgen", help="the fapgen program")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--check", metavar="PAGE", help="compare PAGE's tables with fapgen's")
    group.add_argument("--write", metavar="PAGE", help="rewrite PAGE's tables from fapgen's")
    args = parser.parse_args(argv)
    blocks = tables(args.fapgen)
    path = args.check or args.write
    if not path:
        for name, text in blocks.items():
            begin, end = marker(name)
            sys.stdout.write(f"{begin}\n{text}{end}\n\n")
        return 0
    with open(path, encoding="utf-8") as f:
        page = f.read()
    page, changed = replace_blocks(page, blocks, path)
    if args.write:
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(page)
        return 0
    for name, line, written, made in changed:
        print(f"{path}:{line}:1: error: expected the {name} table fapgen gives, found another; "
              "rewrite it with docs/tools/lip-settings-table.py --write", file=sys.stderr)
        sys.stderr.writelines(difflib.unified_diff(written.splitlines(True),
                                                   made.splitlines(True), path, "fapgen model"))
    return 1 if changed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
