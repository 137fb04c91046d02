base_score: 662.12336371647621
base_std: 8.4650602318407646
removed: []
channels:
  - {channel: q_jt, importance: 0.9371046847770329, score: 41.644457677439085, diff_stderr: 0.017156192932542589, dims: []}
  - {channel: q_jt_dot, importance: 0.70415281080418368, score: 195.88733605639862, diff_stderr: 0.043533726151763798, dims: []}
  - {channel: theta, importance: 0.90297105979239634, score: 64.245128268103329, diff_stderr: 0.0050394753491238157, dims: []}
  - {channel: theta_dot, importance: 0.76991182935660041, score: 152.34675349777831, diff_stderr: 0.042170362959804093, dims: []}
  - {channel: c1_ddot, importance: 0.68335763585864007, score: 209.65630724041452, diff_stderr: 0.057449092294311194, dims: []}
  - {channel: c1_dot, importance: 0.90434605193653439, score: 63.334713844542947, diff_stderr: 0.028644292382644834, dims: []}
