train_steps: 5000
wall_seconds: 3.939
base_score: 72.412217588145211
base_std: 27.577777136740067
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.36824300745368344, score: 45.746924807096107, diff_stderr: 0.17585873461211521, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.49787621021215422, score: 36.359897122301575, diff_stderr: 0.15133752785020627, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.56007590858712941, score: 31.855879029655863, diff_stderr: 0.15428311385531329, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.37610515588463128, score: 45.177609204204018, diff_stderr: 0.18133121908960301, dims: []}
  - {channel: contact, importance: 0.43014286402073304, score: 41.26461892468793, diff_stderr: 0.10492694826354829, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.52828927746272913, score: 34.157619479030053, diff_stderr: 0.1821634497986494, dims: []}
