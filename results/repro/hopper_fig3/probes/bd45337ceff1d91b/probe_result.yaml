train_steps: 200000
wall_seconds: 1319.056
base_score: 2681.9712179833678
base_std: 581.42240646713265
removed: []
channels:
  - {channel: q_jt, importance: 0.90974720805736131, score: 242.05539033279837, diff_stderr: 0.06869675409451316, dims: [{label: "q_jt[thigh_joint]", importance: 0.99739150573543178}, {label: "q_jt[leg_joint]", importance: 0.74736185930162269}, {label: "q_jt[foot_joint]", importance: 0.74307333545856935}]}
  - {channel: q_jt_dot, importance: 0.98114009432122118, score: 50.581724204365671, diff_stderr: 0.071187494473104934, dims: [{label: "q_jt_dot[thigh_joint]", importance: 0.96611231327301994}, {label: "q_jt_dot[leg_joint]", importance: 0.8673717967853114}, {label: "q_jt_dot[foot_joint]", importance: 0.95056001591914008}]}
  - {channel: theta, importance: 0.88010865704690433, score: 321.54513108557575, diff_stderr: 0.063957405806789269, dims: [{label: theta.roll, importance: 0}, {label: theta.pitch, importance: 0.86824238771661266}, {label: theta.yaw, importance: 0}]}
  - {channel: theta_dot, importance: 0.8351250864944797, score: 442.18977258930255, diff_stderr: 0.081848064662010334, dims: [{label: theta_dot.x, importance: 0}, {label: theta_dot.y, importance: 0.9031427065384422}, {label: theta_dot.z, importance: 0}]}
  - {channel: c1_ddot, importance: 0.99663424423484726, score: 9.0268600889010067, diff_stderr: 0.072046274417106024, dims: [{label: C_1_ddot.x, importance: 0.84203713738759922}, {label: C_1_ddot.y, importance: 0}, {label: C_1_ddot.z, importance: 0.99760196387163891}]}
  - {channel: z, importance: 0.90984975389428435, score: 241.7803653496465, diff_stderr: 0.079974990936627743, dims: [{label: z, importance: 0.90984975389428435}]}
  - {channel: c1_dot, importance: 0.99858360861614204, score: 3.7987209249066951, diff_stderr: 0.072106413903919503, dims: [{label: C_1_dot.x, importance: 0.89741857120437718}, {label: C_1_dot.y, importance: 0}, {label: C_1_dot.z, importance: 0.92180310423979106}]}
