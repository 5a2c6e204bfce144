<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE cables SYSTEM "../../../../templates/cables.dtd">
<cables default_cable_set="AEI_demo">
    <cable_set id="AEI_demo">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.064 0.641 2.028</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 2" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>1.925 0.5170 0.094</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 3" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>1.921 0.642 2.042</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 4" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>1.927 0.084 0.094</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 -0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 5" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>1.932 -0.042 2.027</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 -0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 6" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.076 0.0835 0.096</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 -0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 7" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.073 -0.042 2.03</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 -0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.075 0.5165 0.094</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    <cable_set id="AEI_demo_90">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.072 0.642 2.021</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 2" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>1.9199 0.52 0.092</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 3" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>1.921 0.642 2.02</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 4" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>1.921 0.084 0.095</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 -0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 5" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>1.923 -0.042 2.017</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 -0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 6" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.076 0.081 0.098</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 -0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 7" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.075 -0.042 2.023</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 -0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>0.076 0.523 0.096</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    <cable_set id="AEI_demo_90_AB1">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1168 2.7330 2.216</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 2" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0142 2.7450 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 3" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0142 2.7450 2.295</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 4" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0155 0.039 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 -0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 5" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>4.0155 0.039 2.225</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>0.06221 -0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 6" attachment_reference="joint">
            <properties>
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1225 0.039 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 -0.047215 0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 7" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1225 0.039 2.199</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 -0.047215 -0.018</location>
                </attachment>
            </attachments>
        </cable_ideal>
        <cable_ideal name="cable 8" attachment_reference="joint">
            <properties>s
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
            </properties>
            <attachments>
                <attachment>
                    <link>0</link>
                    <location>-0.1168 2.7330 0.136</location>
                </attachment>
                <attachment>
                    <link>1</link>
                    <location>-0.06221 0.047215 0.018</location>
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
                    <location>-0.115 -0.115 -0.0655</location>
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
                    <location>-0.115 0.0615 0.0655</location>
                </attachment>
            </attachments>
        </cable_ideal>
    </cable_set>
    <cable_set id="demo_AB1">
        <cable_ideal name="cable 1" attachment_reference="joint">
            <properties>
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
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
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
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
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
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
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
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
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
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
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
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
                <force_min>10.0</force_min>
                <force_max>100.0</force_max>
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
                <force_min>1.0</force_min>
                <force_max>100.0</force_max>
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
    
</cables>