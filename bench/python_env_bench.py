"""Step speed from Python against the C++ Env (issue 18's target: within 1.3x
for Hopper). Both run the same episodes: the same pre-drawn actions, reset on
episode end, one thread; best of `reps`, the two interleaved so machine load
hits both alike. Prints the ratio python time / C++ time.

    PYTHONPATH=build/python python3 bench/python_env_bench.py [steps=20000] [reps=5]
"""
import sys
import time

import numpy as np

import obspace

steps = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 5
print(f"Python env.step vs the C++ Env: {steps} steps x {reps} reps (best rep), 1 thread")
print(f"{'task':<26} {'space':<8} {'C++ steps/s':>12} {'Python steps/s':>15} {'ratio':>7}  target <= 1.3")
ok = True
for task, space in [("hopper", "oai"), ("hopper", "ours"), ("inverted_double_pendulum", "oai"), ("ant", "oai")]:
    env = obspace.make(task, space=space)
    nu = env.action_space.shape[0]
    actions = np.random.default_rng(0).uniform(-1, 1, size=(4096, nu)).astype(np.float32)
    rows = [actions[i] for i in range(len(actions))]
    best_py = best_cpp = float("inf")
    for _ in range(reps):
        best_cpp = min(best_cpp, env._core.time_cpp_steps(actions, steps, 0))
        env.reset(seed=0)
        t0 = time.perf_counter()
        for t in range(steps):
            _, _, terminated, truncated, _ = env.step(rows[t % 4096])
            if terminated or truncated:
                env.reset()
        best_py = min(best_py, time.perf_counter() - t0)
    ratio = best_py / best_cpp
    if task == "hopper":
        ok = ok and ratio <= 1.3
    print(f"{task:<26} {space:<8} {steps / best_cpp:>12.0f} {steps / best_py:>15.0f} {ratio:>7.3f}  "
          f"{'ok' if ratio <= 1.3 else 'over'}")
print("overall:", "Hopper within 1.3x of C++" if ok else "target missed")
