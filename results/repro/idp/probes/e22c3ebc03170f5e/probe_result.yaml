base_score: 9358.3394940422986
base_std: 0.12819567429163806
removed: []
channels:
  - {channel: q_jt, importance: 0.9924810840412136, score: 70.364568169496408, diff_stderr: 0.00086910087379564005, dims: []}
  - {channel: q_jt_dot, importance: 0.99320186596236903, score: 63.619246250154696, diff_stderr: 0.0006779403491683799, dims: []}
  - {channel: c1_ddot, importance: 0.99111357051103743, score: 83.162224047580793, diff_stderr: 0.00053971528637110876, dims: []}
  - {channel: c_i, importance: 0.95239454047747107, score: 445.5080519817152, diff_stderr: 0.0038106839641934439, dims: []}
  - {channel: c1_dot, importance: 0.95689622874475833, score: 403.3797248800937, diff_stderr: 0.0028650641028746741, dims: []}
