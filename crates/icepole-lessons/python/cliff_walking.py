"""Q-learning, SARSA and Expected SARSA on CliffWalking, raced as icepole's lesson races them.

{{EPISODES}} episodes per run, seeds {{SEED_TEXT}}, epsilon {{EPSILON}}, alpha {{ALPHA}}, gamma {{GAMMA}}, slippery {{SLIPPERY}}.
icepole's CliffWalking is Gymnasium's step for step and its random numbers are NumPy's draw
for draw. Each run draws everything from one generator, the one env.reset(seed=...) creates:
the resets, the environment's moves (the slips on slippery ground) and the agent's choices, in
the order icepole draws them. So this prints the page's numbers for every agent and seed.
Needs: pip install gymnasium numpy
"""
import gymnasium as gym
import numpy as np

EPISODES = {{EPISODES}}
ALPHA = {{ALPHA}}
EPSILON = {{EPSILON}}
GAMMA = {{GAMMA}}
SLIPPERY = {{SLIPPERY}}
SEEDS = {{SEEDS}}
AGENTS = ["Q-learning", "SARSA", "Expected SARSA"]
SETTLED = 100  # the page's status line averages the last 100 episodes
CAP = 1000  # the most moves of a greedy episode on slippery ground

env = gym.make("CliffWalking-v1", is_slippery=SLIPPERY)


def choose(rng, q):
    """Epsilon-greedy: one rng.random() against EPSILON; below it a random action, otherwise
    one of the best, picked at random when several tie (no draw when one is best)."""
    if rng.random() < EPSILON:  # @choose
        return int(rng.integers(env.action_space.n))
    return int(rng.choice(np.flatnonzero(q == q.max())))


def expected_value(q):
    """The mean of q under the epsilon-greedy policy: 1 - EPSILON on the best action, EPSILON
    spread over all four. The four are added left to right, as icepole adds them."""
    return (1 - EPSILON) * q.max() + EPSILON * ((q[0] + q[1] + q[2] + q[3]) / 4)


def train(agent, seed):
    """One run of `agent` from `seed`: each episode's sum of rewards, and the table learnt."""
    Q = np.zeros((env.observation_space.n, env.action_space.n))
    sums = []
    for i in range(EPISODES):
        s, info = env.reset(seed=seed) if i == 0 else env.reset()  # @reset
        rng = env.unwrapped.np_random  # the agent draws from the environment's generator
        a = choose(rng, Q[s])
        total = 0
        while True:
            s1, r, terminated, truncated, info = env.step(a)  # @step
            # Where the three differ: the target, the value the update moves Q[s, a] towards.
            if agent == "Q-learning":
                target = Q[s1].max()  # @q_learning_target
            elif agent == "SARSA":
                a1 = None if terminated else choose(rng, Q[s1])  # chosen now, taken next
                target = 0.0 if terminated else Q[s1, a1]  # @sarsa_target
            else:
                target = expected_value(Q[s1])  # @expected_sarsa_target
            Q[s, a] = (1 - ALPHA) * Q[s, a] + ALPHA * (r + GAMMA * target)  # @update
            total += r  # @return
            if terminated or truncated:
                break
            s, a = s1, (a1 if agent == "SARSA" else choose(rng, Q[s1]))
        sums.append(total)
    return sums, Q


def greedy_path(Q, seed):
    """Where the greedy policy (the lowest action on ties) goes from the start, and the return
    if it reaches the goal. On firm ground the walk is certain, and stops when it comes back to
    a state it has seen (it would loop forever); on slippery ground it is one episode sampled
    from `seed`, at most CAP moves."""
    s, info = env.reset(seed=seed)
    path, total = [s], 0
    while len(path) <= CAP:
        s, r, terminated, truncated, info = env.step(int(np.argmax(Q[s])))
        path.append(s)
        total += r
        if terminated:
            return path, total
        if not SLIPPERY and s in path[:-1]:
            break
    return path, None


def page_mean(runs):
    """The page's status line: each episode's mean over the seeds, then the mean of the last
    SETTLED of those, added up in order as the page adds them."""
    per_episode = [sum(column) / len(column) for column in zip(*runs)]
    last = per_episode[-SETTLED:]
    total = 0.0
    for m in last:
        total += m
    return total / len(last)


settled = {}
for agent in AGENTS:
    runs = []
    for seed in SEEDS:
        sums, Q = train(agent, seed)
        runs.append(sums)
        path, ret = greedy_path(Q, seed)
        ending = f"return {ret}" if ret is not None else "never reaches the goal"
        print(f"{agent}, seed {seed}: sum of rewards over all {EPISODES} episodes {sum(sums)}, "
              f"last five {sums[-5:]}, value of the start max Q[{path[0]}] = {Q[path[0]].max()}")
        print(f"  greedy path, {len(path) - 1} moves, {ending}: {' '.join(map(str, path))}")
    settled[agent] = page_mean(runs)
means = ", ".join(f"{agent} {settled[agent]:.1f}" for agent in AGENTS)
print(f"Mean sum of rewards over the last {min(SETTLED, EPISODES)} episodes: {means}")  # @summary
