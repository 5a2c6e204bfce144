<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE bodies_system SYSTEM "../../../../templates/bodies.dtd">
<bodies_system>
    <links display_range="-0.5 0.5 -5.0 5.0 -6.0 6.0" view_angle="90 0">
      <link_rigid num="1" name="Link 1">
        <joint type="PLANAR_YZ" q_initial="0 0 0" q_min="-5.0 -6.0 -3.1416" q_max="5.0 6.0 3.1416"/>
        <physical>
          <mass>3</mass>
          <com_location>0.0 0.0 0.0</com_location>
          <end_location>0.0 0.0 0.0</end_location>
          <inertia ref="com">
            <Ixx>0.0925</Ixx>
            <Iyy>0.0</Iyy>
            <Izz>0.0</Izz>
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