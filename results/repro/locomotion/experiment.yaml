# Reproduction on Walker2d and HalfCheetah (issue 31, item 1): the seven
# Figure 1 spaces and Ours+x, lr 3e-3, [256,256], as Hopper's item 2
# (experiments/repro/hopper.yaml). RS, OAI and Ours (claim C1) come first in
# each task's list, so they finish first.
# Differs from the paper: 3 seeds instead of 10, 200k steps instead of 1M,
# Gymnasium's Walker2d-v4 and HalfCheetah-v4 (MuJoCo 2.2.2) instead of Gym -v2.
# About 18 core-hours (48 trials at ~150 steps/s per core).
# Rerun: build/obspace run experiments/repro/locomotion.yaml --out results/repro/locomotion
# sac.gemm: openblas: the kernel that trained the committed results (the
# default became onednn on 2026-12-19; docs/performance.md).
# HalfCheetah trains on oneDNN fp32 (task_set, 2026-12-25): its trials had not
# started, and oneDNN trains 1.9x as fast as OpenBLAS on the Zen 5 of these
# sessions, with learning parity on Hopper and Walker2d (docs/performance.md).
# Each task stays on one kernel, so every comparison within a task is of one
# engine; each trial's provenance names its kernel. Walker2d keeps OpenBLAS and
# its ids. HalfCheetah is listed first so that its C1 spaces come next.
name: repro-locomotion
tasks: [half_cheetah, walker2d]
task_set: {half_cheetah: {sac.gemm: onednn}}
spaces: [rs, oai, ours, gc, mc, rs+c, rs+cp, ours+x]
seeds: 3
steps: 200000
sac_preset: paper
set: {sac.gemm: openblas}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
figures:
  - {title: "Figure 1 spaces", spaces: [rs, gc, mc, oai, rs+c, rs+cp, ours]}
  - {title: "Figure 2b Ours and Ours+x", spaces: [ours, ours+x]}
