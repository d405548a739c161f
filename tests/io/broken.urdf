<?xml version="1.0"?>
<!-- Deliberately broken (a joint names a link that does not exist) for the loader tests. -->
<robot name="broken">
  <link name="a"/>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="nothing"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
