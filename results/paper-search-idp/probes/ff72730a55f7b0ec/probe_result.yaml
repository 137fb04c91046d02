base_score: 9358.6316296279274
base_std: 0.19145724574825854
removed: []
channels:
  - {channel: q_jt, importance: 0.99038072055438231, score: 90.023292873988538, diff_stderr: 0.0015988153812863401, dims: []}
  - {channel: q_jt_dot, importance: 0.99248690952870744, score: 70.312246120895708, diff_stderr: 0.00085655478597976298, dims: []}
  - {channel: c1_ddot, importance: 0.9852166189063073, score: 138.35221789627533, diff_stderr: 0.0020014496792095638, dims: []}
  - {channel: c_i, importance: 0.91516808754581858, score: 793.91061909553014, diff_stderr: 0.014170086522224522, dims: []}
  - {channel: c1_dot, importance: 0.96740703401708894, score: 305.02556235105851, diff_stderr: 0.0032326864268897504, dims: []}
