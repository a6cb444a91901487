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


MAPS = {
    "4x4": None,
    "8x8": None,
    "SFH,FFG": ["SFH", "FFG"],
    "FFFG,FSHF,HFFF": ["FFFG", "FSHF", "HFFF"],
}


def make_lake(name, slippery, **kwargs):
    desc = MAPS[name]
    if desc is None:
        return gym.make("FrozenLake-v1", map_name=name, is_slippery=slippery, **kwargs)
    return gym.make("FrozenLake-v1", desc=desc, is_slippery=slippery, **kwargs)


def frozenlake_tables():
    """Gymnasium's P for each map, slippery or not, entry order kept."""
    cases = []
    for name in MAPS:
        for slippery in [False, True]:
            env = make_lake(name, slippery).unwrapped
            table = [
                [[[float(p), int(s2), float(r), bool(t)] for (p, s2, r, t) in env.P[s][a]]
                 for a in range(4)]
                for s in range(env.observation_space.n)
            ]
            cases.append({"map": name, "slippery": slippery, "P": table})
    # Gymnasium >= 1.2.1: a chosen success rate and reward schedule (goal, hole, frozen).
    for success_rate, rewards in [(0.5, (5, -1, 0)), (0.8, (1, -2, -0.25))]:
        env = gym.make("FrozenLake-v1", map_name="4x4", is_slippery=True,
                       success_rate=success_rate, reward_schedule=rewards).unwrapped
        table = [
            [[[float(p), int(s2), float(r), bool(t)] for (p, s2, r, t) in env.P[s][a]]
             for a in range(4)]
            for s in range(env.observation_space.n)
        ]
        cases.append({"map": "4x4", "slippery": True, "success_rate": success_rate,
                      "reward_schedule": list(rewards), "P": table})
    write("frozenlake_tables.json", {"gymnasium": gym.__version__, "cases": cases})


def play(env, seed, action_seed, episodes, first_seeded=True):
    """Several episodes: reset(seed) first, then plain resets; random actions from a
    separately seeded action space. Records every observation, `info["prob"]` and the ANSI render."""
    env.action_space.seed(action_seed)
    runs = []
    for k in range(episodes):
        obs, info = env.reset(seed=seed) if (k == 0 and first_seeded) else env.reset()
        steps = []
        render0 = env.render()
        while True:
            a = int(env.action_space.sample())
            obs2, r, term, trunc, step_info = env.step(a)
            steps.append({"action": a, "obs": int(obs2), "reward": float(r),
                          "terminated": bool(term), "truncated": bool(trunc),
                          "prob": float(step_info["prob"]), "render": env.render()})
            if term or trunc:
                break
        runs.append({"reset_obs": int(obs), "reset_prob": float(info["prob"]),
                     "reset_render": render0, "steps": steps})
    return runs


def frozenlake_episodes():
    cases = []
    for name in MAPS:
        for slippery in [False, True]:
            for seed in [0, 5, 42]:
                env = make_lake(name, slippery, render_mode="ansi")
                limit = env.spec.max_episode_steps
                cases.append({"map": name, "slippery": slippery, "seed": seed,
                              "max_episode_steps": limit,
                              "episodes": play(env, seed, seed + 1000, 6)})
    # Termination exactly at the time limit: both flags true on the same step.
    for slippery in [False, True]:
        for seed in range(40):
            env = make_lake("4x4", slippery, render_mode="ansi")
            run = play(env, seed, seed + 7, 1)[0]
            last = run["steps"][-1]
            if last["terminated"] and len(run["steps"]) > 2:
                limit = len(run["steps"])
                env = make_lake("4x4", slippery, render_mode="ansi", max_episode_steps=limit)
                again = play(env, seed, seed + 7, 1)
                assert again[0]["steps"][-1]["terminated"] and again[0]["steps"][-1]["truncated"]
                cases.append({"map": "4x4", "slippery": slippery, "seed": seed,
                              "max_episode_steps": limit, "episodes": again})
                break
    write("frozenlake_episodes.json", {"gymnasium": gym.__version__, "cases": cases})


def frozenlake_random_maps():
    cases = []
    for size in [2, 3, 4, 5, 8, 11]:
        for p in [0.8, 0.5, 1.0, 1.5, 0.35]:
            for seed in [0, 1, 2, 3, 123]:
                if p < 0.5 and size > 5:
                    continue
                rows = generate_random_map(size=size, p=p, seed=seed)
                cases.append({"size": size, "p": p, "seed": seed, "rows": rows})
    write("frozenlake_random_maps.json", {"gymnasium": gym.__version__, "cases": cases})


def lesson_q_learning(slippery, seed, episodes=2000, alpha=0.1, gamma=0.95, map_name="4x4",
                      noise="legacy"):
    """The lesson's loop on Gymnasium, with the environment and the noise sharing one PCG64:
    Generator(bg) for the environment, and for the noise either RandomState(bg).randn (the
    legacy polar method, noise="legacy") or the same Generator's standard_normal (its
    ziggurat, noise="generator"). icepole's QLearning with Pcg64::seed_from_u64(seed) and
    NoiseSampler::LegacyPolar or NoiseSampler::NumpyZiggurat makes the same draws."""
    bg = np.random.PCG64(seed)
    if map_name == "8x8":
        # FrozenLake8x8-v1: the 8x8 map with its registered 200-step limit, as icepole's.
        env = gym.make("FrozenLake8x8-v1", is_slippery=slippery)
    else:
        env = make_lake(map_name, slippery)
    env.reset(seed=0)
    rng = np.random.Generator(bg)
    env.unwrapped.np_random = rng
    if noise == "legacy":
        legacy = np.random.RandomState(bg)
        draw_noise = legacy.randn
    else:
        draw_noise = lambda rows, n: rng.standard_normal((rows, n))
    Q = np.zeros([env.observation_space.n, env.action_space.n])
    rs = np.zeros([episodes])
    steps = 0
    for i in range(episodes):
        r_sum_i = 0
        t = 0
        done = False
        s, _ = env.reset()
        while not done:
            a = np.argmax(Q[s, :] + draw_noise(1, env.action_space.n) * (1. / (i / 10 + 1)))
            s1, r, terminated, truncated, _ = env.step(a)
            done = terminated or truncated
            Q[s, a] = (1 - alpha) * Q[s, a] + alpha * (r + gamma * np.max(Q[s1, :]))
            r_sum_i += r * gamma ** t
            s = s1
            t += 1
            steps += 1
        rs[i] = r_sum_i
    n = len(rs) // 10
    counts = [int(np.sum(rs[k * n:(k + 1) * n] > 0)) for k in range(10)]
    case = {"slippery": slippery, "seed": seed, "episodes": episodes, "alpha": alpha,
            "gamma": gamma, "env_steps": steps, "goal_counts": counts,
            "returns": [float(x) for x in rs], "q": Q.tolist(),
            "rewards_line": "Rewards: {0}".format(np.array(counts, dtype=float))}
    if noise != "legacy":
        case = {"map": map_name, "noise": noise, **case}
    return case


def frozenlake_q_learning():
    cases = [lesson_q_learning(slippery, seed) for slippery in [True, False] for seed in [0, 1]]
    write("frozenlake_qlearning.json", {"gymnasium": gym.__version__, "cases": cases})


def frozenlake_q_learning_generator():
    """The lesson's loop with Generator.standard_normal noise, on three maps."""
    runs = [("4x4", slippery, seed) for slippery in [True, False] for seed in [0, 1]]
    runs += [("8x8", True, 0), ("8x8", False, 1), ("FFFG,FSHF,HFFF", True, 3)]
    cases = [lesson_q_learning(slippery, seed, map_name=name, noise="generator")
             for name, slippery, seed in runs]
    write("frozenlake_qlearning_generator.json",
          {"gymnasium": gym.__version__, "numpy": np.__version__, "cases": cases})


def value_iteration(P, n_states, horizon=None, gamma=1.0, tol=1e-12):
    """Backward induction (horizon) or discounted iteration to convergence; ties -> lowest."""
    V = np.zeros(n_states)
    def q_values(V):
        return np.array([[sum(p * (r + (0.0 if t else gamma * V[s2])) for p, s2, r, t in P[s][a])
                          for a in range(4)] for s in range(n_states)])
    if horizon is not None:
        for _ in range(horizon):
            Q = q_values(V)
            V = Q.max(axis=1)
    else:
        while True:
            Q = q_values(V)
            V2 = Q.max(axis=1)
            if np.max(np.abs(V2 - V)) < tol:
                V = V2
                break
            V = V2
        Q = q_values(V)
    return V, [int(x) for x in np.argmax(Q, axis=1)]


def frozenlake_value_iteration():
    cases = []
    for name, horizon in [("4x4", 100), ("8x8", 200)]:
        P = make_lake(name, True).unwrapped.P
        n = len(P)
        for setting in [{"horizon": horizon}, {"gamma": 0.999}, {"gamma": 0.99}, {"gamma": 1.0}]:
            V, policy = value_iteration(P, n, setting.get("horizon"), setting.get("gamma", 1.0))
            cases.append({"map": name, "slippery": True, **setting,
                          "values": [float(v) for v in V], "policy": policy})
    write("frozenlake_value_iteration.json", {"gymnasium": gym.__version__, "cases": cases})


# The lesson's three-state MDP, typed in from docs/lesson-reference-numbers.md:
# P[s][a] = [(p, s', r), ...].
LESSON_MDP = [
    [[(0.5, 0, 0.0), (0.5, 2, 0.0)], [(1.0, 2, 0.0)]],
    [[(0.7, 0, 5.0), (0.1, 1, 0.0), (0.2, 2, 0.0)], [(0.95, 1, 0.0), (0.05, 2, 0.0)]],
    [[(0.4, 0, 0.0), (0.6, 2, 0.0)], [(0.3, 0, -1.0), (0.3, 1, 0.0), (0.4, 2, 0.0)]],
]


def lesson_mdp_value_iteration():
    """Discounted value iteration on the lesson's MDP, in plain Python."""
    cases = []
    for gamma in [0.5, 0.9, 0.95, 0.99]:
        V = [0.0, 0.0, 0.0]
        while True:
            Q = [[sum(p * (r + gamma * V[s2]) for p, s2, r in a) for a in s] for s in LESSON_MDP]
            V2 = [max(q) for q in Q]
            done = max(abs(x - y) for x, y in zip(V, V2)) < 1e-12
            V = V2
            if done:
                break
        Q = [[sum(p * (r + gamma * V[s2]) for p, s2, r in a) for a in s] for s in LESSON_MDP]
        cases.append({"gamma": gamma, "values": V, "policy": [int(np.argmax(q)) for q in Q]})
    write("mdp_lesson_value_iteration.json", {"cases": cases})


def main():
    numpy_pcg64()
    frozenlake_tables()
    frozenlake_episodes()
    frozenlake_random_maps()
    frozenlake_q_learning()
    frozenlake_q_learning_generator()
    frozenlake_value_iteration()
    lesson_mdp_value_iteration()


if __name__ == "__main__":
    main()
