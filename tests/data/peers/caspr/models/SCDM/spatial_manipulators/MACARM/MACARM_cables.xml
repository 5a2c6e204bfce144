<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">
<!-- Template generated XML file for cables in CASPR -->
<cables default_cable_set="original">
  <!-- Use cable set tags for each possible set of cable attachments -->  
  <cable_set id="original">
      <cable_ideal name="1" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>310</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0 0 0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.255 -0.165 -0.025</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="2" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>310</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0 0 2.34</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.255 -0.165 0.025</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="3" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>310</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0 2.34 0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.255 0.165 -0.025</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="4" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>310</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0 2.34 2.34</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.255 0.165 0.025</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="5" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>310</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>2.34 0 0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.255 -0.165 -0.025</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="6" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>310</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>2.34 0 2.34</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.255 -0.165 0.025</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="7" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>310</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>2.34 2.34 0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.255 0.165 -0.025</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="1" attachment_reference="com">
      <properties>
        <force_min>0</force_min>
        <force_max>310</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>2.34 2.34 2.34</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.255 0.165 0.025</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
</cables>
