train_steps: 30000
wall_seconds: 75.322
base_score: 9359.4132263349675
base_std: 0.091808777194616456
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99118176145067938, score: 82.533538511488217, diff_stderr: 0.00089658365660415544, dims: []}
  - {channel: q_jt_dot, importance: 0.99299867060840397, score: 65.528334909631326, diff_stderr: 0.00066073296705519864, dims: []}
  - {channel: theta, importance: 0, score: 9359.4132263349675, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.4132263349675, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98729792936562233, score: 118.88392789723521, diff_stderr: 0.0016816196843030401, dims: []}
  - {channel: c_i, importance: 0.91733600780671509, score: 773.68646187547995, diff_stderr: 0.016648103161433128, dims: []}
