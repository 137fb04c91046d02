train_steps: 5000
wall_seconds: 5.051
base_score: 160.25122032219042
base_std: 107.05213899449194
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.34772336419102146, score: 104.52812687604178, diff_stderr: 0.25616535727572304, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.40398974567927914, score: 95.511370579434583, diff_stderr: 0.17268481883531703, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.32249437439759671, score: 108.57110327793418, diff_stderr: 0.25439026106952983, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.2823234092998701, score: 115.00854945636499, diff_stderr: 0.31947291426729812, dims: []}
  - {channel: contact, importance: 0.40223101159050834, score: 95.793209863382344, diff_stderr: 0.30530573328000771, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.20185063256010749, score: 127.90441013162713, diff_stderr: 0.26785844992397712, dims: []}
  - {channel: theta_dot, importance: 0.53895320310481409, score: 73.883311828090612, diff_stderr: 0.25537224750008802, dims: []}
  - {channel: sensor:imu_quat, importance: 0.37235990699508303, score: 100.58009082717103, diff_stderr: 0.2193952312103816, dims: []}
  - {channel: c_i_dot, importance: 0.84952380283961804, score: 24.113994224393743, diff_stderr: 0.23951109485679048, dims: []}
