<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">
<!-- Template generated XML file for cables in CASPR -->
<cables default_cable_set="original">
  <!-- Use cable set tags for each possible set of cable attachments -->  
  <cable_set id="original">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.05 0.494 0.616</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0325 0.0325 -0.0250</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 2" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.794 0.494 0.193</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0325 0.0325 0.0250</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 3" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.794 0.494 0.616</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0325 0.0325 -0.0250</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 4" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.794 0.045 0.193</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0325 -0.0325 0.0250</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 5" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.794 0.045 0.616</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0325 -0.0325 -0.0250</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 6" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.05 0.045 0.194</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0325 -0.0325 0.0250</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 7" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.05 0.045 0.616</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0325 -0.0325 -0.0250</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.05 0.494 0.194</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0325 0.0325 0.0250</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
</cables>
