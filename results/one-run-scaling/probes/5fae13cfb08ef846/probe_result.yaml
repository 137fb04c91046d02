train_steps: 5000
wall_seconds: 4.359
base_score: 24.249646272757985
base_std: 1.9374214712811058
removed: [sensor:enc_hip_f, sensor:enc_knee_f, sensor:enc_hip_b, sensor:enc_knee_b]
channels:
  - {channel: sensor:enc_hip_f, importance: -0.92062548961732482, score: 46.574488745662741, diff_stderr: 0.28756162716646883, dims: []}
  - {channel: sensor:enc_knee_f, importance: -0.83993896190858586, score: 44.617868989748736, diff_stderr: 0.22498712026580084, dims: []}
  - {channel: sensor:enc_hip_b, importance: -0.56689782056888061, score: 37.996717894350766, diff_stderr: 0.10289763433797428, dims: []}
  - {channel: sensor:enc_knee_b, importance: -0.51650918742769103, score: 36.774811364509148, diff_stderr: 0.14956615239032919, dims: []}
  - {channel: r_i, importance: 0.15877787634862262, score: 20.399338935364181, diff_stderr: 0.074274918787944025, dims: []}
