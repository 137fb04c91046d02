base_score: 2216.2760763116635
base_std: 5.0648789537889636
removed: [sensor:enc_hip_f, sensor:enc_hip_b]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.00097656804651625908, score: 2214.1117319132791, diff_stderr: 0.0006674133858719654, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.96867910074267272, score: 69.415759712582258, diff_stderr: 0.0034626256612458285, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.021504242899429246, score: 2168.6167372344635, diff_stderr: 0.0019738117961689487, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.87940437898609092, score: 267.2731897610746, diff_stderr: 0.032749878027909719, dims: []}
  - {channel: sensor:vel_hip_f, importance: 0.98336058222229838, score: 36.877543544475174, diff_stderr: 0.001858311384588737, dims: []}
  - {channel: sensor:vel_knee_f, importance: 0.98210665222443583, score: 39.6565986001076, diff_stderr: 0.0013741480549630594, dims: []}
  - {channel: sensor:vel_hip_b, importance: 0.97520990931133711, score: 54.941684922879901, diff_stderr: 0.0044941745997443289, dims: []}
  - {channel: sensor:vel_knee_b, importance: 0.96721615000087502, score: 72.658062442450998, diff_stderr: 0.003433686933738341, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.97713063818219448, score: 50.684819477317724, diff_stderr: 0.0035183666014303849, dims: []}
  - {channel: sensor:imu_acc, importance: 0.97826234678240453, score: 48.176640781316024, diff_stderr: 0.0032780977709063169, dims: []}
  - {channel: sensor:imu_quat, importance: 0.10074724946879263, score: 1992.9923575597754, diff_stderr: 0.11634500296137501, dims: []}
  - {channel: c1_dot, importance: 0.96952052430377611, score: 67.55093280406382, diff_stderr: 0.0055465532017310052, dims: []}
