<?xml version="1.0"?>
<!-- REEM's head-camera chain (PAL Robotics' public REEM description): base_footprint, torso
     yaw and pitch, head pan and tilt, and the Asus Xtion's optical frame (z forward, x right,
     y down). Origins in m, angles in rad; limits: torso_1 / head_1 +-75 deg, torso_2 / head_2
     -15..45 deg. Only the kinematic chain is described: no inertia or meshes are needed. -->
<robot name="reem">
  <link name="base_footprint"/>
  <link name="base_link"/>
  <link name="torso_1_link"/>
  <link name="torso_2_link"/>
  <link name="head_1_link"/>
  <link name="head_2_link"/>
  <link name="head_mount_xtion_link"/>
  <link name="head_mount_xtion_optical_frame"/>

  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <joint name="torso_1_joint" type="revolute">
    <parent link="base_link"/>
    <child link="torso_1_link"/>
    <origin xyz="-0.1407 0 0.8725" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3089969" upper="1.3089969" effort="100" velocity="1.0"/>
  </joint>

  <joint name="torso_2_joint" type="revolute">
    <parent link="torso_1_link"/>
    <child link="torso_2_link"/>
    <origin xyz="0 0 0.1985" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2617994" upper="0.7853982" effort="100" velocity="1.0"/>
  </joint>

  <joint name="head_1_joint" type="revolute">
    <parent link="torso_2_link"/>
    <child link="head_1_link"/>
    <origin xyz="-0.024 -0.412 0" rpy="1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3089969" upper="1.3089969" effort="10" velocity="3.0"/>
  </joint>

  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/>
    <child link="head_2_link"/>
    <origin xyz="0.0445 0 0" rpy="-1.5707963 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2617994" upper="0.7853982" effort="10" velocity="3.0"/>
  </joint>

  <joint name="head_mount_xtion_joint" type="fixed">
    <parent link="head_2_link"/>
    <child link="head_mount_xtion_link"/>
    <origin xyz="0.085 -0.25 0" rpy="1.57 0 0.458756"/>
  </joint>

  <joint name="head_mount_xtion_optical_joint" type="fixed">
    <parent link="head_mount_xtion_link"/>
    <child link="head_mount_xtion_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.57 0 -1.57"/>
  </joint>
</robot>
