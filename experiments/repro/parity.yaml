# Reproduction, learning parity of the SAC itself (docs/reproduction.md):
# Hopper-v4 and Walker2d-v4 with the default observation (OAI), 5 seeds,
# 200k steps, lr 1e-3 for actor and critics, a fixed entropy coefficient of
# 0.2 (SB3 ent_coef=0.2), learning_starts 10000, [256,256], batch 256, so the
# curves can be set beside published SAC curves at 100k and 200k steps.
# Rerun: build/obspace run experiments/repro/parity.yaml --out results/repro/parity
# sac.gemm: openblas: the kernel that trained the committed results (the
# default became onednn on 2026-12-19; docs/performance.md).
name: repro-parity
tasks: [Hopper-v4, Walker2d-v4]
spaces: [oai]
seeds: 5
steps: 200000
sac_preset: sb3
set: {sac.learning_rate: 1e-3, sac.ent_coef: 0.2, sac.learning_starts: 10000, sac.hidden: [256, 256], sac.batch_size: 256, sac.gemm: openblas}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
report_at: [100000, 200000]
