<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE bodies_system SYSTEM "../../../../templates/bodies.dtd">
<bodies_system>
    <links display_range="-0.5 0.5 -0.5 0.5 -0.5 0.5" view_angle="-37 32">
      <link_rigid num="1" name="Link 1">
        <joint type="S_EULER_XYZ" q_initial="0 0 0" q_min="-3.1416 -3.1416 -3.1416" q_max="3.1416 3.1416 3.1416"/>
        <physical>
          <mass>1</mass>
          <com_location>0.0 0.0 -0.225</com_location>
          <end_location>0.0 0.0 -0.450</end_location>
          <inertia ref="com">
            <Ixx>1</Ixx>
            <Iyy>1</Iyy>
            <Izz>1</Izz>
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