train_steps: 5000
wall_seconds: 3.720
base_score: 35.990595418541893
base_std: 2.4484011443583791
removed: [sensor:enc_hip_f, sensor:enc_knee_f, sensor:enc_hip_b, sensor:enc_knee_b, theta]
channels:
  - {channel: sensor:enc_hip_f, importance: -0.22495076304781739, score: 44.086707320488173, diff_stderr: 0.18413220141284531, dims: []}
  - {channel: sensor:enc_knee_f, importance: -0.14113739580296178, score: 41.070214329312904, diff_stderr: 0.14376596226691343, dims: []}
  - {channel: sensor:enc_hip_b, importance: -0.071207674003573571, score: 38.553402004299933, diff_stderr: 0.1259055413998095, dims: []}
  - {channel: sensor:enc_knee_b, importance: -0.02202983184400047, score: 36.783462183577825, diff_stderr: 0.16524477568094831, dims: []}
  - {channel: theta, importance: -1.4073804187798595, score: 86.643054670825876, diff_stderr: 0.31665112374327264, dims: []}
