# Learning parity of the fused engine on oneDNN fp32 (issue 30): the parity
# experiment's settings (Hopper-v4, Walker2d-v4, OAI, 5 seeds, 200k, lr 1e-3,
# ent_coef 0.2, learning_starts 10000, [256,256]) with sac.gemm=onednn, beside
# the committed OpenBLAS runs (results/repro/parity) and bf16
# (parity_bf16.yaml).
# Rerun: scripts/repro.sh parity_onednn   (results/repro/parity_onednn)
name: repro-parity-onednn
tasks: [Hopper-v4, Walker2d-v4]
spaces: [oai]
seeds: 5
steps: 200000
sac_preset: sb3
set: {sac.learning_rate: 1e-3, sac.ent_coef: 0.2, sac.learning_starts: 10000, sac.hidden: [256, 256], sac.batch_size: 256, sac.gemm: onednn}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
report_at: [100000, 200000]
