"""Why CartPole needs a network: a Q-table over its four numbers cut into bins, against the
weights of the DQN lesson's network, sized as icepole's CartPole lesson sizes them.

{{BINS}} bins for each number. Prints the sentence under the page's slider.
Needs: pip install numpy
"""
import numpy as np

BINS = {{BINS}}
HIDDEN = {{HIDDEN}}  # the DQN lesson's network: 4 inputs, these hidden layers, 2 outputs

# A row for every combination of the four numbers' bins, a Q-value for each of the 2 actions.
q_table = np.zeros((BINS, BINS, BINS, BINS, 2))
rows = q_table.size // 2
sizes = [4] + HIDDEN + [2]
weights = sum(n_in * n_out + n_out for n_in, n_out in zip(sizes, sizes[1:]))  # with the biases
print(f"{BINS} bins for each of the 4 numbers: {BINS}^4 = {rows:,} table rows, {q_table.size:,} "  # @summary
      "Q-values, each learnt only from the steps that land in its own row. "
      f"The lesson's network has {weights:,} weights, and nearby states share them.")
