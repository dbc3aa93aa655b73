<!--
  KUKA LBR iiwa 7 R800, seven revolute joints, from two published sources:
   [K] KUKA, "LBR iiwa" brochure / technical data of the LBR iiwa 7 R800 (the axis-data table
       that Drake's manipulation/models/iiwa_description/README.md cites for the iiwa 14):
       kinematics, joint ranges, maximum torques and velocities.
   [D] Drake (RobotLocomotion/drake), manipulation/models/iiwa_description/iiwa7/
       iiwa7_no_collision.sdf: link frames, masses, centres of mass, inertia tensors and joint
       axes of the iiwa 7. Drake does not say how its inertial values were obtained; they are a
       publicly distributed robot description, not an identification we could check.

  Kinematics [K]: joint 2 at 0.340 m above the base, joint 4 0.400 m above joint 2, joint 6
  0.400 m above joint 4, flange 0.126 m above joint 6 (zero pose: arm straight up).
  Joint axes in the base frame at the zero pose [D]: z, y, z, -y, z, y, z.
  Link frames [D] (origin height in the base frame at the zero pose, rotation as Drake's rpy):
      link  height   rpy            link  height   rpy
        1   0.1575   0 0 0            5   0.924    0 0 pi
        2   0.3405   pi/2 0 pi        6   1.1395   pi/2 0 pi
        3   0.5245   0 0 0            7   1.22     0 0 0
        4   0.74     pi/2 0 0
  Every link's z axis is its joint axis, so each hinge below is axis="0 0 1". Links 1, 3, 5, 7
  sit on vertical axes, so their height does not change the kinematics. Links 2 and 6 turn about
  horizontal axes: we put them at the datasheet heights 0.340 and 1.140 m [K] instead of
  Drake's 0.3405 and 1.1395 m, and keep each centre of mass where [D] gives it in its own link
  frame, i.e. relative to its joint (a 0.5 mm shift of those two links).
  Body pos/quat are the relative poses R_parent^T (p_child - p_parent) and R_parent^T R_child of
  these frames; Rz(pi) Rx(pi/2) and Rx(-pi/2) Rz(pi) are both the quaternion (0, 0, s, s) and
  Rx(pi/2) is (s, s, 0, 0), s = sqrt(1/2).

  Inertials [D], in the link frame (products of inertia zero in [D], so principal axes along
  the link frame); masses (kg) 2.7025, 2.7258, 3.175, 2.73, 1.69, 1.8, 0.4, total 15.2233 kg.
  Every tensor satisfies the triangle inequality as published; none is changed. The fixed base
  link 0 (3.863 kg in [D]) is welded to the world and carries no joint: it is left out (it adds
  nothing to M(q) or g(q)); its geom is drawn.
  Joint ranges [K]: +-170, +-120, +-170, +-120, +-170, +-120, +-175 degrees (= [D]'s limits).
  Torque limits (ctrlrange, N m) [K]: 176, 176, 110, 110, 110, 40, 40. Velocity limits [K]
  (for scenarios, not in this file): 98, 98, 100, 130, 140, 180, 180 deg/s.
  Drives, NOT published for the iiwa 7 (assumptions): armature 0.1 kg m^2 on joints 1-4 and
  0.03 kg m^2 on joints 5-7 (chosen, the order of a reflected motor inertia); viscous damping
  0.5 N m s/rad on every joint, the value used by the IFL-CAMP iiwa_stack description
  (iiwa_description/urdf/iiwa7.xacro, joint_damping); no Coulomb friction.
  Geoms are visual only, sizes chosen (contacts disabled; the <inertial> elements define the
  dynamics).
-->
<mujoco model="iiwa7">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.00025" gravity="0 0 -9.81" integrator="Euler">
    <flag contact="disable"/>
  </option>

  <visual>
    <global offwidth="640" offheight="480" azimuth="135" elevation="-20"/>
    <quality shadowsize="2048"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.4 0.4 0.4"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.1 0.15 0.25"
             width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.24 0.26 0.28"
             width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.15"/>
    <material name="base" rgba="0.25 0.25 0.28 1"/>
    <material name="grey" rgba="0.55 0.55 0.57 1"/>
    <material name="orange" rgba="1.0 0.42 0.04 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="2 -2 3" dir="-0.5 0.5 -0.7" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <geom name="floor" type="plane" size="3 3 0.05" material="floor"/>
    <geom name="link0" type="cylinder" fromto="0 0 0 0 0 0.1575" size="0.09" material="base"/>

    <body name="link1" pos="0 0 0.1575">
      <joint name="j1" type="hinge" axis="0 0 1" limited="true" range="-2.9670597283903604 2.9670597283903604"
             armature="0.1" damping="0.5"/>
      <inertial pos="0 -0.0347 0.113" mass="2.7025" diaginertia="0.0171 0.0163 0.006"/>
      <geom name="link1" type="capsule" fromto="0 0 0.02 0 0 0.1825" size="0.065" material="grey"/>

      <!-- 0.340 - 0.1575 = 0.1825 -->
      <body name="link2" pos="0 0 0.1825" quat="0 0 0.7071067811865476 0.7071067811865476">
        <joint name="j2" type="hinge" axis="0 0 1" limited="true" range="-2.0943951023931953 2.0943951023931953"
               armature="0.1" damping="0.5"/>
        <inertial pos="0 0.0668 0.0344" mass="2.7258" diaginertia="0.017 0.0162 0.0061"/>
        <geom name="link2" type="capsule" fromto="0 0 0 0 0.1845 0" size="0.065" material="orange"/>

        <!-- 0.5245 - 0.340 = 0.1845 along link 2's y (up at the zero pose) -->
        <body name="link3" pos="0 0.1845 0" quat="0 0 0.7071067811865476 0.7071067811865476">
          <joint name="j3" type="hinge" axis="0 0 1" limited="true" range="-2.9670597283903604 2.9670597283903604"
                 armature="0.1" damping="0.5"/>
          <inertial pos="0 0.0296 0.1265" mass="3.175" diaginertia="0.025 0.0238 0.0076"/>
          <geom name="link3" type="capsule" fromto="0 0 0 0 0 0.2155" size="0.06" material="grey"/>

          <!-- 0.74 - 0.5245 = 0.2155 -->
          <body name="link4" pos="0 0 0.2155" quat="0.7071067811865476 0.7071067811865476 0 0">
            <joint name="j4" type="hinge" axis="0 0 1" limited="true" range="-2.0943951023931953 2.0943951023931953"
                   armature="0.1" damping="0.5"/>
            <inertial pos="0 0.067 0.034" mass="2.73" diaginertia="0.017 0.0162 0.0061"/>
            <geom name="link4" type="capsule" fromto="0 0 0 0 0.184 0" size="0.06" material="orange"/>

            <!-- 0.924 - 0.74 = 0.184 along link 4's y (up at the zero pose) -->
            <body name="link5" pos="0 0.184 0" quat="0 0 0.7071067811865476 0.7071067811865476">
              <joint name="j5" type="hinge" axis="0 0 1" limited="true" range="-2.9670597283903604 2.9670597283903604"
                     armature="0.03" damping="0.5"/>
              <inertial pos="0.0001 0.021 0.076" mass="1.69" diaginertia="0.01 0.0087 0.00449"/>
              <geom name="link5" type="capsule" fromto="0 0 0 0 0 0.216" size="0.055" material="grey"/>

              <!-- 1.140 - 0.924 = 0.216 -->
              <body name="link6" pos="0 0 0.216" quat="0.7071067811865476 0.7071067811865476 0 0">
                <joint name="j6" type="hinge" axis="0 0 1" limited="true" range="-2.0943951023931953 2.0943951023931953"
                       armature="0.03" damping="0.5"/>
                <inertial pos="0 0.0026 0.0005" mass="1.8" diaginertia="0.0051 0.0049 0.0035"/>
                <geom name="link6" type="cylinder" fromto="0 0 -0.06 0 0 0.06" size="0.055" material="orange"/>

                <!-- 1.22 - 1.140 = 0.08 along link 6's y (up at the zero pose) -->
                <body name="link7" pos="0 0.08 0" quat="0 0 0.7071067811865476 0.7071067811865476">
                  <joint name="j7" type="hinge" axis="0 0 1" limited="true" range="-3.0543261909900767 3.0543261909900767"
                         armature="0.03" damping="0.5"/>
                  <inertial pos="0 0 0.0294" mass="0.4" diaginertia="0.0004 0.0004 0.0005"/>
                  <!-- flange 1.140 + 0.126 = 1.266 m, 0.046 above the link 7 frame -->
                  <geom name="flange" type="cylinder" fromto="0 0 -0.02 0 0 0.046" size="0.04" material="grey"/>
                  <site name="tool" pos="0 0 0.046" size="0.015" rgba="0.9 0.9 0.2 1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="m1" joint="j1" gear="1" ctrllimited="true" ctrlrange="-176 176"/>
    <motor name="m2" joint="j2" gear="1" ctrllimited="true" ctrlrange="-176 176"/>
    <motor name="m3" joint="j3" gear="1" ctrllimited="true" ctrlrange="-110 110"/>
    <motor name="m4" joint="j4" gear="1" ctrllimited="true" ctrlrange="-110 110"/>
    <motor name="m5" joint="j5" gear="1" ctrllimited="true" ctrlrange="-110 110"/>
    <motor name="m6" joint="j6" gear="1" ctrllimited="true" ctrlrange="-40 40"/>
    <motor name="m7" joint="j7" gear="1" ctrllimited="true" ctrlrange="-40 40"/>
  </actuator>
</mujoco>
