train_steps: 30000
wall_seconds: 25.870
base_score: 9359.7075529285539
base_std: 0.14068035259916942
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99338995388919527, score: 61.868098508504204, diff_stderr: 0.00052732042974121046, dims: []}
  - {channel: q_jt_dot, importance: 0.99322725221227792, score: 63.390938622821899, diff_stderr: 0.000861424521884553, dims: []}
  - {channel: theta, importance: 0, score: 9359.7075529285539, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.7075529285539, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.99000126298689006, score: 93.585254341351231, diff_stderr: 0.0012906764850013626, dims: []}
  - {channel: c_i, importance: 0.93250173654308188, score: 631.76400628727765, diff_stderr: 0.0041146617516564996, dims: []}
