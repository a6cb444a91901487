#!/usr/bin/env python3
"""Writes crates/icepole/tests/golden/cartpole_*.json from Gymnasium's CartPole.

Optional: the Rust tests read the committed JSON and need no Python.
    pip install gymnasium numpy && python3 scripts/gymnasium_cartpole_golden.py
"""
import json
import warnings
import pathlib

import gymnasium as gym
import numpy as np

OUT = pathlib.Path(__file__).resolve().parent.parent / "crates/icepole/tests/golden"


def obs_list(obs):
    # float32 -> Python float is exact, so the Rust side can cast back to f32 bit for bit.
    return [float(v) for v in np.asarray(obs, dtype=np.float32)]


def trace(env_id, state, actions, integrator="euler", **kwargs):
    """Steps `env_id` from `state` with `actions` (a string of 0/1), past termination too."""
    env = gym.make(env_id, **kwargs)
    env.reset(seed=0)
    # Not a constructor argument: an attribute the step reads.
    env.unwrapped.kinematics_integrator = integrator
    env.unwrapped.state = np.array(state, dtype=np.float64)
    steps = []
    for t, a in enumerate(actions):
        obs, reward, terminated, truncated, _ = env.step(int(a))
        steps.append({
            "t": t + 1,
            "obs": obs_list(obs),
            "state": [float(v) for v in env.unwrapped.state],
            "reward": float(reward),
            "terminated": bool(terminated),
            "truncated": bool(truncated),
        })
        if truncated:
            break
    return {"env_id": env_id, "integrator": integrator, "sutton_barto_reward": kwargs.get("sutton_barto_reward", False), "state": state, "actions": actions, "steps": steps}


def seeded_resets():
    out = []
    env = gym.make("CartPole-v1").unwrapped
    for seed in [0, 1, 42, 123, 2**32 - 1, 12345678901234]:
        for bounds in [None, (-0.1, 0.1), (-1.0, 0.5)]:
            options = None if bounds is None else {"low": bounds[0], "high": bounds[1]}
            obs, _ = env.reset(seed=seed, options=options)
            state = [float(v) for v in env.state]
            # A second, unseeded reset continues the same generator.
            obs2, _ = env.reset(options=options)
            out.append({
                "seed": seed,
                "low": -0.05 if bounds is None else bounds[0],
                "high": 0.05 if bounds is None else bounds[1],
                "obs": obs_list(obs),
                "state": state,
                "next_obs": obs_list(obs2),
            })
    return out


def main():
    warnings.filterwarnings("ignore")  # stepping past termination on purpose
    OUT.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(7)
    traces = []
    start = [0.01, -0.02, 0.03, 0.04]
    traces.append(trace("CartPole-v1", start, "0" * 40))
    traces.append(trace("CartPole-v1", start, "1" * 40))
    traces.append(trace("CartPole-v1", start, "01" * 30))
    traces.append(trace("CartPole-v1", [0.0, 0.0, 0.0, 0.0], "0110" * 10))
    # Near the edges: termination by x and by theta, in both directions.
    traces.append(trace("CartPole-v1", [2.35, 1.0, 0.0, 0.0], "1" * 12))
    traces.append(trace("CartPole-v1", [-2.35, -1.0, 0.0, 0.0], "0" * 12))
    traces.append(trace("CartPole-v1", [0.0, 0.0, 0.2, 0.5], "1" * 12))
    traces.append(trace("CartPole-v1", [0.0, 0.0, -0.2, -0.5], "0" * 12))
    for _ in range(6):
        s = [float(v) for v in rng.uniform(-0.2, 0.2, size=4)]
        acts = "".join(str(int(a)) for a in rng.integers(0, 2, size=60))
        traces.append(trace("CartPole-v1", s, acts))
    traces.append(trace("CartPole-v1", start, "01" * 30, sutton_barto_reward=True))
    traces.append(trace("CartPole-v1", [0.0, 0.0, 0.2, 0.5], "1" * 12, sutton_barto_reward=True))
    traces.append(trace("CartPole-v1", start, "1" * 30, integrator="semi-implicit"))
    traces.append(trace("CartPole-v1", [0.0, 0.0, 0.15, 0.3], "1" * 15, integrator="semi-implicit"))
    # A balancing policy that survives to the time limits: truncation at 200 and 500.
    for env_id, n in [("CartPole-v0", 260), ("CartPole-v1", 560)]:
        env = gym.make(env_id)
        env.reset(seed=3)
        env.unwrapped.state = np.array([0.0, 0.0, 0.01, 0.0])
        acts = []
        state = env.unwrapped.state
        for _ in range(n):
            a = 1 if state[2] + 0.5 * state[3] > 0 else 0
            acts.append(str(a))
            env.step(a)
            state = env.unwrapped.state
        traces.append(trace(env_id, [0.0, 0.0, 0.01, 0.0], "".join(acts)))
    (OUT / "cartpole_traces.json").write_text(json.dumps(traces))
    (OUT / "cartpole_resets.json").write_text(json.dumps(seeded_resets()))
    print("wrote", len(traces), "traces")


if __name__ == "__main__":
    main()
