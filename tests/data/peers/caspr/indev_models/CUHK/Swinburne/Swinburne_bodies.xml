<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE bodies_system SYSTEM "../../../templates/bodies.dtd">
<bodies_system>
    <links display_range="0 5.3 0 3.8 0 2.8" view_angle="-37 32">
      <link_rigid num="1" name="Cable robot">
        <joint type="SPATIAL_EULER_XYZ" q_initial="2 2 1 0 0 0" q_min="0.0 0.0 0.0 -3.1416 -3.1416 -3.1416" q_max="3.8 5.3 2.8 3.1416 3.1416 3.1416"/>
        <physical>
          <mass>10</mass>
          <com_location>0.0 0.0 0.0</com_location>
          <end_location>0.0 0.0 0.0</end_location>
          <inertia ref="com">
            <Ixx>10.0</Ixx>
            <Iyy>10.0</Iyy>
            <Izz>10.0</Izz>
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