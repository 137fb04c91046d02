train_steps: 5000
wall_seconds: 4.740
base_score: 69.815958891251697
base_std: 9.4056191442725066
removed: [prev_action]
channels:
  - {channel: r_i, importance: 0.47262611147333905, score: 36.819113721696915, diff_stderr: 0.052751929053731536, dims: []}
  - {channel: prev_action, importance: -0.19564546251013637, score: 83.475134459119303, diff_stderr: 0.14632828886824761, dims: []}
  - {channel: c_i_dot, importance: 0.41351779435037789, score: 40.945817560084642, diff_stderr: 0.10532834964345143, dims: []}
