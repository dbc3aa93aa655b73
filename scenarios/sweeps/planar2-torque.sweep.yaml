# The planar2 torque pair over sensor seeds, controller model error and an external torque
# disturbance on the plant: 40 random draws of (sensor seed, mass_scale in [0.8, 1.2]), each
# without and with a disturbance (a 3 N m pulse on joint 1 during [0.3, 0.6) s and band-limited
# noise on both joints), each run without and with scaling (160 runs).
name: planar2-torque
base: [../manipulator/planar2-torque-noscale.yaml, ../manipulator/planar2-torque-scaled.yaml]
draws: 40
seed: 2
axes:
  seed: random
  mass_scale: {uniform: [0.8, 1.2]}
  disturbance:
    - none
    - steps: [{t: 0.3, joint: 1, torque: 3.0}, {t: 0.6, joint: 1, torque: -3.0}]
      noise: {seed: 5, std: [0.5, 0.2], bandwidth: 20}
