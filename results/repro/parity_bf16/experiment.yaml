# Learning parity of the fused engine in bf16 (issue 30): the parity
# experiment's settings (Hopper-v4, Walker2d-v4, OAI, 5 seeds, 200k, lr 1e-3,
# ent_coef 0.2, learning_starts 10000, [256,256]) with sac.precision=bf16
# (oneDNN, bf16 matmul inputs, fp32 accumulation and master weights), beside
# the committed OpenBLAS runs (results/repro/parity) and fp32 on oneDNN
# (parity_onednn.yaml). Needs a CPU with AVX512-BF16 or AMX.
# Rerun: scripts/repro.sh parity_bf16   (results/repro/parity_bf16)
name: repro-parity-bf16
tasks: [Hopper-v4, Walker2d-v4]
spaces: [oai]
seeds: 5
steps: 200000
sac_preset: sb3
set: {sac.learning_rate: 1e-3, sac.ent_coef: 0.2, sac.learning_starts: 10000, sac.hidden: [256, 256], sac.batch_size: 256, sac.gemm: onednn, sac.precision: bf16}
eval_freq: 10000
eval_episodes: 10
test_episodes: 10
log_interval: 5000
checkpoint_freq: 25000
report_at: [100000, 200000]
