<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">

<cables default_cable_set="original">
  <cable_set id="original">
    <cable_ideal name="Cable 1" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.060 0.045 -0.100</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.015 0.015 0.180</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 2" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.060 0.080 -0.050</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.015 0.015 0.195</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 3" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.060 0.082 0.010</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.015 0.025 0.050</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 4" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.015 0.045 0.038</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0 0.025 -0.110</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 5" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.050 0 0.040</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.015 0.025 0.050</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 6" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.015 -0.045 0.005</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.015 0.025 0.050</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 7" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.060 -0.080 0.01</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.015 -0.015 0.195</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 8" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.060 -0.082 -0.050</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.015 -0.015 0.185</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="Cable 9" attachment_reference="com">
      <properties>
        <force_min>0.1</force_min>
        <force_max>1000</force_max>
        <force_error>1500</force_error>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>-0.060 -0.055 -0.100</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.015 -0.015 0.175</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>