train_steps: 5000
wall_seconds: 4.846
base_score: 47.169396808529491
base_std: 4.8205065085277958
removed: [sensor:enc_hip_b]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.1890865784248478, score: 38.250296959640714, diff_stderr: 0.10787930051981709, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.27448222298875796, score: 34.222235915485491, diff_stderr: 0.058884358142593046, dims: []}
  - {channel: sensor:enc_hip_b, importance: -0.15877775000168901, score: 54.658847502724655, diff_stderr: 0.11183051178766727, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.12569044336800733, score: 41.24065441026395, diff_stderr: 0.071601349589821686, dims: []}
  - {channel: sensor:imu_quat, importance: 0.28468158627270684, score: 33.741138101550561, diff_stderr: 0.073900320972034944, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.49542576273433847, score: 23.800462416945098, diff_stderr: 0.097524908028478269, dims: []}
