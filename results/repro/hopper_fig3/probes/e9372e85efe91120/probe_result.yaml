train_steps: 200000
wall_seconds: 1364.602
base_score: 1023.0747215878697
base_std: 25.75548488588387
removed: []
channels:
  - {channel: q_jt, importance: 0.44090276535470974, score: 571.99824767527821, diff_stderr: 0.16459435811946482, dims: [{label: "q_jt[thigh_joint]", importance: 0.89496498830182059}, {label: "q_jt[leg_joint]", importance: 0.11482741051340678}, {label: "q_jt[foot_joint]", importance: 0.36261575182884848}]}
  - {channel: q_jt_dot, importance: 0.97543683525264924, score: 25.129952935212827, diff_stderr: 0.013282471868825904, dims: [{label: "q_jt_dot[thigh_joint]", importance: 0.6430714641585985}, {label: "q_jt_dot[leg_joint]", importance: 0.60479168467862798}, {label: "q_jt_dot[foot_joint]", importance: 0.62479071791709007}]}
  - {channel: theta, importance: 0.93880371095610282, score: 62.608376375796013, diff_stderr: 0.0084821366815757918, dims: [{label: theta.roll, importance: 0}, {label: theta.pitch, importance: 0.93740042927724954}, {label: theta.yaw, importance: 0}]}
  - {channel: theta_dot, importance: 0.92842148711461303, score: 73.230167141891044, diff_stderr: 0.018290838421857587, dims: [{label: theta_dot.x, importance: 0}, {label: theta_dot.y, importance: 0.94314157331789283}, {label: theta_dot.z, importance: 0}]}
  - {channel: c1_ddot, importance: 0.92065799035737694, score: 81.17280442534863, diff_stderr: 0.026567847068296364, dims: [{label: C_1_ddot.x, importance: 0.92577336194602589}, {label: C_1_ddot.y, importance: 0}, {label: C_1_ddot.z, importance: 0.58315945265565261}]}
  - {channel: z, importance: 0.3182369787702814, score: 697.49451313349925, diff_stderr: 0.026000244083920286, dims: [{label: z, importance: 0.3182369787702814}]}
  - {channel: c1_dot, importance: 0.96161594147258489, score: 39.269759991347698, diff_stderr: 0.016725040020587563, dims: [{label: C_1_dot.x, importance: 0.24155472681957402}, {label: C_1_dot.y, importance: 0}, {label: C_1_dot.z, importance: 0.86736037411387257}]}
  - {channel: x, importance: 0.068781138050648449, score: 952.70647792620571, diff_stderr: 0.10675644323591994, dims: [{label: x, importance: 0.068781138050648449}]}
