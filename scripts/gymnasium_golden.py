#!/usr/bin/env python3
"""Writes the reference numbers icepole's golden tests compare against.

Optional: the Rust tests read the committed JSON and need no Python. To regenerate, from the
repository root:

    pip install "gymnasium>=1.2.1,<2" numpy
    python3 scripts/gymnasium_golden.py

Outputs go to crates/icepole/tests/golden/.
"""
import json
import pathlib
import sys

import numpy as np
import gymnasium as gym
from gymnasium.envs.toy_text.frozen_lake import generate_random_map

OUT = pathlib.Path(__file__).resolve().parent.parent / "crates" / "icepole" / "tests" / "golden"

SEEDS = [0, 1, 7, 42, 123, 2**32 - 1, 2**32, 2**64 - 1]


def write(name, data):
    OUT.mkdir(parents=True, exist_ok=True)
    path = OUT / name
    path.write_text(json.dumps(data, separators=(",", ":")) + "\n")
    print("wrote", path, file=sys.stderr)


def numpy_pcg64():
    """SeedSequence words, raw PCG64 output, and the Generator methods icepole mirrors."""
    cases = []
    for seed in SEEDS:
        words = [int(w) for w in np.random.SeedSequence(seed).generate_state(4, np.uint64)]
        raw = [int(x) for x in np.random.PCG64(seed).random_raw(8)]
        rng = np.random.default_rng(seed)
        doubles = [float(x) for x in rng.random(8)]
        rng = np.random.default_rng(seed)
        uniforms = [float(rng.uniform(-0.05, 0.05)) for _ in range(4)]
        # Scalar integers() calls interleaved with random(): shows NumPy's 32-bit buffering.
        rng = np.random.default_rng(seed)
        mixed = []
        for op in ["i4", "i4", "r", "i4", "i1000", "i4", "i4", "i3", "r", "i1099511627776", "i7"]:
            if op == "r":
                mixed.append(["random", float(rng.random())])
            else:
                n = int(op[1:])
                mixed.append(["integers", n, int(rng.integers(n))])
        legacy = np.random.RandomState(np.random.PCG64(seed))
        normals = [float(x) for x in legacy.standard_normal(9)]
        cases.append({
            "seed": seed,
            "state_words": words,
            "raw": raw,
            "random": doubles,
            "uniform_pm005": uniforms,
            "mixed": mixed,
            "legacy_normal": normals,
        })
    write("numpy_pcg64.json", {"numpy": np.__version__, "cases": cases})


def main():
    numpy_pcg64()


if __name__ == "__main__":
    main()
