"""Many seeds of each of the two recipes of icepole's DQN lesson, in PyTorch: seeds {{SEED_TEXT}}.

Each seed is one run of the lesson's DQN script, the same train() with the recipe's settings:
the same recipe in law, not in bits. icepole draws every random number from one seeded
generator and computes in its own order, PyTorch initialises and samples in its own way, so a
seed here is not the page's seed and its "solved after" is another; over many seeds each recipe
solves about as often, and about as soon, as on the page.
Needs: pip install gymnasium numpy torch
"""
{{TRAIN}}


SEEDS = {{SEEDS}}
# Each recipe's settings, as the one-run script writes them.
RECIPES = {
    "lesson": dict(
{{LESSON}}
    ),
    "improved": dict(
{{IMPROVED}}
    ),
}

for name, settings in RECIPES.items():
    globals().update(settings)  # train() reads the recipe from these names
    solved = []
    for seed in SEEDS:
        after = train(seed, log=lambda line: None)  # @run
        verdict = f"not solved in {EPISODES} episodes" if after is None else f"solved after {after}"
        print(f"{name}, seed {seed}: {verdict}")
        if after is not None:
            solved.append(after)
    median = f", median solved after {float(np.median(solved))}" if solved else ""
    print(f"{name}: solved {len(solved)} of {len(SEEDS)} seeds{median}")
