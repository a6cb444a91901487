"""Q-learning on FrozenLake over several seeds, slippery and firm ice side by side, as icepole's
Q-learning lesson compares them.

Map {{MAP}}, alpha {{ALPHA}}, gamma {{GAMMA}}, {{EPISODES}} episodes, seeds {{SEED_TEXT}} on each side.
Every run is the lesson's run, the loop of its Q-learning script: icepole's lake is Gymnasium's
step for step and its random numbers are NumPy's draw for draw, the slips and the exploration
noise both from the generator env.reset(seed=...) creates. So each run prints the Rewards line
the page's run of that seed gives, and each side the sentence under the page's chart.
Needs: pip install gymnasium numpy
"""
import gymnasium as gym
import numpy as np

ALPHA = {{ALPHA}}
GAMMA = {{GAMMA}}
EPISODES = {{EPISODES}}
SEEDS = {{SEEDS}}
SIDES = [("Slippery ice", {{MAKE_SLIPPERY_ENV}}), ("Firm ice", {{MAKE_FIRM_ENV}})]


def train(env, seed):
    """One run of the lesson's Q-learning from `seed`: each episode's discounted return."""
    Q = np.zeros([env.observation_space.n, env.action_space.n])
    returns = np.zeros(EPISODES)
    rng = None
    for i in range(EPISODES):
        obs, info = env.reset(seed=seed) if i == 0 else env.reset()
        if rng is None:
            rng = env.unwrapped.np_random  # the noise shares the lake's generator
        s, r_sum, t, done = obs, 0.0, 0, False
        while not done:
            # The greedy action after adding standard normal noise, one draw per action, that
            # shrinks as the episodes go by.
            a = int(np.argmax(Q[s, :] + rng.standard_normal((1, env.action_space.n)) * (1.0 / (i / 10 + 1))))
            s1, r, terminated, truncated, info = env.step(a)
            done = terminated or truncated
            Q[s, a] = (1 - ALPHA) * Q[s, a] + ALPHA * (r + GAMMA * np.max(Q[s1, :]))
            r_sum += r * GAMMA**t
            s, t = s1, t + 1
        returns[i] = r_sum
    return returns


for name, env in SIDES:
    last_tenths = []
    for seed in SEEDS:
        returns = train(env, seed)  # @run
        # The lesson's summary: how often the goal was reached in each tenth of the run.
        N = len(returns) // 10
        num_Gs = np.zeros(10)
        for k in range(10):
            num_Gs[k] = np.sum(returns[k * N:(k + 1) * N] > 0)
        print(f"{name}, seed {seed}: Rewards: {num_Gs}")
        last_tenths.append(int(num_Gs[-1]))
    mean = sum(last_tenths) / len(last_tenths)  # the page's caption: the last tenth's mean
    print(f"{name}: {len(last_tenths)} runs, on average {mean:.1f} goals in the last tenth of each run.")  # @summary
