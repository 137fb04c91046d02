train_steps: 5000
wall_seconds: 5.190
base_score: 136.77655174692185
base_std: 50.937482621028678
removed: []
channels:
  - {channel: r_i, importance: 0.70172096913985882, score: 40.797577299463804, diff_stderr: 0.15340630504614133, dims: []}
  - {channel: c_i_dot, importance: 0.72551609173178022, score: 37.542962482945505, diff_stderr: 0.12550957063418672, dims: []}
  - {channel: c_i, importance: 0.40423834148280086, score: 81.486225315009676, diff_stderr: 0.11553618041307193, dims: []}
