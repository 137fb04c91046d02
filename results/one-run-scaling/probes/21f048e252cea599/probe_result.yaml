train_steps: 5000
wall_seconds: 3.367
base_score: 55.730632706829603
base_std: 19.772434845165737
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.39392227156481258, score: 33.777095275211046, diff_stderr: 0.16830567336328217, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.1955156519347627, score: 44.834421720417005, diff_stderr: 0.18335307128728109, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.4567511659656831, score: 30.275601237979949, diff_stderr: 0.17481830179588476, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.32355476410557948, score: 37.698720987916658, diff_stderr: 0.098382285883378912, dims: []}
  - {channel: sensor:touch_b, importance: 0.78734399668963717, score: 11.851453613392177, diff_stderr: 0.11887931132007604, dims: []}
  - {channel: sensor:imu_quat, importance: 0.18666246881023502, score: 45.327815217416358, diff_stderr: 0.1872500595921959, dims: []}
