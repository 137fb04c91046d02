# Reproduction, issue 31 item 5: a 4th and 5th seed (seeds 3 and 4) of C8 on
# Hopper, the searched space against RS and OAI: hopper.yaml's search `paper`
# (metric All, K = 100k, semantic groups, dropout 0.1, threshold 0.05; OpenBLAS
# fp32) on seeds 3 and 4, then each seed's selected space at 200k.
# scripts/claim_stats.py reads Hopper's "search:paper" from results/repro/hopper
# (seeds 0-2) and from here (3-4), and RS and OAI's seeds 3-4 from
# hopper_seeds.yaml. A file of its own so that hopper_seeds.yaml's 12 trials
# do not wait behind these searches (an experiment runs its searches first).
# Cost: 2 searches of about 1.1M steps each (Hopper's seeds 0-2 took that)
# and 2 trials of 200k, about 5 core-hours at OpenBLAS rates.
# Rerun: scripts/repro.sh hopper_seeds_search   (results/repro/hopper_seeds_search)
name: repro-hopper-seeds-search
tasks: [hopper]
searches:
  paper: {steps: 100000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05}
spaces: ["search:paper"]
seeds: [3, 4]
steps: 200000
sac_preset: paper
set: {sac.gemm: openblas}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
