# The PUMA 560 torque pair over sensor noise seeds and controller model error: 100 random draws
# of (sensor seed, mass_scale in [0.9, 1.1]), each run without and with scaling (200 runs).
# Figure: results/figures/sweep-puma560-torque-mass-scale.png (README, "Sweeps").
name: puma560-torque
base: [../manipulator/puma560-torque-noscale.yaml, ../manipulator/puma560-torque-scaled.yaml]
draws: 100
seed: 560
axes:
  seed: random
  mass_scale: {uniform: [0.9, 1.1]}
