#!/usr/bin/env python3
"""How a search's cost grows with the number of candidate groups (issue 34;
docs/search.md, "How the cost grows with the number of groups"), from an
experiment folder's committed records (experiments/one_run/scaling.yaml):
for each search job, its method (paper, fast = the paper's with a race,
masked, saliency, gates), G (the candidate groups outside the start space),
what it trained and evaluated in environment steps and how long that took.

  paper, fast: the start space and every candidate (K each, or where a raced
    one stopped) plus one Algorithm 2 policy per acceptance; time = the
    store's wall_seconds of those trials plus each probe's
    (scripts/search_cost.py's accounting: a run two searches share counts
    in each, so each search's numbers are what it costs alone).
  one-run methods: the selector run (its trial's wall_seconds) plus the
    scoring on it (evaluation_steps and evaluation_seconds of result.yaml).

Prints a markdown table per G and method, with Algorithm 1's worst case
(1 + G(G+1)/2 trainings of K) beside it, and with --plot FILE.png draws env
steps and time against G (gnuplot; an SVG beside it).

  /usr/bin/python3 scripts/search_scaling.py results/one-run-scaling [--plot docs/search_scaling.png]
Standard library only (and gnuplot for --plot).
"""
import argparse
import csv
import os
import sqlite3
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import one_run_benchmark  # noqa: E402  (result.yaml's flat reader)
import search_cost  # noqa: E402  (a candidate's trial, a probe's time)

METHODS = ["paper", "fast", "masked", "saliency", "gates"]


def flat(path):
    """The top-level `key: value` lines of a record ({} when it is missing)."""
    return one_run_benchmark.flat_yaml(path) if os.path.exists(path) else {}


def job_cost(folder, db, d):
    """One finished search job's record, or None while it runs."""
    res = flat(os.path.join(d, "result.yaml"))
    if not res:
        return None
    job = flat(os.path.join(d, "search_job.txt"))
    groups = job.get("groups", "").split()
    method = res.get("method", "paper")
    racing = "race" in res
    if method == "paper" and racing:
        method = "fast"
    K, seed, task = int(res["K"]), int(res["seed"]), res["task"]
    with open(os.path.join(d, "search.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    out = dict(method=method, G=len(groups), task=task, seed=seed, K=K, decisions=len(rows) - 1,
               selected=res.get("selected_groups", "[]").strip("[]").replace(",", "") or "-", missing=[])
    if method in ("paper", "fast"):
        ps = int(job.get("probe_steps", "0") or 0)
        probe_k = ps if ps > 0 else K
        prune = job.get("prune", "true") != "false"
        steps = seconds = 0.0
        accepted = 0
        for x in rows:
            stop = int(x.get("stopped_at") or 0)
            steps += stop if stop > 0 else K
            t = search_cost.trials(db, task, x["space"], seed, K, racing and x["index"] != "0")
            if t:
                seconds += t[2]
            else:
                out["missing"].append(x["space"])
            if x["index"] != "0" and x["accepted"] == "1":
                accepted += 1
                if prune:
                    steps += probe_k
                    p = search_cost.probe_seconds(folder, x["space"], seed, probe_k)
                    seconds += p or 0.0
                    if p is None:
                        out["missing"].append("probe " + x["space"])
        out.update(trainings=len(rows) + (accepted if prune else 0), train_steps=steps, eval_steps=0,
                   train_seconds=seconds, eval_seconds=0.0)
    else:
        row = db.execute("select wall_seconds from trials where id=?", (res["selector_trial"],)).fetchone()
        if row is None:
            out["missing"].append("selector " + res["selector_trial"])
        ev = res.get("evaluation_seconds")
        if ev is None:
            out["missing"].append("evaluation_seconds")
        out.update(trainings=1, train_steps=float(res["selector_steps"]), eval_steps=float(res.get("evaluation_steps", 0)),
                   train_seconds=row[0] if row else 0.0, eval_seconds=float(ev or 0.0))
    return out


def read(folder):
    db = sqlite3.connect(os.path.join(folder, "store.sqlite"))
    base = os.path.join(folder, "searches")
    jobs = []
    for name in sorted(os.listdir(base)):
        for task in sorted(os.listdir(os.path.join(base, name))):
            for sd in sorted(os.listdir(os.path.join(base, name, task))):
                j = job_cost(folder, db, os.path.join(base, name, task, sd))
                if j:
                    j["variant"] = name
                    jobs.append(j)
    return jobs


def plot(jobs, path):
    data = path.rsplit(".", 1)[0] + ".dat"
    Gs = sorted({j["G"] for j in jobs})
    with open(data, "w") as f:
        for m in METHODS:
            f.write(f"# {m}\n")
            for G in Gs:
                sel = [j for j in jobs if j["method"] == m and j["G"] == G]
                if sel:
                    steps = sum(j["train_steps"] + j["eval_steps"] for j in sel) / len(sel)
                    secs = sum(j["train_seconds"] + j["eval_seconds"] for j in sel) / len(sel)
                    f.write(f"{G} {steps / 1e3:.3f} {secs / 60:.3f}\n")
            f.write("\n\n")
        f.write("# worst case of Algorithm 1 without probes: 1 + G(G+1)/2 trainings of K\n")
        K = jobs[0]["K"]
        for G in range(min(Gs), max(Gs) + 1):
            f.write(f"{G} {(1 + G * (G + 1) / 2) * K / 1e3:.3f}\n")
    styles = "".join(f"'{data}' index {i} using 1:{{col}} with linespoints lw 2 pt 7 title '{m}', "
                     for i, m in enumerate(METHODS))
    worst = f"'{data}' index {len(METHODS)} using 1:2 with lines dt 2 lc 'black' title 'worst case'"
    for term, out in (("pngcairo size 1300,420", path), ("svg size 1300,420", path.rsplit(".", 1)[0] + ".svg")):
        script = f"""set terminal {term}
set output '{out}'
set multiplot layout 1,2
set xlabel 'candidate groups G'
set logscale y
set key outside right top
set grid
set xtics ({", ".join(str(g) for g in Gs)})
set ylabel 'environment steps (thousands)'
set title 'Steps trained and evaluated per search (K = {K})'
plot {styles.format(col=2)}{worst}
set ylabel 'minutes'
set title 'Training and scoring time per search'
plot {styles.format(col=3).rstrip(', ')}
unset multiplot
"""
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.remove(data)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("folder")
    ap.add_argument("--plot", help="write the figure here (PNG; an SVG beside it)")
    a = ap.parse_args()
    jobs = read(a.folder)
    if not jobs:
        sys.exit(f"{a.folder}: no finished search job")
    print("| G | method | seed | trainings | decisions | env steps trained | env steps scoring | training time | "
          "scoring time | groups kept | vs paper's steps |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    for G in sorted({j["G"] for j in jobs}):
        K = jobs[0]["K"]
        paper = {j["seed"]: j["train_steps"] for j in jobs if j["G"] == G and j["method"] == "paper"}
        for m in METHODS:
            for j in sorted((j for j in jobs if j["G"] == G and j["method"] == m), key=lambda j: j["seed"]):
                total = j["train_steps"] + j["eval_steps"]
                ratio = f"{total / paper[j['seed']]:.3f}" if j["seed"] in paper else "-"
                note = f" (not found: {', '.join(j['missing'])})" if j["missing"] else ""
                one_run = m not in ("paper", "fast")
                ev_steps = f"{j['eval_steps'] / 1e3:.1f}k" if one_run else "-"
                ev_time = f"{j['eval_seconds']:.1f} s" if one_run else "-"
                print(f"| {G} | {m} | {j['seed']} | {j['trainings']} | {j['decisions']} | {j['train_steps'] / 1e3:.0f}k | "
                      f"{ev_steps} | {j['train_seconds'] / 60:.1f} min | {ev_time} | {j['selected']} | {ratio}{note} |")
        print(f"| {G} | Algorithm 1's worst case, no probes | | {1 + G * (G + 1) // 2} | | "
              f"{(1 + G * (G + 1) / 2) * K / 1e3:.0f}k | | | | | |")
    # Per G and method: the seeds finished, mean steps and their range, and
    # the mean of the per-seed ratios to the paper's search of that seed.
    print("\n| G | method | seeds | env steps per search, mean (min-max) | of the paper's steps, mean (min-max) | "
          "trainings, mean |")
    print("|---:|---|---:|---:|---:|---:|")
    for G in sorted({j["G"] for j in jobs}):
        paper = {j["seed"]: j["train_steps"] for j in jobs if j["G"] == G and j["method"] == "paper"}
        for m in METHODS:
            sel = [j for j in jobs if j["G"] == G and j["method"] == m]
            if not sel:
                continue
            steps = [j["train_steps"] + j["eval_steps"] for j in sel]
            ratios = [(j["train_steps"] + j["eval_steps"]) / paper[j["seed"]] for j in sel if j["seed"] in paper]
            r = f"{sum(ratios) / len(ratios):.3f} ({min(ratios):.3f}-{max(ratios):.3f})" if ratios else "-"
            print(f"| {G} | {m} | {len(sel)} | {sum(steps) / len(steps) / 1e3:.1f}k ({min(steps) / 1e3:.1f}k-"
                  f"{max(steps) / 1e3:.1f}k) | {r} | {sum(j['trainings'] for j in sel) / len(sel):.1f} |")
    if a.plot:
        plot(jobs, a.plot)
        print(f"\nwrote {a.plot}")


if __name__ == "__main__":
    main()
