search: paper_g24
task: strider
seed: 3
metric: all
grouping: custom
K: 5000
selected_groups: [touch_b, quaternion, gyro]
selected_space: "sensor:touch_b,sensor:imu_gyro"
score: 30.874611491961613
