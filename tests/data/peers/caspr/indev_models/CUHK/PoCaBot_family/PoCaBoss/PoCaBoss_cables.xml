<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">
<!-- Template generated XML file for cables in CASPR -->
<cables default_cable_set="aluminium_frame">
    <cable_set id="aluminium_frame">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.080 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.061 0.127 0.02</location>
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
                    <location>3.923 3.923 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.061 0.127 -0.02</location>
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
                    <location>3.923 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.061 0.127 0.02</location>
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
                    <location>3.922 0.077 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.061 -0.127 -0.02</location>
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
                    <location>3.922 0.077 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.061 -0.127 0.02</location>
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
                    <location>0.08 0.075 0.109</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.061 -0.127 -0.02</location>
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
                    <location>0.08 0.075 2.287</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.061 -0.127 0.02</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>s
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.080 3.923 0.105</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.061 0.127 -0.02</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
</cables>
