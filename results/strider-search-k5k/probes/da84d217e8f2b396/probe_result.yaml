base_score: 89.912946244096219
base_std: 56.46736993619897
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.25627639303062105, score: 66.870380693903115, diff_stderr: 0.22578997401201284, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.44736165271739231, score: 49.689342011647284, diff_stderr: 0.18164918885890846, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.28512983954421589, score: 64.276082308569357, diff_stderr: 0.21619106351302769, dims: []}
  - {channel: sensor:vel_hip_f, importance: 0.55855509600969544, score: 39.69161192221047, diff_stderr: 0.24376838535558926, dims: []}
  - {channel: sensor:vel_knee_f, importance: 0.39528683630441003, score: 54.371542180458938, diff_stderr: 0.18483778642108439, dims: []}
  - {channel: sensor:vel_hip_b, importance: 0.72870618766337747, score: 24.392825964978677, diff_stderr: 0.18735372673858092, dims: []}
  - {channel: sensor:vel_knee_b, importance: 0.32401836571248488, score: 60.779500345689655, diff_stderr: 0.24682645025362851, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.44796248765643504, score: 49.635319172071561, diff_stderr: 0.24806012704834077, dims: []}
  - {channel: sensor:imu_acc, importance: 0.559519728081879, score: 39.604879010558896, diff_stderr: 0.29821210171797352, dims: []}
  - {channel: c1_dot, importance: 0.16402154087994, score: 75.165286256084343, diff_stderr: 0.25031227647731741, dims: []}
  - {channel: prev_action, importance: 0.41128145383075532, score: 52.933418994617774, diff_stderr: 0.22273010627289266, dims: []}
