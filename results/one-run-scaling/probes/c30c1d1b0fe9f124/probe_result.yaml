train_steps: 5000
wall_seconds: 125.849
base_score: 55.191060193990495
base_std: 3.8079533776680625
removed: [sensor:enc_hip_b]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.20570780846566167, score: 43.837828154588294, diff_stderr: 0.077356302994519718, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.23376758637944908, score: 42.289179262718449, diff_stderr: 0.069213712114691905, dims: []}
  - {channel: sensor:enc_hip_b, importance: -0.027744871085680564, score: 56.722329044154797, diff_stderr: 0.10526157896805954, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.33734761249137413, score: 36.572487806680087, diff_stderr: 0.067493014475001611, dims: []}
  - {channel: theta_dot, importance: 0.42678731881144394, score: 31.636215591436279, diff_stderr: 0.15661670298190616, dims: []}
  - {channel: contact, importance: 0.11028496629025535, score: 49.1043159809728, diff_stderr: 0.057809246455738907, dims: []}
