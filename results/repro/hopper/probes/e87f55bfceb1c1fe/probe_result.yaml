train_steps: 100000
wall_seconds: 1066.974
base_score: 194.46237852869342
base_std: 7.5235624546519677
removed: [q_jt_dot, c1_ddot]
channels:
  - {channel: q_jt, importance: 0.91259486049373317, score: 16.997011324020914, diff_stderr: 0.069101251621274604, dims: []}
  - {channel: q_jt_dot, importance: -0.85921635402974372, score: 361.5476344040693, diff_stderr: 0.18868164903226201, dims: []}
  - {channel: theta, importance: 0.3718556256180009, score: 122.15044910174163, diff_stderr: 0.038719461098121868, dims: []}
  - {channel: theta_dot, importance: 0.42322474231203583, score: 112.16108848650158, diff_stderr: 0.11911015051955667, dims: []}
  - {channel: c1_ddot, importance: -0.17504768421137895, score: 228.50256755637778, diff_stderr: 0.1350424536705197, dims: []}
  - {channel: c_i, importance: 0.51173876368915872, score: 94.948441356366644, diff_stderr: 0.15781608487300663, dims: []}
