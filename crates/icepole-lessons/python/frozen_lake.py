"""FrozenLake's random agent, as icepole's FrozenLake lesson runs it from Reset.

Map {{MAP}}, slippery {{SLIPPERY}}, seed {{SEED}}, {{EPISODES}} episodes. icepole's lake is
Gymnasium's step for step and its random numbers are NumPy's draw for draw: the agent's
actions and the lake's slips come from one generator, the one env.reset(seed=...) creates, so
this prints the page's episodes.
Needs: pip install gymnasium numpy
"""
import gymnasium as gym

SEED = {{SEED}}
EPISODES = {{EPISODES}}

env = {{MAKE_ENV}}
obs, info = env.reset(seed=SEED)  # @reset
rng = env.unwrapped.np_random  # the lake's generator; the agent draws from it too
episode = 0
while True:
    action = int(rng.integers(env.action_space.n))  # @choose
    obs, reward, terminated, truncated, info = env.step(action)  # @step
    print(f"episode {episode}: action {action} -> obs {obs}, reward {reward}, "
          f"terminated {terminated}, truncated {truncated}")
    if terminated or truncated:
        episode += 1
        if episode == EPISODES:
            break
        obs, info = env.reset()
