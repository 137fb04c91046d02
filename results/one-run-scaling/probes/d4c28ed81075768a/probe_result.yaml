train_steps: 5000
wall_seconds: 3.757
base_score: 42.41550286484209
base_std: 6.8090164897442715
removed: []
channels:
  - {channel: r_i, importance: 0.53008349583691139, score: 19.931744828566064, diff_stderr: 0.12617349006070996, dims: []}
  - {channel: prev_action, importance: 0.11502524197741777, score: 37.536649384219771, diff_stderr: 0.23409163357863438, dims: []}
