name: search-strider
tasks: [strider]
seeds: [0]
sac_preset: paper
eval_freq: 0
checkpoint_freq: 0
test_episodes: 10
searches:
  search:
    steps: 30000
    metric: all
    grouping: semantic
    prune: true
    dropout: 0.1
    threshold: 0.05
    probe_steps: 0
    probe_episodes: 10
