<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 04:32:18 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="straight.nod.xml"/>
        <edge-files value="straight.edg.xml"/>
        <connection-files value="straight.con.xml"/>
    </input>

    <output>
        <output-file value="../straight.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-60.00,1000.00,60.00" origBoundary="0.00,-60.00,1000.00,60.00" projParameter="!"/>

    <edge id=":B_0" function="internal">
        <lane id=":B_0_0" index="0" disallow="pedestrian" speed="20.00" length="5.00" shape="498.50,-1.60 503.50,-1.60"/>
    </edge>
    <edge id=":B_c0" function="crossing" crossingEdges="BC">
        <lane id=":B_c0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="501.50,-3.20 501.50,0.00"/>
    </edge>
    <edge id=":B_w0" function="walkingarea">
        <lane id=":B_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.58" width="4.00" shape="500.00,1.50 502.00,1.50 503.50,0.00 499.50,0.00"/>
    </edge>
    <edge id=":B_w1" function="walkingarea">
        <lane id=":B_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.50" width="4.00" shape="499.50,-3.20 503.50,-3.20 503.50,-5.20 502.00,-6.70 500.00,-6.70 498.50,-5.20 498.50,-3.20"/>
    </edge>

    <edge id="AB" from="A" to="B" priority="-1">
        <lane id="AB_0" index="0" allow="pedestrian" speed="20.00" length="498.50" width="2.00" shape="0.00,-4.20 498.50,-4.20"/>
        <lane id="AB_1" index="1" disallow="pedestrian" speed="20.00" length="498.50" shape="0.00,-1.60 498.50,-1.60"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="-1">
        <lane id="BC_0" index="0" allow="pedestrian" speed="20.00" length="496.50" width="2.00" shape="503.50,-4.20 1000.00,-4.20"/>
        <lane id="BC_1" index="1" disallow="pedestrian" speed="20.00" length="496.50" shape="503.50,-1.60 1000.00,-1.60"/>
    </edge>
    <edge id="BPN" from="B" to="PN" priority="-1">
        <lane id="BPN_0" index="0" allow="pedestrian" speed="2.00" length="58.50" width="2.00" shape="501.00,1.50 501.00,60.00"/>
    </edge>
    <edge id="PSB" from="PS" to="B" priority="-1">
        <lane id="PSB_0" index="0" allow="pedestrian" speed="2.00" length="53.30" width="2.00" shape="501.00,-60.00 501.00,-6.70"/>
    </edge>

    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-5.20"/>
    <junction id="B" type="priority" x="500.00" y="0.00" incLanes="PSB_0 AB_0 AB_1 :B_w1_0" intLanes=":B_0_0 :B_c0_0" shape="500.00,1.50 502.00,1.50 502.17,0.67 502.38,0.38 502.67,0.17 503.04,0.04 503.50,0.00 503.50,-5.20 502.67,-5.37 502.38,-5.58 502.17,-5.87 502.04,-6.24 502.00,-6.70 500.00,-6.70 499.83,-5.87 499.62,-5.57 499.33,-5.37 498.96,-5.24 498.50,-5.20 498.50,0.00 499.33,0.17 499.62,0.38 499.83,0.67 499.96,1.04">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="C" type="dead_end" x="1000.00" y="0.00" incLanes="BC_0 BC_1" intLanes="" shape="1000.00,-5.20 1000.00,0.00"/>
    <junction id="PN" type="dead_end" x="500.00" y="60.00" incLanes="BPN_0" intLanes="" shape="502.00,60.00 500.00,60.00"/>
    <junction id="PS" type="dead_end" x="500.00" y="-60.00" incLanes="" intLanes="" shape="500.00,-60.00 502.00,-60.00"/>

    <connection from="AB" to="BC" fromLane="1" toLane="1" via=":B_0_0" dir="s" state="M"/>

    <connection from=":B_0" to="BC" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":B_c0" to=":B_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_w0" to="BPN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_w1" to=":B_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B_w1" to="BC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="PSB" to=":B_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="AB" to=":B_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
