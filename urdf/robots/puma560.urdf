<?xml version="1.0"?>
<robot name="puma560">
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
  <link name="link_1" />
  <link name="link_2">
    <visual>
      <origin xyz="0.2159 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.4318" />
      </geometry>
      <material name="link_grey" />
    </visual>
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
  </link>
  <link name="link_4">
    <visual>
      <origin xyz="0.0 0.0 0.2159" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.4318" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_5" />
  <link name="link_6" />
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
</robot>
