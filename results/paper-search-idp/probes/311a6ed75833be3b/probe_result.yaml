base_score: 9359.7582204425071
base_std: 0.094219795796090591
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.99090577547215564, score: 85.119742783041104, diff_stderr: 0.001135782357314426, dims: []}
  - {channel: q_jt_dot, importance: 0.9934912832038697, score: 60.92001553711215, diff_stderr: 0.00041558536074593952, dims: []}
  - {channel: theta, importance: 0, score: 9359.7582204425071, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9359.7582204425071, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98485719053501819, score: 141.73303537045746, diff_stderr: 0.0022458992965837467, dims: []}
  - {channel: c_i, importance: 0.92310191205687453, score: 719.74751076197981, diff_stderr: 0.011294990309395998, dims: []}
