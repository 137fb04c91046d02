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
                 the difference is not significant (not both tests at
                 p <= 0.10, claim_stats.py's test)
  not parity     its mean AUC lies outside that range, or both tests give
                 p <= 0.10
  too few seeds  fewer than 5 seeds finished (the issue asks for 5)

  scripts/parity_stats.py              the Markdown table (docs/performance.md)
  scripts/parity_stats.py --update-doc also puts it in docs/performance.md,
                                       in place of the table there
Needs Python 3 and the standard library only.
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from claim_stats import ALPHA, ROOT, mean, permutation, read_auc, welch  # noqa: E402

ENGINES = [("parity", "openblas fp32"), ("parity_onednn", "onednn fp32"), ("parity_bf16", "onednn bf16")]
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
    """{task: set of seeds whose trial is done} from trials.csv."""
    path = os.path.join(ROOT, "results", "repro", folder, "csv", "trials.csv")
    out = {}
    if not os.path.exists(path):
        return out
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row.get("status") == "done":
                out.setdefault(row["task"], set()).add(int(row["seed"]))
    return out


def table():
    lines = []
    out = lines.append  # the table's rows, in order
    out("| task | engine | seeds | return at 100k | return at 200k | AUC mean [min, max] | AUC ratio vs openblas | "
          "Welch t (df), p | permutation p | seeds inside openblas range | verdict |")
    out("|---|---|---|---|---|---|---|---|---|---|---|")
    # Each folder's exports, read once.
    data = {}
    for folder, _ in ENGINES:
        path = os.path.join(ROOT, "results", "repro", folder, "csv", "evaluations.csv")
        data[folder] = (finished(folder), read_auc(folder) if os.path.exists(path) else {}, returns_at(folder))
    for task, label in TASKS:
        ref = None
        for folder, engine in ENGINES:
            done_by_task, aucs, at = data[folder]
            done = done_by_task.get(task, set())
            auc = {s: v for s, v in aucs.get((task, "oai"), {}).items() if s in done}
            if not auc:
                out(f"| {label} | {engine} | 0 | | | | | | | | not yet run |")
                continue
            r100 = [v for s, v in at.get((task, AT[0]), {}).items() if s in done]
            r200 = [v for s, v in at.get((task, AT[1]), {}).items() if s in done]
            x = list(auc.values())
            cells = f"| {label} | {engine} | {len(x)} | {mean(r100):.1f} | {mean(r200):.1f} | " \
                    f"{mean(x):.1f} [{min(x):.1f}, {max(x):.1f}] |"
            if ref is None:
                ref = x
                out(cells + " (reference) | | | | |")
                continue
            lo, hi = min(ref), max(ref)
            inside = sum(lo <= v <= hi for v in x)
            t, df, pw = welch(x, ref) if len(x) >= 2 else (0.0, 0.0, 1.0)
            pp = permutation(x, ref)
            tests = f" {t:+.2f} ({df:.1f}), {pw:.3f} | {pp:.3f} |" if len(x) >= 2 else " | |"
            significant = len(x) >= 2 and pw <= ALPHA and pp <= ALPHA
            if len(x) < SEEDS_WANTED:
                v = "too few seeds"
            elif lo <= mean(x) <= hi and not significant:
                v = "parity"
            else:
                v = "not parity"
            out(cells + f" {mean(x) / mean(ref):.2f} |" + tests + f" {inside} of {len(x)} | {v} |")
    return lines


def main():
    rows = table()
    if "--update-doc" in sys.argv:
        path = os.path.join(ROOT, "docs", "performance.md")
        with open(path) as f:
            text = f.read().split("\n")
        start = text.index("#### Learning parity, from the stores")
        first = next(i for i in range(start, len(text)) if text[i].startswith("|"))
        last = next(i for i in range(first, len(text)) if not text[i].startswith("|"))
        text[first:last] = rows
        with open(path, "w") as f:
            f.write("\n".join(text))
    sys.stdout.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
