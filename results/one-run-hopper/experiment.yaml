# Issue 34's benchmark on Hopper (docs/search.md, "One-run methods:
# measured"): the three one-run methods with the settings of the
# reproduction's Hopper search (results/repro/hopper, experiments/repro/
# hopper.yaml: Algorithm 1 from RS, K = 100k, semantic groups, 3 seeds, the
# paper's SAC, lr 3e-3, [256,256]), so each seed's selection compares with
# the paper's search of that seed there; then each seed's selected space for
# 200k steps, beside the reproduction's RS, OAI and search:paper curves.
# The committed reproduction trained with sac.gemm openblas; these run on
# the default onednn kernel (another equally valid curve per seed).
# Rerun (continues from what is committed):
#   build/obspace run experiments/one_run/hopper.yaml --out results/one-run-hopper
#   /usr/bin/python3 scripts/one_run_benchmark.py results/one-run-hopper --paper results/repro/hopper
name: one-run-hopper
tasks: [hopper]
searches:
  masked: {steps: 100000, grouping: semantic, method: masked, mask_rate: 0.5}
  saliency: {steps: 100000, grouping: semantic, method: saliency, saliency_threshold: 0.25}
  gates: {steps: 100000, grouping: semantic, method: gates, gate_penalty: 0.1, gate_threshold: 0.1}
spaces: ["search:masked", "search:saliency", "search:gates"]
seeds: 3
steps: 200000
sac_preset: paper
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
