# Issue 16's Hopper measurement: RS as simulated against RS as a typical
# robot delivers it (@realistic: docs/observations.md), each with the
# symmetric critic and with a privileged one. Paper SAC settings, 3 seeds,
# 100k steps (a short run).
# Rerun: build/obspace run experiments/corruption_hopper.yaml --out results/corruption-hopper
name: corruption-hopper
tasks: [hopper]
spaces: ["rs@realistic", rs]
# The symmetric critic (same) and a privileged one: the clean generalized
# state q, q_dot (the preset gc) and the foot contact flag.
critic_spaces: [same, "q,q_dot,contact"]
seeds: 3
steps: 100000
sac_preset: paper
eval_freq: 5000
eval_episodes: 5
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
# Each trained policy under failing sensors (the report's robustness tables).
robustness: {episodes: 3}
