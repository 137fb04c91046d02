train_steps: 5000
wall_seconds: 5.232
base_score: 121.69287151632223
base_std: 14.510669306626987
removed: []
channels:
  - {channel: sensor:enc_knee_f, importance: 0.51438241654812389, score: 59.096198189076041, diff_stderr: 0.12531656405419114, dims: []}
  - {channel: c1_dot, importance: 0.74867251593973094, score: 30.584763226266848, diff_stderr: 0.052390704901341394, dims: []}
  - {channel: z, importance: 0.68009311661441996, score: 38.930387257028478, diff_stderr: 0.076311419816280576, dims: []}
