<?xml version="1.0"?>
<robot name="two_pieces">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="cd" type="fixed"><parent link="c"/><child link="d"/></joint>
</robot>
