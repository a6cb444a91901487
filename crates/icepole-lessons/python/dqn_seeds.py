"""Many seeds of each recipe of icepole's DQN lesson, in PyTorch: seeds {{SEED_TEXT}}.

Each seed is one run of the lesson's DQN script, its train() with the recipe's settings: the
same recipe in law, not in bits. PyTorch initialises and samples in its own way, so a seed here
is not the page's seed; over many seeds each recipe solves about as often, and as soon.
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
