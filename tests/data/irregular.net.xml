<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="80.00,95.00" convBoundary="0.00,0.00,410.00,225.00" origBoundary="-80.00,-95.00,330.00,130.00" projParameter="!"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" disallow="pedestrian" speed="8.84" length="5.12" shape="75.63,99.80 74.31,100.10 73.62,100.86 73.03,101.90 71.97,103.02"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" disallow="pedestrian" speed="12.45" length="10.34" shape="70.05,100.46 75.63,90.20"/>
        <lane id=":n0_1_1" index="1" disallow="pedestrian" speed="11.58" length="10.34" shape="70.05,100.46 75.63,93.40"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="5.78" length="10.56" shape="196.98,103.43 194.55,101.82 192.76,101.96 191.62,103.84 191.12,107.46"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" disallow="pedestrian" speed="12.45" length="13.20" shape="196.98,103.43 194.39,101.45 191.85,100.36 188.80,99.90 184.71,99.80"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" speed="9.32" length="8.20" shape="196.98,103.43 193.40,99.28 192.47,96.73"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" speed="3.65" length="1.44" shape="196.98,103.43 196.62,102.04"/>
    </edge>
    <edge id=":n1_12" function="internal">
        <lane id=":n1_12_0" index="0" speed="9.32" length="10.95" shape="192.47,96.73 191.87,95.09 192.39,90.88 194.95,86.63"/>
    </edge>
    <edge id=":n1_13" function="internal">
        <lane id=":n1_13_0" index="0" speed="3.65" length="3.23" shape="196.62,102.04 196.86,101.17 197.69,100.85 199.12,101.05"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" speed="7.38" length="11.62" shape="199.85,90.75 197.84,93.74 197.04,96.45 197.47,98.89 199.12,101.05"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" speed="10.95" length="19.18" shape="199.85,90.75 195.95,95.70 193.28,99.94 191.71,103.75 191.12,107.46"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" disallow="pedestrian" speed="11.97" length="15.39" shape="197.40,88.69 194.11,92.15 190.90,94.62 187.76,96.11 184.71,96.60"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" speed="3.65" length="4.67" shape="197.40,88.69 196.02,89.10 195.15,88.89 194.79,88.07 194.95,86.63"/>
    </edge>
    <edge id=":n1_8" function="internal">
        <lane id=":n1_8_0" index="0" disallow="pedestrian" speed="9.66" length="9.85" shape="184.71,90.20 186.34,89.85 188.19,88.79 190.24,87.03 192.51,84.57"/>
    </edge>
    <edge id=":n1_9" function="internal">
        <lane id=":n1_9_0" index="0" disallow="pedestrian" speed="12.45" length="18.85" shape="184.71,90.20 190.24,91.43 193.90,94.37 196.57,97.95 199.12,101.05"/>
    </edge>
    <edge id=":n1_10" function="internal">
        <lane id=":n1_10_0" index="0" disallow="pedestrian" speed="8.63" length="6.78" shape="184.71,93.40 187.72,94.28 189.79,96.91 189.86,97.19"/>
    </edge>
    <edge id=":n1_11" function="internal">
        <lane id=":n1_11_0" index="0" disallow="pedestrian" speed="3.65" length="2.34" shape="184.71,93.40 185.91,94.20 186.31,95.00"/>
    </edge>
    <edge id=":n1_14" function="internal">
        <lane id=":n1_14_0" index="0" disallow="pedestrian" speed="8.63" length="10.40" shape="189.86,97.19 190.92,101.31 191.12,107.46"/>
    </edge>
    <edge id=":n1_15" function="internal">
        <lane id=":n1_15_0" index="0" disallow="pedestrian" speed="3.65" length="2.34" shape="186.31,95.00 185.91,95.80 184.71,96.60"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="12.45" length="8.40" shape="304.78,133.52 302.44,133.73 300.80,133.06 299.12,132.27 296.71,132.17"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" speed="12.45" length="8.05" shape="296.18,129.01 298.19,127.69 298.60,125.40 298.97,122.99 300.90,121.32"/>
        <lane id=":n2_1_1" index="1" speed="12.45" length="8.05" shape="296.18,129.01 298.11,128.19 299.07,126.88 300.01,125.48 301.87,124.37"/>
        <lane id=":n2_1_2" index="2" speed="12.45" length="8.05" shape="296.18,129.01 298.19,128.67 299.55,128.39 300.90,128.03 302.84,127.42"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="9.67" length="25.26" shape="403.55,81.66 407.34,88.63 408.93,94.60 407.47,99.31 402.15,102.53"/>
        <lane id=":n4_0_1" index="1" speed="8.98" length="21.60" shape="403.55,81.66 406.74,88.12 407.41,93.24 405.56,97.03 401.18,99.48"/>
    </edge>
    <edge id=":n4_2" function="internal">
        <lane id=":n4_2_0" index="0" speed="6.03" length="9.07" shape="398.27,90.34 400.60,89.21 401.80,87.67 401.88,85.72 400.84,83.36"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="6.76" length="5.82" shape="277.45,2.86 275.95,2.79 274.58,3.08 273.35,3.75 272.25,4.78"/>
        <lane id=":n5_0_1" index="1" speed="7.72" length="7.77" shape="277.45,2.86 274.42,2.43 272.13,2.26 270.59,2.36 269.80,2.72"/>
    </edge>
    <edge id=":n5_2" function="internal">
        <lane id=":n5_2_0" index="0" speed="9.91" length="13.20" shape="264.91,-1.40 266.02,-1.68 268.57,-1.59 272.56,-1.13 277.98,-0.29"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="3.65" length="4.67" shape="0.96,156.28 -0.48,156.36 -1.28,155.96 -1.44,155.08 -0.96,153.72"/>
    </edge>

    <edge id="e01" from="n0" to="n1" priority="-1">
        <lane id="e01_0" index="0" allow="pedestrian" speed="13.89" length="109.07" width="2.00" shape="75.63,87.60 184.71,87.60"/>
        <lane id="e01_1" index="1" disallow="pedestrian" speed="13.89" length="109.07" shape="75.63,90.20 184.71,90.20"/>
        <lane id="e01_2" index="2" disallow="pedestrian" speed="13.89" length="109.07" shape="75.63,93.40 184.71,93.40"/>
    </edge>
    <edge id="e06" from="n0" to="n6" priority="-1">
        <lane id="e06_0" index="0" speed="11.00" length="88.77" shape="71.97,103.02 0.96,156.28"/>
    </edge>
    <edge id="e10" from="n1" to="n0" priority="-1">
        <lane id="e10_0" index="0" allow="pedestrian" speed="13.89" length="109.07" width="2.00" shape="184.71,102.40 75.63,102.40"/>
        <lane id="e10_1" index="1" disallow="pedestrian" speed="13.89" length="109.07" shape="184.71,99.80 75.63,99.80"/>
        <lane id="e10_2" index="2" disallow="pedestrian" speed="13.89" length="109.07" shape="184.71,96.60 75.63,96.60"/>
    </edge>
    <edge id="e12" from="n1" to="n2" priority="-1" shape="190.00,95.00 240.00,140.00 300.00,130.00">
        <lane id="e12_0" index="0" speed="11.00" length="112.12" shape="199.12,101.05 240.50,138.30 296.18,129.01"/>
    </edge>
    <edge id="e13" from="n1" to="n3" priority="-1">
        <lane id="e13_0" index="0" speed="8.00" length="117.69" shape="191.12,107.46 186.60,225.06"/>
    </edge>
    <edge id="e15" from="n1" to="n5" priority="-1">
        <lane id="e15_0" index="0" speed="13.89" length="112.40" shape="192.51,84.57 264.91,-1.40"/>
        <lane id="e15_1" index="1" speed="13.89" length="112.40" shape="194.95,86.63 267.35,0.66"/>
    </edge>
    <edge id="e21" from="n2" to="n1" priority="-1" shape="300.00,130.00 240.00,140.00 190.00,95.00">
        <lane id="e21_0" index="0" speed="11.00" length="115.20" shape="296.71,132.17 239.50,141.70 196.98,103.43"/>
    </edge>
    <edge id="e24" from="n2" to="n4" priority="-1">
        <lane id="e24_0" index="0" speed="13.89" length="102.18" shape="300.90,121.32 398.27,90.34"/>
        <lane id="e24_1" index="1" speed="13.89" length="102.18" shape="301.87,124.37 399.24,93.39"/>
        <lane id="e24_2" index="2" speed="13.89" length="102.18" shape="302.84,127.42 400.21,96.43"/>
    </edge>
    <edge id="e42" from="n4" to="n2" priority="-1">
        <lane id="e42_0" index="0" speed="13.89" length="102.18" shape="402.15,102.53 304.78,133.52"/>
        <lane id="e42_1" index="1" speed="13.89" length="102.18" shape="401.18,99.48 303.81,130.47"/>
    </edge>
    <edge id="e45" from="n4" to="n5" priority="-1" shape="410.00,95.00 360.00,15.00 270.00,0.00">
        <lane id="e45_0" index="0" speed="11.00" length="161.59" shape="400.84,83.36 359.03,16.46 277.45,2.86"/>
    </edge>
    <edge id="e51" from="n5" to="n1" priority="-1">
        <lane id="e51_0" index="0" speed="13.89" length="112.40" shape="272.25,4.78 199.85,90.75"/>
        <lane id="e51_1" index="1" speed="13.89" length="112.40" shape="269.80,2.72 197.40,88.69"/>
    </edge>
    <edge id="e54" from="n5" to="n4" priority="-1" shape="270.00,0.00 360.00,15.00 410.00,95.00">
        <lane id="e54_0" index="0" speed="11.00" length="164.47" shape="277.98,-0.29 360.97,13.54 403.55,81.66"/>
    </edge>
    <edge id="e60" from="n6" to="n0" priority="-1">
        <lane id="e60_0" index="0" speed="11.00" length="88.77" shape="-0.96,153.72 70.05,100.46"/>
    </edge>

    <junction id="n0" type="priority" x="80.00" y="95.00" incLanes="e10_0 e10_1 e10_2 e60_0" intLanes=":n0_0_0 :n0_1_0 :n0_1_1" shape="75.63,103.40 75.63,86.60 73.08,87.24 72.05,88.92 71.83,91.29 71.73,94.03 71.05,96.77 69.09,99.18 72.93,104.30 73.82,103.69 74.18,103.53 74.55,103.44 75.02,103.41">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="190.00" y="95.00" incLanes="e21_0 e51_0 e51_1 e01_0 e01_1 e01_2" intLanes=":n1_0_0 :n1_1_0 :n1_12_0 :n1_13_0 :n1_4_0 :n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0 :n1_9_0 :n1_14_0 :n1_15_0" shape="195.91,104.62 200.19,99.87 198.79,97.62 198.73,96.33 199.09,94.93 199.87,93.41 201.07,91.79 191.28,83.54 189.41,85.24 188.35,85.84 187.22,86.26 186.00,86.52 184.71,86.60 184.71,103.40 187.45,103.84 188.40,104.40 189.06,105.18 189.43,106.18 189.52,107.40 192.72,107.52 193.17,104.72 193.62,104.01 194.23,103.76 194.99,103.96">
        <request index="0"  response="000000000000" foes="010000100000" cont="0"/>
        <request index="1"  response="000000000000" foes="010000100000" cont="0"/>
        <request index="2"  response="001000000000" foes="001011100000" cont="1"/>
        <request index="3"  response="001000010000" foes="001000010000" cont="1"/>
        <request index="4"  response="001000000000" foes="001000001000" cont="0"/>
        <request index="5"  response="011000000111" foes="011000000111" cont="0"/>
        <request index="6"  response="011000000100" foes="111000000100" cont="0"/>
        <request index="7"  response="000000000100" foes="000000000100" cont="0"/>
        <request index="8"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000011" foes="000001100011" cont="1"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="n2" type="priority" x="300.00" y="130.00" incLanes="e42_0 e42_1 e12_0" intLanes=":n2_0_0 :n2_1_0 :n2_1_1 :n2_1_2" shape="305.27,135.04 300.42,119.79 295.92,127.44 296.97,133.75 300.07,134.06 301.17,134.61 302.26,135.12 303.55,135.34">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n3" type="dead_end" x="185.00" y="225.00" incLanes="e13_0" intLanes="" shape="188.20,225.12 185.00,225.00"/>
    <junction id="n4" type="priority" x="410.00" y="95.00" incLanes="e54_0 e24_0 e24_1 e24_2" intLanes=":n4_0_0 :n4_0_1 :n4_2_0" shape="404.91,80.81 399.48,84.21 400.23,86.23 400.12,87.05 399.67,87.76 398.89,88.35 397.79,88.81 402.64,104.06 406.59,102.17 409.12,99.49 410.21,96.02 409.87,91.75 408.11,86.68">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="270.00" y="0.00" incLanes="e45_0 e15_0 e15_1" intLanes=":n5_0_0 :n5_0_1 :n5_2_0" shape="277.19,4.44 278.24,-1.87 274.18,-2.50 270.77,-2.91 268.01,-3.11 265.91,-3.10 264.47,-2.87 263.68,-2.43 273.47,5.81 274.54,4.88 275.14,4.60 275.78,4.43 276.46,4.38">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="0.00" y="155.00" incLanes="e06_0" intLanes=":n6_0_0" shape="0.00,155.00 1.92,157.56 0.00,155.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":n1_12_0" type="internal" x="192.47" y="96.73" incLanes=":n1_2_0 e01_1" intLanes=":n1_5_0 :n1_6_0 :n1_7_0 :n1_8_0 :n1_9_0"/>
    <junction id=":n1_13_0" type="internal" x="196.62" y="102.04" incLanes=":n1_3_0 e01_1 e51_0" intLanes=":n1_4_0 :n1_9_0"/>
    <junction id=":n1_14_0" type="internal" x="189.86" y="97.19" incLanes=":n1_10_0 e21_0" intLanes=":n1_0_0 :n1_1_0 :n1_5_0 :n1_6_0"/>
    <junction id=":n1_15_0" type="internal" x="186.31" y="95.00" incLanes=":n1_11_0 e21_0 e51_1" intLanes=":n1_1_0 :n1_6_0"/>

    <connection from="e01" to="e15" fromLane="1" toLane="0" via=":n1_8_0" dir="r" state="M"/>
    <connection from="e01" to="e12" fromLane="1" toLane="0" via=":n1_9_0" dir="s" state="M"/>
    <connection from="e01" to="e13" fromLane="2" toLane="0" via=":n1_10_0" dir="l" state="m"/>
    <connection from="e01" to="e10" fromLane="2" toLane="2" via=":n1_11_0" dir="t" state="m"/>
    <connection from="e06" to="e60" fromLane="0" toLane="0" via=":n6_0_0" dir="t" state="M"/>
    <connection from="e10" to="e06" fromLane="1" toLane="0" via=":n0_0_0" dir="s" state="M"/>
    <connection from="e12" to="e24" fromLane="0" toLane="0" via=":n2_1_0" dir="s" state="M"/>
    <connection from="e12" to="e24" fromLane="0" toLane="1" via=":n2_1_1" dir="s" state="M"/>
    <connection from="e12" to="e24" fromLane="0" toLane="2" via=":n2_1_2" dir="s" state="M"/>
    <connection from="e15" to="e54" fromLane="0" toLane="0" via=":n5_2_0" dir="l" state="M"/>
    <connection from="e21" to="e13" fromLane="0" toLane="0" via=":n1_0_0" dir="r" state="M"/>
    <connection from="e21" to="e10" fromLane="0" toLane="1" via=":n1_1_0" dir="s" state="M"/>
    <connection from="e21" to="e15" fromLane="0" toLane="1" via=":n1_2_0" dir="l" state="m"/>
    <connection from="e21" to="e12" fromLane="0" toLane="0" via=":n1_3_0" dir="t" state="m"/>
    <connection from="e24" to="e45" fromLane="0" toLane="0" via=":n4_2_0" dir="r" state="M"/>
    <connection from="e42" to="e21" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="e45" to="e51" fromLane="0" toLane="0" via=":n5_0_0" dir="r" state="M"/>
    <connection from="e45" to="e51" fromLane="0" toLane="1" via=":n5_0_1" dir="r" state="M"/>
    <connection from="e51" to="e12" fromLane="0" toLane="0" via=":n1_4_0" dir="r" state="m"/>
    <connection from="e51" to="e13" fromLane="0" toLane="0" via=":n1_5_0" dir="s" state="m"/>
    <connection from="e51" to="e10" fromLane="1" toLane="2" via=":n1_6_0" dir="l" state="m"/>
    <connection from="e51" to="e15" fromLane="1" toLane="1" via=":n1_7_0" dir="t" state="m"/>
    <connection from="e54" to="e42" fromLane="0" toLane="0" via=":n4_0_0" dir="l" state="M"/>
    <connection from="e54" to="e42" fromLane="0" toLane="1" via=":n4_0_1" dir="l" state="M"/>
    <connection from="e60" to="e01" fromLane="0" toLane="1" via=":n0_1_0" dir="s" state="M"/>
    <connection from="e60" to="e01" fromLane="0" toLane="2" via=":n0_1_1" dir="s" state="M"/>

    <connection from=":n0_0" to="e06" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_1" to="e01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n0_1" to="e01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n1_0" to="e13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1" to="e10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_2" to="e15" fromLane="0" toLane="1" via=":n1_12_0" dir="l" state="m"/>
    <connection from=":n1_12" to="e15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_3" to="e12" fromLane="0" toLane="0" via=":n1_13_0" dir="t" state="m"/>
    <connection from=":n1_13" to="e12" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_4" to="e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_5" to="e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_6" to="e10" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":n1_7" to="e15" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n1_8" to="e15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_9" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_10" to="e13" fromLane="0" toLane="0" via=":n1_14_0" dir="l" state="m"/>
    <connection from=":n1_14" to="e13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_11" to="e10" fromLane="0" toLane="2" via=":n1_15_0" dir="t" state="m"/>
    <connection from=":n1_15" to="e10" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":n2_0" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1" to="e24" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1" to="e24" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n4_0" to="e42" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_0" to="e42" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":n4_2" to="e45" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_0" to="e51" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_0" to="e51" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":n5_2" to="e54" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n6_0" to="e60" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
