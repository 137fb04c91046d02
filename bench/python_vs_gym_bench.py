"""obspace beside the tools users know, measured in one run on one core:
env steps/s of obspace's environments against Gymnasium's own MuJoCo tasks
(through gymnasium.make, unwrapped, and vectorized), and SAC training
steps/s of `obspace train` against Stable-Baselines3's SAC at the same
network and batch ([256, 256], 256, one update per step, one thread).

    .venv/bin/python bench/python_vs_gym_bench.py [--env-steps 20000] [--reps 3] [--sac-steps 2000]
                                                  [--skip-env] [--skip-sac]

Each pair runs the same pre-drawn actions, interleaved rep by rep so that
machine load hits both alike; the best rep counts. Ratios are obspace's
speed over the other's (> 1: obspace faster). Needs gymnasium, mujoco and
stable-baselines3 (scripts/setup.sh puts them in .venv).
"""
import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import csv  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402

import numpy as np  # noqa: E402

import obspace  # noqa: E402

TASKS = [("Hopper-v4", "hopper"), ("Walker2d-v4", "walker2d"), ("HalfCheetah-v4", "half_cheetah"),
         ("InvertedDoublePendulum-v4", "inverted_double_pendulum"), ("Ant-v4", "ant")]


def time_env(env, actions, steps):
    env.reset(seed=0)
    t0 = time.perf_counter()
    for t in range(steps):
        _, _, term, trunc, _ = env.step(actions[t % len(actions)])
        if term or trunc:
            env.reset()
    return time.perf_counter() - t0


def time_vec(venv, actions, steps):
    venv.reset(seed=0)
    t0 = time.perf_counter()
    for t in range(steps):
        venv.step(actions[t % len(actions)])
    return time.perf_counter() - t0


def env_table(gym, steps, reps, nvec):
    print(f"Env steps/s, {steps} steps x {reps} reps (best), one thread; vectorized: {nvec} envs")
    print("| task | how | obspace | Gymnasium | ratio |")
    print("|---|---|---|---|---|")
    for gym_id, _ in TASKS:
        rows = []
        for how in ("gymnasium.make", "unwrapped"):
            ours, theirs = gym.make("obspace/" + gym_id), gym.make(gym_id)
            if how == "unwrapped":
                ours, theirs = ours.unwrapped, theirs.unwrapped
            nu = ours.action_space.shape[0]
            actions = np.random.default_rng(0).uniform(-1, 1, (4096, nu)).astype(np.float32)
            best = [float("inf"), float("inf")]
            for _ in range(reps):
                best[0] = min(best[0], time_env(ours, actions, steps))
                best[1] = min(best[1], time_env(theirs, actions, steps))
            rows.append((how, steps / best[0], steps / best[1]))
        for mode in ("sync", "async"):
            ours = gym.make_vec("obspace/" + gym_id, num_envs=nvec, vectorization_mode=mode)
            theirs = gym.make_vec(gym_id, num_envs=nvec, vectorization_mode=mode)
            nu = ours.single_action_space.shape[0]
            actions = np.random.default_rng(0).uniform(-1, 1, (64, nvec, nu)).astype(np.float32)
            best = [float("inf"), float("inf")]
            vsteps = max(1, steps // nvec)
            for _ in range(reps):
                best[0] = min(best[0], time_vec(ours, actions, vsteps))
                best[1] = min(best[1], time_vec(theirs, actions, vsteps))
            ours.close()
            theirs.close()
            rows.append((f"{mode} vector x{nvec}", vsteps * nvec / best[0], vsteps * nvec / best[1]))
        for how, a, b in rows:
            print(f"| {gym_id} | {how} | {a:,.0f} | {b:,.0f} | {a / b:.2f} |")


def obspace_train_rate(steps, starts, tmp):
    run = os.path.join(tmp, "obspace-train")
    shutil.rmtree(run, ignore_errors=True)
    total = starts + steps
    subprocess.run([obspace.cli(), "train", "--task", "Hopper-v4", "--space", "oai", "--steps", str(total),
                    "--seed", "0", "--run", run, "--set", f"sac.learning_starts={starts}",
                    "--set", f"log_interval={starts}", "--set", "eval_freq=0", "--set", "test_episodes=1",
                    "--set", "sac.hidden=[256, 256]", "--set", "sac.batch_size=256"],
                   check=True, capture_output=True)
    with open(os.path.join(run, "progress.csv"), newline="") as f:
        t = {int(float(r["time/total_timesteps"])): float(r["time/time_elapsed"]) for r in csv.DictReader(f)}
    return (total - starts) / (t[total] - t[starts])


def sb3_train_rate(gym, gym_id, steps, starts):
    import torch
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback

    torch.set_num_threads(1)
    marks = {}

    class Clock(BaseCallback):
        def _on_step(self):
            if self.num_timesteps in (starts, starts + steps):
                marks[self.num_timesteps] = time.perf_counter()
            return True

    model = SAC("MlpPolicy", gym.make(gym_id), learning_starts=starts, batch_size=256, seed=0, device="cpu",
                policy_kwargs={"net_arch": [256, 256]}, verbose=0)
    model.learn(total_timesteps=starts + steps, callback=Clock())
    return steps / (marks[starts + steps] - marks[starts])


def sac_table(gym, steps, reps):
    import stable_baselines3
    import torch
    starts = 1000
    print()
    print(f"SAC training steps/s on Hopper-v4 after {starts} random steps, {steps} steps of one update each, "
          f"[256, 256], batch 256, one thread, {reps} reps interleaved (best)")
    best = {"obspace": 0.0, "sb3-obspace": 0.0, "sb3-gym": 0.0}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(reps):
            best["obspace"] = max(best["obspace"], obspace_train_rate(steps, starts, tmp))
            best["sb3-obspace"] = max(best["sb3-obspace"], sb3_train_rate(gym, "obspace/Hopper-v4", steps, starts))
            best["sb3-gym"] = max(best["sb3-gym"], sb3_train_rate(gym, "Hopper-v4", steps, starts))
    print(f"| learner | environment | steps/s | obspace train / this |")
    print("|---|---|---|---|")
    print(f"| obspace train (fused engine, its default GEMM) | obspace | {best['obspace']:.0f} | 1.00 |")
    print(f"| SB3 {stable_baselines3.__version__} SAC (torch {torch.__version__}) | obspace (gymnasium.make) | "
          f"{best['sb3-obspace']:.0f} | {best['obspace'] / best['sb3-obspace']:.2f} |")
    print(f"| SB3 {stable_baselines3.__version__} SAC (torch {torch.__version__}) | Gymnasium's Hopper-v4 | "
          f"{best['sb3-gym']:.0f} | {best['obspace'] / best['sb3-gym']:.2f} |")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--env-steps", type=int, default=20000)
    p.add_argument("--reps", type=int, default=3)
    p.add_argument("--vec", type=int, default=8)
    p.add_argument("--sac-steps", type=int, default=2000)
    p.add_argument("--skip-sac", action="store_true")
    p.add_argument("--skip-env", action="store_true")
    args = p.parse_args()
    warnings.filterwarnings("ignore")
    try:
        import gymnasium as gym
        import mujoco  # noqa: F401
    except ImportError:
        sys.exit("python_vs_gym_bench: needs gymnasium and mujoco (scripts/setup.sh puts them in .venv; "
                 "run it with .venv/bin/python)")
    with open("/proc/cpuinfo") as f:
        cpu = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), "?")
    print(f"CPU: {cpu}; OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', 'unset')}")
    if not args.skip_env:
        env_table(gym, args.env_steps, args.reps, args.vec)
    if not args.skip_sac:
        sac_table(gym, args.sac_steps, args.reps)


if __name__ == "__main__":
    main()
