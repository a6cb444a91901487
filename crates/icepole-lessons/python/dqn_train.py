import math
import random
from collections import deque

import gymnasium as gym
import numpy as np
import torch
import torch.nn.functional as F


def network():
    """The recipe's network: 4 inputs, the HIDDEN layers with a ReLU after each, 2 outputs."""
    sizes = [4] + HIDDEN + [2]
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(torch.nn.Linear(sizes[i], sizes[i + 1], dtype=torch.float64))
        if i < len(sizes) - 2:
            layers.append(torch.nn.ReLU())
    return torch.nn.Sequential(*layers)


def as_tensor(rows):
    return torch.tensor(np.array(rows), dtype=torch.float64)


def train(seed, log):
    """One run of the recipe whose settings the script's upper-case names hold, from `seed`,
    its progress lines handed to `log`: the episode after which it solved CartPole, or None."""
    random.seed(seed)
    np.random.seed(seed % 2**32)
    torch.manual_seed(seed)
    env = gym.make("CartPole-v0", max_episode_steps=MAX_EPISODE_STEPS)
    env.action_space.seed(seed)
    online = network()
    target = network() if TARGET_NETWORK else online
    target.load_state_dict(online.state_dict())
    optimiser = torch.optim.Adam(online.parameters(), lr=LEARNING_RATE)
    memory = deque(maxlen=REPLAY_CAPACITY)
    steps_done = 0
    lesson_epsilon = 1.0

    def epsilon(episode):
        if EPSILON == "lesson":
            return max(EPSILON_MIN, min(lesson_epsilon, 1.0 - math.log10((episode + 1) * EPSILON_DECAY)))
        if steps_done >= EPSILON_STEPS:
            return EPSILON_END
        return EPSILON_START + steps_done / EPSILON_STEPS * (EPSILON_END - EPSILON_START)

    def update():
        nonlocal lesson_epsilon
        n = min(len(memory), BATCH_SIZE)
        if SAMPLE_WITH_REPLACEMENT:
            batch = [memory[random.randrange(len(memory))] for _ in range(n)]
        else:
            batch = random.sample(memory, n)
        s, a, r, s1, stop = (as_tensor([t[k] for t in batch]) for k in range(5))
        a = a.long()
        with torch.no_grad():
            if DOUBLE_DQN:
                best = online(s1).argmax(dim=1, keepdim=True)
                next_q = target(s1).gather(1, best).squeeze(1)
            else:
                next_q = target(s1).max(dim=1).values
            y = r + GAMMA * next_q * (1.0 - stop)
        q = online(s)
        if LOSS_ON_TAKEN_ACTION_ONLY:
            prediction, goal = q.gather(1, a.unsqueeze(1)).squeeze(1), y
        else:
            goal = q.detach().clone()
            goal[torch.arange(n), a] = y
            prediction = q
        if LOSS == "huber":
            loss = F.smooth_l1_loss(prediction, goal, beta=HUBER_DELTA)
        else:
            loss = F.mse_loss(prediction, goal)
        optimiser.zero_grad()
        loss.backward()
        if MAX_GRAD_NORM is not None:
            torch.nn.utils.clip_grad_norm_(online.parameters(), MAX_GRAD_NORM)
        optimiser.step()
        if TARGET_NETWORK == "soft":
            with torch.no_grad():
                for p, p_target in zip(online.parameters(), target.parameters()):
                    p_target.mul_(1 - TAU).add_(TAU * p)
        if EPSILON == "lesson" and lesson_epsilon > EPSILON_MIN:
            lesson_epsilon *= EPSILON_DECAY

    lengths = deque(maxlen=SOLVE_WINDOW)
    for episode in range(EPISODES):
        obs, info = env.reset(seed=seed) if episode == 0 else env.reset()  # @reset
        done, length = False, 0
        while not done:
            if random.random() <= epsilon(episode):  # @choose
                action = env.action_space.sample()
            else:
                with torch.no_grad():
                    action = int(online(as_tensor([obs])).argmax())
            obs1, reward, terminated, truncated, info = env.step(action)  # @step
            done = terminated or truncated
            stop = terminated if BOOTSTRAP_ON_TRUNCATION else done
            memory.append((obs, action, reward, obs1, float(stop)))
            obs, length, steps_done = obs1, length + 1, steps_done + 1
            if TRAIN_EVERY and len(memory) >= LEARNING_STARTS and steps_done % TRAIN_EVERY == 0:
                update()  # @update
            if TARGET_NETWORK == "hard" and steps_done % COPY_EVERY == 0:
                target.load_state_dict(online.state_dict())
        if not TRAIN_EVERY:
            update()
        lengths.append(length)
        mean = sum(lengths) / len(lengths)
        if mean >= SOLVE_MEAN and episode >= SOLVE_WINDOW:  # @summary
            log(f"Ran {episode} episodes. Solved after {episode - SOLVE_WINDOW} trials")
            return episode - SOLVE_WINDOW
        if episode % 100 == 0:
            log(f"[Episode {episode}] - Mean survival time over last 100 episodes was {mean} ticks.")
    log(f"Did not solve after {EPISODES - 1} episodes")
    return None
