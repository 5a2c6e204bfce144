<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">
<cables default_cable_set="box_endeffector_frame4by4by23_improvedjoint_middle">
    <cable_set id="box_endeffector_frame4by4by23_improvedjoint_middle">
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
                    <location>-0.115 0.115 -0.0655</location>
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
                    <location>0.0615 0.115 0.0655</location>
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
                    <location>0.115 0.115 -0.0655</location>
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
                    <location>0.0615 -0.115 0.0655</location>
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
                    <location>0.115 -0.115 -0.0655</location>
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
                    <location>-0.0615 -0.115 0.0655</location>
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
                    <location>-0.115 -0.115 -0.0655</location>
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
                    <location>-0.0615 0.115 0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
    
    
    <cable_set id="expo_model">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.051 1.940 1.632</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.1135 0.1135 -0.0625</location>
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
                    <location>1.930 1.94 0.07</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06 0.115 0.0625</location>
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
                    <location>1.953 1.939 1.632</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.1135 0.1135 -0.0625</location>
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
                    <location>1.934 0.059 0.07</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06 -0.115 0.0625</location>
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
                    <location>1.955 0.066 1.632</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.1135 -0.1135 -0.0625</location>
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
                    <location>0.072 0.058 0.07</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06 -0.115 0.0625</location>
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
                    <location>0.055 0.062 1.631</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.1135 -0.1135 -0.0625</location>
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
                    <location>0.072 1.932 0.07</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06 0.115 0.0625</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
    
    <cable_set id="darwin_model">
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
                    <location>-0.115 0.115 -0.0655</location>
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
                    <location>0.0615 0.115 0.0655</location>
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
                    <location>0.115 0.115 -0.0655</location>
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
                    <location>0.0615 -0.115 0.0655</location>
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
                    <location>0.115 -0.115 -0.0655</location>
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
                    <location>0.060 0.062 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.0615 -0.115 0.0655</location>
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
                    <location>-0.115 -0.115 -0.0655</location>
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
                    <location>-0.0615 0.115 0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 9" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>2.00 3.935 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 0.115 0.0625</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 10" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>3.9405 2.000 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.115 0 0.0625</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 11" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>2.000 0.064 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.000 -0.115 0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 12" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>30</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.072 2.000 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.115 0.000 0.0625</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
    
    <cable_set id="point_mass">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>50</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.06 3.933 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0 0 0</location>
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
                    <location>3.937 3.932 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0 0 0</location>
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
                    <location>3.940 3.938 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0 0 0</location>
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
                    <location>3.942 0.06329 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0 0 0</location>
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
                    <location>3.941 0.064 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0 0 0</location>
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
                    <location>0.060 0.062 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0 0 0</location>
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
                    <location>0.060 0.064 2.3</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0 0 0</location>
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
                    <location>0.060 3.9324 0.08</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0 0 0</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
    <cable_set id="labtest_1F">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>999</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1168 2.7330 2.216</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.115 0.115 -0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 2" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>999</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0142 2.7450 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.115 0.0615 0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 3" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>999</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0142 2.7450 2.295</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.115 0.115 -0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 4" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>999</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0155 0.039 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.115 -0.0615 0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 5" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>999</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0155 0.039 2.225</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.115 -0.115 -0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 6" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>999</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1225 0.039 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.115 -0.0615 0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 7" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>999</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1225 0.039 2.199</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.115 -0.115 -0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>
                <force_min>0</force_min>
                <force_max>999</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1168 2.7330 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.115 0.0615 0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    
</cables>