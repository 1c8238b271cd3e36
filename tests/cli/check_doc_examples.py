#!/usr/bin/env python3
"""Runs the examples marked in the documentation and compares the figures
they quote with what the commands print now, so the docs cannot drift.

A marker is an HTML comment on the line before a fenced code block:

  <!-- example: run -->             every line of the block is a command, run
                                    in order (comments after '#' dropped)
  <!-- example: output of CMD -->   CMD is run; the block is what it prints
  <!-- example: output -->          the block's first line is "$ CMD"

Commands run with bash in one scratch folder per file, in document order,
with `cndt` the built command and `data/` the shared data's SemanticKITTI
folder (data/sequences/07 is scan 964 of sequence 07). Quoted output is
compared line by line: a line "key: value" with the line of the same key in
the output, a line without a key must appear as it is, "..." (anywhere in a
quoted line, or on a line of its own) stands for text left out, and the keys
named after "ignore" in the marker (`ignore time`) are measured, so left
alone.

  check_doc_examples.py --cndt PATH --data DIR FILE.md...
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile

MARKER = re.compile(r"^<!-- example: (.*?) -->\s*$")


def blocks(path):
    """(line number, marker text, block lines) for every marked block."""
    lines = open(path, encoding="utf-8").read().split("\n")
    found = []
    for i, line in enumerate(lines):
        m = MARKER.match(line)
        if not m:
            continue
        if i + 1 >= len(lines) or not lines[i + 1].startswith("```"):
            raise SystemExit(f"{path}:{i + 1}: an example marker must come right before a code block")
        end = i + 2
        while end < len(lines) and not lines[end].startswith("```"):
            end += 1
        found.append((i + 1, m.group(1).strip(), lines[i + 2:end]))
    return found


def run(command, cwd, env):
    r = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"`{command}` exited {r.returncode}\n{r.stdout}{r.stderr}")
    return r.stdout


def key_of(line):
    m = re.match(r"^([A-Za-z][A-Za-z0-9 _-]*):", line)
    return m.group(1).strip() if m else None


def matches(quoted, printed):
    """Whether a printed line is the quoted one, "..." standing for any text."""
    parts = [re.escape(p) for p in quoted.rstrip().split("...")]
    return re.fullmatch(".*".join(parts) + (".*" if quoted.rstrip().endswith("...") else ""), printed.rstrip()) is not None


def compare(quoted, printed, ignore):
    """The differences between the quoted lines and the printed output."""
    out_lines = printed.rstrip("\n").split("\n")
    by_key = {}
    for line in out_lines:
        k = key_of(line)
        if k is not None and k not in by_key:
            by_key[k] = line
    problems = []
    for q in quoted:
        if q.strip() in ("", "..."):
            continue
        k = key_of(q)
        if k in ignore:
            continue
        if k is not None:
            actual = by_key.get(k)
            if actual is None:
                problems.append(f"quoted: {q}\n  the output has no line '{k}:'")
            elif not matches(q, actual):
                problems.append(f"quoted:  {q}\n  printed: {actual}")
        elif not any(matches(q, l) for l in out_lines):
            problems.append(f"quoted: {q}\n  no such line in the output")
    return problems


def check_file(path, cndt, data):
    failures = []
    with tempfile.TemporaryDirectory(prefix="cndt-doc-examples-") as work:
        os.symlink(os.path.join(data, "semantickitti"), os.path.join(work, "data"))
        bin_dir = os.path.join(work, "bin")
        os.mkdir(bin_dir)
        os.symlink(os.path.abspath(cndt), os.path.join(bin_dir, "cndt"))
        env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))
        for line_no, marker, body in blocks(path):
            where = f"{path}:{line_no}"
            try:
                if marker == "run":
                    for command in body:
                        command = command.split("#", 1)[0].strip()
                        if command:
                            run(command, work, env)
                    continue
                m = re.match(r"^output(?: of (.*?))?(?:, ignore (.*))?$", marker)
                if not m:
                    raise AssertionError(f"unknown marker '{marker}'")
                command, ignore = m.group(1), set((m.group(2) or "").split())
                quoted = body
                if command is None:
                    if not body or not body[0].startswith("$ "):
                        raise AssertionError("'example: output' needs the block to start with '$ COMMAND'")
                    command, quoted = body[0][2:], body[1:]
                problems = compare(quoted, run(command, work, env), ignore)
                if problems:
                    raise AssertionError(f"`{command}` prints other figures than quoted:\n" + "\n".join(problems))
            except AssertionError as e:
                failures.append(f"{where}: {e}")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cndt", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("files", nargs="+")
    a = parser.parse_args()
    failures, count = [], 0
    for f in a.files:
        count += len(blocks(f))
        failures += check_file(f, a.cndt, a.data)
    for f in failures:
        print(f, file=sys.stderr)
    if count == 0:
        print("no marked example found", file=sys.stderr)
        return 1
    print(f"{count} marked examples, {len(failures)} failing")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
