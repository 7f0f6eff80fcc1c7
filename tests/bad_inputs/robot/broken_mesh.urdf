<?xml version="1.0"?>
<robot name="arm">
  <link name="a"/>
  <link name="b">
    <collision><geometry><mesh filename="meshes/broken.stl"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <axis xyz="0 0 1"/>
    <limit lower=-1 upper=1 effort=1 velocity=1/>
  </joint>
</robot>
