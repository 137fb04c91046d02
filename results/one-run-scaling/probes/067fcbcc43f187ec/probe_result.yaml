train_steps: 5000
wall_seconds: 14.309
base_score: 45.861673696108156
base_std: 16.652002694844569
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.57420831892368973, score: 19.527519140039093, diff_stderr: 0.18039583073111393, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.51212302967036638, score: 22.374854417103496, diff_stderr: 0.21040594131681473, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.45989979665439146, score: 24.769899289037962, diff_stderr: 0.24481513309614489, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.58713379110763919, score: 18.934735352370677, diff_stderr: 0.15203563679678356, dims: []}
  - {channel: sensor:imu_quat, importance: 0.56815281643027815, score: 19.805234619457902, diff_stderr: 0.11966041555066366, dims: []}
