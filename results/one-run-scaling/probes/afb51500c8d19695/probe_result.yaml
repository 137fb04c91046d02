train_steps: 5000
wall_seconds: 3.529
base_score: 55.756836843747649
base_std: 14.439514551408632
removed: [z]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.69465688644355317, score: 17.024966163928717, diff_stderr: 0.1331809370256227, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.80566877621877331, score: 10.835294338015668, diff_stderr: 0.11198814165968474, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.55086731258663413, score: 25.042217973300957, diff_stderr: 0.16009861971643186, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.71322570161380605, score: 15.989627766099222, diff_stderr: 0.12280236182619052, dims: []}
  - {channel: z, importance: -0.018947844523813321, score: 56.813308719402606, diff_stderr: 0.16255062097743439, dims: []}
