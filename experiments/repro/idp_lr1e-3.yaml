# Reproduction, the learning-rate check the issue asks for where a space
# fails at the paper's lr of 3e-3 (docs/reproduction.md, C1 and C2): on
# InvertedDoublePendulum MC does not learn at 3e-3 (AUC 2598 against GC's
# 8755, 10 seeds) and RS is below OAI and GC. The same four spaces with lr
# 1e-3 for actor, critics and entropy coefficient, everything else as in
# idp.yaml ([64,64], 100k steps, evaluation every 5k, 10 episodes).
# Differs from the paper: the learning rate (the point of the check) and 3
# seeds instead of 10.
# Rerun: build/obspace run experiments/repro/idp_lr1e-3.yaml --out results/repro/idp_lr1e-3
# sac.gemm: openblas: the kernel that trained the committed results (the
# default became onednn on 2026-12-19; docs/performance.md).
name: repro-idp-lr1e-3
tasks: [inverted_double_pendulum]
spaces: [rs, gc, mc, oai]
seeds: 3
steps: 100000
sac_preset: paper
set: {sac.learning_rate: 1e-3, sac.gemm: openblas}
eval_freq: 5000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
