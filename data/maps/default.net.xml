<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,600.00,600.00" origBoundary="0.00,0.00,600.00,600.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,110.40 94.85,107.95 93.80,106.20 92.05,105.15 89.60,104.80"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,110.40 95.20,89.60"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,110.40 98.40,89.60"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,110.40 99.11,105.44"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,105.44 99.15,105.15 101.40,101.40 105.15,99.15 110.40,98.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,104.80 107.95,105.15 106.20,106.20 105.15,107.95 104.80,110.40"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,104.80 89.60,104.80"/>
        <lane id=":A0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,101.60 89.60,101.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="110.40,101.60 105.15,100.85 101.40,98.60 99.15,94.85 98.40,89.60"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,89.60 105.15,92.05 106.20,93.80 107.95,94.85 110.40,95.20"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,89.60 104.80,110.40"/>
        <lane id=":A0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,89.60 101.60,110.40"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,89.60 100.89,94.56"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,94.56 100.85,94.85 98.60,98.60 94.85,100.85 89.60,101.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,95.20 92.05,94.85 93.80,93.80 94.85,92.05 95.20,89.60"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,95.20 110.40,95.20"/>
        <lane id=":A0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,98.40 110.40,98.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="89.60,98.40 94.85,99.15 98.60,101.40 100.85,105.15 101.60,110.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,210.40 94.85,207.95 93.80,206.20 92.05,205.15 89.60,204.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,210.40 95.20,189.60"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,210.40 98.40,189.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,210.40 99.11,205.44"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,205.44 99.15,205.15 101.40,201.40 105.15,199.15 110.40,198.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,204.80 107.95,205.15 106.20,206.20 105.15,207.95 104.80,210.40"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,204.80 89.60,204.80"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,201.60 89.60,201.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="110.40,201.60 105.15,200.85 101.40,198.60 99.15,194.85 98.40,189.60"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,189.60 105.15,192.05 106.20,193.80 107.95,194.85 110.40,195.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,189.60 104.80,210.40"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,189.60 101.60,210.40"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,189.60 100.89,194.56"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,194.56 100.85,194.85 98.60,198.60 94.85,200.85 89.60,201.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,195.20 92.05,194.85 93.80,193.80 94.85,192.05 95.20,189.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,195.20 110.40,195.20"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,198.40 110.40,198.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="89.60,198.40 94.85,199.15 98.60,201.40 100.85,205.15 101.60,210.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,310.40 94.85,307.95 93.80,306.20 92.05,305.15 89.60,304.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,310.40 95.20,289.60"/>
        <lane id=":A2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,310.40 98.40,289.60"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,310.40 99.11,305.44"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,305.44 99.15,305.15 101.40,301.40 105.15,299.15 110.40,298.40"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,304.80 107.95,305.15 106.20,306.20 105.15,307.95 104.80,310.40"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,304.80 89.60,304.80"/>
        <lane id=":A2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,301.60 89.60,301.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="110.40,301.60 105.15,300.85 101.40,298.60 99.15,294.85 98.40,289.60"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,289.60 105.15,292.05 106.20,293.80 107.95,294.85 110.40,295.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,289.60 104.80,310.40"/>
        <lane id=":A2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,289.60 101.60,310.40"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,289.60 100.89,294.56"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,294.56 100.85,294.85 98.60,298.60 94.85,300.85 89.60,301.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,295.20 92.05,294.85 93.80,293.80 94.85,292.05 95.20,289.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,295.20 110.40,295.20"/>
        <lane id=":A2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,298.40 110.40,298.40"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="89.60,298.40 94.85,299.15 98.60,301.40 100.85,305.15 101.60,310.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,410.40 94.85,407.95 93.80,406.20 92.05,405.15 89.60,404.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,410.40 95.20,389.60"/>
        <lane id=":A3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,410.40 98.40,389.60"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,410.40 99.11,405.44"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,405.44 99.15,405.15 101.40,401.40 105.15,399.15 110.40,398.40"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,404.80 107.95,405.15 106.20,406.20 105.15,407.95 104.80,410.40"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,404.80 89.60,404.80"/>
        <lane id=":A3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,401.60 89.60,401.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="110.40,401.60 105.15,400.85 101.40,398.60 99.15,394.85 98.40,389.60"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,389.60 105.15,392.05 106.20,393.80 107.95,394.85 110.40,395.20"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,389.60 104.80,410.40"/>
        <lane id=":A3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,389.60 101.60,410.40"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,389.60 100.89,394.56"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,394.56 100.85,394.85 98.60,398.60 94.85,400.85 89.60,401.60"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,395.20 92.05,394.85 93.80,393.80 94.85,392.05 95.20,389.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,395.20 110.40,395.20"/>
        <lane id=":A3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,398.40 110.40,398.40"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="89.60,398.40 94.85,399.15 98.60,401.40 100.85,405.15 101.60,410.40"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="95.20,510.40 94.85,507.95 93.80,506.20 92.05,505.15 89.60,504.80"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="95.20,510.40 95.20,489.60"/>
        <lane id=":A4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="98.40,510.40 98.40,489.60"/>
    </edge>
    <edge id=":A4_3" function="internal">
        <lane id=":A4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="98.40,510.40 99.11,505.44"/>
    </edge>
    <edge id=":A4_16" function="internal">
        <lane id=":A4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="99.11,505.44 99.15,505.15 101.40,501.40 105.15,499.15 110.40,498.40"/>
    </edge>
    <edge id=":A4_4" function="internal">
        <lane id=":A4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="110.40,504.80 107.95,505.15 106.20,506.20 105.15,507.95 104.80,510.40"/>
    </edge>
    <edge id=":A4_5" function="internal">
        <lane id=":A4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="110.40,504.80 89.60,504.80"/>
        <lane id=":A4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="110.40,501.60 89.60,501.60"/>
    </edge>
    <edge id=":A4_7" function="internal">
        <lane id=":A4_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="110.40,501.60 105.15,500.85 101.40,498.60 99.15,494.85 98.40,489.60"/>
    </edge>
    <edge id=":A4_8" function="internal">
        <lane id=":A4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="104.80,489.60 105.15,492.05 106.20,493.80 107.95,494.85 110.40,495.20"/>
    </edge>
    <edge id=":A4_9" function="internal">
        <lane id=":A4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="104.80,489.60 104.80,510.40"/>
        <lane id=":A4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="101.60,489.60 101.60,510.40"/>
    </edge>
    <edge id=":A4_11" function="internal">
        <lane id=":A4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="101.60,489.60 100.89,494.56"/>
    </edge>
    <edge id=":A4_17" function="internal">
        <lane id=":A4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="100.89,494.56 100.85,494.85 98.60,498.60 94.85,500.85 89.60,501.60"/>
    </edge>
    <edge id=":A4_12" function="internal">
        <lane id=":A4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="89.60,495.20 92.05,494.85 93.80,493.80 94.85,492.05 95.20,489.60"/>
    </edge>
    <edge id=":A4_13" function="internal">
        <lane id=":A4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="89.60,495.20 110.40,495.20"/>
        <lane id=":A4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="89.60,498.40 110.40,498.40"/>
    </edge>
    <edge id=":A4_15" function="internal">
        <lane id=":A4_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="89.60,498.40 94.85,499.15 98.60,501.40 100.85,505.15 101.60,510.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,110.40 194.85,107.95 193.80,106.20 192.05,105.15 189.60,104.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,110.40 195.20,89.60"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,110.40 198.40,89.60"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,110.40 199.11,105.44"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,105.44 199.15,105.15 201.40,101.40 205.15,99.15 210.40,98.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,104.80 207.95,105.15 206.20,106.20 205.15,107.95 204.80,110.40"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,104.80 189.60,104.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,101.60 189.60,101.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="210.40,101.60 205.15,100.85 201.40,98.60 199.15,94.85 198.40,89.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,89.60 205.15,92.05 206.20,93.80 207.95,94.85 210.40,95.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,89.60 204.80,110.40"/>
        <lane id=":B0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,89.60 201.60,110.40"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,89.60 200.89,94.56"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,94.56 200.85,94.85 198.60,98.60 194.85,100.85 189.60,101.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,95.20 192.05,94.85 193.80,93.80 194.85,92.05 195.20,89.60"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,95.20 210.40,95.20"/>
        <lane id=":B0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,98.40 210.40,98.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="189.60,98.40 194.85,99.15 198.60,101.40 200.85,105.15 201.60,110.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="210.40,201.60 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="189.60,198.40 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,310.40 194.85,307.95 193.80,306.20 192.05,305.15 189.60,304.80"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,310.40 195.20,289.60"/>
        <lane id=":B2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,310.40 198.40,289.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,310.40 199.11,305.44"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,305.44 199.15,305.15 201.40,301.40 205.15,299.15 210.40,298.40"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,304.80 207.95,305.15 206.20,306.20 205.15,307.95 204.80,310.40"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,304.80 189.60,304.80"/>
        <lane id=":B2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,301.60 189.60,301.60"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="210.40,301.60 205.15,300.85 201.40,298.60 199.15,294.85 198.40,289.60"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,289.60 205.15,292.05 206.20,293.80 207.95,294.85 210.40,295.20"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,289.60 204.80,310.40"/>
        <lane id=":B2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,289.60 201.60,310.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,289.60 200.89,294.56"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,294.56 200.85,294.85 198.60,298.60 194.85,300.85 189.60,301.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,295.20 192.05,294.85 193.80,293.80 194.85,292.05 195.20,289.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,295.20 210.40,295.20"/>
        <lane id=":B2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,298.40 210.40,298.40"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="189.60,298.40 194.85,299.15 198.60,301.40 200.85,305.15 201.60,310.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,410.40 194.85,407.95 193.80,406.20 192.05,405.15 189.60,404.80"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,410.40 195.20,389.60"/>
        <lane id=":B3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,410.40 198.40,389.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,410.40 199.11,405.44"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,405.44 199.15,405.15 201.40,401.40 205.15,399.15 210.40,398.40"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,404.80 207.95,405.15 206.20,406.20 205.15,407.95 204.80,410.40"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,404.80 189.60,404.80"/>
        <lane id=":B3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,401.60 189.60,401.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="210.40,401.60 205.15,400.85 201.40,398.60 199.15,394.85 198.40,389.60"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,389.60 205.15,392.05 206.20,393.80 207.95,394.85 210.40,395.20"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,389.60 204.80,410.40"/>
        <lane id=":B3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,389.60 201.60,410.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,389.60 200.89,394.56"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,394.56 200.85,394.85 198.60,398.60 194.85,400.85 189.60,401.60"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,395.20 192.05,394.85 193.80,393.80 194.85,392.05 195.20,389.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,395.20 210.40,395.20"/>
        <lane id=":B3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,398.40 210.40,398.40"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="189.60,398.40 194.85,399.15 198.60,401.40 200.85,405.15 201.60,410.40"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="195.20,510.40 194.85,507.95 193.80,506.20 192.05,505.15 189.60,504.80"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="195.20,510.40 195.20,489.60"/>
        <lane id=":B4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="198.40,510.40 198.40,489.60"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="198.40,510.40 199.11,505.44"/>
    </edge>
    <edge id=":B4_16" function="internal">
        <lane id=":B4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="199.11,505.44 199.15,505.15 201.40,501.40 205.15,499.15 210.40,498.40"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="210.40,504.80 207.95,505.15 206.20,506.20 205.15,507.95 204.80,510.40"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="210.40,504.80 189.60,504.80"/>
        <lane id=":B4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="210.40,501.60 189.60,501.60"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="210.40,501.60 205.15,500.85 201.40,498.60 199.15,494.85 198.40,489.60"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="204.80,489.60 205.15,492.05 206.20,493.80 207.95,494.85 210.40,495.20"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="204.80,489.60 204.80,510.40"/>
        <lane id=":B4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="201.60,489.60 201.60,510.40"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="201.60,489.60 200.89,494.56"/>
    </edge>
    <edge id=":B4_17" function="internal">
        <lane id=":B4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="200.89,494.56 200.85,494.85 198.60,498.60 194.85,500.85 189.60,501.60"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="189.60,495.20 192.05,494.85 193.80,493.80 194.85,492.05 195.20,489.60"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="189.60,495.20 210.40,495.20"/>
        <lane id=":B4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="189.60,498.40 210.40,498.40"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="189.60,498.40 194.85,499.15 198.60,501.40 200.85,505.15 201.60,510.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,110.40 294.85,107.95 293.80,106.20 292.05,105.15 289.60,104.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,110.40 295.20,89.60"/>
        <lane id=":C0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,110.40 298.40,89.60"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,110.40 299.11,105.44"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,105.44 299.15,105.15 301.40,101.40 305.15,99.15 310.40,98.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,104.80 307.95,105.15 306.20,106.20 305.15,107.95 304.80,110.40"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,104.80 289.60,104.80"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,101.60 289.60,101.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="310.40,101.60 305.15,100.85 301.40,98.60 299.15,94.85 298.40,89.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,89.60 305.15,92.05 306.20,93.80 307.95,94.85 310.40,95.20"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,89.60 304.80,110.40"/>
        <lane id=":C0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,89.60 301.60,110.40"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,89.60 300.89,94.56"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,94.56 300.85,94.85 298.60,98.60 294.85,100.85 289.60,101.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,95.20 292.05,94.85 293.80,93.80 294.85,92.05 295.20,89.60"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,95.20 310.40,95.20"/>
        <lane id=":C0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,98.40 310.40,98.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="289.60,98.40 294.85,99.15 298.60,101.40 300.85,105.15 301.60,110.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,210.40 294.85,207.95 293.80,206.20 292.05,205.15 289.60,204.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,210.40 295.20,189.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,210.40 298.40,189.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,210.40 299.11,205.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,205.44 299.15,205.15 301.40,201.40 305.15,199.15 310.40,198.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,204.80 307.95,205.15 306.20,206.20 305.15,207.95 304.80,210.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,204.80 289.60,204.80"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,201.60 289.60,201.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="310.40,201.60 305.15,200.85 301.40,198.60 299.15,194.85 298.40,189.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,189.60 305.15,192.05 306.20,193.80 307.95,194.85 310.40,195.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,189.60 304.80,210.40"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,189.60 301.60,210.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,189.60 300.89,194.56"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,194.56 300.85,194.85 298.60,198.60 294.85,200.85 289.60,201.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,195.20 292.05,194.85 293.80,193.80 294.85,192.05 295.20,189.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,195.20 310.40,195.20"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,198.40 310.40,198.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="289.60,198.40 294.85,199.15 298.60,201.40 300.85,205.15 301.60,210.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,310.40 294.85,307.95 293.80,306.20 292.05,305.15 289.60,304.80"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,310.40 295.20,289.60"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,310.40 298.40,289.60"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,310.40 299.11,305.44"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,305.44 299.15,305.15 301.40,301.40 305.15,299.15 310.40,298.40"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,304.80 307.95,305.15 306.20,306.20 305.15,307.95 304.80,310.40"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,304.80 289.60,304.80"/>
        <lane id=":C2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,301.60 289.60,301.60"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="310.40,301.60 305.15,300.85 301.40,298.60 299.15,294.85 298.40,289.60"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,289.60 305.15,292.05 306.20,293.80 307.95,294.85 310.40,295.20"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,289.60 304.80,310.40"/>
        <lane id=":C2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,289.60 301.60,310.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,289.60 300.89,294.56"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,294.56 300.85,294.85 298.60,298.60 294.85,300.85 289.60,301.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,295.20 292.05,294.85 293.80,293.80 294.85,292.05 295.20,289.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,295.20 310.40,295.20"/>
        <lane id=":C2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,298.40 310.40,298.40"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="289.60,298.40 294.85,299.15 298.60,301.40 300.85,305.15 301.60,310.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,410.40 294.85,407.95 293.80,406.20 292.05,405.15 289.60,404.80"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,410.40 295.20,389.60"/>
        <lane id=":C3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,410.40 298.40,389.60"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,410.40 299.11,405.44"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,405.44 299.15,405.15 301.40,401.40 305.15,399.15 310.40,398.40"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,404.80 307.95,405.15 306.20,406.20 305.15,407.95 304.80,410.40"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,404.80 289.60,404.80"/>
        <lane id=":C3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,401.60 289.60,401.60"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="310.40,401.60 305.15,400.85 301.40,398.60 299.15,394.85 298.40,389.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,389.60 305.15,392.05 306.20,393.80 307.95,394.85 310.40,395.20"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,389.60 304.80,410.40"/>
        <lane id=":C3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,389.60 301.60,410.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,389.60 300.89,394.56"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,394.56 300.85,394.85 298.60,398.60 294.85,400.85 289.60,401.60"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,395.20 292.05,394.85 293.80,393.80 294.85,392.05 295.20,389.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,395.20 310.40,395.20"/>
        <lane id=":C3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,398.40 310.40,398.40"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="289.60,398.40 294.85,399.15 298.60,401.40 300.85,405.15 301.60,410.40"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="295.20,510.40 294.85,507.95 293.80,506.20 292.05,505.15 289.60,504.80"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="295.20,510.40 295.20,489.60"/>
        <lane id=":C4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="298.40,510.40 298.40,489.60"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="298.40,510.40 299.11,505.44"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="299.11,505.44 299.15,505.15 301.40,501.40 305.15,499.15 310.40,498.40"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="310.40,504.80 307.95,505.15 306.20,506.20 305.15,507.95 304.80,510.40"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="310.40,504.80 289.60,504.80"/>
        <lane id=":C4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="310.40,501.60 289.60,501.60"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="310.40,501.60 305.15,500.85 301.40,498.60 299.15,494.85 298.40,489.60"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="304.80,489.60 305.15,492.05 306.20,493.80 307.95,494.85 310.40,495.20"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="304.80,489.60 304.80,510.40"/>
        <lane id=":C4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="301.60,489.60 301.60,510.40"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="301.60,489.60 300.89,494.56"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="300.89,494.56 300.85,494.85 298.60,498.60 294.85,500.85 289.60,501.60"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="289.60,495.20 292.05,494.85 293.80,493.80 294.85,492.05 295.20,489.60"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="289.60,495.20 310.40,495.20"/>
        <lane id=":C4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="289.60,498.40 310.40,498.40"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="289.60,498.40 294.85,499.15 298.60,501.40 300.85,505.15 301.60,510.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,110.40 394.85,107.95 393.80,106.20 392.05,105.15 389.60,104.80"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,110.40 395.20,89.60"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,110.40 398.40,89.60"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,110.40 399.11,105.44"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,105.44 399.15,105.15 401.40,101.40 405.15,99.15 410.40,98.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,104.80 407.95,105.15 406.20,106.20 405.15,107.95 404.80,110.40"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,104.80 389.60,104.80"/>
        <lane id=":D0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,101.60 389.60,101.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="410.40,101.60 405.15,100.85 401.40,98.60 399.15,94.85 398.40,89.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,89.60 405.15,92.05 406.20,93.80 407.95,94.85 410.40,95.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,89.60 404.80,110.40"/>
        <lane id=":D0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,89.60 401.60,110.40"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,89.60 400.89,94.56"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,94.56 400.85,94.85 398.60,98.60 394.85,100.85 389.60,101.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,95.20 392.05,94.85 393.80,93.80 394.85,92.05 395.20,89.60"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,95.20 410.40,95.20"/>
        <lane id=":D0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,98.40 410.40,98.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="389.60,98.40 394.85,99.15 398.60,101.40 400.85,105.15 401.60,110.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,210.40 394.85,207.95 393.80,206.20 392.05,205.15 389.60,204.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,210.40 395.20,189.60"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,210.40 398.40,189.60"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,210.40 399.11,205.44"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,205.44 399.15,205.15 401.40,201.40 405.15,199.15 410.40,198.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,204.80 407.95,205.15 406.20,206.20 405.15,207.95 404.80,210.40"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,204.80 389.60,204.80"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,201.60 389.60,201.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="410.40,201.60 405.15,200.85 401.40,198.60 399.15,194.85 398.40,189.60"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,189.60 405.15,192.05 406.20,193.80 407.95,194.85 410.40,195.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,189.60 404.80,210.40"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,189.60 401.60,210.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,189.60 400.89,194.56"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,194.56 400.85,194.85 398.60,198.60 394.85,200.85 389.60,201.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,195.20 392.05,194.85 393.80,193.80 394.85,192.05 395.20,189.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,195.20 410.40,195.20"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,198.40 410.40,198.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="389.60,198.40 394.85,199.15 398.60,201.40 400.85,205.15 401.60,210.40"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,310.40 394.85,307.95 393.80,306.20 392.05,305.15 389.60,304.80"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,310.40 395.20,289.60"/>
        <lane id=":D2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,310.40 398.40,289.60"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,310.40 399.11,305.44"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,305.44 399.15,305.15 401.40,301.40 405.15,299.15 410.40,298.40"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,304.80 407.95,305.15 406.20,306.20 405.15,307.95 404.80,310.40"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,304.80 389.60,304.80"/>
        <lane id=":D2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,301.60 389.60,301.60"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="410.40,301.60 405.15,300.85 401.40,298.60 399.15,294.85 398.40,289.60"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,289.60 405.15,292.05 406.20,293.80 407.95,294.85 410.40,295.20"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,289.60 404.80,310.40"/>
        <lane id=":D2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,289.60 401.60,310.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,289.60 400.89,294.56"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,294.56 400.85,294.85 398.60,298.60 394.85,300.85 389.60,301.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,295.20 392.05,294.85 393.80,293.80 394.85,292.05 395.20,289.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,295.20 410.40,295.20"/>
        <lane id=":D2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,298.40 410.40,298.40"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="389.60,298.40 394.85,299.15 398.60,301.40 400.85,305.15 401.60,310.40"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,410.40 394.85,407.95 393.80,406.20 392.05,405.15 389.60,404.80"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,410.40 395.20,389.60"/>
        <lane id=":D3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,410.40 398.40,389.60"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,410.40 399.11,405.44"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,405.44 399.15,405.15 401.40,401.40 405.15,399.15 410.40,398.40"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,404.80 407.95,405.15 406.20,406.20 405.15,407.95 404.80,410.40"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,404.80 389.60,404.80"/>
        <lane id=":D3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,401.60 389.60,401.60"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="410.40,401.60 405.15,400.85 401.40,398.60 399.15,394.85 398.40,389.60"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,389.60 405.15,392.05 406.20,393.80 407.95,394.85 410.40,395.20"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,389.60 404.80,410.40"/>
        <lane id=":D3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,389.60 401.60,410.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,389.60 400.89,394.56"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,394.56 400.85,394.85 398.60,398.60 394.85,400.85 389.60,401.60"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,395.20 392.05,394.85 393.80,393.80 394.85,392.05 395.20,389.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,395.20 410.40,395.20"/>
        <lane id=":D3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,398.40 410.40,398.40"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="389.60,398.40 394.85,399.15 398.60,401.40 400.85,405.15 401.60,410.40"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="395.20,510.40 394.85,507.95 393.80,506.20 392.05,505.15 389.60,504.80"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="395.20,510.40 395.20,489.60"/>
        <lane id=":D4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="398.40,510.40 398.40,489.60"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="398.40,510.40 399.11,505.44"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="399.11,505.44 399.15,505.15 401.40,501.40 405.15,499.15 410.40,498.40"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="410.40,504.80 407.95,505.15 406.20,506.20 405.15,507.95 404.80,510.40"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="410.40,504.80 389.60,504.80"/>
        <lane id=":D4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="410.40,501.60 389.60,501.60"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="410.40,501.60 405.15,500.85 401.40,498.60 399.15,494.85 398.40,489.60"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="404.80,489.60 405.15,492.05 406.20,493.80 407.95,494.85 410.40,495.20"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="404.80,489.60 404.80,510.40"/>
        <lane id=":D4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="401.60,489.60 401.60,510.40"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="401.60,489.60 400.89,494.56"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="400.89,494.56 400.85,494.85 398.60,498.60 394.85,500.85 389.60,501.60"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="389.60,495.20 392.05,494.85 393.80,493.80 394.85,492.05 395.20,489.60"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="389.60,495.20 410.40,495.20"/>
        <lane id=":D4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="389.60,498.40 410.40,498.40"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="389.60,498.40 394.85,499.15 398.60,501.40 400.85,505.15 401.60,510.40"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,110.40 494.85,107.95 493.80,106.20 492.05,105.15 489.60,104.80"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,110.40 495.20,89.60"/>
        <lane id=":E0_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,110.40 498.40,89.60"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,110.40 499.11,105.44"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,105.44 499.15,105.15 501.40,101.40 505.15,99.15 510.40,98.40"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,104.80 507.95,105.15 506.20,106.20 505.15,107.95 504.80,110.40"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,104.80 489.60,104.80"/>
        <lane id=":E0_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,101.60 489.60,101.60"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="510.40,101.60 505.15,100.85 501.40,98.60 499.15,94.85 498.40,89.60"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,89.60 505.15,92.05 506.20,93.80 507.95,94.85 510.40,95.20"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,89.60 504.80,110.40"/>
        <lane id=":E0_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,89.60 501.60,110.40"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,89.60 500.89,94.56"/>
    </edge>
    <edge id=":E0_17" function="internal">
        <lane id=":E0_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,94.56 500.85,94.85 498.60,98.60 494.85,100.85 489.60,101.60"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,95.20 492.05,94.85 493.80,93.80 494.85,92.05 495.20,89.60"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,95.20 510.40,95.20"/>
        <lane id=":E0_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,98.40 510.40,98.40"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="489.60,98.40 494.85,99.15 498.60,101.40 500.85,105.15 501.60,110.40"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,210.40 494.85,207.95 493.80,206.20 492.05,205.15 489.60,204.80"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,210.40 495.20,189.60"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,210.40 498.40,189.60"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,210.40 499.11,205.44"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,205.44 499.15,205.15 501.40,201.40 505.15,199.15 510.40,198.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,204.80 507.95,205.15 506.20,206.20 505.15,207.95 504.80,210.40"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,204.80 489.60,204.80"/>
        <lane id=":E1_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,201.60 489.60,201.60"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="510.40,201.60 505.15,200.85 501.40,198.60 499.15,194.85 498.40,189.60"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,189.60 505.15,192.05 506.20,193.80 507.95,194.85 510.40,195.20"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,189.60 504.80,210.40"/>
        <lane id=":E1_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,189.60 501.60,210.40"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,189.60 500.89,194.56"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,194.56 500.85,194.85 498.60,198.60 494.85,200.85 489.60,201.60"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,195.20 492.05,194.85 493.80,193.80 494.85,192.05 495.20,189.60"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,195.20 510.40,195.20"/>
        <lane id=":E1_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,198.40 510.40,198.40"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="489.60,198.40 494.85,199.15 498.60,201.40 500.85,205.15 501.60,210.40"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,310.40 494.85,307.95 493.80,306.20 492.05,305.15 489.60,304.80"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,310.40 495.20,289.60"/>
        <lane id=":E2_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,310.40 498.40,289.60"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,310.40 499.11,305.44"/>
    </edge>
    <edge id=":E2_16" function="internal">
        <lane id=":E2_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,305.44 499.15,305.15 501.40,301.40 505.15,299.15 510.40,298.40"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,304.80 507.95,305.15 506.20,306.20 505.15,307.95 504.80,310.40"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,304.80 489.60,304.80"/>
        <lane id=":E2_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,301.60 489.60,301.60"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="510.40,301.60 505.15,300.85 501.40,298.60 499.15,294.85 498.40,289.60"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,289.60 505.15,292.05 506.20,293.80 507.95,294.85 510.40,295.20"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,289.60 504.80,310.40"/>
        <lane id=":E2_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,289.60 501.60,310.40"/>
    </edge>
    <edge id=":E2_11" function="internal">
        <lane id=":E2_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,289.60 500.89,294.56"/>
    </edge>
    <edge id=":E2_17" function="internal">
        <lane id=":E2_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,294.56 500.85,294.85 498.60,298.60 494.85,300.85 489.60,301.60"/>
    </edge>
    <edge id=":E2_12" function="internal">
        <lane id=":E2_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,295.20 492.05,294.85 493.80,293.80 494.85,292.05 495.20,289.60"/>
    </edge>
    <edge id=":E2_13" function="internal">
        <lane id=":E2_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,295.20 510.40,295.20"/>
        <lane id=":E2_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,298.40 510.40,298.40"/>
    </edge>
    <edge id=":E2_15" function="internal">
        <lane id=":E2_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="489.60,298.40 494.85,299.15 498.60,301.40 500.85,305.15 501.60,310.40"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,410.40 494.85,407.95 493.80,406.20 492.05,405.15 489.60,404.80"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,410.40 495.20,389.60"/>
        <lane id=":E3_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,410.40 498.40,389.60"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,410.40 499.11,405.44"/>
    </edge>
    <edge id=":E3_16" function="internal">
        <lane id=":E3_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,405.44 499.15,405.15 501.40,401.40 505.15,399.15 510.40,398.40"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,404.80 507.95,405.15 506.20,406.20 505.15,407.95 504.80,410.40"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,404.80 489.60,404.80"/>
        <lane id=":E3_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,401.60 489.60,401.60"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="510.40,401.60 505.15,400.85 501.40,398.60 499.15,394.85 498.40,389.60"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,389.60 505.15,392.05 506.20,393.80 507.95,394.85 510.40,395.20"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,389.60 504.80,410.40"/>
        <lane id=":E3_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,389.60 501.60,410.40"/>
    </edge>
    <edge id=":E3_11" function="internal">
        <lane id=":E3_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,389.60 500.89,394.56"/>
    </edge>
    <edge id=":E3_17" function="internal">
        <lane id=":E3_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,394.56 500.85,394.85 498.60,398.60 494.85,400.85 489.60,401.60"/>
    </edge>
    <edge id=":E3_12" function="internal">
        <lane id=":E3_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,395.20 492.05,394.85 493.80,393.80 494.85,392.05 495.20,389.60"/>
    </edge>
    <edge id=":E3_13" function="internal">
        <lane id=":E3_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,395.20 510.40,395.20"/>
        <lane id=":E3_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,398.40 510.40,398.40"/>
    </edge>
    <edge id=":E3_15" function="internal">
        <lane id=":E3_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="489.60,398.40 494.85,399.15 498.60,401.40 500.85,405.15 501.60,410.40"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="495.20,510.40 494.85,507.95 493.80,506.20 492.05,505.15 489.60,504.80"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="13.89" length="20.80" width="3.20" shape="495.20,510.40 495.20,489.60"/>
        <lane id=":E4_1_1" index="1" speed="13.89" length="20.80" width="3.20" shape="498.40,510.40 498.40,489.60"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="9.26" length="5.01" width="3.20" shape="498.40,510.40 499.11,505.44"/>
    </edge>
    <edge id=":E4_16" function="internal">
        <lane id=":E4_16_0" index="0" speed="9.26" length="14.34" width="3.20" shape="499.11,505.44 499.15,505.15 501.40,501.40 505.15,499.15 510.40,498.40"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="510.40,504.80 507.95,505.15 506.20,506.20 505.15,507.95 504.80,510.40"/>
    </edge>
    <edge id=":E4_5" function="internal">
        <lane id=":E4_5_0" index="0" speed="13.89" length="20.80" width="3.20" shape="510.40,504.80 489.60,504.80"/>
        <lane id=":E4_5_1" index="1" speed="13.89" length="20.80" width="3.20" shape="510.40,501.60 489.60,501.60"/>
    </edge>
    <edge id=":E4_7" function="internal">
        <lane id=":E4_7_0" index="0" speed="9.26" length="19.35" width="3.20" shape="510.40,501.60 505.15,500.85 501.40,498.60 499.15,494.85 498.40,489.60"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="6.51" length="9.03" width="3.20" shape="504.80,489.60 505.15,492.05 506.20,493.80 507.95,494.85 510.40,495.20"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="13.89" length="20.80" width="3.20" shape="504.80,489.60 504.80,510.40"/>
        <lane id=":E4_9_1" index="1" speed="13.89" length="20.80" width="3.20" shape="501.60,489.60 501.60,510.40"/>
    </edge>
    <edge id=":E4_11" function="internal">
        <lane id=":E4_11_0" index="0" speed="9.26" length="5.01" width="3.20" shape="501.60,489.60 500.89,494.56"/>
    </edge>
    <edge id=":E4_17" function="internal">
        <lane id=":E4_17_0" index="0" speed="9.26" length="14.34" width="3.20" shape="500.89,494.56 500.85,494.85 498.60,498.60 494.85,500.85 489.60,501.60"/>
    </edge>
    <edge id=":E4_12" function="internal">
        <lane id=":E4_12_0" index="0" speed="6.51" length="9.03" width="3.20" shape="489.60,495.20 492.05,494.85 493.80,493.80 494.85,492.05 495.20,489.60"/>
    </edge>
    <edge id=":E4_13" function="internal">
        <lane id=":E4_13_0" index="0" speed="13.89" length="20.80" width="3.20" shape="489.60,495.20 510.40,495.20"/>
        <lane id=":E4_13_1" index="1" speed="13.89" length="20.80" width="3.20" shape="489.60,498.40 510.40,498.40"/>
    </edge>
    <edge id=":E4_15" function="internal">
        <lane id=":E4_15_0" index="0" speed="9.26" length="19.35" width="3.20" shape="489.60,498.40 494.85,499.15 498.60,501.40 500.85,505.15 501.60,510.40"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="104.80,110.40 104.80,189.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="101.60,110.40 101.60,189.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,95.20 189.60,95.20"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,98.40 189.60,98.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="95.20,89.60 95.20,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="98.40,89.60 98.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,104.80 0.00,104.80"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,101.60 0.00,101.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="95.20,189.60 95.20,110.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="98.40,189.60 98.40,110.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="104.80,210.40 104.80,289.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="101.60,210.40 101.60,289.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,195.20 189.60,195.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,198.40 189.60,198.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,204.80 0.00,204.80"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,201.60 0.00,201.60"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="95.20,289.60 95.20,210.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="98.40,289.60 98.40,210.40"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="104.80,310.40 104.80,389.60"/>
        <lane id="A2A3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="101.60,310.40 101.60,389.60"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,295.20 189.60,295.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,298.40 189.60,298.40"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,304.80 0.00,304.80"/>
        <lane id="A2left2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,301.60 0.00,301.60"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="95.20,389.60 95.20,310.40"/>
        <lane id="A3A2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="98.40,389.60 98.40,310.40"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="104.80,410.40 104.80,489.60"/>
        <lane id="A3A4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="101.60,410.40 101.60,489.60"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,395.20 189.60,395.20"/>
        <lane id="A3B3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,398.40 189.60,398.40"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,404.80 0.00,404.80"/>
        <lane id="A3left3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,401.60 0.00,401.60"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="95.20,489.60 95.20,410.40"/>
        <lane id="A4A3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="98.40,489.60 98.40,410.40"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="110.40,495.20 189.60,495.20"/>
        <lane id="A4B4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="110.40,498.40 189.60,498.40"/>
    </edge>
    <edge id="A4left4" from="A4" to="left4" priority="-1">
        <lane id="A4left4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="89.60,504.80 0.00,504.80"/>
        <lane id="A4left4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="89.60,501.60 0.00,501.60"/>
    </edge>
    <edge id="A4top0" from="A4" to="top0" priority="-1">
        <lane id="A4top0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="104.80,510.40 104.80,600.00"/>
        <lane id="A4top0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="101.60,510.40 101.60,600.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,104.80 110.40,104.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,101.60 110.40,101.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="204.80,110.40 204.80,189.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="201.60,110.40 201.60,189.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,95.20 289.60,95.20"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,98.40 289.60,98.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="195.20,89.60 195.20,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="198.40,89.60 198.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,204.80 110.40,204.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,201.60 110.40,201.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="195.20,189.60 195.20,110.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="198.40,189.60 198.40,110.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="204.80,210.40 204.80,289.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="201.60,210.40 201.60,289.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,195.20 289.60,195.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,198.40 289.60,198.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,304.80 110.40,304.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,301.60 110.40,301.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="195.20,289.60 195.20,210.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="198.40,289.60 198.40,210.40"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="204.80,310.40 204.80,389.60"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="201.60,310.40 201.60,389.60"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,295.20 289.60,295.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,298.40 289.60,298.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,404.80 110.40,404.80"/>
        <lane id="B3A3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,401.60 110.40,401.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="195.20,389.60 195.20,310.40"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="198.40,389.60 198.40,310.40"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="204.80,410.40 204.80,489.60"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="201.60,410.40 201.60,489.60"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,395.20 289.60,395.20"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,398.40 289.60,398.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="189.60,504.80 110.40,504.80"/>
        <lane id="B4A4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="189.60,501.60 110.40,501.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="195.20,489.60 195.20,410.40"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="198.40,489.60 198.40,410.40"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="210.40,495.20 289.60,495.20"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="210.40,498.40 289.60,498.40"/>
    </edge>
    <edge id="B4top1" from="B4" to="top1" priority="-1">
        <lane id="B4top1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="204.80,510.40 204.80,600.00"/>
        <lane id="B4top1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="201.60,510.40 201.60,600.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,104.80 210.40,104.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,101.60 210.40,101.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="304.80,110.40 304.80,189.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="301.60,110.40 301.60,189.60"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,95.20 389.60,95.20"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,98.40 389.60,98.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="295.20,89.60 295.20,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="298.40,89.60 298.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,204.80 210.40,204.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="295.20,189.60 295.20,110.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="298.40,189.60 298.40,110.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="304.80,210.40 304.80,289.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="301.60,210.40 301.60,289.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,195.20 389.60,195.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,198.40 389.60,198.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,304.80 210.40,304.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,301.60 210.40,301.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="295.20,289.60 295.20,210.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="298.40,289.60 298.40,210.40"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="304.80,310.40 304.80,389.60"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="301.60,310.40 301.60,389.60"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,295.20 389.60,295.20"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,298.40 389.60,298.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,404.80 210.40,404.80"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,401.60 210.40,401.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="295.20,389.60 295.20,310.40"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="298.40,389.60 298.40,310.40"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="304.80,410.40 304.80,489.60"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="301.60,410.40 301.60,489.60"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,395.20 389.60,395.20"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,398.40 389.60,398.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="289.60,504.80 210.40,504.80"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="289.60,501.60 210.40,501.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="295.20,489.60 295.20,410.40"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="298.40,489.60 298.40,410.40"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="310.40,495.20 389.60,495.20"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="310.40,498.40 389.60,498.40"/>
    </edge>
    <edge id="C4top2" from="C4" to="top2" priority="-1">
        <lane id="C4top2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="304.80,510.40 304.80,600.00"/>
        <lane id="C4top2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="301.60,510.40 301.60,600.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,104.80 310.40,104.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,101.60 310.40,101.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="404.80,110.40 404.80,189.60"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="401.60,110.40 401.60,189.60"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,95.20 489.60,95.20"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,98.40 489.60,98.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="395.20,89.60 395.20,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="398.40,89.60 398.40,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,204.80 310.40,204.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,201.60 310.40,201.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="395.20,189.60 395.20,110.40"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="398.40,189.60 398.40,110.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="404.80,210.40 404.80,289.60"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="401.60,210.40 401.60,289.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,195.20 489.60,195.20"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,198.40 489.60,198.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,304.80 310.40,304.80"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,301.60 310.40,301.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="395.20,289.60 395.20,210.40"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="398.40,289.60 398.40,210.40"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="404.80,310.40 404.80,389.60"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="401.60,310.40 401.60,389.60"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,295.20 489.60,295.20"/>
        <lane id="D2E2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,298.40 489.60,298.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,404.80 310.40,404.80"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,401.60 310.40,401.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="395.20,389.60 395.20,310.40"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="398.40,389.60 398.40,310.40"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="404.80,410.40 404.80,489.60"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="401.60,410.40 401.60,489.60"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,395.20 489.60,395.20"/>
        <lane id="D3E3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,398.40 489.60,398.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="389.60,504.80 310.40,504.80"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="389.60,501.60 310.40,501.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="395.20,489.60 395.20,410.40"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="398.40,489.60 398.40,410.40"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="410.40,495.20 489.60,495.20"/>
        <lane id="D4E4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="410.40,498.40 489.60,498.40"/>
    </edge>
    <edge id="D4top3" from="D4" to="top3" priority="-1">
        <lane id="D4top3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="404.80,510.40 404.80,600.00"/>
        <lane id="D4top3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="401.60,510.40 401.60,600.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,104.80 410.40,104.80"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,101.60 410.40,101.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="504.80,110.40 504.80,189.60"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="501.60,110.40 501.60,189.60"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="495.20,89.60 495.20,0.00"/>
        <lane id="E0bottom4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="498.40,89.60 498.40,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1">
        <lane id="E0right0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,95.20 600.00,95.20"/>
        <lane id="E0right0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,98.40 600.00,98.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,204.80 410.40,204.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,201.60 410.40,201.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="79.20" width="3.20" shape="495.20,189.60 495.20,110.40"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="79.20" width="3.20" shape="498.40,189.60 498.40,110.40"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="504.80,210.40 504.80,289.60"/>
        <lane id="E1E2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="501.60,210.40 501.60,289.60"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1">
        <lane id="E1right1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,195.20 600.00,195.20"/>
        <lane id="E1right1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,198.40 600.00,198.40"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,304.80 410.40,304.80"/>
        <lane id="E2D2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,301.60 410.40,301.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="13.89" length="79.20" width="3.20" shape="495.20,289.60 495.20,210.40"/>
        <lane id="E2E1_1" index="1" speed="13.89" length="79.20" width="3.20" shape="498.40,289.60 498.40,210.40"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="504.80,310.40 504.80,389.60"/>
        <lane id="E2E3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="501.60,310.40 501.60,389.60"/>
    </edge>
    <edge id="E2right2" from="E2" to="right2" priority="-1">
        <lane id="E2right2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,295.20 600.00,295.20"/>
        <lane id="E2right2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,298.40 600.00,298.40"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,404.80 410.40,404.80"/>
        <lane id="E3D3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,401.60 410.40,401.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="13.89" length="79.20" width="3.20" shape="495.20,389.60 495.20,310.40"/>
        <lane id="E3E2_1" index="1" speed="13.89" length="79.20" width="3.20" shape="498.40,389.60 498.40,310.40"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="504.80,410.40 504.80,489.60"/>
        <lane id="E3E4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="501.60,410.40 501.60,489.60"/>
    </edge>
    <edge id="E3right3" from="E3" to="right3" priority="-1">
        <lane id="E3right3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,395.20 600.00,395.20"/>
        <lane id="E3right3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,398.40 600.00,398.40"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="13.89" length="79.20" width="3.20" shape="489.60,504.80 410.40,504.80"/>
        <lane id="E4D4_1" index="1" speed="13.89" length="79.20" width="3.20" shape="489.60,501.60 410.40,501.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="13.89" length="79.20" width="3.20" shape="495.20,489.60 495.20,410.40"/>
        <lane id="E4E3_1" index="1" speed="13.89" length="79.20" width="3.20" shape="498.40,489.60 498.40,410.40"/>
    </edge>
    <edge id="E4right4" from="E4" to="right4" priority="-1">
        <lane id="E4right4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="510.40,495.20 600.00,495.20"/>
        <lane id="E4right4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="510.40,498.40 600.00,498.40"/>
    </edge>
    <edge id="E4top4" from="E4" to="top4" priority="-1">
        <lane id="E4top4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="504.80,510.40 504.80,600.00"/>
        <lane id="E4top4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="501.60,510.40 501.60,600.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="104.80,0.00 104.80,89.60"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="101.60,0.00 101.60,89.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="204.80,0.00 204.80,89.60"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="201.60,0.00 201.60,89.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="304.80,0.00 304.80,89.60"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="301.60,0.00 301.60,89.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="404.80,0.00 404.80,89.60"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="401.60,0.00 401.60,89.60"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="E0" priority="-1">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="504.80,0.00 504.80,89.60"/>
        <lane id="bottom4E0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="501.60,0.00 501.60,89.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,95.20 89.60,95.20"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,98.40 89.60,98.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,195.20 89.60,195.20"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,198.40 89.60,198.40"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,295.20 89.60,295.20"/>
        <lane id="left2A2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,298.40 89.60,298.40"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,395.20 89.60,395.20"/>
        <lane id="left3A3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,398.40 89.60,398.40"/>
    </edge>
    <edge id="left4A4" from="left4" to="A4" priority="-1">
        <lane id="left4A4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="0.00,495.20 89.60,495.20"/>
        <lane id="left4A4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="0.00,498.40 89.60,498.40"/>
    </edge>
    <edge id="right0E0" from="right0" to="E0" priority="-1">
        <lane id="right0E0_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,104.80 510.40,104.80"/>
        <lane id="right0E0_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,101.60 510.40,101.60"/>
    </edge>
    <edge id="right1E1" from="right1" to="E1" priority="-1">
        <lane id="right1E1_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,204.80 510.40,204.80"/>
        <lane id="right1E1_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,201.60 510.40,201.60"/>
    </edge>
    <edge id="right2E2" from="right2" to="E2" priority="-1">
        <lane id="right2E2_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,304.80 510.40,304.80"/>
        <lane id="right2E2_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,301.60 510.40,301.60"/>
    </edge>
    <edge id="right3E3" from="right3" to="E3" priority="-1">
        <lane id="right3E3_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,404.80 510.40,404.80"/>
        <lane id="right3E3_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,401.60 510.40,401.60"/>
    </edge>
    <edge id="right4E4" from="right4" to="E4" priority="-1">
        <lane id="right4E4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="600.00,504.80 510.40,504.80"/>
        <lane id="right4E4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="600.00,501.60 510.40,501.60"/>
    </edge>
    <edge id="top0A4" from="top0" to="A4" priority="-1">
        <lane id="top0A4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="95.20,600.00 95.20,510.40"/>
        <lane id="top0A4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="98.40,600.00 98.40,510.40"/>
    </edge>
    <edge id="top1B4" from="top1" to="B4" priority="-1">
        <lane id="top1B4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="195.20,600.00 195.20,510.40"/>
        <lane id="top1B4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="198.40,600.00 198.40,510.40"/>
    </edge>
    <edge id="top2C4" from="top2" to="C4" priority="-1">
        <lane id="top2C4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="295.20,600.00 295.20,510.40"/>
        <lane id="top2C4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="298.40,600.00 298.40,510.40"/>
    </edge>
    <edge id="top3D4" from="top3" to="D4" priority="-1">
        <lane id="top3D4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="395.20,600.00 395.20,510.40"/>
        <lane id="top3D4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="398.40,600.00 398.40,510.40"/>
    </edge>
    <edge id="top4E4" from="top4" to="E4" priority="-1">
        <lane id="top4E4_0" index="0" speed="13.89" length="89.60" width="3.20" shape="495.20,600.00 495.20,510.40"/>
        <lane id="top4E4_1" index="1" speed="13.89" length="89.60" width="3.20" shape="498.40,600.00 498.40,510.40"/>
    </edge>

    <junction id="A0" type="priority" x="100.00" y="100.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 bottom0A0_0 bottom0A0_1 left0A0_0 left0A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_16_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_17_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_15_0" shape="93.60,110.40 106.40,110.40 106.84,108.18 107.40,107.40 108.18,106.84 109.18,106.51 110.40,106.40 110.40,93.60 108.18,93.16 107.40,92.60 106.84,91.82 106.51,90.82 106.40,89.60 93.60,89.60 93.16,91.82 92.60,92.60 91.82,93.16 90.82,93.49 89.60,93.60 89.60,106.40 91.82,106.84 92.60,107.40 93.16,108.18 93.49,109.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="100.00" y="200.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 left1A1_0 left1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_17_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_15_0" shape="93.60,210.40 106.40,210.40 106.84,208.18 107.40,207.40 108.18,206.84 109.18,206.51 110.40,206.40 110.40,193.60 108.18,193.16 107.40,192.60 106.84,191.82 106.51,190.82 106.40,189.60 93.60,189.60 93.16,191.82 92.60,192.60 91.82,193.16 90.82,193.49 89.60,193.60 89.60,206.40 91.82,206.84 92.60,207.40 93.16,208.18 93.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="100.00" y="300.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 left2A2_0 left2A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_16_0 :A2_4_0 :A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_17_0 :A2_12_0 :A2_13_0 :A2_13_1 :A2_15_0" shape="93.60,310.40 106.40,310.40 106.84,308.18 107.40,307.40 108.18,306.84 109.18,306.51 110.40,306.40 110.40,293.60 108.18,293.16 107.40,292.60 106.84,291.82 106.51,290.82 106.40,289.60 93.60,289.60 93.16,291.82 92.60,292.60 91.82,293.16 90.82,293.49 89.60,293.60 89.60,306.40 91.82,306.84 92.60,307.40 93.16,308.18 93.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="100.00" y="400.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1 left3A3_0 left3A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_16_0 :A3_4_0 :A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_17_0 :A3_12_0 :A3_13_0 :A3_13_1 :A3_15_0" shape="93.60,410.40 106.40,410.40 106.84,408.18 107.40,407.40 108.18,406.84 109.18,406.51 110.40,406.40 110.40,393.60 108.18,393.16 107.40,392.60 106.84,391.82 106.51,390.82 106.40,389.60 93.60,389.60 93.16,391.82 92.60,392.60 91.82,393.16 90.82,393.49 89.60,393.60 89.60,406.40 91.82,406.84 92.60,407.40 93.16,408.18 93.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="A4" type="priority" x="100.00" y="500.00" incLanes="top0A4_0 top0A4_1 B4A4_0 B4A4_1 A3A4_0 A3A4_1 left4A4_0 left4A4_1" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_16_0 :A4_4_0 :A4_5_0 :A4_5_1 :A4_7_0 :A4_8_0 :A4_9_0 :A4_9_1 :A4_17_0 :A4_12_0 :A4_13_0 :A4_13_1 :A4_15_0" shape="93.60,510.40 106.40,510.40 106.84,508.18 107.40,507.40 108.18,506.84 109.18,506.51 110.40,506.40 110.40,493.60 108.18,493.16 107.40,492.60 106.84,491.82 106.51,490.82 106.40,489.60 93.60,489.60 93.16,491.82 92.60,492.60 91.82,493.16 90.82,493.49 89.60,493.60 89.60,506.40 91.82,506.84 92.60,507.40 93.16,508.18 93.49,509.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="200.00" y="100.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 bottom1B0_0 bottom1B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_16_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_17_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_15_0" shape="193.60,110.40 206.40,110.40 206.84,108.18 207.40,107.40 208.18,106.84 209.18,106.51 210.40,106.40 210.40,93.60 208.18,93.16 207.40,92.60 206.84,91.82 206.51,90.82 206.40,89.60 193.60,89.60 193.16,91.82 192.60,92.60 191.82,93.16 190.82,93.49 189.60,93.60 189.60,106.40 191.82,106.84 192.60,107.40 193.16,108.18 193.49,109.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="200.00" y="200.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_17_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_15_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="200.00" y="300.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_16_0 :B2_4_0 :B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_17_0 :B2_12_0 :B2_13_0 :B2_13_1 :B2_15_0" shape="193.60,310.40 206.40,310.40 206.84,308.18 207.40,307.40 208.18,306.84 209.18,306.51 210.40,306.40 210.40,293.60 208.18,293.16 207.40,292.60 206.84,291.82 206.51,290.82 206.40,289.60 193.60,289.60 193.16,291.82 192.60,292.60 191.82,293.16 190.82,293.49 189.60,293.60 189.60,306.40 191.82,306.84 192.60,307.40 193.16,308.18 193.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="200.00" y="400.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_16_0 :B3_4_0 :B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_17_0 :B3_12_0 :B3_13_0 :B3_13_1 :B3_15_0" shape="193.60,410.40 206.40,410.40 206.84,408.18 207.40,407.40 208.18,406.84 209.18,406.51 210.40,406.40 210.40,393.60 208.18,393.16 207.40,392.60 206.84,391.82 206.51,390.82 206.40,389.60 193.60,389.60 193.16,391.82 192.60,392.60 191.82,393.16 190.82,393.49 189.60,393.60 189.60,406.40 191.82,406.84 192.60,407.40 193.16,408.18 193.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="200.00" y="500.00" incLanes="top1B4_0 top1B4_1 C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_16_0 :B4_4_0 :B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_17_0 :B4_12_0 :B4_13_0 :B4_13_1 :B4_15_0" shape="193.60,510.40 206.40,510.40 206.84,508.18 207.40,507.40 208.18,506.84 209.18,506.51 210.40,506.40 210.40,493.60 208.18,493.16 207.40,492.60 206.84,491.82 206.51,490.82 206.40,489.60 193.60,489.60 193.16,491.82 192.60,492.60 191.82,493.16 190.82,493.49 189.60,493.60 189.60,506.40 191.82,506.84 192.60,507.40 193.16,508.18 193.49,509.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="300.00" y="100.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 bottom2C0_0 bottom2C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_16_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_17_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_15_0" shape="293.60,110.40 306.40,110.40 306.84,108.18 307.40,107.40 308.18,106.84 309.18,106.51 310.40,106.40 310.40,93.60 308.18,93.16 307.40,92.60 306.84,91.82 306.51,90.82 306.40,89.60 293.60,89.60 293.16,91.82 292.60,92.60 291.82,93.16 290.82,93.49 289.60,93.60 289.60,106.40 291.82,106.84 292.60,107.40 293.16,108.18 293.49,109.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="300.00" y="200.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_17_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_15_0" shape="293.60,210.40 306.40,210.40 306.84,208.18 307.40,207.40 308.18,206.84 309.18,206.51 310.40,206.40 310.40,193.60 308.18,193.16 307.40,192.60 306.84,191.82 306.51,190.82 306.40,189.60 293.60,189.60 293.16,191.82 292.60,192.60 291.82,193.16 290.82,193.49 289.60,193.60 289.60,206.40 291.82,206.84 292.60,207.40 293.16,208.18 293.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="300.00" y="300.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_16_0 :C2_4_0 :C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_17_0 :C2_12_0 :C2_13_0 :C2_13_1 :C2_15_0" shape="293.60,310.40 306.40,310.40 306.84,308.18 307.40,307.40 308.18,306.84 309.18,306.51 310.40,306.40 310.40,293.60 308.18,293.16 307.40,292.60 306.84,291.82 306.51,290.82 306.40,289.60 293.60,289.60 293.16,291.82 292.60,292.60 291.82,293.16 290.82,293.49 289.60,293.60 289.60,306.40 291.82,306.84 292.60,307.40 293.16,308.18 293.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="300.00" y="400.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_16_0 :C3_4_0 :C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_17_0 :C3_12_0 :C3_13_0 :C3_13_1 :C3_15_0" shape="293.60,410.40 306.40,410.40 306.84,408.18 307.40,407.40 308.18,406.84 309.18,406.51 310.40,406.40 310.40,393.60 308.18,393.16 307.40,392.60 306.84,391.82 306.51,390.82 306.40,389.60 293.60,389.60 293.16,391.82 292.60,392.60 291.82,393.16 290.82,393.49 289.60,393.60 289.60,406.40 291.82,406.84 292.60,407.40 293.16,408.18 293.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="300.00" y="500.00" incLanes="top2C4_0 top2C4_1 D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_16_0 :C4_4_0 :C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_17_0 :C4_12_0 :C4_13_0 :C4_13_1 :C4_15_0" shape="293.60,510.40 306.40,510.40 306.84,508.18 307.40,507.40 308.18,506.84 309.18,506.51 310.40,506.40 310.40,493.60 308.18,493.16 307.40,492.60 306.84,491.82 306.51,490.82 306.40,489.60 293.60,489.60 293.16,491.82 292.60,492.60 291.82,493.16 290.82,493.49 289.60,493.60 289.60,506.40 291.82,506.84 292.60,507.40 293.16,508.18 293.49,509.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="400.00" y="100.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 bottom3D0_0 bottom3D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_16_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_17_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_15_0" shape="393.60,110.40 406.40,110.40 406.84,108.18 407.40,107.40 408.18,106.84 409.18,106.51 410.40,106.40 410.40,93.60 408.18,93.16 407.40,92.60 406.84,91.82 406.51,90.82 406.40,89.60 393.60,89.60 393.16,91.82 392.60,92.60 391.82,93.16 390.82,93.49 389.60,93.60 389.60,106.40 391.82,106.84 392.60,107.40 393.16,108.18 393.49,109.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="400.00" y="200.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_17_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_15_0" shape="393.60,210.40 406.40,210.40 406.84,208.18 407.40,207.40 408.18,206.84 409.18,206.51 410.40,206.40 410.40,193.60 408.18,193.16 407.40,192.60 406.84,191.82 406.51,190.82 406.40,189.60 393.60,189.60 393.16,191.82 392.60,192.60 391.82,193.16 390.82,193.49 389.60,193.60 389.60,206.40 391.82,206.84 392.60,207.40 393.16,208.18 393.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="400.00" y="300.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_16_0 :D2_4_0 :D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_17_0 :D2_12_0 :D2_13_0 :D2_13_1 :D2_15_0" shape="393.60,310.40 406.40,310.40 406.84,308.18 407.40,307.40 408.18,306.84 409.18,306.51 410.40,306.40 410.40,293.60 408.18,293.16 407.40,292.60 406.84,291.82 406.51,290.82 406.40,289.60 393.60,289.60 393.16,291.82 392.60,292.60 391.82,293.16 390.82,293.49 389.60,293.60 389.60,306.40 391.82,306.84 392.60,307.40 393.16,308.18 393.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="400.00" y="400.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_16_0 :D3_4_0 :D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_17_0 :D3_12_0 :D3_13_0 :D3_13_1 :D3_15_0" shape="393.60,410.40 406.40,410.40 406.84,408.18 407.40,407.40 408.18,406.84 409.18,406.51 410.40,406.40 410.40,393.60 408.18,393.16 407.40,392.60 406.84,391.82 406.51,390.82 406.40,389.60 393.60,389.60 393.16,391.82 392.60,392.60 391.82,393.16 390.82,393.49 389.60,393.60 389.60,406.40 391.82,406.84 392.60,407.40 393.16,408.18 393.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="D4" type="priority" x="400.00" y="500.00" incLanes="top3D4_0 top3D4_1 E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_16_0 :D4_4_0 :D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_17_0 :D4_12_0 :D4_13_0 :D4_13_1 :D4_15_0" shape="393.60,510.40 406.40,510.40 406.84,508.18 407.40,507.40 408.18,506.84 409.18,506.51 410.40,506.40 410.40,493.60 408.18,493.16 407.40,492.60 406.84,491.82 406.51,490.82 406.40,489.60 393.60,489.60 393.16,491.82 392.60,492.60 391.82,493.16 390.82,493.49 389.60,493.60 389.60,506.40 391.82,506.84 392.60,507.40 393.16,508.18 393.49,509.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E0" type="priority" x="500.00" y="100.00" incLanes="E1E0_0 E1E0_1 right0E0_0 right0E0_1 bottom4E0_0 bottom4E0_1 D0E0_0 D0E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_16_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_17_0 :E0_12_0 :E0_13_0 :E0_13_1 :E0_15_0" shape="493.60,110.40 506.40,110.40 506.84,108.18 507.40,107.40 508.18,106.84 509.18,106.51 510.40,106.40 510.40,93.60 508.18,93.16 507.40,92.60 506.84,91.82 506.51,90.82 506.40,89.60 493.60,89.60 493.16,91.82 492.60,92.60 491.82,93.16 490.82,93.49 489.60,93.60 489.60,106.40 491.82,106.84 492.60,107.40 493.16,108.18 493.49,109.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E1" type="priority" x="500.00" y="200.00" incLanes="E2E1_0 E2E1_1 right1E1_0 right1E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_16_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_17_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_15_0" shape="493.60,210.40 506.40,210.40 506.84,208.18 507.40,207.40 508.18,206.84 509.18,206.51 510.40,206.40 510.40,193.60 508.18,193.16 507.40,192.60 506.84,191.82 506.51,190.82 506.40,189.60 493.60,189.60 493.16,191.82 492.60,192.60 491.82,193.16 490.82,193.49 489.60,193.60 489.60,206.40 491.82,206.84 492.60,207.40 493.16,208.18 493.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="500.00" y="300.00" incLanes="E3E2_0 E3E2_1 right2E2_0 right2E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_16_0 :E2_4_0 :E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_17_0 :E2_12_0 :E2_13_0 :E2_13_1 :E2_15_0" shape="493.60,310.40 506.40,310.40 506.84,308.18 507.40,307.40 508.18,306.84 509.18,306.51 510.40,306.40 510.40,293.60 508.18,293.16 507.40,292.60 506.84,291.82 506.51,290.82 506.40,289.60 493.60,289.60 493.16,291.82 492.60,292.60 491.82,293.16 490.82,293.49 489.60,293.60 489.60,306.40 491.82,306.84 492.60,307.40 493.16,308.18 493.49,309.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="500.00" y="400.00" incLanes="E4E3_0 E4E3_1 right3E3_0 right3E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_16_0 :E3_4_0 :E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_17_0 :E3_12_0 :E3_13_0 :E3_13_1 :E3_15_0" shape="493.60,410.40 506.40,410.40 506.84,408.18 507.40,407.40 508.18,406.84 509.18,406.51 510.40,406.40 510.40,393.60 508.18,393.16 507.40,392.60 506.84,391.82 506.51,390.82 506.40,389.60 493.60,389.60 493.16,391.82 492.60,392.60 491.82,393.16 490.82,393.49 489.60,393.60 489.60,406.40 491.82,406.84 492.60,407.40 493.16,408.18 493.49,409.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="E4" type="priority" x="500.00" y="500.00" incLanes="top4E4_0 top4E4_1 right4E4_0 right4E4_1 E3E4_0 E3E4_1 D4E4_0 D4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_16_0 :E4_4_0 :E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_17_0 :E4_12_0 :E4_13_0 :E4_13_1 :E4_15_0" shape="493.60,510.40 506.40,510.40 506.84,508.18 507.40,507.40 508.18,506.84 509.18,506.51 510.40,506.40 510.40,493.60 508.18,493.16 507.40,492.60 506.84,491.82 506.51,490.82 506.40,489.60 493.60,489.60 493.16,491.82 492.60,492.60 491.82,493.16 490.82,493.49 489.60,493.60 489.60,506.40 491.82,506.84 492.60,507.40 493.16,508.18 493.49,509.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="100.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes="" shape="100.00,0.00 93.60,0.00 100.00,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="200.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes="" shape="200.00,0.00 193.60,0.00 200.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="300.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes="" shape="300.00,0.00 293.60,0.00 300.00,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="400.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes="" shape="400.00,0.00 393.60,0.00 400.00,0.00" fringe="outer"/>
    <junction id="bottom4" type="dead_end" x="500.00" y="0.00" incLanes="E0bottom4_0 E0bottom4_1" intLanes="" shape="500.00,0.00 493.60,0.00 500.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="100.00" incLanes="A0left0_0 A0left0_1" intLanes="" shape="0.00,100.00 0.00,106.40 0.00,100.00" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="200.00" incLanes="A1left1_0 A1left1_1" intLanes="" shape="0.00,200.00 0.00,206.40 0.00,200.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="300.00" incLanes="A2left2_0 A2left2_1" intLanes="" shape="0.00,300.00 0.00,306.40 0.00,300.00" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="400.00" incLanes="A3left3_0 A3left3_1" intLanes="" shape="0.00,400.00 0.00,406.40 0.00,400.00" fringe="outer"/>
    <junction id="left4" type="dead_end" x="0.00" y="500.00" incLanes="A4left4_0 A4left4_1" intLanes="" shape="0.00,500.00 0.00,506.40 0.00,500.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="600.00" y="100.00" incLanes="E0right0_0 E0right0_1" intLanes="" shape="600.00,100.00 600.00,93.60 600.00,100.00" fringe="outer"/>
    <junction id="right1" type="dead_end" x="600.00" y="200.00" incLanes="E1right1_0 E1right1_1" intLanes="" shape="600.00,200.00 600.00,193.60 600.00,200.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="600.00" y="300.00" incLanes="E2right2_0 E2right2_1" intLanes="" shape="600.00,300.00 600.00,293.60 600.00,300.00" fringe="outer"/>
    <junction id="right3" type="dead_end" x="600.00" y="400.00" incLanes="E3right3_0 E3right3_1" intLanes="" shape="600.00,400.00 600.00,393.60 600.00,400.00" fringe="outer"/>
    <junction id="right4" type="dead_end" x="600.00" y="500.00" incLanes="E4right4_0 E4right4_1" intLanes="" shape="600.00,500.00 600.00,493.60 600.00,500.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="100.00" y="600.00" incLanes="A4top0_0 A4top0_1" intLanes="" shape="100.00,600.00 106.40,600.00 100.00,600.00" fringe="outer"/>
    <junction id="top1" type="dead_end" x="200.00" y="600.00" incLanes="B4top1_0 B4top1_1" intLanes="" shape="200.00,600.00 206.40,600.00 200.00,600.00" fringe="outer"/>
    <junction id="top2" type="dead_end" x="300.00" y="600.00" incLanes="C4top2_0 C4top2_1" intLanes="" shape="300.00,600.00 306.40,600.00 300.00,600.00" fringe="outer"/>
    <junction id="top3" type="dead_end" x="400.00" y="600.00" incLanes="D4top3_0 D4top3_1" intLanes="" shape="400.00,600.00 406.40,600.00 400.00,600.00" fringe="outer"/>
    <junction id="top4" type="dead_end" x="500.00" y="600.00" incLanes="E4top4_0 E4top4_1" intLanes="" shape="500.00,600.00 506.40,600.00 500.00,600.00" fringe="outer"/>

    <junction id=":A0_16_0" type="internal" x="99.11" y="105.44" incLanes=":A0_3_0 bottom0A0_0 bottom0A0_1" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_17_0" type="internal" x="100.89" y="94.56" incLanes=":A0_11_0 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A1_16_0" type="internal" x="99.11" y="205.44" incLanes=":A1_3_0 A0A1_0 A0A1_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="100.89" y="194.56" incLanes=":A1_11_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A2_16_0" type="internal" x="99.11" y="305.44" incLanes=":A2_3_0 A1A2_0 A1A2_1" intLanes=":A2_5_0 :A2_5_1 :A2_7_0 :A2_8_0 :A2_9_0 :A2_9_1 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A2_17_0" type="internal" x="100.89" y="294.56" incLanes=":A2_11_0 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_1_1 :A2_5_0 :A2_5_1 :A2_7_0 :A2_13_0 :A2_13_1 :A2_15_0"/>
    <junction id=":A3_16_0" type="internal" x="99.11" y="405.44" incLanes=":A3_3_0 A2A3_0 A2A3_1" intLanes=":A3_5_0 :A3_5_1 :A3_7_0 :A3_8_0 :A3_9_0 :A3_9_1 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A3_17_0" type="internal" x="100.89" y="394.56" incLanes=":A3_11_0 A4A3_0 A4A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_1_1 :A3_5_0 :A3_5_1 :A3_7_0 :A3_13_0 :A3_13_1 :A3_15_0"/>
    <junction id=":A4_16_0" type="internal" x="99.11" y="505.44" incLanes=":A4_3_0 A3A4_0 A3A4_1" intLanes=":A4_5_0 :A4_5_1 :A4_7_0 :A4_8_0 :A4_9_0 :A4_9_1 :A4_13_0 :A4_13_1 :A4_15_0"/>
    <junction id=":A4_17_0" type="internal" x="100.89" y="494.56" incLanes=":A4_11_0 top0A4_0 top0A4_1" intLanes=":A4_0_0 :A4_1_0 :A4_1_1 :A4_5_0 :A4_5_1 :A4_7_0 :A4_13_0 :A4_13_1 :A4_15_0"/>
    <junction id=":B0_16_0" type="internal" x="199.11" y="105.44" incLanes=":B0_3_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_17_0" type="internal" x="200.89" y="94.56" incLanes=":B0_11_0 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B1_16_0" type="internal" x="199.11" y="205.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="200.89" y="194.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B2_16_0" type="internal" x="199.11" y="305.44" incLanes=":B2_3_0 B1B2_0 B1B2_1" intLanes=":B2_5_0 :B2_5_1 :B2_7_0 :B2_8_0 :B2_9_0 :B2_9_1 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B2_17_0" type="internal" x="200.89" y="294.56" incLanes=":B2_11_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_5_0 :B2_5_1 :B2_7_0 :B2_13_0 :B2_13_1 :B2_15_0"/>
    <junction id=":B3_16_0" type="internal" x="199.11" y="405.44" incLanes=":B3_3_0 B2B3_0 B2B3_1" intLanes=":B3_5_0 :B3_5_1 :B3_7_0 :B3_8_0 :B3_9_0 :B3_9_1 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B3_17_0" type="internal" x="200.89" y="394.56" incLanes=":B3_11_0 B4B3_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_1_1 :B3_5_0 :B3_5_1 :B3_7_0 :B3_13_0 :B3_13_1 :B3_15_0"/>
    <junction id=":B4_16_0" type="internal" x="199.11" y="505.44" incLanes=":B4_3_0 B3B4_0 B3B4_1" intLanes=":B4_5_0 :B4_5_1 :B4_7_0 :B4_8_0 :B4_9_0 :B4_9_1 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":B4_17_0" type="internal" x="200.89" y="494.56" incLanes=":B4_11_0 top1B4_0 top1B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_1_1 :B4_5_0 :B4_5_1 :B4_7_0 :B4_13_0 :B4_13_1 :B4_15_0"/>
    <junction id=":C0_16_0" type="internal" x="299.11" y="105.44" incLanes=":C0_3_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_17_0" type="internal" x="300.89" y="94.56" incLanes=":C0_11_0 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C1_16_0" type="internal" x="299.11" y="205.44" incLanes=":C1_3_0 C0C1_0 C0C1_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="300.89" y="194.56" incLanes=":C1_11_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C2_16_0" type="internal" x="299.11" y="305.44" incLanes=":C2_3_0 C1C2_0 C1C2_1" intLanes=":C2_5_0 :C2_5_1 :C2_7_0 :C2_8_0 :C2_9_0 :C2_9_1 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C2_17_0" type="internal" x="300.89" y="294.56" incLanes=":C2_11_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_5_1 :C2_7_0 :C2_13_0 :C2_13_1 :C2_15_0"/>
    <junction id=":C3_16_0" type="internal" x="299.11" y="405.44" incLanes=":C3_3_0 C2C3_0 C2C3_1" intLanes=":C3_5_0 :C3_5_1 :C3_7_0 :C3_8_0 :C3_9_0 :C3_9_1 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C3_17_0" type="internal" x="300.89" y="394.56" incLanes=":C3_11_0 C4C3_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_1_1 :C3_5_0 :C3_5_1 :C3_7_0 :C3_13_0 :C3_13_1 :C3_15_0"/>
    <junction id=":C4_16_0" type="internal" x="299.11" y="505.44" incLanes=":C4_3_0 C3C4_0 C3C4_1" intLanes=":C4_5_0 :C4_5_1 :C4_7_0 :C4_8_0 :C4_9_0 :C4_9_1 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":C4_17_0" type="internal" x="300.89" y="494.56" incLanes=":C4_11_0 top2C4_0 top2C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_1_1 :C4_5_0 :C4_5_1 :C4_7_0 :C4_13_0 :C4_13_1 :C4_15_0"/>
    <junction id=":D0_16_0" type="internal" x="399.11" y="105.44" incLanes=":D0_3_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_17_0" type="internal" x="400.89" y="94.56" incLanes=":D0_11_0 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D1_16_0" type="internal" x="399.11" y="205.44" incLanes=":D1_3_0 D0D1_0 D0D1_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="400.89" y="194.56" incLanes=":D1_11_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D2_16_0" type="internal" x="399.11" y="305.44" incLanes=":D2_3_0 D1D2_0 D1D2_1" intLanes=":D2_5_0 :D2_5_1 :D2_7_0 :D2_8_0 :D2_9_0 :D2_9_1 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D2_17_0" type="internal" x="400.89" y="294.56" incLanes=":D2_11_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_1_1 :D2_5_0 :D2_5_1 :D2_7_0 :D2_13_0 :D2_13_1 :D2_15_0"/>
    <junction id=":D3_16_0" type="internal" x="399.11" y="405.44" incLanes=":D3_3_0 D2D3_0 D2D3_1" intLanes=":D3_5_0 :D3_5_1 :D3_7_0 :D3_8_0 :D3_9_0 :D3_9_1 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D3_17_0" type="internal" x="400.89" y="394.56" incLanes=":D3_11_0 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_1_1 :D3_5_0 :D3_5_1 :D3_7_0 :D3_13_0 :D3_13_1 :D3_15_0"/>
    <junction id=":D4_16_0" type="internal" x="399.11" y="505.44" incLanes=":D4_3_0 D3D4_0 D3D4_1" intLanes=":D4_5_0 :D4_5_1 :D4_7_0 :D4_8_0 :D4_9_0 :D4_9_1 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":D4_17_0" type="internal" x="400.89" y="494.56" incLanes=":D4_11_0 top3D4_0 top3D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_1_1 :D4_5_0 :D4_5_1 :D4_7_0 :D4_13_0 :D4_13_1 :D4_15_0"/>
    <junction id=":E0_16_0" type="internal" x="499.11" y="105.44" incLanes=":E0_3_0 bottom4E0_0 bottom4E0_1" intLanes=":E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E0_17_0" type="internal" x="500.89" y="94.56" incLanes=":E0_11_0 E1E0_0 E1E0_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_5_0 :E0_5_1 :E0_7_0 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E1_16_0" type="internal" x="499.11" y="205.44" incLanes=":E1_3_0 E0E1_0 E0E1_1" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_17_0" type="internal" x="500.89" y="194.56" incLanes=":E1_11_0 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E2_16_0" type="internal" x="499.11" y="305.44" incLanes=":E2_3_0 E1E2_0 E1E2_1" intLanes=":E2_5_0 :E2_5_1 :E2_7_0 :E2_8_0 :E2_9_0 :E2_9_1 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E2_17_0" type="internal" x="500.89" y="294.56" incLanes=":E2_11_0 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_1_1 :E2_5_0 :E2_5_1 :E2_7_0 :E2_13_0 :E2_13_1 :E2_15_0"/>
    <junction id=":E3_16_0" type="internal" x="499.11" y="405.44" incLanes=":E3_3_0 E2E3_0 E2E3_1" intLanes=":E3_5_0 :E3_5_1 :E3_7_0 :E3_8_0 :E3_9_0 :E3_9_1 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E3_17_0" type="internal" x="500.89" y="394.56" incLanes=":E3_11_0 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_1_1 :E3_5_0 :E3_5_1 :E3_7_0 :E3_13_0 :E3_13_1 :E3_15_0"/>
    <junction id=":E4_16_0" type="internal" x="499.11" y="505.44" incLanes=":E4_3_0 E3E4_0 E3E4_1" intLanes=":E4_5_0 :E4_5_1 :E4_7_0 :E4_8_0 :E4_9_0 :E4_9_1 :E4_13_0 :E4_13_1 :E4_15_0"/>
    <junction id=":E4_17_0" type="internal" x="500.89" y="494.56" incLanes=":E4_11_0 top4E4_0 top4E4_1" intLanes=":E4_0_0 :E4_1_0 :E4_1_1 :E4_5_0 :E4_5_1 :E4_7_0 :E4_13_0 :E4_13_1 :E4_15_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_9_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_1" dir="s" state="M"/>
    <connection from="A0A1" to="A1left1" fromLane="1" toLane="1" via=":A1_11_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_12_0" dir="r" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_13_0" dir="s" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_13_1" dir="s" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_15_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" dir="r" state="M"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" dir="s" state="M"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" dir="s" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_3_0" dir="l" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_8_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_9_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_1" dir="s" state="M"/>
    <connection from="A1A2" to="A2left2" fromLane="1" toLane="1" via=":A2_11_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_3_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_8_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="0" toLane="0" via=":A3_9_0" dir="s" state="M"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_9_1" dir="s" state="M"/>
    <connection from="A2A3" to="A3left3" fromLane="1" toLane="1" via=":A3_11_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_13_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_13_1" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" dir="r" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_1_1" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_3_0" dir="l" state="m"/>
    <connection from="A3A4" to="A4B4" fromLane="0" toLane="0" via=":A4_8_0" dir="r" state="M"/>
    <connection from="A3A4" to="A4top0" fromLane="0" toLane="0" via=":A4_9_0" dir="s" state="M"/>
    <connection from="A3A4" to="A4top0" fromLane="1" toLane="1" via=":A4_9_1" dir="s" state="M"/>
    <connection from="A3A4" to="A4left4" fromLane="1" toLane="1" via=":A4_11_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_12_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_13_0" dir="s" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_13_1" dir="s" state="m"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_15_0" dir="l" state="m"/>
    <connection from="A4A3" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" dir="r" state="M"/>
    <connection from="A4A3" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" dir="s" state="M"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_1_1" dir="s" state="M"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_3_0" dir="l" state="m"/>
    <connection from="A4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_12_0" dir="r" state="m"/>
    <connection from="A4B4" to="B4C4" fromLane="0" toLane="0" via=":B4_13_0" dir="s" state="m"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_13_1" dir="s" state="m"/>
    <connection from="A4B4" to="B4top1" fromLane="1" toLane="1" via=":B4_15_0" dir="l" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_4_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_5_0" dir="s" state="m"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_5_1" dir="s" state="m"/>
    <connection from="B0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_7_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_12_0" dir="r" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_13_0" dir="s" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_13_1" dir="s" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_15_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_5_0" dir="s" state="m"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_5_1" dir="s" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_7_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" dir="s" state="M"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" dir="s" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_3_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_8_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_9_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_1" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_11_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_4_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_5_0" dir="s" state="m"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_5_1" dir="s" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_7_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" dir="s" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_1" dir="s" state="M"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_11_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_12_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_13_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_1" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3A4" fromLane="0" toLane="0" via=":A3_4_0" dir="r" state="m"/>
    <connection from="B3A3" to="A3left3" fromLane="0" toLane="0" via=":A3_5_0" dir="s" state="m"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_5_1" dir="s" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_7_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" dir="r" state="M"/>
    <connection from="B3B4" to="B4top1" fromLane="0" toLane="0" via=":B4_9_0" dir="s" state="M"/>
    <connection from="B3B4" to="B4top1" fromLane="1" toLane="1" via=":B4_9_1" dir="s" state="M"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_11_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_12_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_13_0" dir="s" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_1" dir="s" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_15_0" dir="l" state="m"/>
    <connection from="B4A4" to="A4top0" fromLane="0" toLane="0" via=":A4_4_0" dir="r" state="m"/>
    <connection from="B4A4" to="A4left4" fromLane="0" toLane="0" via=":A4_5_0" dir="s" state="m"/>
    <connection from="B4A4" to="A4left4" fromLane="1" toLane="1" via=":A4_5_1" dir="s" state="m"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_7_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="s" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_1" dir="s" state="M"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_12_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_13_0" dir="s" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_13_1" dir="s" state="m"/>
    <connection from="B4C4" to="C4top2" fromLane="1" toLane="1" via=":C4_15_0" dir="l" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="m"/>
    <connection from="C0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_9_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_12_0" dir="r" state="m"/>
    <connection from="C0D0" to="D0E0" fromLane="0" toLane="0" via=":D0_13_0" dir="s" state="m"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_13_1" dir="s" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_15_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" dir="s" state="M"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_1" dir="s" state="M"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_3_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_9_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_1" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" dir="s" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" dir="s" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_5_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_1" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_7_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" dir="r" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_9_0" dir="s" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_1" dir="s" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_12_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_13_0" dir="s" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_13_1" dir="s" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_15_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_5_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_5_1" dir="s" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_1" dir="s" state="M"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_3_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_8_0" dir="r" state="M"/>
    <connection from="C3C4" to="C4top2" fromLane="0" toLane="0" via=":C4_9_0" dir="s" state="M"/>
    <connection from="C3C4" to="C4top2" fromLane="1" toLane="1" via=":C4_9_1" dir="s" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_11_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_12_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_13_0" dir="s" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_1" dir="s" state="m"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_15_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4top1" fromLane="0" toLane="0" via=":B4_4_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4A4" fromLane="0" toLane="0" via=":B4_5_0" dir="s" state="m"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_5_1" dir="s" state="m"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_7_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" dir="s" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_1" dir="s" state="M"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_12_0" dir="r" state="m"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_13_0" dir="s" state="m"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_1" dir="s" state="m"/>
    <connection from="C4D4" to="D4top3" fromLane="1" toLane="1" via=":D4_15_0" dir="l" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" dir="s" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" dir="s" state="m"/>
    <connection from="D0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_7_0" dir="l" state="m"/>
    <connection from="D0D1" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" dir="r" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_9_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_1" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" dir="l" state="m"/>
    <connection from="D0E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_12_0" dir="r" state="m"/>
    <connection from="D0E0" to="E0right0" fromLane="0" toLane="0" via=":E0_13_0" dir="s" state="m"/>
    <connection from="D0E0" to="E0right0" fromLane="1" toLane="1" via=":E0_13_1" dir="s" state="m"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_15_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_7_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" dir="s" state="M"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_1" dir="s" state="M"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_3_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_8_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_9_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_1" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" dir="r" state="m"/>
    <connection from="D1E1" to="E1right1" fromLane="0" toLane="0" via=":E1_13_0" dir="s" state="m"/>
    <connection from="D1E1" to="E1right1" fromLane="1" toLane="1" via=":E1_13_1" dir="s" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_15_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_5_1" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_7_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" dir="s" state="M"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_3_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_8_0" dir="r" state="M"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_9_0" dir="s" state="M"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_1" dir="s" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_11_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2E1" fromLane="0" toLane="0" via=":E2_12_0" dir="r" state="m"/>
    <connection from="D2E2" to="E2right2" fromLane="0" toLane="0" via=":E2_13_0" dir="s" state="m"/>
    <connection from="D2E2" to="E2right2" fromLane="1" toLane="1" via=":E2_13_1" dir="s" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_15_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_4_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_5_0" dir="s" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_1" dir="s" state="m"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_7_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_1" dir="s" state="M"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_3_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_8_0" dir="r" state="M"/>
    <connection from="D3D4" to="D4top3" fromLane="0" toLane="0" via=":D4_9_0" dir="s" state="M"/>
    <connection from="D3D4" to="D4top3" fromLane="1" toLane="1" via=":D4_9_1" dir="s" state="M"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_11_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3E2" fromLane="0" toLane="0" via=":E3_12_0" dir="r" state="m"/>
    <connection from="D3E3" to="E3right3" fromLane="0" toLane="0" via=":E3_13_0" dir="s" state="m"/>
    <connection from="D3E3" to="E3right3" fromLane="1" toLane="1" via=":E3_13_1" dir="s" state="m"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_15_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4top2" fromLane="0" toLane="0" via=":C4_4_0" dir="r" state="m"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_5_0" dir="s" state="m"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_1" dir="s" state="m"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_7_0" dir="l" state="m"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="r" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" dir="s" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_1" dir="s" state="M"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" dir="l" state="m"/>
    <connection from="D4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_12_0" dir="r" state="m"/>
    <connection from="D4E4" to="E4right4" fromLane="0" toLane="0" via=":E4_13_0" dir="s" state="m"/>
    <connection from="D4E4" to="E4right4" fromLane="1" toLane="1" via=":E4_13_1" dir="s" state="m"/>
    <connection from="D4E4" to="E4top4" fromLane="1" toLane="1" via=":E4_15_0" dir="l" state="m"/>
    <connection from="E0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_4_0" dir="r" state="m"/>
    <connection from="E0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_5_0" dir="s" state="m"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_5_1" dir="s" state="m"/>
    <connection from="E0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_7_0" dir="l" state="m"/>
    <connection from="E0E1" to="E1right1" fromLane="0" toLane="0" via=":E1_8_0" dir="r" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="0" toLane="0" via=":E1_9_0" dir="s" state="M"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_9_1" dir="s" state="M"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_11_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_4_0" dir="r" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" dir="s" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" dir="s" state="m"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_7_0" dir="l" state="m"/>
    <connection from="E1E0" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" dir="r" state="M"/>
    <connection from="E1E0" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" dir="s" state="M"/>
    <connection from="E1E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_1_1" dir="s" state="M"/>
    <connection from="E1E0" to="E0right0" fromLane="1" toLane="1" via=":E0_3_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2right2" fromLane="0" toLane="0" via=":E2_8_0" dir="r" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_9_0" dir="s" state="M"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_9_1" dir="s" state="M"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_11_0" dir="l" state="m"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_4_0" dir="r" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_5_0" dir="s" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_5_1" dir="s" state="m"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" dir="r" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" dir="s" state="M"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" dir="s" state="M"/>
    <connection from="E2E1" to="E1right1" fromLane="1" toLane="1" via=":E1_3_0" dir="l" state="m"/>
    <connection from="E2E3" to="E3right3" fromLane="0" toLane="0" via=":E3_8_0" dir="r" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_9_0" dir="s" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_9_1" dir="s" state="M"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_11_0" dir="l" state="m"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_4_0" dir="r" state="m"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_5_0" dir="s" state="m"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_1" dir="s" state="m"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_0" dir="l" state="m"/>
    <connection from="E3E2" to="E2D2" fromLane="0" toLane="0" via=":E2_0_0" dir="r" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_1_0" dir="s" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_1" dir="s" state="M"/>
    <connection from="E3E2" to="E2right2" fromLane="1" toLane="1" via=":E2_3_0" dir="l" state="m"/>
    <connection from="E3E4" to="E4right4" fromLane="0" toLane="0" via=":E4_8_0" dir="r" state="M"/>
    <connection from="E3E4" to="E4top4" fromLane="0" toLane="0" via=":E4_9_0" dir="s" state="M"/>
    <connection from="E3E4" to="E4top4" fromLane="1" toLane="1" via=":E4_9_1" dir="s" state="M"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_11_0" dir="l" state="m"/>
    <connection from="E4D4" to="D4top3" fromLane="0" toLane="0" via=":D4_4_0" dir="r" state="m"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" dir="s" state="m"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_1" dir="s" state="m"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_7_0" dir="l" state="m"/>
    <connection from="E4E3" to="E3D3" fromLane="0" toLane="0" via=":E3_0_0" dir="r" state="M"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_1_0" dir="s" state="M"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_1" dir="s" state="M"/>
    <connection from="E4E3" to="E3right3" fromLane="1" toLane="1" via=":E3_3_0" dir="l" state="m"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_8_0" dir="r" state="M"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_9_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_1" dir="s" state="M"/>
    <connection from="bottom0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_11_0" dir="l" state="m"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" dir="r" state="M"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_9_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_1" dir="s" state="M"/>
    <connection from="bottom1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_11_0" dir="l" state="m"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_8_0" dir="r" state="M"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_9_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_1" dir="s" state="M"/>
    <connection from="bottom2C0" to="C0B0" fromLane="1" toLane="1" via=":C0_11_0" dir="l" state="m"/>
    <connection from="bottom3D0" to="D0E0" fromLane="0" toLane="0" via=":D0_8_0" dir="r" state="M"/>
    <connection from="bottom3D0" to="D0D1" fromLane="0" toLane="0" via=":D0_9_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_9_1" dir="s" state="M"/>
    <connection from="bottom3D0" to="D0C0" fromLane="1" toLane="1" via=":D0_11_0" dir="l" state="m"/>
    <connection from="bottom4E0" to="E0right0" fromLane="0" toLane="0" via=":E0_8_0" dir="r" state="M"/>
    <connection from="bottom4E0" to="E0E1" fromLane="0" toLane="0" via=":E0_9_0" dir="s" state="M"/>
    <connection from="bottom4E0" to="E0E1" fromLane="1" toLane="1" via=":E0_9_1" dir="s" state="M"/>
    <connection from="bottom4E0" to="E0D0" fromLane="1" toLane="1" via=":E0_11_0" dir="l" state="m"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_12_0" dir="r" state="m"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_13_0" dir="s" state="m"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_13_1" dir="s" state="m"/>
    <connection from="left0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_15_0" dir="l" state="m"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" dir="r" state="m"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" dir="s" state="m"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" dir="s" state="m"/>
    <connection from="left1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_15_0" dir="l" state="m"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_12_0" dir="r" state="m"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_13_0" dir="s" state="m"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_13_1" dir="s" state="m"/>
    <connection from="left2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_15_0" dir="l" state="m"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_12_0" dir="r" state="m"/>
    <connection from="left3A3" to="A3B3" fromLane="0" toLane="0" via=":A3_13_0" dir="s" state="m"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_13_1" dir="s" state="m"/>
    <connection from="left3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_15_0" dir="l" state="m"/>
    <connection from="left4A4" to="A4A3" fromLane="0" toLane="0" via=":A4_12_0" dir="r" state="m"/>
    <connection from="left4A4" to="A4B4" fromLane="0" toLane="0" via=":A4_13_0" dir="s" state="m"/>
    <connection from="left4A4" to="A4B4" fromLane="1" toLane="1" via=":A4_13_1" dir="s" state="m"/>
    <connection from="left4A4" to="A4top0" fromLane="1" toLane="1" via=":A4_15_0" dir="l" state="m"/>
    <connection from="right0E0" to="E0E1" fromLane="0" toLane="0" via=":E0_4_0" dir="r" state="m"/>
    <connection from="right0E0" to="E0D0" fromLane="0" toLane="0" via=":E0_5_0" dir="s" state="m"/>
    <connection from="right0E0" to="E0D0" fromLane="1" toLane="1" via=":E0_5_1" dir="s" state="m"/>
    <connection from="right0E0" to="E0bottom4" fromLane="1" toLane="1" via=":E0_7_0" dir="l" state="m"/>
    <connection from="right1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" dir="r" state="m"/>
    <connection from="right1E1" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" dir="s" state="m"/>
    <connection from="right1E1" to="E1D1" fromLane="1" toLane="1" via=":E1_5_1" dir="s" state="m"/>
    <connection from="right1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_7_0" dir="l" state="m"/>
    <connection from="right2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" dir="r" state="m"/>
    <connection from="right2E2" to="E2D2" fromLane="0" toLane="0" via=":E2_5_0" dir="s" state="m"/>
    <connection from="right2E2" to="E2D2" fromLane="1" toLane="1" via=":E2_5_1" dir="s" state="m"/>
    <connection from="right2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_7_0" dir="l" state="m"/>
    <connection from="right3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_4_0" dir="r" state="m"/>
    <connection from="right3E3" to="E3D3" fromLane="0" toLane="0" via=":E3_5_0" dir="s" state="m"/>
    <connection from="right3E3" to="E3D3" fromLane="1" toLane="1" via=":E3_5_1" dir="s" state="m"/>
    <connection from="right3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_7_0" dir="l" state="m"/>
    <connection from="right4E4" to="E4top4" fromLane="0" toLane="0" via=":E4_4_0" dir="r" state="m"/>
    <connection from="right4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_5_0" dir="s" state="m"/>
    <connection from="right4E4" to="E4D4" fromLane="1" toLane="1" via=":E4_5_1" dir="s" state="m"/>
    <connection from="right4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_7_0" dir="l" state="m"/>
    <connection from="top0A4" to="A4left4" fromLane="0" toLane="0" via=":A4_0_0" dir="r" state="M"/>
    <connection from="top0A4" to="A4A3" fromLane="0" toLane="0" via=":A4_1_0" dir="s" state="M"/>
    <connection from="top0A4" to="A4A3" fromLane="1" toLane="1" via=":A4_1_1" dir="s" state="M"/>
    <connection from="top0A4" to="A4B4" fromLane="1" toLane="1" via=":A4_3_0" dir="l" state="m"/>
    <connection from="top1B4" to="B4A4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="M"/>
    <connection from="top1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_1_0" dir="s" state="M"/>
    <connection from="top1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_1" dir="s" state="M"/>
    <connection from="top1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_3_0" dir="l" state="m"/>
    <connection from="top2C4" to="C4B4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="M"/>
    <connection from="top2C4" to="C4C3" fromLane="0" toLane="0" via=":C4_1_0" dir="s" state="M"/>
    <connection from="top2C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_1" dir="s" state="M"/>
    <connection from="top2C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_0" dir="l" state="m"/>
    <connection from="top3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_0_0" dir="r" state="M"/>
    <connection from="top3D4" to="D4D3" fromLane="0" toLane="0" via=":D4_1_0" dir="s" state="M"/>
    <connection from="top3D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_1" dir="s" state="M"/>
    <connection from="top3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_0" dir="l" state="m"/>
    <connection from="top4E4" to="E4D4" fromLane="0" toLane="0" via=":E4_0_0" dir="r" state="M"/>
    <connection from="top4E4" to="E4E3" fromLane="0" toLane="0" via=":E4_1_0" dir="s" state="M"/>
    <connection from="top4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_1" dir="s" state="M"/>
    <connection from="top4E4" to="E4right4" fromLane="1" toLane="1" via=":E4_3_0" dir="l" state="m"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="1" via=":A0_16_0" dir="l" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="1" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_3" to="A2B2" fromLane="0" toLane="1" via=":A2_16_0" dir="l" state="m"/>
    <connection from=":A2_16" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_4" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_5" to="A2left2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_7" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_8" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2left2" fromLane="0" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from=":A2_17" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_12" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_13" to="A2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_15" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_3" to="A3B3" fromLane="0" toLane="1" via=":A3_16_0" dir="l" state="m"/>
    <connection from=":A3_16" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_4" to="A3A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_5" to="A3left3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_7" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_8" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_9" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_9" to="A3A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_11" to="A3left3" fromLane="0" toLane="1" via=":A3_17_0" dir="l" state="m"/>
    <connection from=":A3_17" to="A3left3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_12" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_13" to="A3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A3_15" to="A3A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_0" to="A4left4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_1" to="A4A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_3" to="A4B4" fromLane="0" toLane="1" via=":A4_16_0" dir="l" state="m"/>
    <connection from=":A4_16" to="A4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_4" to="A4top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_5" to="A4left4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_5" to="A4left4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_7" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_8" to="A4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_9" to="A4top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_9" to="A4top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_11" to="A4left4" fromLane="0" toLane="1" via=":A4_17_0" dir="l" state="m"/>
    <connection from=":A4_17" to="A4left4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_12" to="A4A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A4_13" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_13" to="A4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A4_15" to="A4top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="l" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_5" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_7" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2A2" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_13" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_3" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="l" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3A3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3A3" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_13" to="B3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B3_15" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_3" to="B4C4" fromLane="0" toLane="1" via=":B4_16_0" dir="l" state="m"/>
    <connection from=":B4_16" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4A4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_9" to="B4top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_11" to="B4A4" fromLane="0" toLane="1" via=":B4_17_0" dir="l" state="m"/>
    <connection from=":B4_17" to="B4A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_13" to="B4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B4_15" to="B4top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="1" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="1" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_4" to="C4top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_9" to="C4top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_9" to="C4top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_15" to="C4top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="1" via=":D0_16_0" dir="l" state="m"/>
    <connection from=":D0_16" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_8" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_3" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="l" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_4" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_5" to="D2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_8" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" via=":D3_16_0" dir="l" state="m"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3C3" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D3_15" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" via=":D4_16_0" dir="l" state="m"/>
    <connection from=":D4_16" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_4" to="D4top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_9" to="D4top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_9" to="D4top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_11" to="D4C4" fromLane="0" toLane="1" via=":D4_17_0" dir="l" state="m"/>
    <connection from=":D4_17" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_12" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D4_15" to="D4top3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_3" to="E0right0" fromLane="0" toLane="1" via=":E0_16_0" dir="l" state="m"/>
    <connection from=":E0_16" to="E0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_7" to="E0bottom4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_8" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_11" to="E0D0" fromLane="0" toLane="1" via=":E0_17_0" dir="l" state="m"/>
    <connection from=":E0_17" to="E0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_12" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_15" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1right1" fromLane="0" toLane="1" via=":E1_16_0" dir="l" state="m"/>
    <connection from=":E1_16" to="E1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_8" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_9" to="E1E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_15" to="E1E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_1" to="E2E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2right2" fromLane="0" toLane="1" via=":E2_16_0" dir="l" state="m"/>
    <connection from=":E2_16" to="E2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_5" to="E2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_7" to="E2E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_8" to="E2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_9" to="E2E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_11" to="E2D2" fromLane="0" toLane="1" via=":E2_17_0" dir="l" state="m"/>
    <connection from=":E2_17" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_12" to="E2E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_13" to="E2right2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E2_15" to="E2E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_1" to="E3E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3right3" fromLane="0" toLane="1" via=":E3_16_0" dir="l" state="m"/>
    <connection from=":E3_16" to="E3right3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_5" to="E3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_7" to="E3E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_8" to="E3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_9" to="E3E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_11" to="E3D3" fromLane="0" toLane="1" via=":E3_17_0" dir="l" state="m"/>
    <connection from=":E3_17" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_12" to="E3E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E3_13" to="E3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_13" to="E3right3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E3_15" to="E3E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_3" to="E4right4" fromLane="0" toLane="1" via=":E4_16_0" dir="l" state="m"/>
    <connection from=":E4_16" to="E4right4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_4" to="E4top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_5" to="E4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_7" to="E4E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_8" to="E4right4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_9" to="E4top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_9" to="E4top4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_11" to="E4D4" fromLane="0" toLane="1" via=":E4_17_0" dir="l" state="m"/>
    <connection from=":E4_17" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_12" to="E4E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E4_13" to="E4right4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_13" to="E4right4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E4_15" to="E4top4" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
