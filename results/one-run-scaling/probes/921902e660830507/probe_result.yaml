train_steps: 5000
wall_seconds: 3.579
base_score: 21.496134005809722
base_std: 1.5876510683648055
removed: [sensor:enc_hip_f, sensor:enc_hip_b, sensor:enc_knee_b, prev_action]
channels:
  - {channel: sensor:enc_hip_f, importance: -0.83463690820809855, score: 39.437600830845717, diff_stderr: 0.19813186742642599, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.14570109159379019, score: 18.364123816116852, diff_stderr: 0.083353945064070942, dims: []}
  - {channel: sensor:enc_hip_b, importance: -0.13217314882515485, score: 24.337345724925083, diff_stderr: 0.11638633527079495, dims: []}
  - {channel: sensor:enc_knee_b, importance: -0.65604543113372094, score: 35.598574507359402, diff_stderr: 0.36275872349203686, dims: []}
  - {channel: prev_action, importance: -0.41295231315137082, score: 30.373012267320689, diff_stderr: 0.23999709439542621, dims: []}
