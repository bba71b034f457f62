#!/usr/bin/env python3
"""Every relative link of README.md and docs/*.md leads to a file of the repository, and its
#anchor, if any, to a heading of that page (GitHub's anchors: lower case, punctuation dropped,
spaces as hyphens, repeats numbered -1, -2, ...).

    python3 check_links.py REPO
"""

import os
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def prose_lines(path):
    """(line number, text) outside fenced and indented code blocks."""
    fenced = False
    for n, line in enumerate(open(path, encoding="utf-8").read().splitlines(), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced or line.startswith("    ") and not line.lstrip().startswith(("-", "|", "*")):
            continue
        yield n, line


def anchors(path):
    seen, out = {}, set()
    for _, line in prose_lines(path):
        m = re.match(r"#{1,6} (.*)", line)
        if not m:
            continue
        slug = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-")
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        out.add(slug if count == 0 else f"{slug}-{count}")
    return out


def main(repo):
    pages = [os.path.join(repo, "README.md")]
    docs = os.path.join(repo, "docs")
    pages += sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    problems = []
    for page in pages:
        if not os.path.exists(page):
            continue
        for n, line in prose_lines(page):
            for m in LINK.finditer(line):
                target = m.group(1)
                if re.match(r"[a-z]+:", target):
                    continue
                file_part, _, anchor = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(page), file_part)) \
                    if file_part else page
                where = f"{os.path.relpath(page, repo)}:{n}:{m.start(1) + 1}"
                if not os.path.exists(dest):
                    problems.append(f"{where}: error: expected a file of the repository, "
                                    f"found '{target}'")
                elif anchor and dest.endswith(".md") and anchor not in anchors(dest):
                    problems.append(f"{where}: error: expected a heading of "
                                    f"{os.path.relpath(dest, repo)}, found '#{anchor}'")
    for p in problems:
        print(p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
