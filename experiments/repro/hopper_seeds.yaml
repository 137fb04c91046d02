# Reproduction, issue 31 item 5: a 4th and 5th seed (seeds 3 and 4) on Hopper
# for the comparisons whose verdicts hinge on close differences: Ours against
# OAI (C1) and a history of N = 2 against none for RS, OAI and Ours (C4).
# The settings are hopper.yaml's (OpenBLAS fp32 included), so these trials
# are the ones hopper.yaml would train with `seeds: 5` (the same trial ids);
# scripts/claim_stats.py reads Hopper from both folders, seeds 0-2 from
# results/repro/hopper and 3-4 from here. C8's searched space would need two
# more searches of about 1.1M steps each (not in this file).
# Cost: 12 trials of 200k, about 5 core-hours at OpenBLAS rates.
# Rerun: scripts/repro.sh hopper_seeds   (results/repro/hopper_seeds)
name: repro-hopper-seeds
tasks: [hopper]
spaces: [ours, oai, rs, "rs@h2", "oai@h2", "ours@h2"]
seeds: [3, 4]
steps: 200000
sac_preset: paper
set: {sac.gemm: openblas}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
figures:
  - {title: "Figure 2a history", spaces: [rs, "rs@h2", oai, "oai@h2", ours, "ours@h2"]}
