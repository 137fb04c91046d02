train_steps: 5000
wall_seconds: 3.409
base_score: 44.488334566257016
base_std: 1.8355026326587973
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.51175988604912603, score: 21.720989538113933, diff_stderr: 0.089312385815794773, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.18082204607237745, score: 36.443862883633948, diff_stderr: 0.083774779568296875, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.10063480084449553, score: 40.011259877278455, diff_stderr: 0.12887879456732709, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.056165698580059681, score: 41.989616176679775, diff_stderr: 0.2048125413745053, dims: []}
  - {channel: sensor:imu_quat, importance: 0.3596911843126589, score: 28.486272818022229, diff_stderr: 0.12590992494736145, dims: []}
