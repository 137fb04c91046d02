train_steps: 5000
wall_seconds: 9.058
base_score: 52.956381770634643
base_std: 23.378617735343546
removed: [sensor:imu_quat]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.23210536495191994, score: 40.664921453228288, diff_stderr: 0.17748054535039245, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.20591954302542817, score: 42.051627836145443, diff_stderr: 0.18566938496391444, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.38926401049735004, score: 32.342368221168641, diff_stderr: 0.12292295142315626, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.14429893997227869, score: 45.314832016364761, diff_stderr: 0.25434029152350729, dims: []}
  - {channel: contact, importance: 0.20239574371262128, score: 42.238235497837543, diff_stderr: 0.14335989822801168, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.1615740529464505, score: 44.400004538573675, diff_stderr: 0.21452851356386166, dims: []}
  - {channel: sensor:imu_quat, importance: -1.9173239642918647, score: 154.49092160166128, diff_stderr: 0.92746023917925358, dims: []}
