<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">

<cables default_cable_set="original">
  <cable_set id="original">
    <cable_ideal name="cable 1" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>1000</force_max>
        <diameter>0.03</diameter>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 -0.10 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
        <diameter>0.03</diameter>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 0.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 -0.10 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>1000</force_max>
        <diameter>0.03</diameter>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 0.10 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
        <diameter>0.03</diameter>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.0 1.0 1.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 0.10 0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
        <diameter>0.03</diameter>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.5 0.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.0 -0.10 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
        <diameter>0.03</diameter>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>1.0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.15 0.10 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 7" attachment_reference="joint">
      <properties>
        <force_min>0.0</force_min>
        <force_max>5000</force_max>
        <diameter>0.03</diameter>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0 1.0 0.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.15 0.10 -0.05</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>