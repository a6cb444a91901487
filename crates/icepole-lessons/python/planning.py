"""Value and policy iteration, one sweep at a time, as icepole's Planning lesson runs them.

Settings: {{SETTINGS}}.
Both planners only read the model P: no episode is played and no random number is drawn. Every
q(s, a) adds its outcomes up in the order the table lists them, as icepole does, so the largest
changes, values and policies printed here are the page's, to the last bit.
Needs: {{NEEDS}}
"""
import numpy as np
{{IMPORTS}}

# The model: P[s][a] lists the outcomes of action a in state s as
# (probability, next state, reward, terminated).
{{MODEL}}
n_states, n_actions = len(P), len(P[0])

METHOD = {{METHOD}}  # "value" or "policy"
GAMMA = {{GAMMA}}
TOLERANCE = 1e-12  # a sweep has converged when no value moved by this much or more
IMPROVEMENT_MARGIN = 1e-9  # improvement switches only to an action better by more than this (relative)
# The page's budget, counted in outcomes backed up: it stops a run that would take too long.
MAX_WORK = 50_000_000
OUTCOMES = sum(len(P[s][a]) for s in range(n_states) for a in range(n_actions))
work = 0


def backup(V, s, a):
    """q(s, a): over the outcomes of a in s, probability times (reward + GAMMA V(next state)).
    An outcome that ends the episode adds probability times reward only: nothing follows it."""
    global work
    work += len(P[s][a])
    q = 0.0
    for p, s1, r, terminated in P[s][a]:
        q += p * (r + (0.0 if terminated else GAMMA * V[s1]))
    return q


def value_iteration_sweep(V):
    """Every state gets its largest q, all computed from the values before the sweep."""
    new_V, greedy = np.zeros(n_states), np.zeros(n_states, dtype=int)
    for s in range(n_states):
        q = [backup(V, s, a) for a in range(n_actions)]  # @backup
        greedy[s] = int(np.argmax(q))  # the lowest action on ties
        new_V[s] = q[greedy[s]]
    return new_V, float(np.max(np.abs(new_V - V))), greedy


def evaluation_sweep(V, policy):
    """Every state gets the q of the policy's own action, from the values before the sweep."""
    new_V = np.array([backup(V, s, policy[s]) for s in range(n_states)])
    return new_V, float(np.max(np.abs(new_V - V)))


def improve(V, policy):
    """The greedy policy for V, keeping the current action unless another is clearly better."""
    new_policy, changed = policy.copy(), []
    for s in range(n_states):
        q = [backup(V, s, a) for a in range(n_actions)]
        best, current = int(np.argmax(q)), q[policy[s]]
        if best != policy[s] and q[best] > current + IMPROVEMENT_MARGIN * (1 + abs(current)):
            new_policy[s] = best
            changed.append(s)
    return new_policy, changed


def endless_rewards(actions):
    """With GAMMA = 1 a value is the plain sum of rewards until the episode ends. That sum has no
    end if the start can reach a state whose episode can never end and that it keeps coming back
    to, where a reward other than 0 is paid. actions(s) lists the actions allowed in s."""
    def onward(s):  # where one move from s can lead without ending the episode
        return {s1 for a in actions(s) for p, s1, r, terminated in P[s][a] if p > 0 and not terminated}

    def reach(s):  # every state reachable from s, s included
        seen, todo = {s}, [s]
        while todo:
            for s1 in onward(todo.pop()) - seen:
                seen.add(s1)
                todo.append(s1)
        return seen

    for s in sorted(reach(START)):
        group = reach(s)
        never_ends = not any(o[3] for t in group for a in actions(t) for o in P[t][a] if o[0] > 0)
        comes_back = all(s in reach(t) for t in group)
        pays = any(o[2] != 0 for a in actions(s) for o in P[s][a] if o[0] > 0)
        if never_ends and comes_back and pays:
            return s
    return None


def run_value_iteration():
    """Sweeps from V = 0 until no value moves by TOLERANCE or more, or the budget is spent."""
    V = np.zeros(n_states)  # @reset
    if GAMMA == 1 and endless_rewards(lambda s: range(n_actions)) is not None:
        print("refused: with gamma = 1 the sum of rewards has no end here")
        return V, None
    max_sweeps = max(1, MAX_WORK // OUTCOMES)
    for sweep in range(1, max_sweeps + 1):
        V, delta, greedy = value_iteration_sweep(V)  # @sweep
        print(f"sweep {sweep}: largest change {delta!r}")
        if delta < TOLERANCE:
            print(f"converged after {sweep} sweeps")
            break
    else:
        print(f"out of budget after {max_sweeps} sweeps: V is an estimate")
    return V, greedy


def run_policy_iteration():
    """From action 0 everywhere: evaluation sweeps until the values settle, then one improvement,
    until an improvement changes nothing (or the budget is spent)."""
    V, policy = np.zeros(n_states), np.zeros(n_states, dtype=int)
    if GAMMA == 1 and endless_rewards(lambda s: [policy[s]]) is not None:
        print("refused: with gamma = 1 the sum of rewards has no end here")
        return V, None
    sweep = improvements = 0
    evaluated = False
    while work < MAX_WORK:
        if not evaluated:
            V, delta = evaluation_sweep(V, policy)  # @evaluate
            sweep += 1
            print(f"sweep {sweep}: largest change {delta!r}")
            evaluated = delta < TOLERANCE
            continue
        new_policy, changed = improve(V, policy)  # @improve
        if changed and GAMMA == 1 and endless_rewards(lambda s: [new_policy[s]]) is not None:
            print("stopped: with gamma = 1 the improved policy's sum of rewards has no end")
            return V, policy
        improvements += 1
        print(f"improvement {improvements}: changed {changed}")
        if not changed:
            print(f"stable after {sweep} sweeps and {improvements} improvements")
            return V, policy
        policy, evaluated = new_policy, False
    print(f"out of budget after {sweep} sweeps: V is an estimate")
    return V, policy


V, policy = run_value_iteration() if METHOD == "value" else run_policy_iteration()
print("V:", [float(v) for v in V])  # @summary
print("policy:", None if policy is None else [int(a) for a in policy])
