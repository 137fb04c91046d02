train_steps: 5000
wall_seconds: 12.247
base_score: 30.763994341176318
base_std: 8.5879562123931059
removed: [sensor:imu_gyro]
channels:
  - {channel: sensor:imu_gyro, importance: -0.40024689369777305, score: 43.077187513968006, diff_stderr: 0.28923453873717359, dims: []}
  - {channel: sensor:vel_knee_b, importance: 0.51980434095399419, score: 14.772736537548756, diff_stderr: 0.11854014250424734, dims: []}
