"""The CartPole episode on icepole's page, its pushes replayed in Gymnasium.

Seed {{SEED}}, episode {{EPISODE}} of the seed (counted from 0), {{STEPS}} pushes so far.
icepole's CartPole is Gymnasium's bit for bit, and each episode starts from the next state of
the generator that env.reset(seed=...) seeds: reset as often as the page was, the episode starts
where the page's did, so each step prints what the page's readout shows.
Needs: pip install gymnasium
"""
import gymnasium as gym

SEED = {{SEED}}
EPISODE = {{EPISODE}}
PUSHES = {{PUSHES}}  # 0 pushes the cart left, 1 right

env = gym.make("CartPole-v0")  # the lesson's version: an episode is cut short at 200 steps
obs, info = env.reset(seed=SEED)  # @reset
for _ in range(EPISODE):
    obs, info = env.reset()  # the starting state of the page's next episode
print("reset: obs", [float(x) for x in obs])
for action in PUSHES:
    obs, reward, terminated, truncated, info = env.step(action)  # @step
    done = terminated or truncated
    print(f"step({action}): obs {[float(x) for x in obs]}, reward {reward}, "
          f"terminated {terminated}, truncated {truncated}")
    if done:
        print("The episode is over: the page's next push starts a new one.")
