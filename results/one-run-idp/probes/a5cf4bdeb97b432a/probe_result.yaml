train_steps: 30000
wall_seconds: 47.142
base_score: 9358.1865048239542
base_std: 0.12996103855810703
removed: [theta, theta_dot, prev_action]
channels:
  - {channel: q_jt, importance: 0.99269385276194011, score: 68.372288485469198, diff_stderr: 0.00096132574567476408, dims: []}
  - {channel: q_jt_dot, importance: 0.99280416399898663, score: 67.339975355608956, diff_stderr: 0.00042826315781738011, dims: []}
  - {channel: theta, importance: 0, score: 9358.1865048239542, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9358.1865048239542, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.99110480626371322, score: 83.242881980713534, diff_stderr: 0.0010510866428536561, dims: []}
  - {channel: prev_action, importance: 0.00021868082139851134, score: 9356.1400489122789, diff_stderr: 1.0257557875680076e-05, dims: []}
