#!/usr/bin/env python3
"""The value of stop-wait-go against running into a standing vehicle, on the project's reward.

The reward of envs/sumo/in_process_env.cpp (paper Eq. 9, env.reward.*) on a straight path with
no tracking error is  speed * v  per step (dt = env.dt), plus env.reward.success at the goal,
minus env.reward.cost times the step's cost (a collision costs clip(7.5 * v_rel, 1, 50)).
Discounted by gamma per step. Scene: the ego at V0 m/s, a standing vehicle GAP m ahead of its
front, the goal DIST m ahead. Options:
  crash: keep V0 until the gap is closed, then the episode ends with the collision's cost;
  stop-wait-go: brake at B m/s^2 to a stop (short of the vehicle), stand W s, then accelerate
  at A m/s^2 up to V0 and drive on to the goal (the vehicle has left).
Prints the discounted return of both for W = 0..30 s and each reward variant.
"""
import sys

DT, GAMMA = 0.1, 0.99
V0, GAP, DIST = 8.0, 20.0, 100.0
B, A = 3.0, 3.0           # the rule driver's comfortable braking, env.max_accel
COST_PER_SPEED, COST_MIN, COST_MAX = 7.5, 1.0, 50.0


def crash(success, cost_weight, speed=1.0):
    g, t, s, ret = 1.0, 0, 0.0, 0.0
    while s < GAP:
        s += V0 * DT
        ret += g * speed * V0
        g *= GAMMA
    c = min(max(COST_PER_SPEED * V0, COST_MIN), COST_MAX)
    return ret - (g / GAMMA) * cost_weight * c


def stop_wait_go(wait, success, cost_weight, speed=1.0):
    g, s, v, ret = 1.0, 0.0, V0, 0.0
    while v > 0.0:                      # brake
        v = max(0.0, v - B * DT)
        s += v * DT
        ret += g * speed * v
        g *= GAMMA
    g *= GAMMA ** round(wait / DT)       # stand: reward 0
    while s < DIST:                      # go
        v = min(V0, v + A * DT)
        s += v * DT
        ret += g * speed * v
        g *= GAMMA
    return ret + (g / GAMMA) * success


VARIANTS = [
    ("paper (success 10, cost 0)", 10.0, 0.0),
    ("success 100", 100.0, 0.0),
    ("success 1000", 1000.0, 0.0),
    ("cost 1 per unit", 10.0, 1.0),
    ("cost 2 per unit", 10.0, 2.0),
    ("cost 4 per unit", 10.0, 4.0),
]

if __name__ == "__main__":
    waits = [0, 5, 10, 13, 15, 20, 25, 30]
    print("| reward | crash | " + " | ".join(f"wait {w} s" for w in waits) + " | longest wait that beats the crash |")
    print("|---|---|" + "---|" * len(waits) + "---|")
    for name, success, cost in VARIANTS:
        c = crash(success, cost)
        values = [stop_wait_go(w, success, cost) for w in waits]
        longest = None
        w = 0.0
        while w <= 120.0 and stop_wait_go(w, success, cost) > c:
            longest = w
            w += 0.5
        cells = " | ".join(f"{v:.1f}" for v in values)
        lw = "none" if longest is None else (">120 s" if longest >= 120.0 else f"{longest:.1f} s")
        print(f"| {name} | {c:.1f} | {cells} | {lw} |")
    sys.exit(0)
