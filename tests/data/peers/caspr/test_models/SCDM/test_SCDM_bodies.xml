<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE bodies_system SYSTEM "../../templates/bodies.dtd">
<bodies_system>
    <links display_range="-1.5 1.5 -1.5 1.5 -0.25 2.25" view_angle="-37 32">
      <link_rigid num="1" name="Spatial Manipulator">
        <joint type="SPATIAL_EULER_XYZ" q_initial="0 0 1.0 0 0 0" q_min="-1.0 -1.0 0.0 -3.1416 -3.1416 -3.1416" q_max="1.0 1.0 2.0 3.1416 3.1416 3.1416"/>
        <physical>
          <mass>1</mass>
          <com_location>0.0 0.0 0.0</com_location>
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