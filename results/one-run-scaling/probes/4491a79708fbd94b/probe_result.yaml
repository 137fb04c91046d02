train_steps: 5000
wall_seconds: 4.682
base_score: 94.511478892131521
base_std: 24.476307506919792
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.50292667130793434, score: 46.979135412521714, diff_stderr: 0.15361277489459668, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.5264442422354173, score: 44.756455004214708, diff_stderr: 0.083445097080405789, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.28287730991036902, score: 67.776325987474735, diff_stderr: 0.11172017643075183, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.096191656027945965, score: 85.42026322384713, diff_stderr: 0.13741740968985888, dims: []}
  - {channel: contact, importance: 0.36315178469256432, score: 60.189466658520338, diff_stderr: 0.1857960215529609, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.58583603283266439, score: 39.143249040817096, diff_stderr: 0.11700060997382787, dims: []}
  - {channel: theta_dot, importance: 0.63989466744662804, score: 34.034087536562012, diff_stderr: 0.12301840606075366, dims: []}
  - {channel: sensor:imu_quat, importance: 0.069962581509771277, score: 87.899211846531742, diff_stderr: 0.13006386820655877, dims: []}
