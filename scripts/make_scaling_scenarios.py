#!/usr/bin/env python3
"""Writes the with/without-scaling scenario pairs of scenarios/manipulator/ (ch.2): each case
is written twice, <name>-noscale.yaml and <name>-scaled.yaml, identical but for `scaling`.
Run it again after editing a case here; the files say they are generated."""
import math
import pathlib

OUT = pathlib.Path(__file__).resolve().parent.parent / "scenarios" / "manipulator"

PLANAR = dict(
    model="../../models/planar2.xml", substeps=4,
    sensor="""sensor:
  noise_std: [5.0e-5, 5.0e-5]
  quantisation: [1.0e-5, 1.0e-5]
  seed: 7
estimator:
  jerk_psd: [100, 100]
controller:
  kp: [400, 400]
  kd: [40, 40]""",
    line="""path:
  type: line
  start: [-1.2, 0.8]
  end: [0.6, -0.4]""",
    cyclic="""path:
  type: cyclic
  centre: [0.3, 0.5]
  amplitude: [0.8, 0.9]
  phase: [0.0, 1.2]
  omega: 1.0
  cycles: 2""",
    limits=dict(velocity=[2.5, 3.0], acceleration=[8, 10], jerk=[60, 80], torque=[50, 20],
                torque_rate=[1500, 800]),
    options="scaling_options: {braking_deceleration: 8, jerk_reserve: 30, max_speed: 20, max_acceleration: 200, max_jerk: 5000}",
)

PUMA = dict(
    model="../../models/puma560.xml", substeps=4,
    sensor="""sensor:
  noise_std: [5.0e-5, 5.0e-5, 5.0e-5, 1.0e-4, 1.0e-4, 1.0e-4]
  quantisation: [1.0e-5, 1.0e-5, 1.0e-5, 2.0e-5, 2.0e-5, 2.0e-5]
  seed: 11
estimator:
  jerk_psd: [50, 50, 50, 100, 100, 100]
controller:
  kp: [900, 900, 900, 900, 900, 900]
  kd: [60, 60, 60, 60, 60, 60]""",
    line="""path:
  type: spline
  waypoints:
    - [0.0, 1.5707963267948966, -1.5707963267948966, 0.0, 0.0, 0.0]
    - [0.5, 1.0, -1.2, 0.5, 0.6, -0.5]
    - [1.0, 0.6, -0.6, 1.0, 0.9, 0.5]
    - [0.6, 0.3, -0.3, 0.4, 0.3, 1.2]""",
    cyclic="""path:
  type: cyclic
  centre: [0.0, 1.2, -1.2, 0.0, 0.4, 0.0]
  amplitude: [0.6, 0.3, 0.3, 0.8, 0.5, 0.8]
  phase: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5]
  omega: 1.0
  cycles: 2""",
    limits=dict(velocity=[2, 2, 2, 4, 4, 4], acceleration=[6, 6, 6, 12, 12, 12], jerk=[40, 40, 40, 80, 80, 80],
                torque=[90, 160, 80, 22, 18, 18], torque_rate=[5000, 6000, 3000, 600, 500, 500]),
    options="scaling_options: {braking_deceleration: 6, jerk_reserve: 20, max_speed: 20, max_acceleration: 200, max_jerk: 5000}",
)

# models/iiwa7.xml: velocity limits are the datasheet's (98, 98, 100, 130, 140, 180, 180 deg/s),
# torque limits 0.9 times its 176, 176, 110, 110, 110, 40, 40 N m; acceleration and jerk are not
# published and chosen like PUMA's; torque rate chosen above the estimation noise of dtau (std
# about 250, 370, 150, 140, 10, 7, 7 N m/s at rest, peaks up to about 1800 on joints 1 and 2 in a
# slow run) and, on joint 1, below what iiwa7-jerk asks (about 2500 N m/s without the noise).
IIWA = dict(
    model="../../models/iiwa7.xml", substeps=4,
    sensor="""sensor:
  noise_std: [5.0e-5, 5.0e-5, 5.0e-5, 5.0e-5, 1.0e-4, 1.0e-4, 1.0e-4]
  quantisation: [1.0e-5, 1.0e-5, 1.0e-5, 1.0e-5, 2.0e-5, 2.0e-5, 2.0e-5]
  seed: 13
estimator:
  jerk_psd: [50, 50, 50, 50, 100, 100, 100]
controller:
  kp: [900, 900, 900, 900, 900, 900, 900]
  kd: [60, 60, 60, 60, 60, 60, 60]""",
    line="""path:
  type: spline
  waypoints:
    - [0.0, 0.4, 0.0, -1.2, 0.0, 0.8, 0.0]
    - [0.6, 0.9, -0.4, -0.6, 0.5, 0.3, 0.8]
    - [1.2, 1.2, -0.8, -0.2, 1.0, -0.4, 1.4]
    - [0.8, 0.6, -0.2, -1.0, 0.4, 0.4, 0.6]""",
    cyclic="""path:
  type: cyclic
  centre: [0.0, 0.6, 0.0, -1.0, 0.0, 0.6, 0.0]
  amplitude: [0.8, 0.4, 0.6, 0.5, 0.8, 0.6, 1.0]
  phase: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
  omega: 1.0
  cycles: 2""",
    limits=dict(velocity=[1.7104, 1.7104, 1.7453, 2.2689, 2.4435, 3.1416, 3.1416],
                acceleration=[6, 6, 6, 8, 8, 10, 10], jerk=[40, 40, 40, 60, 60, 80, 80],
                torque=[158, 158, 99, 99, 99, 36, 36], torque_rate=[2000, 3000, 1200, 1200, 150, 150, 150]),
    options="scaling_options: {braking_deceleration: 6, jerk_reserve: 20, max_speed: 20, max_acceleration: 200, max_jerk: 5000}",
)


def symmetric(values):
    return "[" + ", ".join(f"[{-v:g}, {v:g}]" for v in values) + "]"


def scaled(values, factor):
    return [v * factor for v in values]


def limits_block(limits, **override):
    merged = dict(limits, **override)
    return "limits:\n" + "".join(f"  {k + ':':14s}{symmetric(merged[k])}\n" for k in
                                 ("velocity", "acceleration", "jerk", "torque", "torque_rate"))


def case(arm, name, about, duration, path, time_law, limits, extra=""):
    return name, about, f"""sample_time: 0.001
duration: {duration}
model: {arm['model']}
physics_substeps: {arm['substeps']}
{arm['sensor']}
{path}
{time_law}
{limits}{extra}{arm['options']}
"""


def quintic(travel_time):
    return f"time_law:\n  type: quintic\n  travel_time: {travel_time}\n  start: 0.1"


def cases():
    for arm_name, arm in (("planar2", PLANAR), ("puma560", PUMA)):
        L = arm["limits"]
        planar = arm_name == "planar2"
        # Only the torque limits bind: the kinematic ones are loosened far.
        loose = dict(velocity=scaled(L["velocity"], 4), acceleration=scaled(L["acceleration"], 10),
                     jerk=scaled(L["jerk"], 60), torque_rate=scaled(L["torque_rate"], 30))
        yield case(arm, f"{arm_name}-torque", "a quintic time law too fast for the torque limits",
                   2.5, arm["line"], quintic(0.4 if planar else 1.2), limits_block(L, **loose))
        # Jerk and torque rate bind: velocity and acceleration loosened.
        yield case(arm, f"{arm_name}-jerk", "a time law too fast for the jerk and torque-rate limits",
                   3.0, arm["line"], quintic(1.2 if planar else 2.0),
                   limits_block(L, velocity=loose["velocity"], acceleration=loose["acceleration"]))
        yield case(arm, f"{arm_name}-limit-change", "the velocity limits drop to a third at 0.9 s, mid-motion",
                   4.0, arm["line"], quintic(2.0 if planar else 3.0), limits_block(L),
                   f"limit_changes:\n  - {{t: 0.9, velocity: {symmetric(scaled(L['velocity'], 1 / 3))}}}\n")
        # Two cycles of omega 1: u_f = 4 pi; long enough to finish when slowed down 3 times.
        speed = 4.0 if planar else 6.0
        yield case(arm, f"{arm_name}-cyclic", "a cyclic path at a constant speed too high for it",
                   long_enough(0.0, 0.8 + 4 * math.pi / speed), arm["cyclic"],
                   f"time_law:\n  type: constant_speed\n  speed: {speed}\n  ramp_time: 0.8",
                   limits_block(L))
        yield case(arm, f"{arm_name}-recovery",
                   "tight velocity limits until 1.2 s, then loose: u falls behind u_d and catches up",
                   4.0, arm["line"], quintic(2.4 if planar else 3.2),
                   limits_block(L, velocity=scaled(L["velocity"], 0.2)),
                   f"limit_changes:\n  - {{t: 1.2, velocity: {symmetric(scaled(L['velocity'], 2))}}}\n")


def long_enough(start, law_time):
    """Duration for a run slowed down up to 3 times: 3 times the time law's end, plus 1.5 s."""
    return round(3 * (start + law_time) + 1.5, 1)


def loose_kinematics(L, more=1):
    return dict(velocity=scaled(L["velocity"], 4 * more), acceleration=scaled(L["acceleration"], 10 * more),
                jerk=scaled(L["jerk"], 60 * more), torque_rate=scaled(L["torque_rate"], 30 * more))


# Harder torque cases: the unscaled commanded torque reaches 2 (torque2x) and 4 (torque4x) times
# a torque limit. On the joint with the largest excess the limit is at most half (torque2x) or a
# quarter (torque4x) of the actuator ctrlrange, so saturation does not hide the excess; every
# limit is at least 1.2 times the torque of a slow run (travel time 5 s) along the path, so
# slowing down can meet them. Kinematic limits 4 times looser than in `torque`: only torque binds.
HARDER = {  # arm: (travel time, torque limits) for torque2x and torque4x
    "planar2": ((0.5, [28, 6]), (0.3, [28, 5])),
    "puma560": ((1.0, [48, 52, 18, 4.5, 3.5, 6.5]), (0.8, [48, 52, 16.5, 3.5, 2.5, 4.5])),
    "iiwa7": ((1.5, [38, 72, 6, 21, 1.5, 2, 1.5]), (1.2, [30, 72, 6, 21, 1.5, 2, 1.5])),
}


def harder_torque_cases():
    for arm_name, arm in (("planar2", PLANAR), ("puma560", PUMA)):
        L = arm["limits"]
        for factor, (travel, torque) in zip((2, 4), HARDER[arm_name]):
            yield case(arm, f"{arm_name}-torque{factor}x",
                       f"a quintic time law {factor}x too fast for the torque limits",
                       long_enough(0.1, travel), arm["line"], quintic(travel),
                       limits_block(L, torque=torque, **loose_kinematics(L, 4)))


def iiwa_cases():
    arm, L = IIWA, IIWA["limits"]
    loose = loose_kinematics(L)
    for name, factor, (travel, torque) in zip(("iiwa7-torque", "iiwa7-torque4x"), (2, 4), HARDER["iiwa7"]):
        yield case(arm, name, f"a quintic time law {factor}x too fast for the torque limits",
                   long_enough(0.1, travel), arm["line"], quintic(travel),
                   limits_block(L, torque=torque, **loose_kinematics(L, 4)))
    yield case(arm, "iiwa7-jerk", "a time law too fast for the jerk and torque-rate limits",
               long_enough(0.1, 1.0), arm["line"], quintic(1.0),
               limits_block(L, velocity=loose["velocity"], acceleration=loose["acceleration"]))
    yield case(arm, "iiwa7-limit-change",
               "the velocity limits drop to a third and the torque limits to about half at 0.9 s (joint 1, "
               "which carries no gravity, to 12 N m), mid-motion",
               long_enough(0.1, 3.0), arm["line"], quintic(3.0), limits_block(L),
               f"limit_changes:\n  - {{t: 0.9, velocity: {symmetric(scaled(L['velocity'], 1 / 3))}, "
               f"torque: {symmetric([12] + scaled(L['torque'][1:], 0.5))}}}\n")
    yield case(arm, "iiwa7-cyclic", "a cyclic path at a constant speed too high for it",
               long_enough(0, 0.8 + 2 * 2 * math.pi / 6.0), arm["cyclic"],
               "time_law:\n  type: constant_speed\n  speed: 6.0\n  ramp_time: 0.8", limits_block(L))
    yield case(arm, "iiwa7-recovery",
               "tight velocity limits until 1.2 s, then loose: u falls behind u_d and catches up",
               long_enough(0.1, 3.2), arm["line"], quintic(3.2),
               limits_block(L, velocity=scaled(L["velocity"], 0.2)),
               f"limit_changes:\n  - {{t: 1.2, velocity: {symmetric(scaled(L['velocity'], 2))}}}\n")


for name, about, body in (*cases(), *harder_torque_cases(), *iiwa_cases()):
    for variant, scaling in (("noscale", "false"), ("scaled", "true")):
        text = (f"# Generated by scripts/make_scaling_scenarios.py: {about};\n"
                f"# the pair {name}-noscale / {name}-scaled differs only in `scaling`.\n"
                f"kind: manipulator\nname: {name}-{variant}\n{body}scaling: {scaling}\n")
        (OUT / f"{name}-{variant}.yaml").write_text(text)
