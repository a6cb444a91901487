"""A random walk through the lesson's three-state MDP, as icepole's MDP lesson walks it from
Reset: seed {{SEED}}, {{STEPS}} moves, gamma {{GAMMA}}. Every draw comes from one NumPy
generator seeded as icepole seeds it, so this prints the page's moves and return.
Needs: pip install numpy
"""
import numpy as np

# P[s][a]: the outcomes of action a in state s, (probability, next state, reward).
{{TABLE}}
INITIAL = {{INITIAL}}
SEED = {{SEED}}
STEPS = {{STEPS}}
GAMMA = {{GAMMA}}


def categorical_sample(probabilities, rng):
    """The first index whose running sum exceeds one uniform draw (Gymnasium's rule)."""
    return int(np.argmax(np.cumsum(probabilities) > rng.random()))


rng = np.random.default_rng(SEED)
s = categorical_sample(INITIAL, rng)  # @reset
G, weight = 0.0, 1.0  # weight is GAMMA**t, one product per step
for t in range(STEPS):
    a = int(rng.integers(len(P[s])))  # @choose
    p, s1, r = P[s][a][categorical_sample([o[0] for o in P[s][a]], rng)]  # @step
    print(f"t {t}: s{s} a{a} -> s{s1}, reward {r}")
    G += weight * r  # @return
    weight *= GAMMA
    s = s1
print("Discounted return:", G)  # @summary
