<?xml version="1.0"?>
<robot name="arm">
  <link name="a"/>
  <joint name="hinge" type="fixed"><parent link="a"/><child link="ghost"/></joint>
</robot>
