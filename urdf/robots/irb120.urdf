<?xml version="1.0"?>
<robot name="irb120">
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
      <origin xyz="0.0 0.0 0.145" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.29" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_2">
    <visual>
      <origin xyz="8.266365894244634e-18 -0.135 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.27" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_3">
    <visual>
      <origin xyz="0.035 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.07" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_4">
    <visual>
      <origin xyz="0.0 0.0 0.151" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.302" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="link_5" />
  <link name="link_6">
    <visual>
      <origin xyz="0.0 0.0 0.036" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.072" />
      </geometry>
      <material name="link_grey" />
    </visual>
  </link>
  <link name="tool0" />
  <joint name="joint_1" type="revolute">
    <parent link="base_link" />
    <child link="link_1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" effort="0" velocity="0" />
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1" />
    <child link="link_2" />
    <origin xyz="0.0 0.0 0.29" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.9198621771937625" upper="1.9198621771937625" effort="0" velocity="0" />
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2" />
    <child link="link_3" />
    <origin xyz="1.653273178848927e-17 -0.27 0.0" rpy="0.0 0.0 -1.5707963267948966" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.9198621771937625" upper="1.2217304763960306" effort="0" velocity="0" />
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3" />
    <child link="link_4" />
    <origin xyz="0.07 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="0" velocity="0" />
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4" />
    <child link="link_5" />
    <origin xyz="0.0 0.0 0.302" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="0" velocity="0" />
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5" />
    <child link="link_6" />
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.981317007977318" upper="6.981317007977318" effort="0" velocity="0" />
  </joint>
  <joint name="tool0_joint" type="fixed">
    <parent link="link_6" />
    <child link="tool0" />
    <origin xyz="0.0 0.0 0.072" rpy="0.0 0.0 3.141592653589793" />
  </joint>
</robot>
