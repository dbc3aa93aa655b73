# planar2-torque-scaled with an external torque disturbance on the plant, unknown to the controller:
# a 4 N m step on joint 1 during [0.3, 0.6) s and band-limited noise on both joints.
kind: manipulator
name: planar2-disturbance
sample_time: 0.001
duration: 2.5
model: ../../models/planar2.xml
physics_substeps: 4
sensor:
  noise_std: [5.0e-5, 5.0e-5]
  quantisation: [1.0e-5, 1.0e-5]
  seed: 7
estimator:
  jerk_psd: [100, 100]
controller:
  kp: [400, 400]
  kd: [40, 40]
path:
  type: line
  start: [-1.2, 0.8]
  end: [0.6, -0.4]
time_law:
  type: quintic
  travel_time: 0.4
  start: 0.1
limits:
  velocity:     [[-10, 10], [-12, 12]]
  acceleration: [[-80, 80], [-100, 100]]
  jerk:         [[-3600, 3600], [-4800, 4800]]
  torque:       [[-50, 50], [-20, 20]]
  torque_rate:  [[-45000, 45000], [-24000, 24000]]
scaling_options: {braking_deceleration: 8, jerk_reserve: 30, max_speed: 20, max_acceleration: 200, max_jerk: 5000}
scaling: true
disturbance:
  steps:
    - {t: 0.3, joint: 1, torque: 4.0}
    - {t: 0.6, joint: 1, torque: -4.0}
  noise: {seed: 3, std: [0.5, 0.2], bandwidth: 20}
