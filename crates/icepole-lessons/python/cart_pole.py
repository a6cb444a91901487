"""CartPole's random agent, as icepole's CartPole lesson runs it from Reset.

Seed {{SEED}}, {{EPISODES}} episodes. icepole's CartPole is Gymnasium's bit for bit and its
random numbers are NumPy's: the starting states come from the generator env.reset(seed=...)
creates, the pushes from a second generator seeded with the next seed, so this prints the
page's episode lengths.
Needs: pip install gymnasium numpy
"""
import gymnasium as gym
import numpy as np

SEED = {{SEED}}
EPISODES = {{EPISODES}}

env = gym.make("CartPole-v0")  # the lesson's version: an episode is cut short at 200 steps
agent = np.random.default_rng((SEED + 1) % 2**64)
obs, info = env.reset(seed=SEED)  # @reset
lengths = []
while len(lengths) < EPISODES:
    steps, done = 0, False
    while not done:
        action = int(agent.integers(2))  # @choose
        obs, reward, terminated, truncated, info = env.step(action)  # @step
        steps += 1
        done = terminated or truncated
    lengths.append(steps)
    obs, info = env.reset()
print("Episode lengths:", lengths)  # @summary
