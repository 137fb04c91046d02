train_steps: 5000
wall_seconds: 9.680
base_score: 78.568046444248537
base_std: 28.873010910694514
removed: []
channels:
  - {channel: r_i, importance: 0.73965324822949008, score: 20.454935684714673, diff_stderr: 0.12165117697825514, dims: []}
  - {channel: c_i_dot, importance: 0.63406301538129173, score: 28.750954003190934, diff_stderr: 0.1654126989798512, dims: []}
  - {channel: sensor:vel_hip_b, importance: 0.28067388443847624, score: 56.51604765599869, diff_stderr: 0.1611593980241367, dims: []}
