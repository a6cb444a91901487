#!/usr/bin/env python3
"""Runs every exported script in a directory and compares its output with what icepole's page
model printed for the same settings (<case>.py against <case>.expected, written by
`cargo run -p icepole-lessons --example python_exports -- DIR`).

Lines are compared as text, except the numbers of lines that hold floats (Returns, the
discounted return): those are parsed and compared as numbers, exactly, since Python's repr and
Rust's shortest text write the same double differently below 1e-4. Scripts without an
.expected file (the DQN's, which need PyTorch) are only compiled. Exits 1 on any difference.
"""
import pathlib
import py_compile
import re
import subprocess
import sys

NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def same(expected, got):
    if expected == got:
        return True
    if expected.split(":")[0] != got.split(":")[0]:
        return False
    a, b = NUMBER.findall(expected), NUMBER.findall(got)
    return len(a) == len(b) and all(float(x) == float(y) for x, y in zip(a, b))


def main(directory):
    failures = 0
    scripts = sorted(pathlib.Path(directory).glob("*.py"))
    if not scripts:
        print(f"no scripts in {directory}")
        return 1
    for script in scripts:
        expected_file = script.with_suffix(".expected")
        if not expected_file.exists():
            py_compile.compile(str(script), doraise=True)
            print(f"compiled  {script.name}")
            continue
        run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True)
        if run.returncode != 0:
            print(f"FAILED    {script.name}: exit {run.returncode}\n{run.stderr}")
            failures += 1
            continue
        expected = expected_file.read_text().splitlines()
        got = run.stdout.splitlines()
        bad = [i for i, (e, g) in enumerate(zip(expected, got)) if not same(e, g)]
        if len(expected) != len(got) or bad:
            first = bad[0] if bad else min(len(expected), len(got))
            print(f"DIFFERS   {script.name} at line {first + 1}:")
            print(f"  page:   {expected[first] if first < len(expected) else '(nothing)'}"[:300])
            print(f"  python: {got[first] if first < len(got) else '(nothing)'}"[:300])
            failures += 1
        else:
            print(f"same      {script.name} ({len(got)} lines)")
    print(f"{len(scripts) - failures} of {len(scripts)} exports print what the page printed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
