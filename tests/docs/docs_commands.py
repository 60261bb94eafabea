#!/usr/bin/env python3
"""The docs test (issue 30): every `swarmbt` command shown in README.md and docs/*.md runs.

A command is a line of a fenced code block that starts with `swarmbt SUBCOMMAND ` (or
`./build/app/swarmbt`, `build/app/swarmbt`, after an optional `$ ` prompt; a trailing `\\`
continues it, a `# ...` comment is dropped), and an inline code span of the same form that
names at least one file. Lines with placeholders (TREE, FILE, [--png], A|B, ...) are usage
synopses, and `swarmbt SUBCOMMAND: ...` lines are printed output: both are skipped.

A file the docs show (a fenced block right after a line that ends with "`NAME`:", such as
"`small.xml`:") is written into every scratch folder under that name, so that the commands that
use it run on what the reader sees.

Each document's commands run in order, in a scratch folder of their own whose examples/,
tests/, bench/ and groot_templates/ are the project's (read only) and whose docs/images/ and
/tmp/ paths are the scratch folder's own, so nothing in the project is written. The work is
bounded: --generations and --runs are capped at 2 (an evolve without --generations gets
--generations 2), and a run folder runs/NAME that a command reads before any command made it
is made by a tiny evolution (tests/data/gp/tiny.xml); an evolve without --resume starts from a
fresh --out folder. Every command must exit with status 0.

Usage: docs_commands.py SOURCE_DIR SWARMBT_EXE
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

SUBCOMMANDS = {"check", "compact", "evolve", "expand", "extract", "fmt", "groot", "plot", "replay", "robustness",
               "simulate", "snapshot", "tick"}
PROGRAM = re.compile(r"^(?:\$ )?(?:\./)?(?:build/app/)?swarmbt (\w+)(?= )")
PLACEHOLDER = re.compile(r"(^|\s)[A-Z][A-Z0-9_]+(\.\.\.)?(?=\s|$|,)|\[|\||\.\.\.|\bN\b|sN\b")
FILE_ARGUMENT = re.compile(r"\.(xml|trace|csv|html|svg|png|txt)\b|(^|\s)runs/")


def commands_of(path):
    """(line number, command text) of every command shown in one Markdown file."""
    found = []
    lines = open(path, encoding="utf-8").read().split("\n")
    in_block = False
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.lstrip().startswith("```"):
            in_block = not in_block
            i += 1
            continue
        if in_block:
            text = line.strip()
            start = i + 1
            while text.endswith("\\") and i + 1 < len(lines):
                i += 1
                text = text[:-1].rstrip() + " " + lines[i].strip()
            found.append((start, text))
        else:
            for span in re.findall(r"`([^`]+)`", line):
                if FILE_ARGUMENT.search(span):
                    found.append((i + 1, span.strip()))
        i += 1
    result = []
    for number, line in found:
        for text in (part.strip() for part in line.split(" && ")):
            m = PROGRAM.match(text)
            if not m or m.group(1) not in SUBCOMMANDS:
                continue
            text = re.sub(r"\s+#.*$", "", text[text.index("swarmbt"):])
            if not PLACEHOLDER.search(text):
                result.append((number, text))
    return result


def shown_files(path):
    """{name: text} of the files a Markdown file shows: "`NAME`:" and the fenced block after it."""
    files = {}
    lines = open(path, encoding="utf-8").read().split("\n")
    for i, line in enumerate(lines[:-1]):
        m = re.search(r"`([\w.-]+\.\w+)`:$", line.strip())
        j = i + 1
        while m and j < len(lines) and not lines[j].strip():
            j += 1
        if m and j < len(lines) and lines[j].startswith("```"):
            end = next(k for k in range(j + 1, len(lines)) if lines[k].startswith("```"))
            files[m.group(1)] = "\n".join(lines[j + 1:end]) + "\n"
    return files


def bounded(arguments):
    """The command's arguments with its work capped."""
    out = []
    has_generations = False
    i = 0
    while i < len(arguments):
        a = arguments[i]
        if a in ("--generations", "--runs") and i + 1 < len(arguments) and arguments[i + 1].isdigit():
            has_generations |= a == "--generations"
            out += [a, str(min(int(arguments[i + 1]), 2))]
            i += 2
            continue
        out.append(a.replace("/tmp/", "tmp/"))
        i += 1
    if out[0] == "evolve" and not has_generations:
        out += ["--generations", "2"]
    return out


def run(exe, scratch, arguments, log):
    result = subprocess.run([exe] + arguments, cwd=scratch, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            timeout=300)
    log.write("$ swarmbt " + " ".join(shlex.quote(a) for a in arguments) + "\n")
    log.write(result.stdout.decode("utf-8", "replace")[-2000:])
    return result.returncode, result.stdout.decode("utf-8", "replace")


def main():
    source, exe = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    documents = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(source, "docs")) if f.endswith(".md"))
    failures, ran = [], 0
    shown = {}
    for document in documents:
        shown.update(shown_files(os.path.join(source, document)))
    for document in documents:
        commands = commands_of(os.path.join(source, document))
        if not commands:
            continue
        scratch = tempfile.mkdtemp(prefix="swarmbt-docs-")
        try:
            for shared in ("examples", "tests", "bench", "groot_templates"):
                os.symlink(os.path.join(source, shared), os.path.join(scratch, shared))
            for own in ("docs/images", "tmp", "runs"):
                os.makedirs(os.path.join(scratch, own))
            for name, text in shown.items():
                with open(os.path.join(scratch, name), "w", encoding="utf-8") as f:
                    f.write(text)
            with open(os.path.join(scratch, "log.txt"), "w") as log:
                for number, text in commands:
                    arguments = bounded(shlex.split(text)[1:])
                    # A run folder read before any command of the document made it: a tiny one.
                    for a in arguments[1:]:
                        m = re.match(r"^(runs/[^/]+)", a)
                        made_here = arguments[0] == "evolve" and "--out" in arguments and \
                            arguments[arguments.index("--out") + 1] == m.group(1) if m else False
                        if m and not made_here and not os.path.exists(os.path.join(scratch, m.group(1), "generations.csv")):
                            shutil.rmtree(os.path.join(scratch, m.group(1)), ignore_errors=True)
                            run(exe, scratch, ["evolve", "--config", "tests/data/gp/tiny.xml", "--out", m.group(1),
                                               "--generations", "2"], log)
                    if arguments[0] == "evolve" and "--resume" not in arguments and "--out" in arguments:
                        shutil.rmtree(os.path.join(scratch, arguments[arguments.index("--out") + 1]), ignore_errors=True)
                    status, output = run(exe, scratch, arguments, log)
                    ran += 1
                    if status != 0:
                        failures.append(f"{document}:{number}: `{text}` exited with status {status}: "
                                        + (output.strip().split("\n")[0][:300] if output.strip() else "no output"))
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
    for f in failures:
        print(f)
    print(f"docs test: {ran} documented commands run, {len(failures)} failed")
    if ran == 0:
        print("docs test: no command found (the extraction is broken)")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
