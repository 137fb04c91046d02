# Reproduction, item 5 (docs/reproduction.md): Walker2d and HalfCheetah with
# the spaces of claim C1 (RS, OAI, Ours), lr 3e-3, [256,256], as Hopper's
# item 2 (experiments/repro/hopper.yaml).
# Differs from the paper: 3 seeds instead of 10, 200k steps instead of 1M,
# Gymnasium's Walker2d-v4 and HalfCheetah-v4 (MuJoCo 2.2.2) instead of Gym -v2.
# About 6.6 core-hours (18 trials at ~150 steps/s per core).
# Rerun: build/obspace run experiments/repro/locomotion.yaml --out results/repro/locomotion
name: repro-locomotion
tasks: [walker2d, half_cheetah]
spaces: [rs, oai, ours]
seeds: 3
steps: 200000
sac_preset: paper
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
