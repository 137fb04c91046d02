#!/usr/bin/env python3
"""The data behind the fast search's race rule (docs/search.md): from a
paper-mode search folder's store and records, each candidate's running All
(mean return of its training episodes ended so far) against the incumbent's
at fractions of K, and for a list of rules the share of the paper's steps
(start + candidates + one probe per acceptance) a fast search would train
and how many accepted candidates it would have rejected.
  /usr/bin/python3 scripts/race_analysis.py results/repro/idp repro-idp.search 30000 inverted_double_pendulum
  /usr/bin/python3 scripts/race_analysis.py results/repro/hopper repro-hopper.search 100000 hopper paper
(the last argument: the search's name in the experiment, default "search";
seeds whose search has not finished a step yet are skipped; candidates are
the runs without stop_below, so a fast search in the same store is ignored).
"""
import sqlite3, csv, sys, os, bisect, re
exp_dir = sys.argv[1]; exp = sys.argv[2]; K = int(sys.argv[3]); task = sys.argv[4]
search = sys.argv[5] if len(sys.argv) > 5 else "search"
db = sqlite3.connect(os.path.join(exp_dir, "store.sqlite"))
def trial(space, seed):
    rs = db.execute("select id, config_yaml from trials where experiment=? and space=? and seed=? and status='done'",
                    (exp, space, seed)).fetchall()
    rs = [r for r in rs if "stop_below:" not in r[1]]
    return rs[0][0] if rs else None
def episodes(tid):
    return db.execute("select step, ret from episodes where trial_id=? order by idx", (tid,)).fetchall()
def running(eps, t):
    s = [r for st, r in eps if st <= t]
    return sum(s) / len(s) if s else float('nan')
fr = [0.05, 0.1, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.7]
rows = []
base = os.path.join(exp_dir, "searches", search, task)
def journal_steps(d):
    """search.csv when the search has finished, else its journal's lines so far."""
    if os.path.exists(os.path.join(d, "search.csv")):
        return list(csv.DictReader(open(os.path.join(d, "search.csv"))))
    out = []
    for line in open(os.path.join(d, "search.journal")):
        m = {k: re.search(rf"\b{k}: (\"[^\"]*\"|[^,}}]*)", line) for k in ("index", "group", "space", "score", "accepted")}
        if not all(m.values()): continue
        st = {k: v.group(1).strip('"') for k, v in m.items()}
        st["accepted"] = "1" if st["accepted"] == "true" else "0"
        out.append(st)
    return out
for sd in sorted(os.listdir(base)):
    seed = int(sd.split('-')[1])
    steps = journal_steps(os.path.join(base, sd))
    inc = None
    for st in steps:
        tid = trial(st["space"], seed)
        if tid is None: print("missing", st["space"], seed); continue
        eps = episodes(tid)
        if st["index"] == "0":
            inc = (eps, float(st["score"])); continue
        c = {f: running(eps, f * K) for f in fr}
        i = {f: running(inc[0], f * K) for f in fr}
        rows.append((seed, st["index"], st["group"], float(st["score"]), inc[1], st["accepted"] == "1", c, i))
        if st["accepted"] == "1": inc = (eps, float(st["score"]))
print(f"{len(rows)} candidates, {sum(r[5] for r in rows)} accepted")
if not rows:
    sys.exit(0)
for r in rows:
    seed, idx, g, cs, isc, acc, c, i = r
    print(f"s{seed} #{idx} {g:12s} final {cs:8.1f} vs {isc:8.1f} {'ACC' if acc else 'rej'} | " + " ".join(f"{f}:{c[f]-i[f]:+7.1f}({(c[f]-i[f])/abs(i[f]):+.2f})" for f in [0.2,0.3,0.5,0.7]))
print("\nrule: reject at fraction f when cand_run < inc_run * (1 - m)")
for f in fr:
    for m in [0.0, 0.05, 0.1, 0.15, 0.2, 0.3]:
        wrong = sum(1 for r in rows if r[5] and r[6][f] < r[7][f] * (1 - m))
        rej = sum(1 for r in rows if (not r[5]) and r[6][f] < r[7][f] * (1 - m))
        nrej = sum(1 for r in rows if not r[5])
        print(f"f={f:.2f} m={m:.2f}: wrong {wrong}/{sum(r[5] for r in rows)} accepted, early-rejected {rej}/{nrej} rejected, candidate steps saved {rej*(1-f)/len(rows):.2f}")

print("\nmulti-stage rules: fast steps / paper steps (start + candidates + one probe per acceptance), wrong rejections,")
print("and the seeds whose every decision the rule repeats (no accepted candidate stopped: the search takes the")
print("paper's path, so it selects the paper's space; a seed with a wrong stop may still end alike, so this is a lower bound)")
def sim(rule):
    paper = fast = 0.0; wrong = 0; early = 0; same_seeds = 0
    seeds = sorted(set(r[0] for r in rows))
    for s in seeds:
        rs = [r for r in rows if r[0] == s]
        nacc = sum(r[5] for r in rs)
        paper += 1 + len(rs) + nacc
        fast += 1 + nacc
        seed_wrong = 0
        for r in rs:
            stop = 1.0
            for f, m in rule:
                if r[6][f] < r[7][f] - m * abs(r[7][f]): stop = f; break
            if stop < 1.0:
                early += 1
                if r[5]: wrong += 1; seed_wrong += 1
            fast += stop
        same_seeds += seed_wrong == 0
    return fast / paper, wrong, early, same_seeds, len(seeds)
for rule in [[(0.5, 0.0)], [(0.4, 0.0)], [(0.25, 0.1), (0.5, 0.0)], [(0.2, 0.1), (0.4, 0.0)], [(0.1, 0.1), (0.25, 0.1), (0.5, 0.0)],
             [(0.1, 0.1), (0.2, 0.1), (0.3, 0.05), (0.4, 0.0)], [(0.25, 0.0)], [(0.2, 0.0)], [(0.1, 0.0)],
             [(0.05, 0.2), (0.1, 0.1), (0.25, 0.0)], [(0.05, 0.0)],
             [(0.25, 0.1), (0.5, 0.05)], [(0.2, 0.0), (0.5, 0.05)], [(0.25, 0.0), (0.5, 0.05)], [(0.25, 0.05), (0.5, 0.05)],
             [(0.25, 0.1), (0.5, 0.1)], [(0.5, 0.1)], [(0.25, 0.1), (0.5, 0.1), (0.75, 0.0)], [(0.25, 0.1), (0.5, 0.05), (0.75, 0.0)],
             [(0.25, 0.1), (0.75, 0.0)], [(0.25, 0.1), (0.5, 0.1), (0.75, 0.05)]]:
    ratio, wrong, early, same, n = sim(rule)
    text = ",".join(f"{f:g}:{m:g}" for f, m in rule)
    print(f"{text}: {ratio:.3f} of paper steps, wrong {wrong}, early-rejected {early}, same decisions in {same} of {n} seeds")
