train_steps: 5000
wall_seconds: 4.046
base_score: 51.268665775212526
base_std: 6.9466551652382922
removed: [prev_action]
channels:
  - {channel: r_i, importance: 0.50449381130751358, score: 25.403941177624478, diff_stderr: 0.055859828815333933, dims: []}
  - {channel: c_i_dot, importance: 0.33462444068374675, score: 34.112917165580086, diff_stderr: 0.16106859102101168, dims: []}
  - {channel: prev_action, importance: -0.29464288392566995, score: 66.374613314242438, diff_stderr: 0.099714127134505171, dims: []}
