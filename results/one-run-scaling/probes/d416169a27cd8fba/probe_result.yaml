train_steps: 5000
wall_seconds: 12.430
base_score: 36.440689685260637
base_std: 4.8968556171276907
removed: [sensor:enc_knee_f, sensor:enc_hip_b, z]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.10158837084721507, score: 32.738739387586094, diff_stderr: 0.083240863681879065, dims: []}
  - {channel: sensor:enc_knee_f, importance: -2.2239045021069752, score: 117.48130353619499, diff_stderr: 0.90541888416832617, dims: []}
  - {channel: sensor:enc_hip_b, importance: -1.0361103929368931, score: 74.197266993947423, diff_stderr: 0.41902858575596569, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.47740869612328279, score: 19.043587536787197, diff_stderr: 0.085326671099247825, dims: []}
  - {channel: sensor:vel_knee_b, importance: 0.11151651827328048, score: 32.376950848083325, diff_stderr: 0.091873492897425038, dims: []}
  - {channel: z, importance: -1.3194868287308961, score: 84.523699754831867, diff_stderr: 0.8395896880767213, dims: []}
