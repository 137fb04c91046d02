base_score: 9359.3038839571582
base_std: 0.13912264732824059
removed: [prev_action]
channels:
  - {channel: q_jt, importance: 0.99138821431590374, score: 80.600319200967917, diff_stderr: 0.00099382146836797308, dims: []}
  - {channel: q_jt_dot, importance: 0.99387022427584015, score: 57.370433742915637, diff_stderr: 0.00070802321906225207, dims: []}
  - {channel: c1_ddot, importance: 0.98155807887069402, score: 172.60354405314465, diff_stderr: 0.0018791825955554833, dims: []}
  - {channel: c1_dot, importance: 0.94692359723138053, score: 496.75818257881429, diff_stderr: 0.0055798432819752497, dims: []}
  - {channel: prev_action, importance: 0.00033743276443693669, score: 9356.1457481743892, diff_stderr: 9.5964129843673673e-06, dims: []}
