base_score: 3006.0057501382535
base_std: 3246.2502722246882
removed: [theta, theta_dot]
channels:
  - {channel: q_jt, importance: 0.97224563640103789, score: 83.429776569908071, diff_stderr: 0.35975404141216449, dims: []}
  - {channel: q_jt_dot, importance: 0.98128423389140529, score: 56.259700540678224, diff_stderr: 0.35882772726862322, dims: []}
  - {channel: theta, importance: 0, score: 3006.0057501382535, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 3006.0057501382535, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.93968225678774819, score: 181.31548293139184, diff_stderr: 0.35895559176955832, dims: []}
  - {channel: c_i, importance: 0.75355090032909744, score: 740.82741072712872, diff_stderr: 0.38644798455427637, dims: []}
