#!/usr/bin/env python3
"""The one-run search methods against the paper's search, from an experiment
folder's committed records (experiments/one_run/*.yaml; docs/search.md,
"One-run methods: measured"):

  1. each seed's selection per method (the candidate groups in its final
     space) and the agreement with the paper's search (variant `paper`);
  2. Table 3 side by side: for each group, how many seeds ended with it;
  3. the cost: environment steps of each method against the paper's search
     (start, candidates and Algorithm 2 policies, K each; a one-run method's
     selector run, and the masked method's evaluation episodes on top);
  4. learning of the selected spaces (and RS, OAI) over the experiment's
     steps: the final evaluation and the AUC per label, and for each method's
     selection against the paper's selection, RS and OAI the AUC ratio, the
     seeds on each side, Welch's t-test and the exact permutation test
     (scripts/claim_stats.py's functions);
  5. issue 34's target, per method: its selected spaces learn as well as the
     paper search's (their mean AUC at or above the lowest AUC of the paper
     search's own seeds: within its seed spread, or above it) at no more than
     0.25 of the paper's environment steps, evaluation episodes included;
     where a method misses, by how much.

  scripts/one_run_benchmark.py results/one-run-idp [--bin build/obspace]
  scripts/one_run_benchmark.py results/one-run-hopper --paper results/repro/hopper
Needs Python 3, the standard library and the obspace binary (to read
preset names of selected spaces as channels).
"""
import argparse
import csv
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import claim_stats  # noqa: E402  (AUC, Welch, permutation)
import search_cost  # noqa: E402  (a candidate's trial, a probe's time)
import sqlite3  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def flat_yaml(path):
    """The top-level `key: value` lines of a result.yaml (what it writes)."""
    out = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^([A-Za-z_]+): ?(.*)$", line.rstrip("\n"))
            if m:
                out[m.group(1)] = m.group(2).strip().strip('"')
    return out


def groups_of(job_dir):
    """{group: [channels]} from search_job.txt's groups line."""
    with open(os.path.join(job_dir, "search_job.txt")) as f:
        for line in f:
            if line.startswith("groups:"):
                out = {}
                for item in line[len("groups:"):].split():
                    name, chans = item.split("=", 1)
                    out[name] = chans.split(",")
                return out
    return {}


_channels_cache = {}


def channels(binary, task, space):
    """The channels of a space on a task (presets expanded), via obspace space."""
    key = (task, space)
    if key not in _channels_cache:
        text = subprocess.run([binary, "space", "--task", task, "--space", space], capture_output=True, text=True,
                              check=True).stdout
        names = set()
        for line in text.splitlines()[2:]:
            parts = line.split()
            if parts:
                names.add(parts[0])
        _channels_cache[key] = names
    return _channels_cache[key]


def training_seconds(folder, task, seed, K, method, result, rows):
    """The store's wall_seconds of what the search trained (None where a record lacks it): the
    selector trial of a one-run method; the paper's candidates plus each Algorithm 2 policy."""
    db = sqlite3.connect(os.path.join(folder, "store.sqlite"))
    if method != "paper":
        row = db.execute("select wall_seconds from trials where id=?", (result["selector_trial"],)).fetchone()
        return row[0] if row else None
    total = 0.0
    for x in rows:
        t = search_cost.trials(db, task, x["space"], seed, K, False)
        if t is None:
            return None
        total += t[2]
        if x["index"] != "0" and x["accepted"] == "1":
            p = search_cost.probe_seconds(folder, x["space"], seed, K)
            if p is None:
                return None
            total += p
    return total


def read_jobs(folder, binary):
    """{variant: {seed: job}} with job = result.yaml, groups, final groups, steps."""
    out = {}
    root = os.path.join(folder, "searches")
    for variant in sorted(os.listdir(root)):
        for task in sorted(os.listdir(os.path.join(root, variant))):
            for sd in sorted(os.listdir(os.path.join(root, variant, task))):
                d = os.path.join(root, variant, task, sd)
                res = os.path.join(d, "result.yaml")
                if not os.path.exists(res):
                    continue
                r = flat_yaml(res)
                groups = groups_of(d)
                have = channels(binary, task, r["selected_space"])
                final = [g for g, ch in groups.items() if all(c in have for c in ch)]
                K = int(r["K"])
                with open(os.path.join(d, "search.csv"), newline="") as f:
                    rows = list(csv.DictReader(f))
                method = r.get("method", "paper")
                seconds = training_seconds(folder, task, int(r["seed"]), K, method, r, rows)
                if method == "paper":
                    # Start and candidates K each (a raced one where it stopped),
                    # an Algorithm 2 policy of K per accepted candidate.
                    trained = sum(int(x["stopped_at"]) if int(x.get("stopped_at") or 0) > 0 else K for x in rows)
                    probes = sum(1 for x in rows if x["index"] != "0" and x["accepted"] == "1")
                    steps, extra = trained + probes * K, 0
                else:
                    steps, extra = int(r["selector_steps"]), int(r.get("evaluation_steps", 0))
                out.setdefault(variant, {})[int(r["seed"])] = dict(
                    task=task, method=method, space=r["selected_space"], final=final, groups=list(groups),
                    steps=steps, extra=extra, decisions=len(rows) - 1, seconds=seconds)
    return out


def auc_and_final(folder):
    """{label: {seed: (AUC, final mean)}} from csv/evaluations.csv."""
    curves = {}
    with open(os.path.join(folder, "csv", "evaluations.csv"), newline="") as f:
        for row in csv.DictReader(f):
            curves.setdefault((row["space"], int(row["seed"])), []).append((int(row["step"]), float(row["mean"])))
    out = {}
    for (label, seed), pts in curves.items():
        auc = claim_stats.curve_auc(pts)  # sorts pts
        if auc is not None:
            out.setdefault(label, {})[seed] = (auc, pts[-1][1], pts[-1][0])
    return out


TARGET_STEPS = 0.25


def target_table(methods, seeds, jobs, data, target):
    """Issue 34's target per method: steps (evaluation included) <= target of the paper's,
    and the mean AUC of its selections at or above the paper search's lowest seed."""
    print("\n## The target: as well as the paper's search, at no more than "
          f"{target:g} of its steps\n")
    print("| method | of the paper's steps (with evaluation) | mean AUC | paper search's AUC, seeds [min, max] "
          "| its seeds at or above that lowest | AUC ratio to the paper's mean | target |")
    print("|---|---:|---:|---:|---:|---:|---|")
    paper_auc = [v[0] for v in data.get("search:paper", {}).values()]
    # RS, the start space with nothing selected (no search at all), for scale: where it
    # meets the learning half too, the task cannot tell a selector from none by learning.
    for m in methods + ["rs"]:
        if m == "rs":
            if "rs" not in data:
                continue
            frac, auc, name = 0.0, [v[0] for v in data["rs"].values()], "rs (no search: the start space)"
        else:
            both = [s for s in seeds if s in jobs[m]]
            if not both:
                print(f"| {m} | - | - | - | - | - | not yet run (no seed of the paper's search) |")
                continue
            # The paper's search has no evaluation steps (its "extra" is 0).
            frac = sum(jobs[m][s]["steps"] + jobs[m][s]["extra"] for s in both) / sum(jobs["paper"][s]["steps"]
                                                                                      for s in both)
            auc, name = [v[0] for k, v in data.get(f"search:{m}", {}).items() if k in both], m
        if len(auc) < 2 or len(paper_auc) < 2:
            print(f"| {name} | {frac:.3f} | - | - | - | - | not yet run (fewer than 2 seeds a side) |")
            continue
        mean, low, high = claim_stats.mean(auc), min(paper_auc), max(paper_auc)
        misses = []
        if frac > target:
            misses.append(f"steps {frac:.3f}, {frac / target:.2f}x the target's")
        if mean < low:
            misses.append(f"AUC {mean:.1f} under the paper's lowest seed {low:.1f} ({mean / low:.3f})")
        verdict = "met" if not misses else "missed: " + "; ".join(misses)
        above = sum(1 for x in auc if x >= low)
        print(f"| {name} | {frac:.3f} | {mean:.1f} ({len(auc)} seeds) | {low:.1f}, {high:.1f} ({len(paper_auc)} seeds) "
              f"| {above} of {len(auc)} | {mean / claim_stats.mean(paper_auc):.3f} | {verdict} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("folder")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "obspace"))
    ap.add_argument("--paper", help="take the paper's search (variant paper) and the rs, oai and search:paper "
                                    "curves from this folder instead (e.g. results/repro/hopper)")
    ap.add_argument("--target", type=float, default=TARGET_STEPS,
                    help="the step fraction of the target (default %(default)s)")
    a = ap.parse_args()
    jobs = read_jobs(a.folder, a.bin)
    data = auc_and_final(a.folder) if os.path.exists(os.path.join(a.folder, "csv", "evaluations.csv")) else {}
    if a.paper:
        ref = read_jobs(a.paper, a.bin)
        if "paper" not in ref:
            sys.exit(f"one_run_benchmark: {a.paper} has no finished search of variant 'paper'")
        jobs["paper"] = ref["paper"]
        ref_data = auc_and_final(a.paper)
        for lab in ["rs", "oai", "search:paper"]:
            if lab in ref_data:
                data[lab] = ref_data[lab]
        print(f"(the paper's search and the rs, oai and search:paper curves: {a.paper})\n")
    if "paper" not in jobs:
        sys.exit(f"one_run_benchmark: {a.folder} has no finished search of variant 'paper' to compare with")
    order = {"masked": 0, "saliency": 1, "gates": 2}
    # The one-run variants (the paper's fast mode is not one).
    methods = sorted((v for v in jobs if v != "paper" and any(j["method"] != "paper" for j in jobs[v].values())),
                     key=lambda v: (order.get(v, 9), v))
    seeds = sorted(jobs["paper"])
    short = lambda gs: ", ".join(gs) if gs else "none"
    print("## Selections (candidate groups in each seed's final space)\n")
    print("| seed | paper | " + " | ".join(methods) + " |")
    print("|---|---|" + "---|" * len(methods))
    for s in seeds:
        cells = [short(jobs["paper"][s]["final"])]
        for m in methods:
            j = jobs[m].get(s)
            cells.append("-" if j is None else short(j["final"]) + (" (same)" if j["final"] == jobs["paper"][s]["final"]
                                                                    else ""))
        print(f"| {s} | " + " | ".join(cells) + " |")
    for m in methods:
        both = [s for s in seeds if s in jobs[m]]
        same = sum(1 for s in both if set(jobs[m][s]["final"]) == set(jobs["paper"][s]["final"]))
        agree = sum(1 for s in both for g in jobs["paper"][s]["groups"]
                    if (g in jobs[m][s]["final"]) == (g in jobs["paper"][s]["final"]))
        total = sum(len(jobs["paper"][s]["groups"]) for s in both)
        print(f"\n{m}: the same final groups as the paper's search in {same} of {len(both)} seeds; "
              f"{agree} of {total} (seed, group) in/out calls agree")
    print("\n## Table 3 side by side (seeds whose final space has the group)\n")
    groups = jobs["paper"][seeds[0]]["groups"]
    print("| group | paper | " + " | ".join(methods) + " |")
    print("|---|---:|" + "---:|" * len(methods))
    for g in groups:
        cells = [f"{sum(g in jobs['paper'][s]['final'] for s in seeds)} / {len(seeds)}"]
        for m in methods:
            cells.append(f"{sum(g in j['final'] for j in jobs[m].values())} / {len(jobs[m])}")
        print(f"| {g} | " + " | ".join(cells) + " |")
    print("\n## Cost in environment steps\n")
    print("| method | seeds | env steps | per seed | of the paper's | evaluation steps on top | with them, of the paper's "
          "| training time (h) | of the paper's |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for m in ["paper"] + methods:
        both = [s for s in seeds if s in jobs[m]]
        steps = sum(jobs[m][s]["steps"] for s in both)
        extra = sum(jobs[m][s]["extra"] for s in both)
        paper = sum(jobs["paper"][s]["steps"] for s in both)
        secs = [jobs[m][s]["seconds"] for s in both]
        psecs = [jobs["paper"][s]["seconds"] for s in both]
        timed = None not in secs and None not in psecs
        time_cells = (f"{sum(secs) / 3600:.2f} | {sum(secs) / sum(psecs):.3f}" if timed else "- | -")
        print(f"| {m} | {len(both)} | {steps} | {steps / len(both):.0f} | {steps / paper:.3f} | {extra} | "
              f"{(steps + extra) / paper:.3f} | {time_cells} |")
    print("\n## Learning of the selected spaces\n")
    print("| label | seeds | final return (mean) | AUC (mean) |")
    print("|---|---:|---:|---:|")
    labels = ["rs", "oai", "search:paper"] + [f"search:{m}" for m in methods]
    for lab in labels:
        d = data.get(lab, {})
        if not d:
            print(f"| {lab} | 0 | - | - |")
            continue
        step = max(v[2] for v in d.values())
        print(f"| {lab} | {len(d)} | {claim_stats.mean([v[1] for v in d.values()]):.1f} (at {step}) | "
              f"{claim_stats.mean([v[0] for v in d.values()]):.1f} |")
    print("\n| comparison (AUC) | seeds | ratio A / B | Welch p | permutation p |")
    print("|---|---:|---:|---:|---:|")
    for m in methods:
        for other in ["search:paper", "rs", "oai"]:
            A, B = data.get(f"search:{m}", {}), data.get(other, {})
            if len(A) < 2 or len(B) < 2:
                continue
            xa, xb = [v[0] for v in A.values()], [v[0] for v in B.values()]
            _, _, pw = claim_stats.welch(xa, xb)
            pp = claim_stats.permutation(xa, xb)
            print(f"| search:{m} vs {other} | {len(xa)} vs {len(xb)} | {claim_stats.mean(xa) / claim_stats.mean(xb):.3f} | "
                  f"{pw:.3f} | {pp:.3f} |")
    target_table(methods, seeds, jobs, data, a.target)


if __name__ == "__main__":
    main()
