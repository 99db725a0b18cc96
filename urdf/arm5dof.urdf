<?xml version="1.0"?>
<!--
  arm5dof: a 5-DOF serial arm for the paper's "5-DOF Robot Manipulator" benchmark, Z up.
  Joints: base yaw (z), shoulder pitch (y), elbow pitch (y), wrist pitch (y), wrist roll (z).
  At q = 0 the arm points straight up; reach from the shoulder 0.45 + 0.40 + 0.10 + 0.12 = 1.07 m.

  Where the numbers come from: link lengths and masses are those of a light ~1 m cobot
  (7.2 kg moving, 2 kg fixed base), each link modelled as the primitive in its <collision>
  (solid cylinder or box of that mass). Inertias are the primitive's formulas about its centre
  of mass, in the link frame: cylinder (radius r, length h along z)
  ixx = iyy = m (3 r^2 + h^2) / 12, izz = m r^2 / 2; box (a, b, c) ixx = m (b^2 + c^2) / 12, ...
  Efforts: about 5x the worst static gravity torque at each joint (shoulder: 3.06 kg m x 9.81 =
  30 N m), so that the reference can be tracked through the paper's disturbance (3.25 N m).
  Limits: +-3.0 rad, which the paper's q(0) = [-1, -2, 2, 1, 0] and its +-2 rad reference never
  reach. Damping: 0.05 N m s / rad viscous friction on every joint (explicit, used by the
  simulation and the rigid-body model alike). Collision shapes are primitives; the simulation
  does not collide links with each other (no contacts in the benchmark).
-->
<robot name="arm5dof">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2.0"/>
      <!-- cylinder r = 0.08, h = 0.10 -->
      <inertia ixx="0.004867" ixy="0" ixz="0" iyy="0.004867" iyz="0" izz="0.0064"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.10"/></geometry>
    </collision>
  </link>

  <joint name="base_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turret"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="80" velocity="6.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="turret">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="1.5"/>
      <!-- cylinder r = 0.06, h = 0.15 -->
      <inertia ixx="0.0041625" ixy="0" ixz="0" iyy="0.0041625" iyz="0" izz="0.0027"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="turret"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" effort="150" velocity="6.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <mass value="2.5"/>
      <!-- cylinder r = 0.05, h = 0.45 -->
      <inertia ixx="0.04375" ixy="0" ixz="0" iyy="0.04375" iyz="0" izz="0.003125"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.45"/></geometry>
    </collision>
  </link>

  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" effort="80" velocity="6.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.20" rpy="0 0 0"/>
      <mass value="1.8"/>
      <!-- cylinder r = 0.04, h = 0.40 -->
      <inertia ixx="0.02472" ixy="0" ixz="0" iyy="0.02472" iyz="0" izz="0.00144"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.20" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.40"/></geometry>
    </collision>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0 0 0.40" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="3.0" effort="30" velocity="8.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="wrist">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.8"/>
      <!-- cylinder r = 0.035, h = 0.10 -->
      <inertia ixx="0.000912" ixy="0" ixz="0" iyy="0.000912" iyz="0" izz="0.00049"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.10"/></geometry>
    </collision>
  </link>

  <joint name="wrist_roll" type="revolute">
    <parent link="wrist"/>
    <child link="hand"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="10" velocity="8.0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>

  <link name="hand">
    <inertial>
      <!-- off the roll axis by 2 cm (a gripper finger block), so the roll joint feels gravity -->
      <origin xyz="0.02 0 0.06" rpy="0 0 0"/>
      <mass value="0.6"/>
      <!-- box 0.08 x 0.04 x 0.12 -->
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.00104" iyz="0" izz="0.0004"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.08 0.04 0.12"/></geometry>
    </collision>
  </link>
</robot>
