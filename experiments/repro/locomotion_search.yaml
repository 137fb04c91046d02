# Reproduction, issue 31 item 2 (docs/reproduction.md): Table 3 and Figure 4
# on Walker2d and HalfCheetah. Algorithm 1 from RS with the semantic groups,
# K = 100k (paper: 200k), 3 seeds, then each seed's selected space trained for
# 200k steps, to be set beside RS, OAI and Ours of locomotion.yaml.
# The search is the fast mode under its default rule (0.25:0.1,0.5:0.05),
# which the issue lets stand in for the paper's search: it made the paper
# search's decisions on every Hopper seed (22 of 22) at 0.765 of its steps
# and on every IDP seed (docs/search.md).
# Each task trains on the kernel of its locomotion.yaml trials (task_set), so
# the selected spaces compare with them on one engine: Walker2d on OpenBLAS
# fp32, HalfCheetah on oneDNN fp32.
# Differs from the paper: 3 seeds instead of 10, K 100k instead of 200k,
# 200k steps instead of 1M, the fast mode instead of the paper's search,
# Gymnasium's -v4 tasks (MuJoCo 2.2.2) instead of Gym -v2.
# Cost: about 0.9M env steps per search (Hopper's 0.87M) and 0.2M per
# selected space: about 3 core-hours on HalfCheetah (oneDNN) and 6 on
# Walker2d (OpenBLAS).
# Rerun: scripts/repro.sh locomotion_search   (results/repro/locomotion_search)
name: repro-locomotion-search
tasks: [half_cheetah, walker2d]
searches:
  fast: {steps: 100000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05, race: default}
spaces: ["search:fast"]
seeds: 3
steps: 200000
sac_preset: paper
set: {sac.gemm: openblas}
task_set: {half_cheetah: {sac.gemm: onednn}}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
report_at: [100000, 200000]
