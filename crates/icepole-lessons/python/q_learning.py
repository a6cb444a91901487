"""Tabular Q-learning on FrozenLake, as icepole's Q-learning lesson runs it.

Map {{MAP}}, slippery {{SLIPPERY}}, alpha {{ALPHA}}, gamma {{GAMMA}}, {{EPISODES}} episodes, seed {{SEED}}.
icepole's lake is Gymnasium's step for step and its random numbers are NumPy's draw for draw:
the lake's slips and the exploration noise come from one generator, the one
env.reset(seed=...) creates, so this prints the page's returns and its Rewards line.
Needs: pip install gymnasium numpy
"""
import gymnasium as gym
import numpy as np

ALPHA = {{ALPHA}}
GAMMA = {{GAMMA}}
EPISODES = {{EPISODES}}
SEED = {{SEED}}

env = {{MAKE_ENV}}
Q = np.zeros([env.observation_space.n, env.action_space.n])
returns = np.zeros(EPISODES)
rng = None
for i in range(EPISODES):
    obs, info = env.reset(seed=SEED) if i == 0 else env.reset()  # @reset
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

print("Returns:", [float(x) for x in returns])
# The lesson's summary: how often the goal was reached in each tenth of the run.
N = len(returns) // 10
num_Gs = np.zeros(10)
for k in range(10):
    num_Gs[k] = np.sum(returns[k * N:(k + 1) * N] > 0)
print("Rewards: {0}".format(num_Gs))  # @summary
