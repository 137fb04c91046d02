base_score: 9354.8369642879552
base_std: 0.085269268432198633
removed: [theta, theta_dot, c1]
channels:
  - {channel: q_jt, importance: 0.99189758048775079, score: 75.796813553358106, diff_stderr: 0.00099649225438957763, dims: []}
  - {channel: q_jt_dot, importance: 0.9944784903763052, score: 51.652822326411389, diff_stderr: 0.00051155670135839446, dims: []}
  - {channel: theta, importance: 0, score: 9354.8369642879552, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9354.8369642879552, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.98989338985390096, score: 94.545690178373789, diff_stderr: 0.001299261563897624, dims: []}
  - {channel: c1, importance: 0, score: 9354.8369642879552, diff_stderr: 0, dims: []}
