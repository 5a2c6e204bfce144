<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE bodies_system SYSTEM "../../../templates/bodies.dtd">
<bodies_system>
    <links display_range="-0.2 2.3 -0.2 2.3 0 2.5" view_angle="-37 32">
      <link_rigid num="1" name="UR3 base">
        <joint type="SPATIAL_EULER_XYZ" q_initial="1.4450 1.0005 0.9025 0.0 0.0 0.0" q_min="0.0 0.0 0.0 -0.1 -0.1 -0.1" q_max="2.28 2.28 2.28 0.1 0.1 0.1"/>
        <physical>
          <mass>10.0</mass> <!-- This is a guess still -->
          <com_location>0.0 0.0 0.0</com_location> <!-- This is a guess still -->
          <end_location>0.0 0.0 0.341</end_location>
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
      <link_rigid num="2" name="UR3 shoulder">
        <joint type="R_Z" actuated="true" q_initial="0.0" q_min="-3.1416" q_max="3.1416"/>
        <physical>
          <mass>2.0</mass>
          <com_location>0.0 0.0 -0.02</com_location>
          <end_location>0.0 0.1198 -0.02</end_location>
          <inertia ref="com">
            <Ixx>0.5</Ixx>
            <Iyy>0.1</Iyy>
            <Izz>0.5</Izz>
            <Ixy>0.0</Ixy>
            <Ixz>0.0</Ixz>
            <Iyz>0.0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>1</num>
          <location>0.0 0.0 0.341</location>
        </parent>
      </link_rigid>
      <link_rigid num="3" name="UR3 upper arm">
        <joint type="R_Y" actuated="true" q_initial="0" q_min="-3.1416" q_max="3.1416"/>
        <physical>
          <mass>3.42</mass>
          <com_location>0.1136 -0.0041 0.0</com_location>
          <end_location>0.255 -0.0925 0.0</end_location>
          <inertia ref="com">
            <Ixx>0.1</Ixx>
            <Iyy>0.5</Iyy>
            <Izz>0.5</Izz>
            <Ixy>0.0</Ixy>
            <Ixz>0.0</Ixz>
            <Iyz>0.0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>2</num>
          <location>0.0 0.1198 -0.02</location>
        </parent>
      </link_rigid>
      <link_rigid num="4" name="UR3 forearm">
        <joint type="R_Y" actuated="true" q_initial="0.0" q_min="-3.1416" q_max="3.1416"/>
        <physical>
          <mass>1.26</mass>
          <com_location>0.1633 -0.0035 0.0</com_location>
          <end_location>0.2245 -0.007 0.0</end_location>
          <inertia ref="com">
            <Ixx>0.1</Ixx>
            <Iyy>0.5</Iyy>
            <Izz>0.5</Izz>
            <Ixy>0.0</Ixy>
            <Ixz>0.0</Ixz>
            <Iyz>0.0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>3</num>
          <location>0.255 -0.0925 0.0</location>
        </parent>
      </link_rigid>
      <link_rigid num="5" name="UR3 wrist 1">
        <joint type="R_Y" actuated="true" q_initial="0.0" q_min="-3.1416" q_max="3.1416"/>
        <physical>
          <mass>0.8</mass>
          <com_location>0.0 0.0851 -0.01</com_location>
          <end_location>0.0 0.0792 -0.043</end_location>
          <inertia ref="com">
            <Ixx>0.1</Ixx>
            <Iyy>0.1</Iyy>
            <Izz>0.1</Izz>
            <Ixy>0.0</Ixy>
            <Ixz>0.0</Ixz>
            <Iyz>0.0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>4</num>
          <location>0.2245 -0.007 0.0</location>
        </parent>
      </link_rigid>
      <link_rigid num="6" name="UR3 wrist 2">
        <joint type="R_Z" actuated="true" q_initial="-1.5708" q_min="-3.1416" q_max="3.1416"/>
        <physical>
          <mass>0.8</mass>
          <com_location>0.0 -0.01 -0.04</com_location>
          <end_location>0.0 0.043 -0.0405</end_location>
          <inertia ref="com">
            <Ixx>0.1</Ixx>
            <Iyy>0.1</Iyy>
            <Izz>0.1</Izz>
            <Ixy>0.0</Ixy>
            <Ixz>0.0</Ixz>
            <Iyz>0.0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>5</num>
          <location>0.0 0.0792 -0.043</location>
        </parent>
      </link_rigid>
      <link_rigid num="7" name="UR3 wrist 3">
        <joint type="R_Y" actuated="true" q_initial="0.0" q_min="-3.1416" q_max="3.1416"/>
        <physical>
          <mass>0.35</mass>
          <com_location>0.0 0.0163 0.0</com_location>
          <end_location>0.0 0.0325 0.0</end_location>
          <inertia ref="com">
            <Ixx>0.1</Ixx>
            <Iyy>0.1</Iyy>
            <Izz>0.1</Izz>
            <Ixy>0.0</Ixy>
            <Ixz>0.0</Ixz>
            <Iyz>0.0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>6</num>
          <location>0.0 0.043 -0.0405</location>
        </parent>
      </link_rigid>
    </links>
</bodies_system>