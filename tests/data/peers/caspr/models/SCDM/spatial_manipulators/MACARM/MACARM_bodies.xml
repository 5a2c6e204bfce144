<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE bodies_system SYSTEM "../../../../templates/bodies.dtd">
<!-- Template generated XML file for rigid bodies in CASPR -->
<!-- Mass information currently unspecified -->
<bodies_system>
    <links display_range="-0.5 2.5 -0.5 2.5 -0.5 2.5" view_angle="-37 32">
        <link_rigid num="1" name="END_EFFECTOR">
            <joint type="SPATIAL_EULER_XYZ" q_initial="1.17 1.17 1.17 0 0 0" q_min="0.0 0.0 0.0 -3.1416 -3.1416 -3.1416" q_max="2.34 2.34 2.34 3.1416 3.1416 3.1416"/>
            <physical>
                <mass>1</mass>
                <com_location>0 0 0</com_location>
                <end_location>0 0 0</end_location>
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
                <location>0 0 0</location>
            </parent>
        </link_rigid>
    </links>
</bodies_system>