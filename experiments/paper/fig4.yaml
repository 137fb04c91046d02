# Figure 4 and Table 3 of the paper: Algorithm 1 (semantic groups, metric All,
# pruning with the Dropout-Permutation test at d = 0.1) from RS on each task
# and seed, then the selected space against RS and OAI in full-length curves.
# Each seed's curve uses the space that seed's search selected.
# Full size: K = 200k (30k for IDP), curves 1e6 steps (1e5 for IDP), 10 seeds.
# A quick look: `obspace run experiments/paper/fig4.yaml --scale 0.05`.
name: fig4
tasks: [hopper, walker2d, half_cheetah, inverted_double_pendulum]
searches:
  search:
    steps: {inverted_double_pendulum: 30000, default: 200000}
    metric: all
    grouping: semantic
    dropout: 0.1
    threshold: 0.05
spaces: [rs, oai, "search:search"]
seeds: 10
steps: {inverted_double_pendulum: 100000, default: 1000000}
sac_preset: paper
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 50000
