train_steps: 30000
wall_seconds: 23.768
base_score: 9358.8767211910726
base_std: 1.5191486560438836
removed: [theta, theta_dot, c1]
channels:
  - {channel: q_jt, importance: 0.99328621040381082, score: 62.833529162750224, diff_stderr: 0.00047055940461630504, dims: []}
  - {channel: q_jt_dot, importance: 0.99389461390264411, score: 57.139555820427347, diff_stderr: 0.00056717594195639781, dims: []}
  - {channel: theta, importance: 0, score: 9358.8767211910726, diff_stderr: 0, dims: []}
  - {channel: theta_dot, importance: 0, score: 9358.8767211910726, diff_stderr: 0, dims: []}
  - {channel: c1_ddot, importance: 0.99071163570955567, score: 86.928656335782179, diff_stderr: 0.0011055548282690834, dims: []}
  - {channel: c1, importance: 0, score: 9358.8767211910726, diff_stderr: 0, dims: []}
