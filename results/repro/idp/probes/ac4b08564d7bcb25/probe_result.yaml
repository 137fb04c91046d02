base_score: 9355.6102919933965
base_std: 0.10772122591570109
removed: [c1]
channels:
  - {channel: q_jt, importance: 0.99138627978890626, score: 80.586609459260444, diff_stderr: 0.00083898146477715061, dims: []}
  - {channel: q_jt_dot, importance: 0.99257245856260135, score: 69.489183115935603, diff_stderr: 0.00081294127155750703, dims: []}
  - {channel: c1_ddot, importance: 0.99090413041457337, score: 85.097411108047353, diff_stderr: 0.00084406874334130356, dims: []}
  - {channel: c_i, importance: 0.94322569906021192, score: 531.15823419301228, diff_stderr: 0.011301643091689519, dims: []}
  - {channel: c1, importance: 0, score: 9355.6102919933965, diff_stderr: 0, dims: []}
