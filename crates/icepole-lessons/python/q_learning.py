"""Tabular Q-learning on FrozenLake, as icepole's Q-learning lesson runs it.

Map {{MAP}}, slippery {{SLIPPERY}}, alpha {{ALPHA}}, gamma {{GAMMA}}, {{EPISODES}} episodes, seed {{SEED}}.
icepole's lake is Gymnasium's step for step and its random numbers are NumPy's draw for draw:
the lake's slips and the exploration noise come from one generator, the one
env.reset(seed=...) creates, so this prints the page's returns and its Rewards line.
Needs: pip install gymnasium numpy
"""
{{TRAIN}}


ALPHA = {{ALPHA}}
GAMMA = {{GAMMA}}
EPISODES = {{EPISODES}}
SEED = {{SEED}}

env = {{MAKE_ENV}}
returns = train(env, SEED)
print("Returns:", [float(x) for x in returns])
print("Rewards: {0}".format(goal_counts(returns)))  # @summary
