<?xml version="1.0"?>
<!-- KUKA KR 210 R2700 extra (KR QUANTEC): the ROS-Industrial kuka_kr210_support macro
     kr210r2700extra_macro.xacro expanded by hand with prefix "" (SOURCE.md says what changed).
     Lengths in m, angles in rad; the collision meshes serve as visuals too. -->
<robot name="kuka_kr210r2700extra">
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/base_link.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/base_link.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="link_1">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_1.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_1.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="link_2">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_2.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_2.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="link_3">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_3.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_3.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="link_4">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_4.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_4.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="link_5">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_5.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_5.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="link_6">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_6.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/link_6.stl"/>
      </geometry>
    </collision>
  </link>
  <!-- This frame corresponds to the $FLANGE coordinate system in KUKA KRC controllers. -->
  <link name="tool0"/>

  <joint name="joint_a1" type="revolute">
    <origin xyz="0 0 0.675" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 -1"/>
    <limit effort="0" lower="-3.2288591161895095" upper="3.2288591161895095" velocity="2.1467549799530254"/>
  </joint>
  <joint name="joint_a2" type="revolute">
    <origin xyz="0.350 0 0" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit effort="0" lower="-2.443460952792061" upper="-0.08726646259971647" velocity="2.007128639793479"/>
  </joint>
  <joint name="joint_a3" type="revolute">
    <origin xyz="1.150 0 0" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <limit effort="0" lower="-2.0943951023931953" upper="2.705260340591211" velocity="1.9547687622336491"/>
  </joint>
  <joint name="joint_a4" type="revolute">
    <origin xyz="0 0 -0.041" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="-1 0 0"/>
    <limit effort="0" lower="-6.1086523819801535" upper="6.1086523819801535" velocity="3.12413936106985"/>
  </joint>
  <joint name="joint_a5" type="revolute">
    <origin xyz="1.200 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 1 0"/>
    <limit effort="0" lower="-2.181661564992912" upper="2.181661564992912" velocity="3.001966313430247"/>
  </joint>
  <joint name="joint_a6" type="revolute">
    <origin xyz="0.215 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="-1 0 0"/>
    <limit effort="0" lower="-6.1086523819801535" upper="6.1086523819801535" velocity="3.822271061867582"/>
  </joint>
  <joint name="joint_a6-tool0" type="fixed">
    <parent link="link_6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>

  <!-- ROS base_link to KUKA $ROBROOT coordinate system transform -->
  <link name="base"/>
  <joint name="base_link-base" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="base"/>
  </joint>

  <!-- The weight-compensation cylinder on link_1/link_2 (commented out in the source macro).
       Its joints are passive: they follow joint_a2 through <mimic>, a linear approximation
       of the closed loop the cylinder really forms. -->
  <link name="balancer">
    <visual>
      <origin xyz="-0.092 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/balancer.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.092 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/balancer.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="piston">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/piston.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="collision/piston.stl"/>
      </geometry>
    </collision>
  </link>
  <joint name="balancer_joint" type="continuous">
    <origin xyz="-0.450 0 -0.067" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="balancer"/>
    <axis xyz="0 1 0"/>
    <mimic joint="joint_a2" multiplier="-0.22" offset="-0.3839724354387525"/>
  </joint>
  <joint name="piston_joint" type="continuous">
    <origin xyz="-0.01 0 0.2" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="piston"/>
    <axis xyz="0 1 0"/>
    <mimic joint="joint_a2" multiplier="-1.25" offset="-0.3839724354387525"/>
  </joint>
</robot>
