<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">

<cables default_cable_set="original">
  <cable_set id="original">
    <cable_ideal name="cable 1" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.7400 -0.6790 0.0000</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.0400 0.0000 0.0350</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.7340 -0.6425 0.0975</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.0400 0.0000 0.0350</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.7400 -0.6790 1.0070</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.0375 -0.0375 -0.0350</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.7400 -0.6790 1.0070</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.0375 -0.0375 -0.0350</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.7340 0.6425 0.0975</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.0400 -0.0000 0.0350</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.7400 0.6790 0.0000</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.0400 -0.0000 0.0350</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 7" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.7400 0.6790 1.0070</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.0375 0.0375 -0.0350</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 8" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.7400 0.6790 1.0070</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.0375 0.0375 -0.0350</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 9" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.0090 -0.6320 0.8110</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.0000 -0.0450 0.0385</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 10" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0090 0.6320 0.8110</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.0000 0.0450 0.0385</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>