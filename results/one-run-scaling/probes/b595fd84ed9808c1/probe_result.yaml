train_steps: 5000
wall_seconds: 6.902
base_score: 54.206646781072628
base_std: 11.127856788419669
removed: [theta, c1]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.70068654165393718, score: 16.224778913386327, diff_stderr: 0.15198705827326708, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.67054726315990132, score: 17.858528136948905, diff_stderr: 0.15679388826397281, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.69451886886811909, score: 16.559107773548394, diff_stderr: 0.14552937980430994, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.051405591616168075, score: 51.420122033762937, diff_stderr: 0.12615330791588031, dims: []}
  - {channel: theta, importance: -0.043246336778476696, score: 56.550885683398825, diff_stderr: 0.17227456657497067, dims: []}
  - {channel: theta_dot, importance: 0.65534379191892034, score: 18.682657332354953, diff_stderr: 0.17202060108847556, dims: []}
  - {channel: c1, importance: -0.044717644433115232, score: 56.630640337740104, diff_stderr: 0.038351599730452671, dims: []}
