"""A deep Q-network on CartPole-v0, the recipe of icepole's DQN lesson in PyTorch.

Recipe: {{RECIPE}}. The same recipe in law, not in bits: icepole draws every random number
from one seeded generator and computes in its own order, PyTorch initialises and samples in its
own way, so a seed here is not the page's seed. Over many seeds the recipe behaves the same.
Needs: pip install gymnasium numpy torch
"""
{{TRAIN}}


{{SETTINGS}}

train(SEED, print)
