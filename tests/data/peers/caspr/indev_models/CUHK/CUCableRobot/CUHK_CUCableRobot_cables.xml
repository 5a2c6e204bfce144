<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../templates/cables.dtd">

<cables default_cable_set="calibration_frame">
  <cable_set id="calibration_frame">
    <cable_ideal name="X" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 2.197 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>-0.1825 0.1475 0.140</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Y" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 2.197 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.1825 0.1475 -0.140</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Z" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 2.197 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.1825 0.1475 0.140</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="A" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 0.083 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.1825 -0.1475 -0.140</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="B" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 0.083 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.1825 -0.1475 0.140</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="C" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 0.083 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>-0.1825 -0.1475 -0.140</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="U" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 0.083 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>-0.1825 -0.1475 0.140</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="V" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 2.197 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>-0.1825 0.1475 -0.140</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
  <cable_set id="calibration_point">
    <cable_ideal name="X" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 2.197 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Y" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 2.197 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Z" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 2.197 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="A" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 0.083 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="B" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 0.083 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="C" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 0.083 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="U" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 0.083 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="V" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 2.197 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>  
  <cable_set id="H_frame">
	<cable_ideal name="X" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 2.197 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>-0.200 0.160 0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Y" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 2.197 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.200 0.160 -0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Z" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 2.197 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.200 0.160 0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="A" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 0.083 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.200 -0.160 -0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="B" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>2.197 0.083 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>0.200 -0.160 0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="C" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 0.083 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>-0.200 -0.160 -0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="U" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 0.083 1.905</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>-0.200 -0.160 0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="V" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>2000</force_max>
      </properties>
      <attachments>
        <base_rotating_pulley>
          <fixed_location>0.083 2.197 0.095</fixed_location>
          <pulley_radius>0.045</pulley_radius>
          <cable_entry_vector>0 0 -1</cable_entry_vector>
        </base_rotating_pulley>
        <attachment>
          <link>1</link>
          <location>-0.200 0.160 -0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
  <cable_set id="CUcablerobotWfoutPulley">
	<cable_ideal name="X" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.083 2.197 1.90</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.200 0.160 0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Y" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>2.197 2.197 0.095</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.200 0.160 -0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="Z" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>2.197 2.197 1.905</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.200 0.160 0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="A" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>2.197 0.083 0.095</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.200 -0.160 -0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="B" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>2.197 0.083 1.905</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.200 -0.160 0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="C" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.083 0.083 0.095</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.200 -0.160 -0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="U" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.083 0.083 1.905</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.200 -0.160 0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="V" attachment_reference="joint">
      <properties>
        <force_min>1</force_min>
        <force_max>500</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.083 2.197 0.095</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.200 0.160 -0.07</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>
