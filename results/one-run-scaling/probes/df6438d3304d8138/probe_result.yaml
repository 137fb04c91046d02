train_steps: 5000
wall_seconds: 4.171
base_score: 143.37561514378106
base_std: 278.43050052540895
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.72778467330601138, score: 39.029039916315959, diff_stderr: 0.63801820668180353, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.69419740998759505, score: 43.84463445559004, diff_stderr: 0.6461128012291647, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.65791024504396267, score: 49.047329051207193, diff_stderr: 0.66314945605100606, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.64047313686594731, score: 51.547385162558783, diff_stderr: 0.66620339862964495, dims: []}
  - {channel: contact, importance: 0.78099279844182801, score: 31.400292244320951, diff_stderr: 0.64304573740429216, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.70726407452780116, score: 41.971193389260563, diff_stderr: 0.65416803169161741, dims: []}
  - {channel: theta_dot, importance: 0.77249353390023323, score: 32.618879526241827, diff_stderr: 0.64567751755639091, dims: []}
