#!/usr/bin/env python3
"""Stable-Baselines3's SAC on obspace's Hopper and on Gymnasium's own, with
the parity experiment's settings (issue 38): the "learner against learner,
environment against environment" cells beside obspace's committed runs
(results/repro/parity).

    .venv/bin/python scripts/sb3_parity.py --cell all --seeds 0-4    # both cells, seed by seed
    .venv/bin/python scripts/sb3_parity.py --cell sb3-obspace --seeds 0-4
    .venv/bin/python scripts/sb3_parity.py --cell sb3-gym --seeds 0-4 --task Walker2d-v4

Each cell is a folder results/repro/<cell>_<task>/ with csv/evaluations.csv
and csv/episodes.csv in the columns of obspace's exports (so
scripts/parity_stats.py and claim_stats.py read them as they read obspace's),
csv/trials.csv (one row per finished seed: wall time, versions, CPU) and
settings.yaml (every SB3 argument used). A seed's rows are written when the
seed has finished; rerunning continues with the seeds not yet there. While a
seed trains, a checkpoint (model and replay buffer) is kept under
runs/sb3_parity/ (never committed) every --checkpoint steps; a rerun on the
same machine resumes from it, with a fresh episode at the resumed step, and
says so in trials.csv's "resumed_at" column.

Settings (experiments/repro/parity.yaml's, in SB3's names): lr 1e-3 (actor,
critics and entropy: SB3 has one), fixed ent_coef 0.2, learning_starts
10000, net_arch [256, 256], batch 256, gamma 0.99, tau 0.005, train_freq 1,
gradient_steps 1, buffer 1e6, one torch thread; evaluation every 10k steps,
10 deterministic episodes on a separate environment seeded seed + 10000.
"""

import os

# One math thread (the project's rule: one trial per core): Debian's torch
# calls OpenBLAS, whose pthreads build would otherwise take every core.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import csv  # noqa: E402
import platform  # noqa: E402
import shutil  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
import warnings  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CELLS = {
    "sb3-obspace": "SB3's SAC on obspace's environment (gymnasium.make('obspace/<Task>'))",
    "sb3-gym": "SB3's SAC on Gymnasium's own environment (gymnasium.make('<Task>'), mujoco from the index)",
}
TASKS = {"Hopper-v4": "hopper", "Walker2d-v4": "walker2d", "HalfCheetah-v4": "half_cheetah",
         "InvertedDoublePendulum-v4": "inverted_double_pendulum"}
EVAL_COLUMNS = ["trial_id", "task", "space", "seed", "step", "mean", "std", "returns"]
EPISODE_COLUMNS = ["trial_id", "task", "space", "seed", "step", "return", "length"]
TRIAL_COLUMNS = ["trial_id", "task", "space", "seed", "steps", "wall_seconds", "resumed_at", "versions", "cpu"]


def parse_seeds(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-", 1)
            out += range(int(a), int(b) + 1)
        else:
            out.append(int(part))
    return out


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def make_env(cell, task, seed):
    import gymnasium as gym
    if cell == "sb3-obspace":
        import obspace  # noqa: F401  (registers obspace/<Task>)
        env = gym.make("obspace/" + task, space="oai")
    else:
        env = gym.make(task)
    env.reset(seed=seed)
    env.action_space.seed(seed)
    return env


def settings(args):
    return {
        "policy": "MlpPolicy", "learning_rate": 1e-3, "buffer_size": 1_000_000, "learning_starts": 10_000,
        "batch_size": 256, "tau": 0.005, "gamma": 0.99, "train_freq": 1, "gradient_steps": 1,
        "ent_coef": 0.2, "target_update_interval": 1, "use_sde": False,
        "policy_kwargs": {"net_arch": [256, 256]}, "device": "cpu",
        "total_timesteps": args.steps, "eval_freq": args.eval_freq, "eval_episodes": args.eval_episodes,
        "eval_deterministic": True, "eval_env_seed": "seed + 10000", "torch_threads": 1,
    }


def versions():
    import gymnasium
    import numpy
    import stable_baselines3
    import torch
    out = [f"stable-baselines3 {stable_baselines3.__version__}", f"torch {torch.__version__}",
           f"gymnasium {gymnasium.__version__}", f"numpy {numpy.__version__}",
           f"python {platform.python_version()}"]
    try:
        import mujoco
        out.append(f"mujoco {mujoco.__version__}")
    except ImportError:
        pass
    return "; ".join(out)


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def append_rows(path, columns, rows):
    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        if new:
            w.writeheader()
        for r in rows:
            w.writerow(r)


def run_seed(args, folder, seed):
    import numpy as np
    import torch
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.logger import Logger

    torch.set_num_threads(1)
    task_name = TASKS[args.task]
    trial_id = f"{args.cell}-{task_name}-s{seed}"
    ckpt = os.path.join(ROOT, "runs", "sb3_parity", f"{args.cell}_{task_name}", f"seed-{seed}")
    os.makedirs(ckpt, exist_ok=True)
    cfg = settings(args)
    env = make_env(args.cell, args.task, seed)
    eval_env = make_env(args.cell, args.task, seed + 10000)

    evals, episodes = [], []
    resumed_at = ""
    model_path = os.path.join(ckpt, "model.zip")
    if os.path.exists(model_path) and os.path.exists(os.path.join(ckpt, "progress.csv")):
        model = SAC.load(model_path, env=env, device="cpu")
        model.load_replay_buffer(os.path.join(ckpt, "replay.pkl"))
        saved = read_rows(os.path.join(ckpt, "progress.csv"))
        evals = [r for r in saved if r["kind"] == "eval"]
        episodes = [r for r in saved if r["kind"] == "episode"]
        resumed_at = str(model.num_timesteps)
        print(f"[{trial_id}] resuming at step {model.num_timesteps}", flush=True)
    else:
        kwargs = {k: v for k, v in cfg.items() if k in (
            "learning_rate", "buffer_size", "learning_starts", "batch_size", "tau", "gamma", "train_freq",
            "gradient_steps", "ent_coef", "target_update_interval", "use_sde", "policy_kwargs", "device")}
        model = SAC(cfg["policy"], env, seed=seed, verbose=0, **kwargs)

    t0 = time.time()

    def evaluate(step):
        returns = []
        for _ in range(args.eval_episodes):
            obs, _ = eval_env.reset()
            done, total = False, 0.0
            while not done:
                action, _ = model.predict(obs, deterministic=True)
                obs, r, term, trunc, _ = eval_env.step(action)
                total += float(r)
                done = term or trunc
            returns.append(total)
        evals.append({"kind": "eval", "step": step, "mean": float(np.mean(returns)),
                      "std": float(np.std(returns)), "returns": " ".join(repr(x) for x in returns)})
        print(f"[{trial_id}] step {step}: eval {np.mean(returns):.1f} ({(time.time() - t0):.0f} s)", flush=True)

    def save_checkpoint():
        model.save(model_path)
        model.save_replay_buffer(os.path.join(ckpt, "replay.pkl"))
        with open(os.path.join(ckpt, "progress.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["kind", "step", "mean", "std", "returns", "return", "length"])
            w.writeheader()
            for r in evals + episodes:
                w.writerow(r)

    class Hooks(BaseCallback):
        def _on_step(self):
            step = self.num_timesteps
            for info in self.locals.get("infos", []):
                if "episode" in info:
                    episodes.append({"kind": "episode", "step": step, "return": float(info["episode"]["r"]),
                                     "length": int(info["episode"]["l"])})
            if step % args.eval_freq == 0:
                evaluate(step)
            if step % args.checkpoint == 0 and step < args.steps:
                save_checkpoint()
            return True

    # No log output (the rows above are the record): learn() would otherwise
    # configure SB3's logger, which leaves an empty /tmp/SB3-<time> folder per run.
    model.set_logger(Logger(None, []))
    remaining = args.steps - model.num_timesteps
    model.learn(total_timesteps=remaining, callback=Hooks(), reset_num_timesteps=False)
    wall = time.time() - t0

    # The finished seed's rows, then the checkpoint goes.
    base = {"trial_id": trial_id, "task": task_name, "space": "oai", "seed": seed}
    append_rows(os.path.join(folder, "csv", "evaluations.csv"), EVAL_COLUMNS,
                [dict(base, step=r["step"], mean=r["mean"], std=r["std"], returns=r["returns"]) for r in evals])
    append_rows(os.path.join(folder, "csv", "episodes.csv"), EPISODE_COLUMNS,
                [dict(base, step=r["step"], **{"return": r["return"], "length": r["length"]}) for r in episodes])
    append_rows(os.path.join(folder, "csv", "trials.csv"), TRIAL_COLUMNS,
                [dict(base, steps=args.steps, wall_seconds=round(wall, 1), resumed_at=resumed_at,
                      versions=versions(), cpu=cpu_name())])
    shutil.rmtree(ckpt, ignore_errors=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cell", required=True, choices=sorted(CELLS) + ["all"],
                   help="all: every cell, alternating seed by seed")
    p.add_argument("--task", default="Hopper-v4", choices=sorted(TASKS))
    p.add_argument("--seeds", default="0-4")
    p.add_argument("--steps", type=int, default=200_000)
    p.add_argument("--eval-freq", type=int, default=10_000)
    p.add_argument("--eval-episodes", type=int, default=10)
    p.add_argument("--checkpoint", type=int, default=25_000)
    p.add_argument("--out", default=None, help="results folder (default results/repro/<cell>_<task>)")
    args = p.parse_args()
    try:
        seeds = parse_seeds(args.seeds)
    except ValueError:
        p.error(f"--seeds '{args.seeds}' is not a list of seeds (valid: '0-4', '0,2,5')")
    if args.steps <= 0 or args.eval_freq <= 0 or args.steps % args.eval_freq:
        p.error(f"--steps {args.steps} must be a positive multiple of --eval-freq {args.eval_freq}")
    warnings.filterwarnings("ignore", category=DeprecationWarning)
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        sys.exit("sb3_parity: stable-baselines3 is not importable; run scripts/setup.sh and use .venv/bin/python")
    cells = sorted(CELLS, reverse=True) if args.cell == "all" else [args.cell]
    if args.out and len(cells) > 1:
        p.error("--out names one cell's folder; give --cell too")
    task_name = TASKS[args.task]
    folders = {}
    for cell in cells:
        folder = args.out or os.path.join(ROOT, "results", "repro", f"{cell.replace('-', '_')}_{task_name}")
        os.makedirs(os.path.join(folder, "csv"), exist_ok=True)
        with open(os.path.join(folder, "settings.yaml"), "w") as f:
            f.write(f"# {CELLS[cell]}; written by scripts/sb3_parity.py\n")
            f.write(f"cell: {cell}\ntask: {args.task}\n")
            for k, v in settings(args).items():
                f.write(f"{k}: {v}\n")
        folders[cell] = folder
    for seed in seeds:
        for cell in cells:
            done = {int(r["seed"]) for r in read_rows(os.path.join(folders[cell], "csv", "trials.csv"))}
            if seed in done:
                print(f"[{cell} {task_name}] seed {seed} already finished", flush=True)
                continue
            args.cell = cell
            run_seed(args, folders[cell], seed)

if __name__ == "__main__":
    main()
