# Issue 17: the fast search mode on InvertedDoublePendulum, with the search
# settings and seeds of the reproduction's (experiments/repro/idp.yaml:
# K = 30k, semantic groups, metric All, pruning at d = 0.1, 10 seeds), so
# each seed's decisions compare one to one with the paper's search run by
# the same program (experiments/paper_search_idp.yaml; docs/search.md).
# Rerun: build/obspace run experiments/fast_search_idp.yaml --out results/fast-search-idp
name: fast-search-idp
tasks: [inverted_double_pendulum]
searches:
  fast: {steps: 30000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05, race: "0.25:0.1,0.5:0"}
seeds: 10
sac_preset: paper
eval_freq: 5000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
