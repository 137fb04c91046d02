train_steps: 5000
wall_seconds: 25.336
base_score: 211.37345925689391
base_std: 142.33775676881464
removed: [z]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.61303072715528661, score: 81.795033827311883, diff_stderr: 0.24374289329003768, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.72293313281313831, score: 58.564582162757361, diff_stderr: 0.22406790555159903, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.20519693528097402, score: 168.00027321764145, diff_stderr: 0.35866925802981742, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.58188587221887023, score: 88.37822955327637, diff_stderr: 0.22209800883151065, dims: []}
  - {channel: contact, importance: 0.79906186962379755, score: 42.472987714230669, diff_stderr: 0.22383648402756881, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.8195584832355336, score: 38.140547592066085, diff_stderr: 0.22849524254286721, dims: []}
  - {channel: z, importance: -0.082977469396284365, score: 228.91269400356958, diff_stderr: 0.55055664767487555, dims: []}
