"""Q-learning on FrozenLake over several seeds, slippery and firm ice side by side, as icepole's
Q-learning lesson compares them.

Map {{MAP}}, alpha {{ALPHA}}, gamma {{GAMMA}}, {{EPISODES}} episodes, seeds {{SEED_TEXT}} on each side.
Every run is the lesson's run, the train() of its Q-learning script: icepole's lake is
Gymnasium's step for step and its random numbers are NumPy's draw for draw, so each run prints
the Rewards line the page's run of that seed gives, and each side the sentence under the page's
chart.
Needs: pip install gymnasium numpy
"""
{{TRAIN}}


ALPHA = {{ALPHA}}
GAMMA = {{GAMMA}}
EPISODES = {{EPISODES}}
SEEDS = {{SEEDS}}
SIDES = [("Slippery ice", {{MAKE_SLIPPERY_ENV}}), ("Firm ice", {{MAKE_FIRM_ENV}})]

for name, env in SIDES:
    last_tenths = []
    for seed in SEEDS:
        num_Gs = goal_counts(train(env, seed))  # @run
        print(f"{name}, seed {seed}: Rewards: {num_Gs}")
        last_tenths.append(int(num_Gs[-1]))
    mean = sum(last_tenths) / len(last_tenths)  # the page's caption: the last tenth's mean
    print(f"{name}: {len(last_tenths)} runs, on average {mean:.1f} goals in the last tenth of each run.")  # @summary
