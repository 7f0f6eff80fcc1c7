<?xml version="1.0"?>
<robot name="arm">
  <link name="a"/>
  <link name="b">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="nan 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
