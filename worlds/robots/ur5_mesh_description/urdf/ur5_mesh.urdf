<?xml version="1.0"?>
<!-- Written by scripts/make-mesh-arm (do not edit): a UR5-like arm with mesh collisions, laid out
  as a ROS robot description. Masses: UR5 published values; inertias: solid cylinders. -->
<robot name="ur5_mesh">
  <link name="world"/>
  <joint name="world_joint" type="fixed"><parent link="world"/><child link="base_link"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <link name="base_link">
    <visual><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/base.stl"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/base.stl" scale="1 1 1"/></geometry></collision>
    <inertial><mass value="4.0"/><origin xyz="0 0 0.045" rpy="0 0 0"/><inertia ixx="0.008325" ixy="0" ixz="0" iyy="0.008325" iyz="0" izz="0.01125"/></inertial>
  </link>
  <link name="shoulder_link">
    <visual><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/shoulder.stl"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/shoulder.stl" scale="1 1 1"/></geometry></collision>
    <inertial><mass value="3.7"/><origin xyz="0 0.06 0" rpy="0 0 0"/><inertia ixx="0.0196408333" ixy="0" ixz="0" iyy="0.00666" iyz="0" izz="0.0196408333"/></inertial>
  </link>
  <link name="upper_arm_link">
    <visual><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/upper_arm.obj"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/upper_arm.obj" scale="1 1 1"/></geometry></collision>
    <inertial><mass value="8.393"/><origin xyz="0 0 0.28" rpy="0 0 0"/><inertia ixx="0.132450632" ixy="0" ixz="0" iyy="0.132450632" iyz="0" izz="0.012236994"/></inertial>
  </link>
  <link name="forearm_link">
    <visual><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/forearm.obj"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/forearm.obj" scale="1 1 1"/></geometry></collision>
    <inertial><mass value="2.275"/><origin xyz="0 0 0.25" rpy="0 0 0"/><inertia ixx="0.0300421333" ixy="0" ixz="0" iyy="0.0300421333" iyz="0" izz="0.00182"/></inertial>
  </link>
  <link name="wrist_1_link">
    <visual><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/wrist_1.stl"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/wrist_1.stl" scale="1 1 1"/></geometry></collision>
    <inertial><mass value="1.219"/><origin xyz="0 0.07 0" rpy="0 0 0"/><inertia ixx="0.0019504" ixy="0" ixz="0" iyy="0.0009752" iyz="0" izz="0.0019504"/></inertial>
  </link>
  <link name="wrist_2_link">
    <visual><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/wrist_2.stl"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/wrist_2.stl" scale="1 1 1"/></geometry></collision>
    <inertial><mass value="1.219"/><origin xyz="0 0 0.07" rpy="0 0 0"/><inertia ixx="0.0019504" ixy="0" ixz="0" iyy="0.0019504" iyz="0" izz="0.0009752"/></inertial>
  </link>
  <link name="wrist_3_link">
    <visual><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/wrist_3.dae"/></geometry><material name="grey"><color rgba="0.7 0.7 0.7 1"/></material></visual>
    <collision><geometry><mesh filename="package://ur5_mesh_description/meshes/collision/wrist_3.dae" scale="1 1 1"/></geometry></collision>
    <inertial><mass value="0.1879"/><origin xyz="0 0.06 0" rpy="0 0 0"/><inertia ixx="0.000114305833" ixy="0" ixz="0" iyy="0.00015032" iyz="0" izz="0.000114305833"/></inertial>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/><origin xyz="0 0 0.089159" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307" upper="6.283185307" effort="150" velocity="3.15"/>
    <dynamics damping="0.5" friction="0.2"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/><origin xyz="0 0.13585 0" rpy="0 1.570796327 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307" upper="6.283185307" effort="150" velocity="3.15"/>
    <dynamics damping="0.5" friction="0.2"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/><origin xyz="0 -0.1197 0.425" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="150" velocity="3.15"/>
    <dynamics damping="0.5" friction="0.2"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/><origin xyz="0 0 0.39225" rpy="0 1.570796327 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307" upper="6.283185307" effort="28" velocity="3.15"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/><origin xyz="0 0.093 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307" upper="6.283185307" effort="28" velocity="3.15"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/><origin xyz="0 0 0.09465" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307" upper="6.283185307" effort="28" velocity="3.15"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>
  <link name="base"/>
  <joint name="base_link-base_fixed_joint" type="fixed"><origin xyz="0 0 0" rpy="0 0 3.141592654"/><parent link="base_link"/><child link="base"/></joint>
  <link name="tool0"/>
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed"><origin xyz="0 0.0823 0" rpy="-1.570796327 0 0"/><parent link="wrist_3_link"/><child link="tool0"/></joint>
  <transmission name="shoulder_pan_joint_trans"><type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_pan_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="shoulder_pan_joint_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="shoulder_lift_joint_trans"><type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_lift_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="shoulder_lift_joint_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="elbow_joint_trans"><type>transmission_interface/SimpleTransmission</type>
    <joint name="elbow_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="elbow_joint_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_1_joint_trans"><type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_1_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_1_joint_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_2_joint_trans"><type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_2_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_2_joint_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_3_joint_trans"><type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_3_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_3_joint_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <gazebo><plugin name="ros_control" filename="libgazebo_ros_control.so"/></gazebo>
  <gazebo reference="base_link"><selfCollide>false</selfCollide></gazebo>
</robot>
