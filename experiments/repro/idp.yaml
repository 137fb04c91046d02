# Reproduction, item 1 (docs/reproduction.md): InvertedDoublePendulum at the
# paper's full scale. Figure 1's seven spaces plus the searched space
# (Algorithm 1 from RS, K = 30k, semantic groups, metric All, pruning with
# Algorithm 2 at d = 0.1), 10 seeds, 100k steps, lr 3e-3, [64,64].
# Differs from the paper: Gymnasium's InvertedDoublePendulum-v4 dynamics
# (MuJoCo 2.2.2) instead of Gym -v2; evaluation every 5k steps (10 episodes).
# Rerun: build/obspace run experiments/repro/idp.yaml --out results/repro/idp
# sac.gemm: openblas: the kernel that trained the committed results (the
# default became onednn on 2026-12-19; docs/performance.md).
name: repro-idp
tasks: [inverted_double_pendulum]
searches:
  search: {steps: 30000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05}
spaces: [rs, gc, mc, oai, rs+c, rs+cp, ours, "search:search"]
seeds: 10
steps: 100000
sac_preset: paper
set: {sac.gemm: openblas}
eval_freq: 5000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
