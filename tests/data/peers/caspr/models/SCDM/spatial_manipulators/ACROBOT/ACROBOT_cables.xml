<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">

<cables default_cable_set="original">
  <cable_set id="original">
    <cable_ideal name="cable 1" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.095 0.040 1.165</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.306 0.000 0.137</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.045 0.100 1.165</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.000 0.327 0.013</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.045 1.040 1.165</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.000 0.025 0.137</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.095 1.095 1.165</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.302 0.354 0.011</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.035 1.095 1.165</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.013 0.354 0.138</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.085 1.040 1.165</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.329 0.025 0.012</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 7" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.090 0.095 1.165</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.328 0.332 0.137</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 8" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>80</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.035 0.045 1.165</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.028 0.000 0.012</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>
