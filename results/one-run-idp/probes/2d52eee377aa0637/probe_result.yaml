train_steps: 30000
wall_seconds: 43.101
base_score: 9359.4488909696211
base_std: 0.36230055693039381
removed: []
channels:
  - {channel: q_jt, importance: 0.99289426925657409, score: 66.505723726085336, diff_stderr: 0.00067079112102368002, dims: []}
  - {channel: q_jt_dot, importance: 0.99458079994296256, score: 50.720725963782513, diff_stderr: 0.00050452066215800882, dims: []}
  - {channel: c1_ddot, importance: 0.98731730839410126, score: 118.70300388533883, diff_stderr: 0.0013392399806900601, dims: []}
  - {channel: c1_dot, importance: 0.7575796812543375, score: 2268.9205834325926, diff_stderr: 0.039692559567381089, dims: []}
