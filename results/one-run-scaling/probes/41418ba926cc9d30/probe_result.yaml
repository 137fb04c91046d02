train_steps: 5000
wall_seconds: 4.229
base_score: 42.364143668609586
base_std: 5.2925912544854645
removed: [sensor:enc_hip_b, sensor:enc_knee_b, z]
channels:
  - {channel: sensor:enc_hip_f, importance: 0.32714986187557032, score: 28.504719918947142, diff_stderr: 0.080220476404856536, dims: []}
  - {channel: sensor:enc_knee_f, importance: 0.42831527104864014, score: 24.218933990445539, diff_stderr: 0.087020327219231378, dims: []}
  - {channel: sensor:enc_hip_b, importance: 0.046392704217736142, score: 40.398756481954102, diff_stderr: 0.12815349231115636, dims: []}
  - {channel: sensor:enc_knee_b, importance: 0.036145485484471003, score: 40.832871128573814, diff_stderr: 0.14450369962667883, dims: []}
  - {channel: z, importance: 0.002924291260011759, score: 42.240258573541588, diff_stderr: 0.076230165858888088, dims: []}
