base_score: 9359.8016765362427
base_std: 0.14642960494393914
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.98958621285302462, score: 97.470982397351662, diff_stderr: 0.0015628386696335832, dims: []}
  - {channel: q_jt_dot, importance: 0.99428917297912078, score: 53.45220832443372, diff_stderr: 0.00044940057732486128, dims: []}
  - {channel: theta, importance: 0, score: 9359.8016765362427, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.8016765362427, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98233418256485416, score: 165.34854764686065, diff_stderr: 0.0029262663828430653, dims: []}
  - {channel: c_i, importance: 0.92124940495103513, score: 737.08995156752769, diff_stderr: 0.0091213511770245424, dims: []}
