import gymnasium as gym
import numpy as np


def train(env, seed):
    """The lesson's Q-learning on `env` from `seed`, for EPISODES episodes: each episode's
    discounted return. The lake's slips and the exploration noise both come from the generator
    env.reset(seed=...) creates, as icepole draws them."""
    Q = np.zeros([env.observation_space.n, env.action_space.n])
    returns = np.zeros(EPISODES)
    rng = None
    for i in range(EPISODES):
        obs, info = env.reset(seed=seed) if i == 0 else env.reset()  # @reset
        if rng is None:
            rng = env.unwrapped.np_random  # the noise shares the lake's generator
        s, r_sum, t, done = obs, 0.0, 0, False
        while not done:
            # The greedy action after adding standard normal noise, one draw per action, that
            # shrinks as the episodes go by.
            a = int(np.argmax(Q[s, :] + rng.standard_normal((1, env.action_space.n)) * (1.0 / (i / 10 + 1))))  # @choose
            s1, r, terminated, truncated, info = env.step(a)  # @step
            done = terminated or truncated
            Q[s, a] = (1 - ALPHA) * Q[s, a] + ALPHA * (r + GAMMA * np.max(Q[s1, :]))  # @update
            r_sum += r * GAMMA**t  # @return
            s, t = s1, t + 1
        returns[i] = r_sum
    return returns


def goal_counts(returns):
    """The lesson's summary: how often the goal was reached in each tenth of the run."""
    N = len(returns) // 10
    num_Gs = np.zeros(10)
    for k in range(10):
        num_Gs[k] = np.sum(returns[k * N:(k + 1) * N] > 0)
    return num_Gs
