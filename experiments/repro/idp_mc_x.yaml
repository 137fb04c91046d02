# Reproduction, why MC fails on InvertedDoublePendulum (docs/reproduction.md,
# C2): the paper subtracts the root's horizontal position x from every global
# position, so MC (C_i, C_i dot, r_i) never sees where the cart is on its
# rail, which GC (q: the slider's position) and RS (q_jt) do. This trains MC
# and MC plus the cart's global x ("mc,x"), everything else as in idp.yaml
# (lr 3e-3, [64,64], 100k steps, evaluation every 5k, 10 episodes).
# Differs from the paper: 3 seeds instead of 10; "mc,x" is not one of its spaces.
# Rerun: build/obspace run experiments/repro/idp_mc_x.yaml --out results/repro/idp_mc_x
# sac.gemm: openblas: the kernel that trained the committed results (the
# default became onednn on 2026-12-19; docs/performance.md).
name: repro-idp-mc-x
tasks: [inverted_double_pendulum]
spaces: [mc, "mc,x"]
seeds: 3
steps: 100000
sac_preset: paper
set: {sac.gemm: openblas}
eval_freq: 5000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
