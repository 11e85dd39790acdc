<?xml version="1.0"?>
<robot xmlns:drake="http://drake.mit.edu" xmlns:robot_kinematics="urn:robot_kinematics" name="three_link_arm">
  <material name="link_grey">
    <color rgba="0.6 0.6 0.65 1" />
  </material>
  <link name="base_link">
    <visual>
      <origin xyz="0.0 0.0 -0.02" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.12 0.12 0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_1">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="20.0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="link_2">
    <visual>
      <origin xyz="0.2 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.4" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.4 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.4 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="6.6" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="link_3">
    <visual>
      <origin xyz="0.168 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.336" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.336 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.336 0.0 0.0" rpy="0.0 0.0 0.0" />
      <mass value="7.5" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="tool0" />
  <joint name="three_link_joint_1" type="continuous">
    <parent link="base_link" />
    <child link="link_1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
  </joint>
  <joint name="three_link_joint_2" type="continuous">
    <parent link="link_1" />
    <child link="link_2" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
  </joint>
  <joint name="three_link_joint_3" type="continuous">
    <parent link="link_2" />
    <child link="link_3" />
    <origin xyz="0.4 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
  </joint>
  <joint name="tool0_joint" type="fixed">
    <parent link="link_3" />
    <child link="tool0" />
    <origin xyz="0.336 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <transmission name="three_link_joint_1_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="three_link_joint_1">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="three_link_joint_1_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="5.654609" />
    </actuator>
  </transmission>
  <transmission name="three_link_joint_2_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="three_link_joint_2">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="three_link_joint_2_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="2.004699" />
    </actuator>
  </transmission>
  <transmission name="three_link_joint_3_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="three_link_joint_3">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="three_link_joint_3_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="0.8237586" />
    </actuator>
  </transmission>
  <robot_kinematics:gravity value="9.81" />
</robot>
