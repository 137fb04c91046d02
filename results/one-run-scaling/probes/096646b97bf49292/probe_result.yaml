train_steps: 5000
wall_seconds: 120.300
base_score: 24.03906682732292
base_std: 0.81711077457225467
removed: [sensor:vel_knee_f]
channels:
  - {channel: sensor:imu_gyro, importance: 0.099444141562406843, score: 21.648522462718461, diff_stderr: 0.14007230846583288, dims: []}
  - {channel: sensor:vel_knee_f, importance: -0.60055118182185296, score: 38.4757568203662, diff_stderr: 0.4234123134690535, dims: []}
