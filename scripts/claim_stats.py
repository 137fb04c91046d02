#!/usr/bin/env python3
"""The tests behind docs/reproduction.md's verdicts, from the committed CSV
exports (results/repro/<folder>/csv/evaluations.csv): for each comparison a
verdict rests on, the seeds on each side, each side's mean AUC, the effect
(the AUC ratio A / B), Welch's t-test and the exact two-sided permutation test
over seeds, and the verdict under the rule written on the page:

  confirmed      the difference points the claim's way and both tests give
                 p <= 0.10 (the smallest a permutation test of 3 against 3
                 seeds can give is 0.10)
  consistent     it points the claim's way, not significantly
  not confirmed  it points the other way, not significantly
  contradicted   it points the other way and both tests give p <= 0.10

"The claim's way" is +1 (A above B), -1 (A below B) or 0 for "no notable
difference" claims, which are judged as: consistent when neither test gives
p <= 0.10, not confirmed otherwise.

AUC is the report's: the trapezoid area under a run's evaluation curve over
its steps divided by the step range (the time-averaged return).

  scripts/claim_stats.py            the Markdown table (docs/reproduction.md)
  scripts/claim_stats.py --check    also checks the statistics on known cases
  scripts/claim_stats.py --update-doc  also puts the table in docs/reproduction.md,
                                    in place of the one under "Tests behind the verdicts"
Needs Python 3 and the standard library only.
"""
import csv
import itertools
import math
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
ALPHA = 0.10

# Hopper's seeds 0-2 (hopper.yaml) and 3-4 (hopper_seeds.yaml and, for C8's
# searched space, hopper_seeds_search.yaml; issue 31 item 5: the same
# settings, so the grid's trial ids are hopper.yaml's): one set of seeds.
HOPPER = ("hopper", "hopper_seeds", "hopper_seeds_search")
# Walker2d's and HalfCheetah's grid (locomotion.yaml) and their searched spaces
# (locomotion_search.yaml, issue 31 item 2): one set of spaces.
LOCOMOTION = ("locomotion", "locomotion_search")

# (claim, folder or folders, task, space A, space B, the claim's way, what the claim says of A vs B)
COMPARISONS = [
    ("C1", HOPPER, "hopper", "ours", "rs", +1, "Ours learns faster than RS"),
    ("C1", HOPPER, "hopper", "oai", "rs", +1, "RS learns worst (OAI)"),
    ("C1", HOPPER, "hopper", "ours", "oai", +1, "Ours above OAI"),
    ("C1", "idp", "inverted_double_pendulum", "ours", "rs", 0, "every space learns well on IDP"),
    ("C1", "idp", "inverted_double_pendulum", "oai", "rs", 0, "every space learns well on IDP"),
    ("C2", "idp", "inverted_double_pendulum", "gc", "mc", 0, "GC and MC do not differ notably"),
    ("C2", ("idp", "idp_mc_x"), "inverted_double_pendulum", "mc,x", "gc", 0,
     "MC with the cart's x restored learns like GC"),
    ("C3", "idp", "inverted_double_pendulum", "rs+cp", "rs", 0, "RS+CP changes little"),
    ("C3", HOPPER, "hopper", "rs+c", "rs", 0, "RS+C changes little"),
    ("C4", HOPPER, "hopper", "rs@h2", "rs", +1, "history helps RS"),
    ("C4", HOPPER, "hopper", "oai@h2", "oai", +1, "history helps OAI"),
    ("C4", HOPPER, "hopper", "ours@h2", "ours", +1, "history helps Ours"),
    ("C5", HOPPER, "hopper", "ours+x", "ours", -1, "Ours+x slows Hopper"),
    ("C8", HOPPER, "hopper", "search:paper", "rs", +1, "the searched space above RS"),
    ("C8", HOPPER, "hopper", "search:paper", "oai", 0, "the searched space comparable to OAI"),
    ("C8", "idp", "inverted_double_pendulum", "search:search", "rs", 0, "the searched space comparable to RS"),
    ("C8", "idp", "inverted_double_pendulum", "search:search", "oai", 0, "the searched space comparable to OAI"),
    # Walker2d and HalfCheetah (experiments/repro/locomotion.yaml; "not yet run" until 2 seeds a side)
    ("C1", "locomotion", "walker2d", "ours", "rs", +1, "Ours learns faster than RS"),
    ("C1", "locomotion", "walker2d", "oai", "rs", +1, "RS learns worst (OAI)"),
    ("C1", "locomotion", "walker2d", "ours", "oai", +1, "Ours above OAI"),
    ("C1", "locomotion", "half_cheetah", "ours", "rs", +1, "Ours learns faster than RS"),
    ("C1", "locomotion", "half_cheetah", "oai", "rs", +1, "RS learns worst (OAI)"),
    ("C3", "locomotion", "walker2d", "rs+c", "rs", 0, "RS+C changes little"),
    ("C3", "locomotion", "walker2d", "rs+cp", "rs", 0, "RS+CP changes little"),
    ("C3", "locomotion", "half_cheetah", "rs+c", "rs", +1, "minor gains of RS+C on HalfCheetah"),
    ("C3", "locomotion", "half_cheetah", "rs+cp", "rs", +1, "minor gains of RS+CP on HalfCheetah"),
    # The paper's text (section 4, "Malicious Information"): the root's x "for locomotion tasks"
    ("C5", "locomotion", "walker2d", "ours+x", "ours", -1, "x slows locomotion (Ours+x below Ours)"),
    ("C5", "locomotion", "half_cheetah", "ours+x", "ours", -1, "x slows locomotion (Ours+x below Ours)"),
    ("C8", LOCOMOTION, "walker2d", "search:fast", "rs", +1, "the searched space above RS"),
    ("C8", LOCOMOTION, "walker2d", "search:fast", "oai", 0, "the searched space comparable to OAI"),
    ("C8", LOCOMOTION, "half_cheetah", "search:fast", "gc", -1,
     "the exception: on HalfCheetah the search misses GC's minimal space"),
    # C2 and C3 on locomotion (hopper.yaml's GC, MC and RS+CP; locomotion.yaml's GC and MC)
    ("C2", HOPPER, "hopper", "gc", "mc", 0, "GC and MC do not differ notably"),
    ("C2", "locomotion", "walker2d", "gc", "mc", 0, "GC and MC do not differ notably"),
    ("C2", "locomotion", "half_cheetah", "gc", "mc", 0, "GC and MC do not differ notably"),
    ("C3", HOPPER, "hopper", "rs+cp", "rs", 0, "RS+CP changes little"),
    # C5's other probes (hopper.yaml, Figure 2b): none slows Hopper notably
    ("C5", HOPPER, "hopper", "ours,t", "ours", 0, "t does not slow Hopper"),
    ("C5", HOPPER, "hopper", "ours,frame", "ours", 0, "the frame counter does not slow Hopper"),
    ("C5", HOPPER, "hopper", "ours,prev_action", "ours", 0, "the previous action does not slow Hopper"),
    ("C5", HOPPER, "hopper", "ours,contact_count", "ours", 0, "cumulative contacts do not slow Hopper"),
    ("C5", HOPPER, "hopper", "ours,noise", "ours", 0, "noise does not slow Hopper"),
    # Figure 5 on Hopper (hopper_fig5.yaml): each variant's selected spaces against the reference search's
    ("C9", "hopper_fig5", "hopper", "search:test", "search:all", 0, "metric Test comparable to All"),
    ("C9", "hopper_fig5", "hopper", "search:half", "search:all", -1, "metric Half saturates, below All"),
    ("C10", "hopper_fig5", "hopper", "search:k25k", "search:all", -1, "K = 25k learns slower than K = 100k"),
    ("C10", "hopper_fig5", "hopper", "search:k50k", "search:all", -1, "K = 50k learns slower than K = 100k"),
    ("C11", "hopper_fig5", "hopper", "search:random", "search:all", -1, "random groups slightly below semantic"),
    ("C12", "hopper_fig5", "hopper", "search:nodropout", "search:all", -1, "without dropout the search finds worse spaces"),
]


def read_auc(folder):
    """{(task, space): {seed: AUC}} of a results folder's evaluations, or of several
    folders' seeds together (a tuple). A folder not yet run adds no seeds. A task,
    space and seed must be one trial id: two ids (a setting or kernel changed between
    runs) are refused, naming both; the same id in two folders is one trial, and the
    curve of the first folder that has it is taken."""
    folders = folder if isinstance(folder, tuple) else (folder,)
    curves, ids = {}, {}
    for f in folders:
        path = os.path.join(ROOT, "results", "repro", f, "csv", "evaluations.csv")
        if not os.path.exists(path):
            continue
        mine = {}
        with open(path, newline="") as fh:
            for row in csv.DictReader(fh):
                key = (row["task"], row["space"], int(row["seed"]))
                mine.setdefault(key, {}).setdefault(row["trial_id"], []).append((int(row["step"]), float(row["mean"])))
        for key, by_id in mine.items():
            for tid, pts in by_id.items():
                have = ids.setdefault(key, tid)
                if have != tid:
                    sys.exit(f"claim_stats: {key[0]} {key[1]} seed {key[2]} is two trials, {have} and {tid} "
                             f"(in {', '.join(folders)}): a comparison takes one run per seed")
                curves.setdefault(key, pts)
    out = {}
    for (task, space, seed), pts in curves.items():
        auc = curve_auc(pts)
        if auc is not None:
            out.setdefault((task, space), {})[seed] = auc
    return out


def curve_auc(pts):
    """The report's AUC of one run's [(step, mean)] (sorted here): the trapezoid area
    over its step range divided by that range; None with fewer than two points."""
    pts.sort()
    if len(pts) < 2:
        return None
    area = sum((s1 - s0) * (m0 + m1) / 2 for (s0, m0), (s1, m1) in zip(pts, pts[1:]))
    return area / (pts[-1][0] - pts[0][0])


def mean(x):
    return sum(x) / len(x)


def var(x):
    m = mean(x)
    return sum((v - m) ** 2 for v in x) / (len(x) - 1)


def betacf(a, b, x):
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny = 1e-300
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < 1e-15:
            break
    return h


def betainc(a, b, x):
    """The regularized incomplete beta function I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    lbeta = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log(1.0 - x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(lbeta) * betacf(a, b, x) / a
    return 1.0 - math.exp(lbeta) * betacf(b, a, 1.0 - x) / b


def welch(a, b):
    """Welch's t, its degrees of freedom and the two-sided p-value."""
    va, vb = var(a) / len(a), var(b) / len(b)
    if va + vb == 0.0:
        return float("inf"), float("nan"), 0.0 if mean(a) != mean(b) else 1.0
    t = (mean(a) - mean(b)) / math.sqrt(va + vb)
    df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    p = betainc(df / 2.0, 0.5, df / (df + t * t))
    return t, df, p


def permutation(a, b):
    """Exact two-sided permutation p of the difference of means: the share of
    all splits of the pooled seeds into groups of len(a) and len(b) whose
    |difference| is at least the observed one."""
    pooled = list(a) + list(b)
    observed = abs(mean(a) - mean(b))
    n, hits = 0, 0
    for idx in itertools.combinations(range(len(pooled)), len(a)):
        chosen = set(idx)
        x = [pooled[i] for i in idx]
        y = [pooled[i] for i in range(len(pooled)) if i not in chosen]
        n += 1
        hits += abs(mean(x) - mean(y)) >= observed - 1e-9 * max(1.0, observed)
    return hits / n


def replace_table(doc, heading, rows):
    """Replaces the first Markdown table after the line `heading` of docs/<doc> with rows."""
    path = os.path.join(ROOT, "docs", doc)
    with open(path) as f:
        text = f.read().split("\n")
    start = text.index(heading)
    first = next(i for i in range(start, len(text)) if text[i].startswith("|"))
    last = next(i for i in range(first, len(text)) if not text[i].startswith("|"))
    text[first:last] = rows
    with open(path, "w") as f:
        f.write("\n".join(text))


def verdict(way, diff, p_welch, p_perm):
    """docs/reproduction.md's rule: a difference confirms (or contradicts) only
    when both tests give p <= ALPHA; "no notable difference" is consistent only
    when neither does."""
    significant = p_welch <= ALPHA and p_perm <= ALPHA
    if way == 0:
        return "not confirmed" if p_welch <= ALPHA or p_perm <= ALPHA else "consistent"
    if diff * way > 0:
        return "confirmed" if significant else "consistent"
    return "contradicted" if significant else "not confirmed"


def check():
    # Welch against values computed by hand: equal variances and sizes give
    # Student's t with df = 2n - 2; t = 2.0 at df = 4 has p = 0.1161.
    t, df, p = welch([1.0, 2.0, 3.0], [3.0, 4.0, 5.0])
    assert abs(t + 2.449489742783178) < 1e-12 and abs(df - 4.0) < 1e-12, (t, df)
    assert abs(p - 0.0704) < 1e-4, p
    assert abs(betainc(2.0, 0.5, 0.5) - 0.1161165235168156) < 1e-9
    # 3 against 3 seeds, all of one above all of the other: p = 2/20.
    assert abs(permutation([10, 11, 12], [1, 2, 3]) - 0.1) < 1e-12
    assert abs(permutation([1, 2, 3], [1, 2, 3]) - 1.0) < 1e-12
    # 5 against 3 (unequal sides): of the 56 splits only the observed one is as
    # far apart (the 5 highest against the 3 lowest gives 8.4 - 2 = 6.4 < 8):
    # p = 1/56, where 3 against 3 cannot go below 2/20.
    assert abs(permutation([1, 2, 3, 4, 5], [10, 11, 12]) - 1 / 56) < 1e-12
    # The verdict rule, each branch; one test at p <= 0.10 is enough to
    # doubt "no notable difference", not enough to confirm a difference.
    assert verdict(0, 1.0, 0.5, 0.5) == "consistent"
    assert verdict(0, 1.0, 0.108, 0.100) == "not confirmed"
    assert verdict(0, -1.0, 0.05, 0.5) == "not confirmed"
    assert verdict(+1, 1.0, 0.05, 0.10) == "confirmed"
    assert verdict(+1, 1.0, 0.108, 0.10) == "consistent"
    assert verdict(+1, -1.0, 0.5, 0.5) == "not confirmed"
    assert verdict(-1, 1.0, 0.01, 0.01) == "contradicted"
    assert verdict(-1, -1.0, 0.002, 0.10) == "confirmed"  # a slower space, as C5's Ours+x rows claim
    assert verdict(-1, -1.0, 0.2, 0.10) == "consistent"
    print("claim_stats: checks passed")


def table():
    folders = {}
    rows = ["| claim | task | A vs B (what the claim says) | seeds A / B | AUC A | AUC B | ratio A/B | Welch t (df), p | "
            "permutation p | verdict |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for claim, folder, task, sa, sb, way, says in COMPARISONS:
        if folder not in folders:
            folders[folder] = read_auc(folder)
        auc = folders[folder]
        a, b = auc.get((task, sa), {}), auc.get((task, sb), {})
        if len(a) < 2 or len(b) < 2:
            rows.append(f"| {claim} | {task} | {sa} vs {sb} ({says}) | {len(a)} / {len(b)} | | | | | | not yet run |")
            continue
        xa, xb = list(a.values()), list(b.values())
        t, df, pw = welch(xa, xb)
        pp = permutation(xa, xb)
        v = verdict(way, mean(xa) - mean(xb), pw, pp)
        rows.append(f"| {claim} | {task} | {sa} vs {sb} ({says}) | {len(xa)} / {len(xb)} | {mean(xa):.1f} | "
                    f"{mean(xb):.1f} | {mean(xa) / mean(xb):.2f} | {t:+.2f} ({df:.1f}), {pw:.3f} | {pp:.3f} | {v} |")
    return rows


def main():
    if "--check" in sys.argv:
        check()
    rows = table()
    if "--update-doc" in sys.argv:
        replace_table("reproduction.md", "## Tests behind the verdicts", rows)
    print("\n".join(rows))


if __name__ == "__main__":
    main()
