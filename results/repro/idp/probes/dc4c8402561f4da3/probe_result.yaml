base_score: 9359.6170303089802
base_std: 0.11220275948814942
removed: [c1]
channels:
  - {channel: q_jt, importance: 0.99068433891814134, score: 87.191020110350848, diff_stderr: 0.00063317715273202154, dims: []}
  - {channel: q_jt_dot, importance: 0.99449065841325224, score: 51.565327341114369, diff_stderr: 0.00042219805727200131, dims: []}
  - {channel: c1_ddot, importance: 0.97896790656977839, score: 196.85233985255283, diff_stderr: 0.0024481042353765217, dims: []}
  - {channel: c_i, importance: 0.93217890795517444, score: 634.7794481169019, diff_stderr: 0.0062433409749526733, dims: []}
  - {channel: c1, importance: 0, score: 9359.6170303089802, diff_stderr: 0, dims: []}
