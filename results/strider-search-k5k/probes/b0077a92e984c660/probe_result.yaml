base_score: 79.622244435930881
base_std: 22.019827608673005
removed: [sensor:enc_hip_b, sensor:imu_quat]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.23355020832930126, score: 61.026452660272675, diff_stderr: 0.1199748296435942, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.17476860655816101, score: 65.706775724829953, diff_stderr: 0.13446690758189897, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.0018825371097229945, score: 79.472352606020806, diff_stderr: 0.19241536560796235, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.3478721546916454, score: 51.923882702618734, diff_stderr: 0.16034980231255061, dims: []}
  - {channel: sensor:vel_hip_f, importance: 0.45591123479863888, score: 43.321568657706578, diff_stderr: 0.11484257982211728, dims: []}
  - {channel: sensor:vel_knee_f, importance: 0.2947917627596493, score: 56.150262643783137, diff_stderr: 0.17065318492266179, dims: []}
  - {channel: sensor:vel_hip_b, importance: 0.39534385820065693, score: 48.144079122034178, diff_stderr: 0.17669684941339792, dims: []}
  - {channel: sensor:vel_knee_b, importance: 0.15421468750827322, score: 67.343324891536454, diff_stderr: 0.26696049205020955, dims: []}
  - {channel: sensor:imu_gyro, importance: 0.42859651320528364, score: 45.496428097112108, diff_stderr: 0.10501900942705936, dims: []}
  - {channel: sensor:imu_acc, importance: 0.59926609008935428, score: 31.90733332867174, diff_stderr: 0.13262021243682195, dims: []}
  - {channel: sensor:imu_quat, importance: -0.034920666799934427, score: 82.402706303740956, diff_stderr: 0.26900302478358146, dims: []}
  - {channel: c1_dot, importance: 0.33600976006440908, score: 52.868393187224015, diff_stderr: 0.15392212549068029, dims: []}
