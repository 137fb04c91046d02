#!/usr/bin/env python3
"""The engine's learning parity (issue 30), from the committed CSV exports:
for each task and each engine folder (results/repro/parity: OpenBLAS fp32,
the committed reference; parity_onednn: oneDNN fp32; parity_bf16: oneDNN
bf16), the seeds, the mean evaluation return at 100k and 200k, and the AUC
(the report's: the time-averaged return, as scripts/claim_stats.py computes
it) with its range over seeds; then each oneDNN engine against OpenBLAS:
the AUC ratio, Welch's t-test and the exact permutation test over seeds,
how many of its seeds lie inside the OpenBLAS seeds' AUC range, and the
verdict under the rule written in docs/performance.md:

  parity         its mean AUC lies inside the OpenBLAS seeds' AUC range and
                 neither test gives p <= 0.10 (claim_stats.py's rule for
                 "no notable difference")
  not parity     its mean AUC lies outside that range, or a test gives
                 p <= 0.10
  too few seeds  fewer than 5 seeds finished (the issue asks for 5)

The same for Stable-Baselines3's SAC beside obspace's (issue 38,
scripts/sb3_parity.py): learner against learner, environment against
environment, each cell against obspace's learner on obspace's task, with
the number of seeds at 2,500 or more at 200k (docs/reproduction.md).

  scripts/parity_stats.py              the Markdown tables (--engines, --sb3: one)
  scripts/parity_stats.py --check      the verdict rule's checks
  scripts/parity_stats.py --update-doc also puts them in docs/performance.md
                                       and docs/reproduction.md, in place of
                                       the tables there
Needs Python 3 and the standard library only.
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from claim_stats import ALPHA, ROOT, mean, permutation, read_auc, replace_table, welch  # noqa: E402

ENGINES = [("parity", "openblas fp32"), ("parity_onednn", "onednn fp32"), ("parity_bf16", "onednn bf16")]
# (folder, "learner | environment") per task; the first is the reference.
SB3_CELLS = {
    "hopper": [("parity", "obspace SAC | obspace Hopper-v4"),
               ("sb3_obspace_hopper", "SB3 SAC | obspace Hopper-v4 (gymnasium.make('obspace/Hopper-v4'))"),
               ("sb3_gym_hopper", "SB3 SAC | Gymnasium's Hopper-v4 (mujoco from the index)")],
    "walker2d": [("parity", "obspace SAC | obspace Walker2d-v4"),
                 ("sb3_obspace_walker2d", "SB3 SAC | obspace Walker2d-v4"),
                 ("sb3_gym_walker2d", "SB3 SAC | Gymnasium's Walker2d-v4")],
}
GOOD_AT_200K = 2500.0
TASKS = [("hopper", "Hopper-v4"), ("walker2d", "Walker2d-v4")]
AT = (100000, 200000)
SEEDS_WANTED = 5


def returns_at(folder):
    """{(task, step): {seed: mean evaluation return}} at the steps AT."""
    path = os.path.join(ROOT, "results", "repro", folder, "csv", "evaluations.csv")
    out = {}
    if not os.path.exists(path):
        return out
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            step = int(row["step"])
            if step in AT:
                out.setdefault((row["task"], step), {})[int(row["seed"])] = float(row["mean"])
    return out


def finished(folder):
    """{task: set of seeds whose trial is done} from trials.csv (an SB3
    folder's rows have no status: they are written when a seed is done)."""
    path = os.path.join(ROOT, "results", "repro", folder, "csv", "trials.csv")
    out = {}
    if not os.path.exists(path):
        return out
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row.get("status", "done") == "done":
                out.setdefault(row["task"], set()).add(int(row["seed"]))
    return out


def read_folder(folder):
    path = os.path.join(ROOT, "results", "repro", folder, "csv", "evaluations.csv")
    return finished(folder), read_auc(folder) if os.path.exists(path) else {}, returns_at(folder)


def verdict(x, ref, p_welch, p_perm):
    """The rule of docs/performance.md for seeds' AUCs x against the reference's."""
    if len(x) < SEEDS_WANTED:
        return "too few seeds"
    if min(ref) <= mean(x) <= max(ref) and p_welch > ALPHA and p_perm > ALPHA:
        return "parity"
    return "not parity"


def check():
    ref = [1.0, 2.0, 3.0, 4.0, 5.0]
    assert verdict([2.0, 3.0, 4.0], ref, 0.9, 0.9) == "too few seeds"
    assert verdict([2.0, 3.0, 3.0, 4.0, 4.0], ref, 0.5, 0.5) == "parity"
    # Inside the range, but one test at p <= 0.10: a difference is not ruled out.
    assert verdict([2.0, 3.0, 3.0, 4.0, 4.0], ref, 0.5, 0.10) == "not parity"
    assert verdict([2.0, 3.0, 3.0, 4.0, 4.0], ref, 0.08, 0.5) == "not parity"
    # Outside the range, tests far from significant.
    assert verdict([6.0, 6.0, 6.0, 6.0, 6.0], ref, 0.5, 0.5) == "not parity"
    print("parity_stats: checks passed")


def compare(task, label, folder, data, ref, good=False):
    """One row: the folder's seeds on task against ref (the reference's AUCs,
    None for the reference itself). Returns (row, AUCs or None)."""
    done_by_task, aucs, at = data[folder]
    done = done_by_task.get(task, set())
    auc = {s: v for s, v in aucs.get((task, "oai"), {}).items() if s in done}
    blanks = 8 if good else 7
    if not auc:
        return f"| {label} | 0 |" + " |" * blanks + " not yet run |", None
    r100 = [v for s, v in at.get((task, AT[0]), {}).items() if s in done]
    r200 = [v for s, v in at.get((task, AT[1]), {}).items() if s in done]
    x = list(auc.values())
    cells = f"| {label} | {len(x)} | {mean(r100):.1f} | {mean(r200):.1f} | " \
            f"{mean(x):.1f} [{min(x):.1f}, {max(x):.1f}] |"
    if good:
        cells += f" {sum(v >= GOOD_AT_200K for v in r200)} of {len(r200)} |"
    if ref is None:
        return cells + " (reference) | | | | |", x
    lo, hi = min(ref), max(ref)
    inside = sum(lo <= v <= hi for v in x)
    t, df, pw = welch(x, ref) if len(x) >= 2 else (0.0, 0.0, 1.0)
    pp = permutation(x, ref)
    tests = f" {t:+.2f} ({df:.1f}), {pw:.3f} | {pp:.3f} |" if len(x) >= 2 else " | |"
    v = verdict(x, ref, pw, pp)
    return cells + f" {mean(x) / mean(ref):.2f} |" + tests + f" {inside} of {len(x)} | {v} |", x


def table():
    lines = []
    out = lines.append  # the table's rows, in order
    out("| task | engine | seeds | return at 100k | return at 200k | AUC mean [min, max] | AUC ratio vs openblas | "
        "Welch t (df), p | permutation p | seeds inside openblas range | verdict |")
    out("|---|---|---|---|---|---|---|---|---|---|---|")
    data = {folder: read_folder(folder) for folder, _ in ENGINES}
    for task, label in TASKS:
        ref = None
        for folder, engine in ENGINES:
            row, x = compare(task, f"{label} | {engine}", folder, data, ref)
            out(row)
            ref = ref if ref is not None else x
    return lines


def sb3_table():
    lines = []
    out = lines.append
    out("| learner | environment | seeds | return at 100k | return at 200k | AUC mean [min, max] | "
        "seeds >= 2500 at 200k | AUC ratio vs obspace | Welch t (df), p | permutation p | "
        "seeds inside obspace's range | verdict |")
    out("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for task, cells in SB3_CELLS.items():
        data = {folder: read_folder(folder) for folder, _ in cells}
        ref = None
        for folder, label in cells:
            row, x = compare(task, label, folder, data, ref, good=True)
            out(row)
            ref = ref if ref is not None else x
    return lines


def main():
    if "--check" in sys.argv:
        check()
        return
    rows, sb3 = table(), sb3_table()
    if "--update-doc" in sys.argv:
        replace_table("performance.md", "#### Learning parity, from the stores", rows)
        replace_table("reproduction.md", "### Against Stable-Baselines3 on this machine (issue 38)", sb3)
    if "--engines" in sys.argv:
        sys.stdout.write("\n".join(rows) + "\n")
    elif "--sb3" in sys.argv:
        sys.stdout.write("\n".join(sb3) + "\n")
    else:
        sys.stdout.write("\n".join(rows) + "\n\n" + "\n".join(sb3) + "\n")


if __name__ == "__main__":
    main()
