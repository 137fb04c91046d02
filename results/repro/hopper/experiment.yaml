# Reproduction, item 2 (docs/reproduction.md): Hopper, the spaces of claims
# C1, C3 and C5 (RS, OAI, Ours, Ours+x, RS+C), lr 3e-3, [256,256].
# Differs from the paper: 3 seeds instead of 10, 200k steps instead of 1M,
# Gymnasium's Hopper-v4 (MuJoCo 2.2.2) instead of Gym -v2.
# Rerun: build/obspace run experiments/repro/hopper.yaml --out results/repro/hopper
name: repro-hopper
tasks: [hopper]
spaces: [rs, oai, ours, ours+x, rs+c]
seeds: 3
steps: 200000
sac_preset: paper
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
