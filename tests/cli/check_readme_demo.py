#!/usr/bin/env python3
"""Runs the demo (scripts/demo.sh, without its package check and build) and
compares what it prints with the README's copy of that output, the code
block between <!-- demo:begin --> and <!-- demo:end -->, line for line, so
that the README's tables cannot drift from what the demo prints.

Measured figures are left alone: the simulator's and the demo's durations
and the "ms per scan" column. The octovis lines depend on whether
build-octovis/octovis exists on the machine, so that part is compared only
when the demo prints the same variant the README quotes. The demo writes
into a scratch folder; its paths are compared as the README's build/demo
and build/tools/cndt.

  check_readme_demo.py --cndt PATH --demo scripts/demo.sh README.md
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile


def quoted_block(readme):
    """The lines of the first code block between the demo markers."""
    text = open(readme, encoding="utf-8").read()
    m = re.search(r"<!-- demo:begin -->(.*?)<!-- demo:end -->", text, re.S)
    if not m:
        raise SystemExit(f"{readme}: no <!-- demo:begin --> ... <!-- demo:end --> section")
    block = re.search(r"^```[^\n]*\n(.*?)^```", m.group(1), re.S | re.M)
    if not block:
        raise SystemExit(f"{readme}: the demo section has no code block")
    return block.group(1).rstrip("\n").split("\n")


MEASURED = [
    (re.compile(r"\d+ scans in [0-9.]+ s \(\d+ scans/s\)"), lambda m: m.group(0).split(" in ")[0] + " in <s>"),
    (re.compile(r"done in \d+ s after the build"), lambda m: "done in <s> s after the build"),
]


def normalised(lines):
    """The lines with the measured figures masked and the octovis part set apart."""
    out, octovis = [], []
    in_octovis = False
    for line in lines:
        if line.startswith("In octovis"):
            in_octovis = True
        elif in_octovis and not line.startswith(" ") and not line.startswith("then "):
            in_octovis = False
        if in_octovis:
            octovis.append(line.rstrip())
            continue
        for pattern, mask in MEASURED:
            line = pattern.sub(mask, line)
        cells = line.split("|")
        # The summary table's rows: | mode | ... | ms per scan |
        if len(cells) == 9 and cells[1].strip() in ("octomap", "ndt-om", "c-ndt-om"):
            cells[7] = " <ms> "
            line = "|".join(cells)
        out.append(line.rstrip())
    return out, octovis


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cndt", required=True)
    parser.add_argument("--demo", required=True)
    parser.add_argument("readme")
    a = parser.parse_args()
    quoted, quoted_octovis = normalised(quoted_block(a.readme))
    with tempfile.TemporaryDirectory(prefix="cndt-readme-demo-") as work:
        out_dir = os.path.join(work, "demo")
        r = subprocess.run(["bash", a.demo, "--cndt", a.cndt, "--out", out_dir], capture_output=True, text=True)
        if r.returncode != 0:
            print(f"{a.demo} exited {r.returncode}\n{r.stdout}{r.stderr}", file=sys.stderr)
            return 1
        printed_text = r.stdout.replace(out_dir, "build/demo").replace(a.cndt, "build/tools/cndt")
    printed, printed_octovis = normalised(printed_text.rstrip("\n").split("\n"))
    problems = []
    for i in range(max(len(quoted), len(printed))):
        q = quoted[i] if i < len(quoted) else "<nothing>"
        p = printed[i] if i < len(printed) else "<nothing>"
        if q != p:
            problems.append(f"line {i + 1}:\n  README:  {q}\n  printed: {p}")
    # The same octovis variant (with or without build-octovis) must read the same.
    if printed_octovis[:1] == quoted_octovis[:1] and printed_octovis != quoted_octovis:
        problems.append("the octovis lines differ:\n  README:  " + "\n  README:  ".join(quoted_octovis) +
                        "\n  printed: " + "\n  printed: ".join(printed_octovis))
    if problems:
        print(f"{a.readme}: the demo prints other lines than the README quotes "
              f"(measured times and ms per scan left alone):", file=sys.stderr)
        print("\n".join(problems[:20]), file=sys.stderr)
        return 1
    print(f"{len(quoted)} lines of the README's demo output match what the demo prints")
    return 0


if __name__ == "__main__":
    sys.exit(main())
