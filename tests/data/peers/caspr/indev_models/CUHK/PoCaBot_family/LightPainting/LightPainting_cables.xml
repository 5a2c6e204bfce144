<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">
<cables default_cable_set="ipad_4423">
     <cable_set id="ipad_4423">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.06 3.933 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0675 0.01 -0.12</location>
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
                    <location>3.937 3.932 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.1675 0.01 0.12</location>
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
                    <location>3.940 3.938 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0675 0.01 -0.12</location>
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
                    <location>3.942 0.06329 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.1675 -0.01 0.12</location>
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
                    <location>3.941 0.064 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0675 -0.01 -0.12</location>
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
                    <location>0.060 0.062 0.12</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.1675 -0.01 -0.08</location>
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
                    <location>0.060 0.064 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0675 -0.01 -0.12</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.060 3.9324 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.1675 0.01 0.12</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    <cable_set id="city_demo_ipad">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.083 4.001 2.998</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0675 0.01 -0.12</location>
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
                    <location>4.122 3.969 0.111</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.1675 0.01 0.12</location>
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
                    <location>3.998 4.004 3.003</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0675 0.01 -0.12</location>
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
                    <location>4.124 0.076 0.112</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.1675 -0.01 0.12</location>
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
                    <location>4.001 0.079 3.004</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0675 -0.01 -0.12</location>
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
                    <location>-0.06 0.07 0.11</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.1675 -0.01 0.08</location>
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
                    <location>0.085 0.078 2.783</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0675 -0.01 -0.12</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.042 4.005 0.114</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.1675 0.01 0.12</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    <cable_set id="city_demo_canvas">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.06 3.933 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0675 0.01 -0.12</location>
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
                    <location>3.937 3.932 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.1675 0.01 0.12</location>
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
                    <location>3.940 3.938 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0675 0.01 -0.12</location>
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
                    <location>3.942 0.06329 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.1675 -0.01 0.12</location>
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
                    <location>3.941 0.064 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0675 -0.01 -0.12</location>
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
                    <location>0.060 0.062 0.12</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.1675 -0.01 -0.08</location>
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
                    <location>0.060 0.064 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0675 -0.01 -0.12</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.060 3.9324 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.1675 0.01 0.12</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
</cables>