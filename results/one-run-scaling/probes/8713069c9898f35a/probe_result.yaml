train_steps: 5000
wall_seconds: 16.389
base_score: 50.645314430709938
base_std: 4.2467350543561802
removed: [sensor:enc_knee_f, sensor:enc_knee_b]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.11500160009157619, score: 44.821022234037301, diff_stderr: 0.086076444640668437, dims: []}
  - {channel: sensor:enc_knee_f, importance: -0.32002719496889448, score: 66.853192346287713, diff_stderr: 0.14816579666223326, dims: []}
  - {channel: sensor:enc_knee_b, importance: -0.23968643403892828, score: 62.784309247387078, diff_stderr: 0.11324775080990179, dims: []}
  - {channel: sensor:imu_quat, importance: 0.23342196352500338, score: 38.823585692952435, diff_stderr: 0.061698567747678214, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.18740388812477096, score: 41.154185591093324, diff_stderr: 0.1381631969941079, dims: []}
  - {channel: w_i, importance: 0.75732259437160609, score: 12.290473513278943, diff_stderr: 0.030744663136150423, dims: []}
