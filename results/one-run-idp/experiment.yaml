# Issue 34's benchmark on InvertedDoublePendulum (docs/search.md, "One-run
# methods: measured"): the paper's search (Algorithm 1 with Algorithm 2, as
# the reproduction runs it: K = 30k, semantic groups, metric All, d = 0.1,
# I = 0.05) beside the two one-run methods, each from RS with the same
# groups: masked (one selector run of K = 30k hiding each group with
# probability 0.5 per episode, then Algorithm 1's rounds scored by 10
# deterministic episodes of it), saliency (one selector run of K = 30k on
# every group; keep a group whose actor saliency is at least 0.25 of RS's)
# and gates (one selector run of K = 30k on every group under an input-layer
# group lasso of weight 0.1; keep a group whose column norm per input is at
# least 0.1 of RS's).
# Then each seed's selected space, RS and OAI trained for the reproduction's
# 100k steps (IDP's scale in the paper), 10 seeds, the paper's SAC
# (lr 3e-3, [64,64]), sac.gemm onednn (the default).
# Rerun (continues from what is committed):
#   build/obspace run experiments/one_run/idp.yaml --out results/one-run-idp
#   /usr/bin/python3 scripts/one_run_benchmark.py results/one-run-idp
name: one-run-idp
tasks: [inverted_double_pendulum]
searches:
  paper: {steps: 30000, metric: all, grouping: semantic, dropout: 0.1, threshold: 0.05}
  masked: {steps: 30000, grouping: semantic, method: masked, mask_rate: 0.5}
  saliency: {steps: 30000, grouping: semantic, method: saliency, saliency_threshold: 0.25}
  gates: {steps: 30000, grouping: semantic, method: gates, gate_penalty: 0.1, gate_threshold: 0.1}
spaces: [rs, oai, "search:paper", "search:masked", "search:saliency", "search:gates"]
seeds: 10
steps: 100000
sac_preset: paper
eval_freq: 5000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
