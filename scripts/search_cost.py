#!/usr/bin/env python3
"""What each search of an experiment folder cost, from its committed records:
per search and seed, the candidates, how many stopped early and how many
were accepted, the environment steps trained (start space + every candidate
to K or to where it stopped + one Algorithm 2 policy of K steps per
acceptance) and the training time (the store's wall_seconds of each
candidate trial; a probe's from its probe.log). Runs shared by two searches
of one store (the start space, a probe of the same space, a candidate whose
record one mode took from the other's twin, with its wall time:
src/obspace/study/same_runs.h) count in each, so each mode's numbers are
what it costs alone.
  /usr/bin/python3 scripts/search_cost.py results/repro/hopper
  /usr/bin/python3 scripts/search_cost.py results/paper-search-idp results/fast-search-idp
Each argument is a folder (all its searches) or FOLDER:SEARCH. Prints one
table (markdown) and, for each search against the paper's (or the first), the decisions they share and agree
on, seed by seed.
"""
import datetime, os, re, sqlite3, sys

def trials(db, task, space, seed, K, racing):
    rows = db.execute("select id, status, wall_seconds, config_yaml from trials where experiment like '%.search' "
                      "and task=? and space=? and seed=? and steps=? order by id", (task, space, seed, K)).fetchall()
    rows = [r for r in rows if r[1] == "done" and (("stop_below:" in r[3]) == racing)]
    return rows[0] if rows else None


TS = re.compile(r"^\[(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d\.\d+)\].*step (\d+)/(\d+)")


def probe_seconds(exp_dir, space, seed, K):
    """Training time of the Algorithm 2 policy of `space` (from its log)."""
    base = os.path.join(exp_dir, "probes")
    if not os.path.isdir(base):
        return None
    for h in sorted(os.listdir(base)):
        log = os.path.join(base, h, "probe.log")
        cfg = os.path.join(base, h, "probe.yaml")
        if not (os.path.exists(log) and os.path.exists(cfg)):
            continue
        text = open(cfg).read()
        res = os.path.join(base, h, "probe_result.yaml")
        if not re.search(rf"^  space: \"?{re.escape(space)}\"?$", text, re.M) or not re.search(rf"^  seed: {seed}$", text, re.M):
            continue
        if not re.search(rf"^  total_steps: {K}$", text, re.M):
            continue
        if os.path.exists(res):  # probes since 2026-12-18 record their time
            m = re.search(r"^wall_seconds: ([0-9.]+)", open(res).read(), re.M)
            if m:
                return float(m.group(1))
        pts = []
        for line in open(log):
            m = TS.match(line)
            if m:
                pts.append((datetime.datetime.fromisoformat(m.group(1)), int(m.group(2))))
        if len(pts) >= 2 and pts[-1][1] > pts[0][1]:
            (t0, s0), (t1, s1) = pts[0], pts[-1]
            return (t1 - t0).total_seconds() * K / (s1 - s0)
    return None


def searches():
    for arg in sys.argv[1:]:
        exp_dir, _, only = arg.partition(":")
        db = sqlite3.connect(os.path.join(exp_dir, "store.sqlite"))
        base = os.path.join(exp_dir, "searches")
        for name in sorted(os.listdir(base)):
            if only and name != only:
                continue
            for task in sorted(os.listdir(os.path.join(base, name))):
                for sd in sorted(os.listdir(os.path.join(base, name, task)), key=lambda s: int(s.split("-")[1])):
                    yield exp_dir, db, name, task, int(sd.split("-")[1]), os.path.join(base, name, task, sd)


def flow_map(line):
    """One search.journal line (a YAML flow map of scalars and flow lists) as a dict of strings."""
    body = line.strip()[1:-1]
    parts, depth, quote, cur = [], 0, False, ""
    for ch in body:
        if ch == '"':
            quote = not quote
        elif not quote and ch == "[":
            depth += 1
        elif not quote and ch == "]":
            depth -= 1
        if ch == "," and depth == 0 and not quote:
            parts.append(cur); cur = ""
        else:
            cur += ch
    parts.append(cur)
    out = {}
    for p in parts:
        k, _, v = p.partition(":")
        v = v.strip()
        if v.startswith("[") and v.endswith("]"):
            v = " ".join(x.strip().strip('"') for x in v[1:-1].split(",") if x.strip())
        out[k.strip()] = v.strip('"')
    return out


def journal(d):
    """The search's steps so far (search.journal: one line per decision)."""
    steps = []
    for line in open(os.path.join(d, "search.journal")):
        if line.strip().startswith("{"):
            j = flow_map(line)
            j["accepted"] = "1" if j.get("accepted") == "true" else "0"
            steps.append(j)
    return steps


def main():
    rows, decisions = [], {}
    for exp_dir, db, name, task, seed, d in searches():
        res = open(os.path.join(d, "result.yaml")).read() if os.path.exists(os.path.join(d, "result.yaml")) else ""
        job_text = open(os.path.join(d, "search_job.txt")).read() if os.path.exists(os.path.join(d, "search_job.txt")) else ""
        if re.search(r"^method: (?!paper)", res + job_text, re.M):
            continue  # a one-run method (scripts/one_run_benchmark.py counts its cost)
        steps = journal(d)
        racing = "race:" in res or any("running" in st for st in steps)
        job = open(os.path.join(d, "search_job.txt")).read() if os.path.exists(os.path.join(d, "search_job.txt")) else ""
        K = re.search(r"^K: (\d+)", res, re.M) or re.search(r"^K: (\d+)", job, re.M)
        race_k = [re.search(r"K (\d+)$", st.get("race", "")) for st in steps]
        race_k = [m for m in race_k if m]
        if K:
            K = int(K.group(1))
        elif race_k:
            K = int(race_k[0].group(1))
        else:  # an unfinished search of a folder from before search_job.txt: its start space's trial
            t = db.execute("select steps from trials where experiment like '%.search' and task=? and seed=? "
                           "order by steps desc limit 1", (task, seed)).fetchone()
            K = t[0] if t else 0
        prune = "prune: false" not in job  # folders from before search_job.txt: the paper's (pruning on)
        ps = re.search(r"^probe_steps: (\d+)", job, re.M)
        probe_k = int(ps.group(1)) if ps and int(ps.group(1)) > 0 else K
        env = wall = 0.0
        stopped = accepted = 0
        missing = []
        for st in steps:
            race = racing and st["index"] != "0"
            stop = int(st.get("stopped_at") or 0)
            env += stop if stop else K
            stopped += 1 if stop else 0
            t = trials(db, task, st["space"], seed, K, race)
            if t:
                wall += t[2]
            else:
                missing.append(st["space"])
            if st["index"] != "0" and st["accepted"] == "1":
                accepted += 1
            if prune and st["index"] != "0" and st["accepted"] == "1":
                # One Algorithm 2 policy per accepted candidate (the start space has none).
                env += probe_k
                p = probe_seconds(exp_dir, st["space"], seed, probe_k)
                wall += p or 0.0
                if p is None:
                    missing.append("probe " + st["space"])
            if st["index"] != "0":
                decisions.setdefault((task, seed), {}).setdefault(name, []).append(
                    (st["space"], st["accepted"] == "1", stop))
        sel = re.search(r"^selected_space: \"?([^\"\n]*)\"?", res, re.M)
        rows.append((name, task, seed, max(0, len(steps) - 1), stopped, accepted, env, wall, sel.group(1) if sel else "(running)",
                     missing))

    print("| search | task | seed | candidates | stopped early | accepted | env steps | training time | selected space |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---|")
    tot = {}
    for r in rows:
        name, task, seed, n, stopped, acc, env, wall, sel, missing = r
        note = f" (not found: {', '.join(missing)})" if missing else ""
        print(f"| {name} | {task} | {seed} | {n} | {stopped} | {acc} | {env/1e3:.0f}k | {wall/60:.1f} min{note} | `{sel}` |")
        t = tot.setdefault(name, [0, 0, 0, 0.0, 0.0])
        t[0] += n; t[1] += stopped; t[2] += acc; t[3] += env; t[4] += wall
    for name, t in tot.items():
        print(f"| **{name}, all seeds** | | | {t[0]} | {t[1]} | {t[2]} | {t[3]/1e6:.2f}M | {t[4]/3600:.2f} h | |")
    names = list(tot)
    # Each search against the paper's when there is one (else against the first).
    base = "paper" if "paper" in names else (names[0] if names else None)
    for b in [n for n in names if n != base]:
        a = base
        print(f"\n{b} against {a}: env steps {tot[b][3]/tot[a][3]:.3f}, training time {tot[b][4]/tot[a][4]:.3f} "
              f"(throughput {tot[a][3]/max(tot[a][4], 1e-9):.0f} and {tot[b][3]/max(tot[b][4], 1e-9):.0f} steps/s: "
              "times compare only where both ran under the same load)")
        same = shared = agree = 0
        for key, per in sorted(decisions.items()):
            if a not in per or b not in per:
                continue
            da = {s: acc for s, acc, _ in per[a]}
            db_ = {s: acc for s, acc, _ in per[b]}
            common = [s for s in da if s in db_]
            shared += len(common)
            agree += sum(da[s] == db_[s] for s in common)
            ra = [r for r in rows if r[0] == a and (r[1], r[2]) == key][0]
            rb = [r for r in rows if r[0] == b and (r[1], r[2]) == key][0]
            same += ra[8] == rb[8] and ra[8] != "(running)"
            print(f"{key[0]} seed {key[1]}: {a} `{ra[8]}`, {b} `{rb[8]}`; shared decisions {len(common)}, agreeing "
                  f"{sum(da[s] == db_[s] for s in common)}")
        print(f"same selection in {same} seeds; {agree} of {shared} shared decisions agree")
        done = [(r[1], r[2]) for r in rows if r[0] == a and r[8] != "(running)"]
        done = [k for k in done if any(r[0] == b and (r[1], r[2]) == k and r[8] != "(running)" for r in rows)]
        if done:
            ea = sum(r[6] for r in rows if r[0] == a and (r[1], r[2]) in done)
            eb = sum(r[6] for r in rows if r[0] == b and (r[1], r[2]) in done)
            print(f"seeds finished in both ({len(done)}): env steps {eb/1e6:.2f}M against {ea/1e6:.2f}M, {eb/ea:.3f}")


if __name__ == "__main__":
    main()
