<?xml version="1.0"?>
<robot name="arm">
  <link name="a">
  <link name="b"/>
</robot>
