train_steps: 5000
wall_seconds: 95.762
base_score: 44.524828364613356
base_std: 2.065034717462455
removed: [sensor:enc_knee_f, theta_dot, c1_dot]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.41857407358466242, score: 25.88788958037922, diff_stderr: 0.044777794737101001, dims: []}
  - {channel: sensor:enc_knee_f, importance: -0.046189643742451665, score: 46.581414324468653, diff_stderr: 0.12116183041549466, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.28188029804949338, score: 31.974156474593606, diff_stderr: 0.051489355408658934, dims: []}
  - {channel: theta_dot, importance: -0.2101937974529163, score: 53.883671119510758, diff_stderr: 0.20296031948584678, dims: []}
  - {channel: contact, importance: 0.51949189322354583, score: 21.394540982026928, diff_stderr: 0.078373286819947346, dims: []}
  - {channel: c1_dot, importance: -0.34284355365151131, score: 59.789878746861007, diff_stderr: 0.1629858267494278, dims: []}
