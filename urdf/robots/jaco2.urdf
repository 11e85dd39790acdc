<?xml version="1.0"?>
<robot name="jaco2">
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
      <origin xyz="0.0 0.0 0.13775" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.2755" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_2">
    <visual>
      <origin xyz="1.255262969126037e-17 -0.205 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.41" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_3">
    <visual>
      <origin xyz="0.0 0.0 -0.0049" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.0098" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_4">
    <visual>
      <origin xyz="0.0 0.0 -0.124534750565699" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.249069501131398" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_5">
    <visual>
      <origin xyz="0.0 0.0 -0.04176950113139798" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.08353900226279597" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_6">
    <visual>
      <origin xyz="0.0 0.0 -0.100884750565699" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.201769501131398" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="tool0" />
  <joint name="joint_1" type="continuous">
    <parent link="base_link" />
    <child link="link_1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1" />
    <child link="link_2" />
    <origin xyz="0.0 0.0 0.2755" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="0.8203047484373349" upper="5.462880558742252" effort="0" velocity="0" />
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2" />
    <child link="link_3" />
    <origin xyz="2.510525938252074e-17 -0.41 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="0.33161255787892263" upper="5.951572749300664" effort="0" velocity="0" />
  </joint>
  <joint name="joint_4" type="continuous">
    <parent link="link_3" />
    <child link="link_4" />
    <origin xyz="0.0 0.0 -0.0098" rpy="1.5707963267948966 0.0 1.5707963267948966" />
    <axis xyz="0.0 0.0 1.0" />
  </joint>
  <joint name="joint_5" type="continuous">
    <parent link="link_4" />
    <child link="link_5" />
    <origin xyz="0.0 0.0 -0.249069501131398" rpy="0.9599310885968811 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
  </joint>
  <joint name="joint_6" type="continuous">
    <parent link="link_5" />
    <child link="link_6" />
    <origin xyz="0.0 0.0 -0.08353900226279597" rpy="0.9599310885968811 0.0 3.141592653589793" />
    <axis xyz="0.0 0.0 1.0" />
  </joint>
  <joint name="tool0_joint" type="fixed">
    <parent link="link_6" />
    <child link="tool0" />
    <origin xyz="0.0 0.0 -0.201769501131398" rpy="3.141592653589793 0.0 -1.5707963267948966" />
  </joint>
</robot>
