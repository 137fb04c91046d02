train_steps: 5000
wall_seconds: 4.155
base_score: 118.95879928085772
base_std: 46.548538896213913
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.86375421571544275, score: 16.207634905569694, diff_stderr: 0.11336547059596855, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.77641321223061066, score: 26.597615808110511, diff_stderr: 0.13008182474707167, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.77058981508243352, score: 27.290360140593247, diff_stderr: 0.14600916671238773, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.74236379619836135, score: 30.648093455521291, diff_stderr: 0.15288557483144088, dims: []}
  - {channel: contact, importance: 0.75437936691972518, score: 29.218735589833614, diff_stderr: 0.13513768520140795, dims: []}
