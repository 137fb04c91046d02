train_steps: 5000
wall_seconds: 3.722
base_score: 65.122342795271123
base_std: 4.1909088972419024
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.24061974336115027, score: 49.452621384796132, diff_stderr: 0.10622372861640703, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.39997358060078492, score: 39.075126170334805, diff_stderr: 0.055559514634765196, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.33954133711664697, score: 43.010615446396123, diff_stderr: 0.11081124509037379, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.47031832516754973, score: 34.494111600812161, diff_stderr: 0.044804605718833199, dims: []}
  - {channel: theta, importance: 0.4574115027067342, score: 35.334634117503093, diff_stderr: 0.080695046050719435, dims: []}
  - {channel: theta_dot, importance: 0.4885527525232386, score: 33.306642971879519, diff_stderr: 0.10945265196800069, dims: []}
