#!/usr/bin/env python3
"""The docs' links test: every relative link of README.md and docs/*.md names a file that exists
and, with a #fragment into a Markdown file, a heading (GitHub's anchors: lower case, spaces to
'-', punctuation dropped, repeats numbered) or an <a id="..."> that it has. The "SPEC §n"
citations of the docs point into docs/semantics.md this way, so they cannot go stale.

Usage: docs_links.py SOURCE_DIR
"""
import os
import re
import sys


def outside_code(path):
    """(line number, line) of a Markdown file, fenced code blocks left out."""
    in_code = False
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        if line.startswith("```"):
            in_code = not in_code
        elif not in_code:
            yield number, line


def anchor(heading):
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading.replace("`", "")).strip().lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path):
    found, seen = set(), {}
    for _, line in outside_code(path):
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m:
            a = anchor(m.group(1))
            found.add(a if a not in seen else f"{a}-{seen[a]}")
            seen[a] = seen.get(a, 0) + 1
        found.update(re.findall(r'<a\s+(?:id|name)="([^"]+)"', line))
    return found


def main():
    root = os.path.abspath(sys.argv[1])
    documents = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(root, "docs")) if f.endswith(".md"))
    known, broken, checked = {}, [], 0
    for document in documents:
        path = os.path.join(root, document)
        for number, line in outside_code(path):
            for target in re.findall(r"\]\(([^)\s]+)\)", line):
                if re.match(r"^[a-z]+:", target):
                    continue  # https:, mailto:
                name, _, fragment = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(path), name)) if name else path
                checked += 1
                if not os.path.exists(dest):
                    broken.append(f"{document}:{number}: {target}: no such file")
                elif fragment and dest.endswith(".md"):
                    if dest not in known:
                        known[dest] = anchors(dest)
                    if fragment not in known[dest]:
                        broken.append(f"{document}:{number}: {target}: no heading or anchor #{fragment}")
    for b in broken:
        print(b)
    print(f"docs links: {checked} links checked, {len(broken)} broken")
    return 1 if broken or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
