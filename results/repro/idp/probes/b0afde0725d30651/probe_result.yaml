base_score: 9359.043891302299
base_std: 0.13799110162675579
removed: [theta, theta_dot, prev_action]
channels:
  - {channel: q_jt, importance: 0.9918893809346766, score: 75.907639817994593, diff_stderr: 0.001026848399427326, dims: []}
  - {channel: q_jt_dot, importance: 0.99496337458778072, score: 47.137998297008906, diff_stderr: 0.00054541911778681915, dims: []}
  - {channel: theta, importance: 0, score: 9359.043891302299, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.043891302299, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.9707112494321869, score: 274.11470208556779, diff_stderr: 0.0027695440231093769, dims: []}
  - {channel: prev_action, importance: 0.0003214845541084723, score: 9356.0351032500221, diff_stderr: 1.4407917572843694e-05, dims: []}
