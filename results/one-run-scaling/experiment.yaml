# Issue 34's scaling measurement (docs/search.md, "How the cost grows with
# the number of groups"): the paper's search (Algorithm 1 with Algorithm 2),
# its fast mode and the three one-run methods on Strider (models/strider.xml)
# from its four joint encoders, with G = 4, 8, 16 and 24 candidate groups of
# one sensor or channel each (the groups of G = 4 are the first four of
# G = 8, those the first eight of G = 16, and so on), 5 seeds. What is
# measured is the cost: the environment steps each search trains and its
# training time. To make 100 searches affordable on two cores, every
# candidate is a small run (K = 5000, learning_starts 1000, [64, 64]
# networks, the paper's SAC otherwise), so the selections are not findings
# about Strider; the step counts are what Algorithm 1's rounds and each
# method's single run cost at any K.
# Rerun (continues from what is committed):
#   build/obspace run experiments/one_run/scaling.yaml --out results/one-run-scaling
#   /usr/bin/python3 scripts/search_scaling.py results/one-run-scaling
name: one-run-scaling
tasks: [strider]
searches:
  paper_g4: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", metric: all, dropout: 0.1, threshold: 0.05,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"]}}
  fast_g4: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", metric: all, dropout: 0.1, threshold: 0.05, race: default,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"]}}
  masked_g4: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: masked, mask_rate: 0.5,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"]}}
  saliency_g4: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: saliency, saliency_threshold: 0.25,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"]}}
  gates_g4: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: gates, gate_penalty: 0.1, gate_threshold: 0.1,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"]}}
  paper_g8: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", metric: all, dropout: 0.1, threshold: 0.05,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"]}}
  fast_g8: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", metric: all, dropout: 0.1, threshold: 0.05, race: default,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"]}}
  masked_g8: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: masked, mask_rate: 0.5,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"]}}
  saliency_g8: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: saliency, saliency_threshold: 0.25,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"]}}
  gates_g8: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: gates, gate_penalty: 0.1, gate_threshold: 0.1,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"]}}
  paper_g16: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", metric: all, dropout: 0.1, threshold: 0.05,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"]}}
  fast_g16: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", metric: all, dropout: 0.1, threshold: 0.05, race: default,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"]}}
  masked_g16: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: masked, mask_rate: 0.5,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"]}}
  saliency_g16: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: saliency, saliency_threshold: 0.25,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"]}}
  gates_g16: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: gates, gate_penalty: 0.1, gate_threshold: 0.1,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"]}}
  paper_g24: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", metric: all, dropout: 0.1, threshold: 0.05,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"], acceleration: ["c1_ddot"], joint_velocity: ["q_jt_dot"], body_positions: ["c_i"], body_velocities: ["c_i_dot"], body_rates: ["w_i"], body_angles: ["r_i"], contact_count: ["contact_count"], forward_position: ["x"]}}
  fast_g24: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", metric: all, dropout: 0.1, threshold: 0.05, race: default,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"], acceleration: ["c1_ddot"], joint_velocity: ["q_jt_dot"], body_positions: ["c_i"], body_velocities: ["c_i_dot"], body_rates: ["w_i"], body_angles: ["r_i"], contact_count: ["contact_count"], forward_position: ["x"]}}
  masked_g24: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: masked, mask_rate: 0.5,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"], acceleration: ["c1_ddot"], joint_velocity: ["q_jt_dot"], body_positions: ["c_i"], body_velocities: ["c_i_dot"], body_rates: ["w_i"], body_angles: ["r_i"], contact_count: ["contact_count"], forward_position: ["x"]}}
  saliency_g24: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: saliency, saliency_threshold: 0.25,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"], acceleration: ["c1_ddot"], joint_velocity: ["q_jt_dot"], body_positions: ["c_i"], body_velocities: ["c_i_dot"], body_rates: ["w_i"], body_angles: ["r_i"], contact_count: ["contact_count"], forward_position: ["x"]}}
  gates_g24: {steps: 5000, start: "sensor:enc_hip_f,sensor:enc_knee_f,sensor:enc_hip_b,sensor:enc_knee_b", method: gates, gate_penalty: 0.1, gate_threshold: 0.1,
    groups: {gyro: ["sensor:imu_gyro"], root_velocity: ["c1_dot"], height: ["z"], previous_action: ["prev_action"], vel_hip_f: ["sensor:vel_hip_f"], vel_knee_f: ["sensor:vel_knee_f"], vel_hip_b: ["sensor:vel_hip_b"], vel_knee_b: ["sensor:vel_knee_b"], accelerometer: ["sensor:imu_acc"], quaternion: ["sensor:imu_quat"], touch_f: ["sensor:touch_f"], touch_b: ["sensor:touch_b"], orientation: ["theta"], angular_velocity: ["theta_dot"], root_position: ["c1"], contact: ["contact"], acceleration: ["c1_ddot"], joint_velocity: ["q_jt_dot"], body_positions: ["c_i"], body_velocities: ["c_i_dot"], body_rates: ["w_i"], body_angles: ["r_i"], contact_count: ["contact_count"], forward_position: ["x"]}}
spaces: []
seeds: 5
steps: 5000
sac_preset: paper
set: {sac.hidden: [64, 64], sac.learning_starts: 1000}
log_interval: 1000
checkpoint_freq: 5000
