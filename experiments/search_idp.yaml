# A small real run of the whole pipeline (docs/results.md): Algorithm 1 with
# pruning on InvertedDoublePendulum for 3 seeds at K = 10k steps, then the
# selected spaces against RS and OAI in 30k-step curves, Table 3 and a
# Figure 3 probe of OAI plus the noise and time probes. ~15 minutes on 2 cores.
name: search_idp
tasks: [inverted_double_pendulum]
searches:
  search: {steps: 10000, metric: all, grouping: semantic, dropout: 0.1, probe_episodes: 10}
spaces: [rs, oai, "search:search"]
probes:
  - {task: inverted_double_pendulum, space: "oai,noise,t", dropout: [0.3, 0.1, 0.05, 0.01], steps: 10000, episodes: 10}
seeds: 3
steps: 30000
sac_preset: paper
eval_freq: 2500
eval_episodes: 5
test_episodes: 10
log_interval: 2500
checkpoint_freq: 0
