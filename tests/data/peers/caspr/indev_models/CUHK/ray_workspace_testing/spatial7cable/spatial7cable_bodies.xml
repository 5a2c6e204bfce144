<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE bodies_system SYSTEM "../../../../templates/bodies.dtd">
<bodies_system>
    <links display_range="-3.5 3.5 -3.5 3.5 -0.5 3.5" view_angle="-37 32">
      <link_rigid num="1" name="NIST ROBOCRANE">
        <joint type="SPATIAL_EULER_XYZ" q_initial="0.5 0.5 0.5 0.0 0.0 0.0" q_min="0.0 0.0 0.0 -1.570796326794897 -1.570796326794897 -1.570796326794897" q_max="1.0 1.0 1.0 1.570796326794897 1.570796326794897 1.570796326794897"/>
        <physical>
          <mass>1.0</mass>
          <com_location>0 0 0</com_location>
          <end_location>0.0 0.0 0.0</end_location>
          <inertia ref="com">
            <Ixx>1.0</Ixx>
            <Iyy>1.0</Iyy>
            <Izz>1.0</Izz>
            <Ixy>0.0</Ixy>
            <Ixz>0.0</Ixz>
            <Iyz>0.0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>0</num>
          <location>0.0 0.0 0.0</location>
        </parent>
      </link_rigid>
    </links>
</bodies_system>