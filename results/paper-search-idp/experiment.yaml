# Issue 17's baseline: the paper's search on InvertedDoublePendulum with the
# settings and seeds of experiments/fast_search_idp.yaml (and of the
# reproduction's searches), run by the same program as the fast mode so that
# each seed's decisions compare one to one (the reproduction's records were
# trained with OpenBLAS's own kernel choice, OPENBLAS_CORETYPE unset, and do
# not repeat bit for bit with this environment's Haswell kernels:
# docs/reproduction.md, "Numerics").
# `fast2` is the fast mode under the default rule since 2026-12-18
# (0.25:0.1,0.5:0.05) in the same store, so a candidate its race does not
# stop takes the paper's record (one run, many ids: docs/search.md).
# Rerun: build/obspace run experiments/paper_search_idp.yaml --out results/paper-search-idp
name: paper-search-idp
tasks: [inverted_double_pendulum]
searches:
  paper: {steps: 30000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05}
  fast2: {steps: 30000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05, race: "0.25:0.1,0.5:0.05"}
seeds: 10
sac_preset: paper
eval_freq: 5000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
