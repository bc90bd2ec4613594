// A small URDF for the tests of URDF jobs: a revolute and a prismatic joint from base_link to
// link_b, and a side branch (j3 to `side`) that a serial chain to link_b must leave out.
#pragma once

#include <string_view>

namespace wiresim {

inline constexpr std::string_view kArmUrdf = R"(<robot name="arm">
  <link name="base_link"/>
  <link name="link_a"/>
  <link name="link_b"/>
  <link name="side"/>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="link_a"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="link_a"/><child link="link_b"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" velocity="0.5"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="base_link"/><child link="side"/>
    <origin xyz="0 0.3 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1"/>
  </joint>
</robot>
)";

}  // namespace wiresim
