train_steps: 5000
wall_seconds: 25.106
base_score: 88.561133115028269
base_std: 44.842760354848572
removed: []
channels:
  - {channel: sensor:enc_hip_f, importance: 0.40917819074060102, score: 52.323848897083472, diff_stderr: 0.12702496818319434, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.68142184446271747, score: 28.213642440077457, diff_stderr: 0.1741974035610819, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.67435363511422908, score: 28.839611069073822, diff_stderr: 0.17543826918442731, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.65172324004107141, score: 30.843784499593426, diff_stderr: 0.17878830386637362, dims: []}
  - {channel: sensor:vel_knee_b, importance: 0.65518495723964731, score: 30.537210901963761, diff_stderr: 0.17433944056945386, dims: []}
