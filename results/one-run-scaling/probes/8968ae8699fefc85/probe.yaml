config: |
  task: strider
  space: r_i,c_i_dot,sensor:vel_hip_b
  history: 0
  total_steps: 5000
  seed: 1
  threads: 1
  eval_freq: 0
  eval_episodes: 5
  test_episodes: 0
  log_interval: 1000
  checkpoint_freq: 0
  sac_preset: paper
  sac:
    backend: fused
    gemm: onednn
    learning_rate: 0.003
    buffer_size: 1000000
    batch_size: 256
    tau: 0.005
    gamma: 0.99
    learning_starts: 1000
    train_freq: 1
    gradient_steps: 1
    target_update_interval: 1
    hidden: [64, 64]
    init_temperature: 1
    target_entropy: 0
    dropout: 0.1
    log_std_min: -20
    log_std_max: 2

episodes: 10
threshold: 0.050000000000000003
per_dimension: false
checkpoint_freq: 5000
