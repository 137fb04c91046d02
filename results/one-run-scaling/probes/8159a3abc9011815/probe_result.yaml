train_steps: 5000
wall_seconds: 59.694
base_score: 25.362854137061287
base_std: 5.662339371487116
removed: [sensor:enc_hip_f, sensor:enc_knee_f, sensor:enc_hip_b, sensor:enc_knee_b, sensor:imu_gyro, z]
channels:
  - {channel: sensor:enc_hip_f, importance: -0.094279390877463856, score: 27.754048576017389, diff_stderr: 0.15702390306684944, dims: []}
  - {channel: sensor:enc_knee_f, importance: -0.82524249610193201, score: 46.293359193398956, diff_stderr: 0.18666003044936147, dims: []}
  - {channel: sensor:enc_hip_b, importance: -0.27596580450197006, score: 32.362134583461525, diff_stderr: 0.1769232327963596, dims: []}
  - {channel: sensor:enc_knee_b, importance: -0.24597007003199065, score: 31.601357145365416, diff_stderr: 0.17703625245095767, dims: []}
  - {channel: sensor:imu_gyro, importance: -0.14941167247873088, score: 29.152360592513713, diff_stderr: 0.25837475185910425, dims: []}
  - {channel: z, importance: 0.04117567704637555, score: 24.318521446139322, diff_stderr: 0.057341646703330786, dims: []}
