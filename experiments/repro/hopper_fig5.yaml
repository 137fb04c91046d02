# Reproduction, issue 31 item 4 (docs/reproduction.md, claims C9-C12): the
# paper's Figure 5 on Hopper, its four design choices of the search, each as
# Algorithm 1 on 3 seeds from RS and then each seed's selected space trained
# for 200k steps:
#   (a) score metric: Test and Half against All                 (C9)
#   (b) training time K: 25k and 50k against 100k               (C10)
#   (c) grouping: random against semantic                      (C11)
#   (d) the Algorithm 2 policy without dropout against with     (C12)
# "all" is the reference of every panel: the settings of hopper.yaml's
# search `paper` (metric All, K = 100k, semantic groups, dropout 0.1,
# threshold 0.05), retrained here so this store holds the whole figure.
# Differs from the paper: 3 seeds instead of 10, K 25k/50k/100k instead of
# 50k/100k/200k (the reproduction's K is 100k), 200k steps instead of 1M.
# Cost: about 45 core-hours at OpenBLAS fp32 rates (150 steps/s; the 100k
# searches about 2 each per seed, the selected spaces 0.4 each), about 24 on
# oneDNN fp32, which trains 1.9x as fast on the Zen 5 of these sessions.
# Rerun: scripts/repro.sh hopper_fig5   (results/repro/hopper_fig5)
# sac.gemm: onednn (2026-12-25, before any of its trials had started): every
# panel compares spaces of this store only, so all its trials share one
# kernel; oneDNN fp32 has learning parity with OpenBLAS on Hopper and
# Walker2d (docs/performance.md), and each trial's provenance names it. bf16
# is not used here.
name: repro-hopper-fig5
tasks: [hopper]
searches:
  all:       {steps: 100000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05}
  k25k:      {steps: 25000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05}
  k50k:      {steps: 50000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05}
  test:      {steps: 100000, metric: test, grouping: semantic, dropout: 0.1, threshold: 0.05}
  half:      {steps: 100000, metric: half, grouping: semantic, dropout: 0.1, threshold: 0.05}
  random:    {steps: 100000, metric: all, grouping: random, dropout: 0.1, threshold: 0.05}
  nodropout: {steps: 100000, metric: all, grouping: semantic, dropout: 0.0, threshold: 0.05}
spaces: ["search:all", "search:k25k", "search:k50k", "search:test", "search:half", "search:random",
         "search:nodropout"]
figures:
  - {title: "(a) evaluation metric", spaces: ["search:all", "search:test", "search:half"]}
  - {title: "(b) training time K", spaces: ["search:k25k", "search:k50k", "search:all"]}
  - {title: "(c) grouping", spaces: ["search:all", "search:random"]}
  - {title: "(d) dropout in Algorithm 2", spaces: ["search:all", "search:nodropout"]}
seeds: 3
steps: 200000
sac_preset: paper
set: {sac.gemm: onednn}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
report_at: [100000, 200000]
