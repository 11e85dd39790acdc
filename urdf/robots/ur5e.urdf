<?xml version="1.0"?>
<robot name="ur5e">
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
      <origin xyz="0.0 0.0 0.08125" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.1625" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.0 -0.0019300000000000016 0.13689" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 -0.0019300000000000016 0.13689" rpy="1.5707963267948966 0.0 0.0" />
      <mass value="3.761" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="link_2">
    <visual>
      <origin xyz="-0.2125 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.425" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="-0.2125 0.0 0.11336" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="-0.2125 0.0 0.11336" rpy="0.0 0.0 0.0" />
      <mass value="8.058" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="link_3">
    <visual>
      <origin xyz="-0.1961 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.3922" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="-0.2422 0.0 0.0265" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="-0.2422 0.0 0.0265" rpy="0.0 0.0 0.0" />
      <mass value="2.846" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="link_4">
    <visual>
      <origin xyz="0.0 0.0 0.06665" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.1333" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.0 -0.01634 0.1315" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 -0.01634 0.1315" rpy="1.5707963267948966 0.0 0.0" />
      <mass value="1.37" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="link_5">
    <visual>
      <origin xyz="0.0 0.0 0.04985" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.0997" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.0 0.01634 0.0979" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 0.01634 0.0979" rpy="-1.5707963267948966 0.0 0.0" />
      <mass value="1.3" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="link_6">
    <visual>
      <origin xyz="0.0 0.0 0.0498" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.02" length="0.0996" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <visual>
      <origin xyz="0.0 0.0 0.098441" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.04" />
      </geometry>
      <material name="link_grey" />
    </visual>
    <inertial>
      <origin xyz="0.0 0.0 0.098441" rpy="0.0 0.0 0.0" />
      <mass value="0.365" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="tool0" />
  <joint name="joint_1" type="revolute">
    <parent link="base_link" />
    <child link="link_1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0" />
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1" />
    <child link="link_2" />
    <origin xyz="0.0 0.0 0.1625" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0" />
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2" />
    <child link="link_3" />
    <origin xyz="-0.425 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0" />
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3" />
    <child link="link_4" />
    <origin xyz="-0.3922 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0" />
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4" />
    <child link="link_5" />
    <origin xyz="0.0 0.0 0.1333" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0" />
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5" />
    <child link="link_6" />
    <origin xyz="0.0 0.0 0.0997" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="0" velocity="0" />
  </joint>
  <joint name="tool0_joint" type="fixed">
    <parent link="link_6" />
    <child link="tool0" />
    <origin xyz="0.0 0.0 0.0996" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
