train_steps: 5000
wall_seconds: 3.678
base_score: 41.272568694827804
base_std: 6.6207625162792354
removed: [sensor:enc_hip_f, sensor:enc_knee_f, sensor:enc_hip_b, sensor:enc_knee_b, sensor:imu_quat]
channels:
  - {channel: sensor:enc_hip_f, importance: -0.43391382446889337, score: 59.18130682285566, diff_stderr: 0.1882693701882909, dims: []}
  - {channel: sensor:enc_knee_f, importance: -0.2657584784585349, score: 52.241103753240601, diff_stderr: 0.057270311284392035, dims: []}
  - {channel: sensor:enc_hip_b, importance: -0.20191831061151597, score: 49.606256040285174, diff_stderr: 0.056118640154369272, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.0043557357559220718, score: 41.092796291624992, diff_stderr: 0.093053416713301432, dims: []}
  - {channel: sensor:touch_b, importance: 0.42538944841299159, score: 23.715653463147699, diff_stderr: 0.057144870028713012, dims: []}
  - {channel: sensor:imu_quat, importance: -0.076864812543467262, score: 44.444976950743118, diff_stderr: 0.10711703726443898, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.31365753655795037, score: 28.327116470589335, diff_stderr: 0.10851054614794226, dims: []}
