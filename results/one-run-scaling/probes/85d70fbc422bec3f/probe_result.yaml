train_steps: 5000
wall_seconds: 120.592
base_score: 63.811866722283945
base_std: 7.8830512528999517
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.31866012739112226, score: 43.477569143495629, diff_stderr: 0.11336272989590576, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.45042030595449939, score: 35.069706189705073, diff_stderr: 0.043316843764271598, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.10417226656331192, score: 57.164439932187648, diff_stderr: 0.13359509208333006, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.11552749488846016, score: 56.439841615702186, diff_stderr: 0.098550179127163073, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.49792204143999796, score: 32.038531775827252, diff_stderr: 0.077398263217186528, dims: []}
