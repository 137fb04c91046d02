train_steps: 5000
wall_seconds: 4.168
base_score: 31.934457472255065
base_std: 5.3271033382276194
removed: [sensor:enc_hip_f, sensor:enc_knee_f, sensor:enc_hip_b, sensor:enc_knee_b]
channels:
  - {channel: sensor:enc_hip_f, importance: -0.96868487293343686, score: 62.868883350964708, diff_stderr: 0.31319885253792357, dims: []}
  - {channel: sensor:enc_knee_f, importance: -0.14064092785763951, score: 36.425749201783347, diff_stderr: 0.12656618152893145, dims: []}
  - {channel: sensor:enc_hip_b, importance: -0.033348364958103074, score: 32.999419414778849, diff_stderr: 0.1705418884267694, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.039560432044752604, score: 30.671116537537877, diff_stderr: 0.11089895006075685, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.48236324303654049, score: 16.530449001325628, diff_stderr: 0.098738829568563349, dims: []}
