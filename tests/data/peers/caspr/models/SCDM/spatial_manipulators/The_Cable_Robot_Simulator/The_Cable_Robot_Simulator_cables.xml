<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">

<cables default_cable_set="original">
  <cable_set id="original">
    <cable_ideal name="cable 1" attachment_reference="joint">
      <properties>
        <force_min>1000.0</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.8 14.9 7.9</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-1.4 0.5 -0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.8 14.9 0.6</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.8 1.2 0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>11.3 14.6 7.9</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>1.5 0.4 -0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>11.3 14.6 1.2</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>1.0 1.1 0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>11.2 0.6 7.9</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>0.8 -1.3 -0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>11.2 0.5 1.2</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>1.4 -0.6 0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 7" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.42 0.5 8.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-0.9 -1.2 -0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 8" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.42 0.5 0.7</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-1.4 -0.4 0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
  
    <cable_set id="normal">
    <cable_ideal name="cable 1" attachment_reference="joint">
      <properties>
        <force_min>1000.0</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.8 14.9 7.9</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-1.4 0.5 -0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 2" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.8 14.9 0.6</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-1.4 0.5 0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 3" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>11.3 14.6 7.9</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>1.4 0.5 -0.6</location>
        </attachment>
      </attachments>
    </cable_ideal>
    <cable_ideal name="cable 4" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>11.3 14.6 1.2</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>1.4 0.5 0.6</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 5" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>11.2 0.6 7.9</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>1.4 -0.5 -0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 6" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>11.2 0.5 1.2</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>1.4 -0.5 0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 7" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.42 0.5 8.0</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-1.4 -0.5 -0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
	<cable_ideal name="cable 8" attachment_reference="joint">
      <properties>
        <force_min>1000</force_min>
        <force_max>14000</force_max>
      </properties>
      <attachments>
        <attachment>
          <link>0</link>
          <location>0.42 0.5 0.7</location>
        </attachment>
        <attachment>
          <link>1</link>
          <location>-1.4 -0.5 0.7</location>
        </attachment>
      </attachments>
    </cable_ideal>
  </cable_set>
  
</cables>