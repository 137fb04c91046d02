# Reproduction, item 3 (docs/reproduction.md): Figure 3 on Hopper. The
# Dropout-Permutation test (Algorithm 2) on Ours+x with dropout policies
# trained at d = 0.3, 0.1, 0.05 and 0.01, and on Ours at d = 0.1 for
# comparison; 200k steps per dropout policy (the paper's K), lr 3e-3.
# Differs from the paper: one seed per rate (the paper's figure shows one
# policy per rate too), Gymnasium's Hopper-v4 (MuJoCo 2.2.2).
# Rerun: build/obspace run experiments/repro/hopper_fig3.yaml --out results/repro/hopper_fig3
# sac.gemm: openblas: the kernel that trained the committed results (the
# default became onednn on 2026-12-19; docs/performance.md).
name: repro-hopper-fig3
tasks: [hopper]
probes:
  - {task: hopper, space: ours+x, dropout: [0.3, 0.1, 0.05, 0.01], steps: 200000, episodes: 10, threshold: 0.05}
  - {task: hopper, space: ours, dropout: [0.1], steps: 200000, episodes: 10, threshold: 0.05}
sac_preset: paper
set: {sac.gemm: openblas}
checkpoint_freq: 25000
