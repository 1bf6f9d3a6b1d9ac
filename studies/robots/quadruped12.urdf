<?xml version="1.0"?>
<!-- A 12-joint research quadruped for gaitforge (issue 41), written by its developers: a trunk,
     and four legs of hip abduction (roll about x), hip flexion (pitch about y) and knee (pitch
     about y), sphere feet. URDF frames: x forward, y left, z up. doc/urdf.md gives the reasons
     for the dimensions:
       trunk 0.40 x 0.20 x 0.10 m, 5.6 kg; hips at x = +-0.18 m, y = +-0.06 m
       hip link 0.6 kg; thigh 0.20 m, 0.8 kg, 0.08 m outboard of the abduction axis
       shank 0.20 m, 0.15 kg; foot a 0.02 m sphere of 0.05 kg at the shank's end
       total 12.0 kg; every joint: effort 33.5 N m, velocity 21 rad/s
     Standing posture (in the starter study): hip pitch 0.7 rad, knee -1.4 rad, the foot under
     the hip and the hip 0.306 m above the foot's centre. -->
<robot name="quadruped12">
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.6"/>
      <inertia ixx="0.0233333" ixy="0" ixz="0" iyy="0.0793333" iyz="0" izz="0.0933333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.2 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.2 0.1"/></geometry>
    </collision>
  </link>

  <joint name="FL_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <origin xyz="0.18 0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="33.5" velocity="21"/>
  </joint>
  <link name="FL_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00064" ixy="0" ixz="0" iyy="0.00064" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.08"/></geometry>
    </visual>
  </link>
  <joint name="FL_hip_pitch" type="revolute">
    <parent link="FL_hip"/>
    <child link="FL_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="2.5" effort="33.5" velocity="21"/>
  </joint>
  <link name="FL_thigh">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00277333" ixy="0" ixz="0" iyy="0.00277333" iyz="0" izz="0.000213333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.2"/></geometry>
    </collision>
  </link>
  <joint name="FL_knee" type="revolute">
    <parent link="FL_thigh"/>
    <child link="FL_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.5" effort="33.5" velocity="21"/>
  </joint>
  <link name="FL_shank">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.00051125" ixy="0" ixz="0" iyy="0.00051125" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.15"/></geometry>
    </collision>
  </link>
  <joint name="FL_foot_mount" type="fixed">
    <parent link="FL_shank"/>
    <child link="FL_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="FL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <joint name="FR_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <origin xyz="0.18 -0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="33.5" velocity="21"/>
  </joint>
  <link name="FR_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00064" ixy="0" ixz="0" iyy="0.00064" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.08"/></geometry>
    </visual>
  </link>
  <joint name="FR_hip_pitch" type="revolute">
    <parent link="FR_hip"/>
    <child link="FR_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="2.5" effort="33.5" velocity="21"/>
  </joint>
  <link name="FR_thigh">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00277333" ixy="0" ixz="0" iyy="0.00277333" iyz="0" izz="0.000213333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.2"/></geometry>
    </collision>
  </link>
  <joint name="FR_knee" type="revolute">
    <parent link="FR_thigh"/>
    <child link="FR_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.5" effort="33.5" velocity="21"/>
  </joint>
  <link name="FR_shank">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.00051125" ixy="0" ixz="0" iyy="0.00051125" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.15"/></geometry>
    </collision>
  </link>
  <joint name="FR_foot_mount" type="fixed">
    <parent link="FR_shank"/>
    <child link="FR_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="FR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <joint name="HL_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="HL_hip"/>
    <origin xyz="-0.18 0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="33.5" velocity="21"/>
  </joint>
  <link name="HL_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00064" ixy="0" ixz="0" iyy="0.00064" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.08"/></geometry>
    </visual>
  </link>
  <joint name="HL_hip_pitch" type="revolute">
    <parent link="HL_hip"/>
    <child link="HL_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="2.5" effort="33.5" velocity="21"/>
  </joint>
  <link name="HL_thigh">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00277333" ixy="0" ixz="0" iyy="0.00277333" iyz="0" izz="0.000213333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.2"/></geometry>
    </collision>
  </link>
  <joint name="HL_knee" type="revolute">
    <parent link="HL_thigh"/>
    <child link="HL_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.5" effort="33.5" velocity="21"/>
  </joint>
  <link name="HL_shank">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.00051125" ixy="0" ixz="0" iyy="0.00051125" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.15"/></geometry>
    </collision>
  </link>
  <joint name="HL_foot_mount" type="fixed">
    <parent link="HL_shank"/>
    <child link="HL_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="HL_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <joint name="HR_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="HR_hip"/>
    <origin xyz="-0.18 -0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="33.5" velocity="21"/>
  </joint>
  <link name="HR_hip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00064" ixy="0" ixz="0" iyy="0.00064" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.08"/></geometry>
    </visual>
  </link>
  <joint name="HR_hip_pitch" type="revolute">
    <parent link="HR_hip"/>
    <child link="HR_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="2.5" effort="33.5" velocity="21"/>
  </joint>
  <link name="HR_thigh">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00277333" ixy="0" ixz="0" iyy="0.00277333" iyz="0" izz="0.000213333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.2"/></geometry>
    </collision>
  </link>
  <joint name="HR_knee" type="revolute">
    <parent link="HR_thigh"/>
    <child link="HR_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.5" effort="33.5" velocity="21"/>
  </joint>
  <link name="HR_shank">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.00051125" ixy="0" ixz="0" iyy="0.00051125" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.085" rpy="0 0 0"/>
      <geometry><box size="0.03 0.03 0.15"/></geometry>
    </collision>
  </link>
  <joint name="HR_foot_mount" type="fixed">
    <parent link="HR_shank"/>
    <child link="HR_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <link name="HR_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.02"/></geometry>
    </visual>
    <collision>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
</robot>
