<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../templates/cables.dtd">

<cables default_cable_set="basic_7_cables">
  <cable_set id="basic_7_cables">
    <cable_ideal name="cable 1" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 -0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 -0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.5 0.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.0 -0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 7" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
  <cable_set id="alternative_7_cables">
    <cable_ideal name="cable 1" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>9999999999</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 -0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>9999999999</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 -0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>9999999999</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>9999999999</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>9999999999</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 0.5 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 0.0 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>9999999999</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 -0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 7" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>9999999999</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
  <cable_set id="basic_8_cables">
    <cable_ideal name="cable 1" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 -0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 -0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 0.1 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 7" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 -0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 8" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 -0.1 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
   <cable_set id="cross_8_cables">
    <cable_ideal name="cable 1" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.05 -0.025 -0.1</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.05 -0.025 -0.1</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.05 0.025 -0.1</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.05 0.025 -0.1</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.025 0.05 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.025 0.05 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 7" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 0.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.025 -0.05 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 8" attachment_reference="com">
      <properties>
        <force_min>5.0</force_min>
        <force_max>300</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.025 -0.05 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>