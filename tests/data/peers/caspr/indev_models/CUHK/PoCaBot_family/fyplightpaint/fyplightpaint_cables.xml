<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">
<cables default_cable_set="original">
<cable_set id="original">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1168 2.7330 2.216</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.036 0.233 0.133</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 2" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0142 2.7450 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.089 0.172 -0.132</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 3" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0142 2.7450 2.295</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.088 0.175 0.140</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 4" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0155 0.039 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.090 -0.175 -0.130</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 5" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0155 0.039 2.225</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.087 -0.175 0.147</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 6" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1225 0.039 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.035 -0.235 -0.135</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 7" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1225 0.039 2.199</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.033 -0.235 0.135</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1168 2.7330 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.035 0.235 -0.135</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    <cable_set id="2F_improved">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1168 2.7330 2.216</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.035 0.235 0.1375</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 2" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0142 2.7450 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.086 0.180 -0.1375</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 3" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0142 2.7450 2.295</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.086 0.180 0.1375</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 4" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0155 0.039 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.086 -0.18 -0.1375</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 5" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0155 0.039 2.225</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.086 -0.18 0.1375</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 6" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1225 0.039 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.035 -0.235 -0.1375</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 7" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1225 0.039 2.199</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.035 -0.235 0.175</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1168 2.7330 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.035 0.235 -0.1375</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
</cables>
