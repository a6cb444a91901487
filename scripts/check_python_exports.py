#!/usr/bin/env python3
"""Runs every exported script in a directory and compares its output with what icepole's page
model printed for the same settings (<case>.py against <case>.expected, written by
`cargo run -p icepole-lessons --example python_exports -- DIR`).

Lines are compared as text, except the numbers of lines that hold floats (Returns, the
discounted return): those are parsed and compared as numbers, exactly, since Python's repr and
Rust's shortest text write the same double differently below 1e-4. Scripts without an
.expected file (the DQN's, which need PyTorch) are only compiled. The scripts run one per
processor at a time: each is a process of its own, and most of its time is Python starting up
and importing NumPy. Exits 1 on any difference.
"""
import concurrent.futures
import os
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


def check(script):
    """Compiles or runs one script; returns the line to print and whether it failed."""
    expected_file = script.with_suffix(".expected")
    if not expected_file.exists():
        py_compile.compile(str(script), doraise=True)
        return f"compiled  {script.name}", False
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True)
    if run.returncode != 0:
        return f"FAILED    {script.name}: exit {run.returncode}\n{run.stderr}", True
    expected = expected_file.read_text().splitlines()
    got = run.stdout.splitlines()
    bad = [i for i, (e, g) in enumerate(zip(expected, got)) if not same(e, g)]
    if len(expected) != len(got) or bad:
        first = bad[0] if bad else min(len(expected), len(got))
        page = expected[first] if first < len(expected) else "(nothing)"
        python = got[first] if first < len(got) else "(nothing)"
        lines = [
            f"DIFFERS   {script.name} at line {first + 1}:",
            f"  page:   {page}"[:300],
            f"  python: {python}"[:300],
        ]
        return "\n".join(lines), True
    return f"same      {script.name} ({len(got)} lines)", False


def main(directory):
    scripts = sorted(pathlib.Path(directory).glob("*.py"))
    if not scripts:
        print(f"no scripts in {directory}")
        return 1
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        results = list(pool.map(check, scripts))
    for line, _ in results:
        print(line)
    failures = sum(failed for _, failed in results)
    print(f"{len(scripts) - failures} of {len(scripts)} exports print what the page printed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
