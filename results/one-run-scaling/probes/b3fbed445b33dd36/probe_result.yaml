train_steps: 5000
wall_seconds: 3.645
base_score: 49.653520641158522
base_std: 1.5131294373332931
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.23698437743578724, score: 37.886411964518558, diff_stderr: 0.089421074621267957, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.62899159709958241, score: 18.421873391459144, diff_stderr: 0.066445031196518248, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.20972779964572752, score: 39.239797012424631, diff_stderr: 0.14181341216994939, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.052064165740733574, score: 47.068351512886309, diff_stderr: 0.089182321504291451, dims: []}
  - {channel: sensor:touch_b, importance: 0.7762558583453123, score: 11.109684355989334, diff_stderr: 0.01000863770388688, dims: []}
