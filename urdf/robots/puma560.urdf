<?xml version="1.0"?>
<robot xmlns:drake="http://drake.mit.edu" name="puma560">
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
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
      <mass value="0.0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.35" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="link_2">
    <visual>
      <origin xyz="0.2159 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.4318" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.068 0.006 0.2275" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.068 0.006 0.2275" rpy="0.0 0.0 0.0" />
      <mass value="17.4" />
      <inertia ixx="0.13" ixy="0.0" ixz="0.0" iyy="0.524" iyz="0.0" izz="0.539" />
    </inertial>
  </link>
  <link name="link_3">
    <visual>
      <origin xyz="0.0 0.0 0.075025" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.15005" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.01015 0.0 0.15005" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.0203" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.0 0.07 0.16415" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 0.07 0.16415" rpy="-1.5707963267948966 0.0 0.0" />
      <mass value="4.8" />
      <inertia ixx="0.066" ixy="0.0" ixz="0.0" iyy="0.086" iyz="0.0" izz="0.0125" />
    </inertial>
  </link>
  <link name="link_4">
    <visual>
      <origin xyz="0.0 0.0 0.2159" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.4318" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.0 1.1634144591899855e-18 0.45080000000000003" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 1.1634144591899855e-18 0.45080000000000003" rpy="1.5707963267948966 0.0 0.0" />
      <mass value="0.82" />
      <inertia ixx="0.0018" ixy="0.0" ixz="0.0" iyy="0.0013" iyz="0.0" izz="0.0018" />
    </inertial>
  </link>
  <link name="link_5">
    <visual>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
      <mass value="0.34" />
      <inertia ixx="0.0003" ixy="0.0" ixz="0.0" iyy="0.0004" iyz="0.0" izz="0.0003" />
    </inertial>
  </link>
  <link name="link_6">
    <visual>
      <origin xyz="0.0 0.0 0.032" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 0.0 0.032" rpy="0.0 0.0 0.0" />
      <mass value="0.09" />
      <inertia ixx="0.00015" ixy="0.0" ixz="0.0" iyy="0.00015" iyz="0.0" izz="4e-05" />
    </inertial>
  </link>
  <link name="tool0" />
  <joint name="joint_1" type="revolute">
    <parent link="base_link" />
    <child link="link_1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="0" velocity="0" />
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1" />
    <child link="link_2" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="0" velocity="0" />
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2" />
    <child link="link_3" />
    <origin xyz="0.4318 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" effort="0" velocity="0" />
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3" />
    <child link="link_4" />
    <origin xyz="0.0203 0.0 0.15005" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" effort="0" velocity="0" />
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4" />
    <child link="link_5" />
    <origin xyz="0.0 0.0 0.4318" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="0" velocity="0" />
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5" />
    <child link="link_6" />
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-4.642575810304916" upper="4.642575810304916" effort="0" velocity="0" />
  </joint>
  <joint name="tool0_joint" type="fixed">
    <parent link="link_6" />
    <child link="tool0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <transmission name="joint_1_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint_1">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="joint_1_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="0.0002" />
      <drake:gear_ratio value="62.6111" />
    </actuator>
  </transmission>
  <transmission name="joint_2_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint_2">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="joint_2_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="0.0002" />
      <drake:gear_ratio value="107.815" />
    </actuator>
  </transmission>
  <transmission name="joint_3_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint_3">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="joint_3_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="0.0002" />
      <drake:gear_ratio value="53.7063" />
    </actuator>
  </transmission>
  <transmission name="joint_4_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint_4">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="joint_4_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="3.3e-05" />
      <drake:gear_ratio value="76.0364" />
    </actuator>
  </transmission>
  <transmission name="joint_5_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint_5">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="joint_5_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="3.3e-05" />
      <drake:gear_ratio value="71.923" />
    </actuator>
  </transmission>
  <transmission name="joint_6_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="joint_6">
      <hardwareInterface>EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="joint_6_actuator">
      <mechanicalReduction>1</mechanicalReduction>
      <drake:rotor_inertia value="3.3e-05" />
      <drake:gear_ratio value="76.686" />
    </actuator>
  </transmission>
</robot>
