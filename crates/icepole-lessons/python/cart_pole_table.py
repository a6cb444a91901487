"""Why CartPole needs a network: a Q-table over its observation's numbers cut into bins, against
the weights of the DQN lesson's network, sized as icepole's CartPole lesson sizes them.

{{BINS}} bins for each number. Prints the sentence under the page's slider.
Needs: pip install gymnasium numpy
"""
import gymnasium as gym
import numpy as np

BINS = {{BINS}}
HIDDEN = {{HIDDEN}}  # the DQN lesson's network: the observation in, these hidden layers, a Q-value per action out

env = gym.make("CartPole-v0")
NUMBERS = env.observation_space.shape[0]  # 4: the cart's position and speed, the pole's angle and its rate
ACTIONS = int(env.action_space.n)  # 2: push left, push right
# A row for every combination of the numbers' bins, a Q-value for each action in it.
q_table = np.zeros((BINS,) * NUMBERS + (ACTIONS,))
rows = q_table.size // ACTIONS
sizes = [NUMBERS] + HIDDEN + [ACTIONS]
weights = sum(n_in * n_out + n_out for n_in, n_out in zip(sizes, sizes[1:]))  # with the biases
print(f"{BINS} bins for each of the {NUMBERS} numbers: {BINS}^{NUMBERS} = {rows:,} table rows, "  # @summary
      f"{q_table.size:,} Q-values, each learnt only from the steps that land in its own row. "
      f"The lesson's network has {weights:,} weights, and nearby states share them.")
