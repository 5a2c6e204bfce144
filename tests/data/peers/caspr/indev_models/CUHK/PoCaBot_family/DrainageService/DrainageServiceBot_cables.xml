<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">

<cables default_cable_set="ds_labtest">
    <cable_set id="ds_labtest_normal">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.080 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0175 0.0175 0.140</location>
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
                    <location>3.923 3.923 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0175 0.0175 0.870</location>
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
                    <location>3.923 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0175 0.0175 0.140</location>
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
                    <location>3.922 0.077 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0175 -0.0175 0.870</location>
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
                    <location>3.922 0.077 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0175 -0.0175 0.140</location>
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
                    <location>0.08 0.075 0.109</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0175 -0.0175 0.870</location>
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
                    <location>0.08 0.075 2.287</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0175 -0.0175 0.140</location>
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
                    <location>0.080 3.923 0.105</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0175 0.0175 0.870</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
    
    
    <cable_set id="ds_labtest">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.080 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 -0.500</location>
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
                    <location>3.923 3.923 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 -0.500</location>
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
                    <location>3.923 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 0.500</location>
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
                    <location>3.922 0.077 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 -0.500</location>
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
                    <location>3.922 0.077 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 0.500</location>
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
                    <location>0.08 0.075 0.109</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 0.500</location>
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
                    <location>0.08 0.075 2.287</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 -0.500</location>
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
                    <location>0.080 3.923 0.105</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 0.500</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
    
    
    <cable_set id="ds_labtest_lower">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.080 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 -0.500</location>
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
                    <location>3.923 3.923 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 -0.500</location>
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
                    <location>3.923 3.923 0.500</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 0.500</location>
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
                    <location>3.922 0.077 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 -0.500</location>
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
                    <location>3.922 0.077 0.500</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 0.500</location>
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
                    <location>0.08 0.075 0.109</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 0.500</location>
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
                    <location>0.08 0.075 2.287</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 -0.500</location>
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
                    <location>0.080 3.923 0.105</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.000 0.500</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
    
    
    <cable_set id="ds_labtest_high_torque">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.080 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0175 0.0175 0.870</location>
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
                    <location>3.923 3.923 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0175 0.0175 0.114</location>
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
                    <location>3.923 3.923 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0175 0.0175 0.870</location>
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
                    <location>3.922 0.077 0.103</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0175 -0.0175 0.114</location>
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
                    <location>3.922 0.077 2.29</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0175 -0.0175 0.870</location>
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
                    <location>0.08 0.075 0.109</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0175 -0.0175 0.114</location>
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
                    <location>0.08 0.075 2.287</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0175 -0.0175 0.870</location>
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
                    <location>0.080 3.923 0.105</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.0175 0.0175 0.114</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
    
    <cable_set id="labtest_1F">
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
                    <location>-0.0175 0.0175 0.140</location>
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
                    <location>0.0175 0.0175 0.870</location>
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
                    <location>0.0175 0.0175 0.140</location>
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
                    <location>0.0175 -0.0175 0.870</location>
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
                    <location>0.0175 -0.0175 0.140</location>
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
                    <location>-0.0175 -0.0175 0.870</location>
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
                    <location>-0.0175 -0.0175 0.140</location>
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
                    <location>-0.0175 0.0175 0.870</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
</cables>
