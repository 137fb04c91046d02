train_steps: 100000
wall_seconds: 919.837
base_score: 1164.5956258587992
base_std: 59.49706314143117
removed: [contact]
channels:
  - {channel: q_jt, importance: 0.98496180413485357, score: 17.513417125357478, diff_stderr: 0.013681300287253022, dims: []}
  - {channel: q_jt_dot, importance: 0.89298447031042771, score: 124.62981777543828, diff_stderr: 0.014199973996941312, dims: []}
  - {channel: theta, importance: 0.86060095747801513, score: 162.34351517000835, diff_stderr: 0.019687723560669893, dims: []}
  - {channel: theta_dot, importance: 0.90608140334080545, score: 109.37718685609477, diff_stderr: 0.022800666587357986, dims: []}
  - {channel: c1_ddot, importance: 0.83512102176413217, score: 192.0173368495598, diff_stderr: 0.023425153206357612, dims: []}
  - {channel: c1_dot, importance: 0.801480847255582, score: 231.19453693534402, diff_stderr: 0.088544595813178653, dims: []}
  - {channel: contact, importance: -0.11467368549165088, score: 1298.1440983834834, diff_stderr: 0.11577028609855949, dims: []}
