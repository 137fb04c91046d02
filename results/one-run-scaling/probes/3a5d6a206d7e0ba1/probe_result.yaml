train_steps: 5000
wall_seconds: 4.470
base_score: 54.222743215410183
base_std: 13.320013872093256
removed: [c_i]
channels:
  - {channel: r_i, importance: 0.60702179125269928, score: 21.308356502156748, diff_stderr: 0.089841611416414197, dims: []}
  - {channel: c_i_dot, importance: 0.48261905798203558, score: 28.05381396358711, diff_stderr: 0.14446285465353567, dims: []}
  - {channel: c_i, importance: -0.071783391697825147, score: 58.115035630572564, diff_stderr: 0.087097028401751028, dims: []}
  - {channel: sensor:imu_acc, importance: 0.35705030942527022, score: 34.862495972461005, diff_stderr: 0.095385660729423741, dims: []}
