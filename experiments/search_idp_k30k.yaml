# The paper's K for InvertedDoublePendulum (30k steps per candidate), 3 seeds,
# then the selected spaces against RS and OAI in 60k-step curves
# (docs/results.md). About half an hour on 2 cores.
name: search_idp_k30k
tasks: [inverted_double_pendulum]
searches:
  search: {steps: 30000, metric: all, grouping: semantic, dropout: 0.1, probe_episodes: 10}
spaces: [rs, oai, "search:search"]
seeds: 3
steps: 60000
sac_preset: paper
eval_freq: 5000
eval_episodes: 5
test_episodes: 10
log_interval: 5000
checkpoint_freq: 0
