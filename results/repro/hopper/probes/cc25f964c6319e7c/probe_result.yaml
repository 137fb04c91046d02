train_steps: 100000
wall_seconds: 1472.489
base_score: 987.25303351031539
base_std: 13.316578606624766
removed: []
channels:
  - {channel: q_jt, importance: 0.90474572009687748, score: 94.040076789198395, diff_stderr: 0.017854643525827045, dims: []}
  - {channel: q_jt_dot, importance: 0.93392318880625713, score: 65.234532295711034, diff_stderr: 0.0072858003852042117, dims: []}
  - {channel: theta, importance: 0.75466297255283055, score: 242.20972457962162, diff_stderr: 0.020563188672830437, dims: []}
  - {channel: theta_dot, importance: 0.89280439905424669, score: 105.82918221265615, diff_stderr: 0.016498252939061209, dims: []}
  - {channel: c1_ddot, importance: 0.40601195111208421, score: 586.41650313346838, diff_stderr: 0.084262500812345958, dims: []}
  - {channel: c1_dot, importance: 0.68171882170936038, score: 314.22405877667154, diff_stderr: 0.096022453656711221, dims: []}
  - {channel: c_i, importance: 0.75035792078076546, score: 246.45990000101173, diff_stderr: 0.015400347849774256, dims: []}
