train_steps: 30000
wall_seconds: 25.110
base_score: 9359.1681418692406
base_std: 0.11175602140433068
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99348696281485793, score: 60.956610129992292, diff_stderr: 0.00066418357564801032, dims: []}
  - {channel: q_jt_dot, importance: 0.99260289776454558, score: 69.230723584213763, diff_stderr: 0.00051607080088304661, dims: []}
  - {channel: theta, importance: 0, score: 9359.1681418692406, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.1681418692406, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98912386757569282, score: 101.79155209232776, diff_stderr: 0.00080868861891986849, dims: []}
  - {channel: c_i, importance: 0.93969391654672207, score: 564.41477501682618, diff_stderr: 0.0070186104967449748, dims: []}
