<?xml version="1.0" encoding="UTF-8"?>
<!-- A signalised T-junction at the origin: junction square [-5, 5] x [-5, 5]; a one-way road from
     the west (WJ, lane centre y = -1.6) that ends 1 cm short of the junction (a rounding gap),
     a road to the east (JE) that starts 10 cm after it (a real gap), and a two-way road to the
     south (JS southbound at x = -1.6, SJ northbound at x = 1.6). A walking area covers the
     junction's north-west corner [-5, -3] x [3, 5]; a crossing spans the south road at y = -8. -->
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="-100.00,-100.00,100.00,0.00" origBoundary="-100.00,-100.00,100.00,0.00" projParameter="!"/>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" speed="13.89" length="10.00" shape="-5.00,-1.60 5.00,-1.60"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" speed="6.00" length="4.81" shape="-5.00,-1.60 -1.60,-5.00"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" speed="6.00" length="4.81" shape="1.60,-5.00 5.00,-1.60"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="JS SJ">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="-5.00,-8.00 5.00,-8.00"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.00" width="2.00" shape="-5.00,3.00 -3.00,3.00 -3.00,5.00 -5.00,5.00"/>
    </edge>
    <edge id="WJ" from="W" to="J" priority="2">
        <lane id="WJ_0" index="0" speed="13.89" length="94.99" shape="-100.00,-1.60 -5.01,-1.60"/>
    </edge>
    <edge id="JE" from="J" to="E" priority="2">
        <lane id="JE_0" index="0" speed="13.89" length="94.90" shape="5.10,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="JS" from="J" to="S" priority="1">
        <lane id="JS_0" index="0" speed="13.89" length="95.00" shape="-1.60,-5.00 -1.60,-100.00"/>
    </edge>
    <edge id="SJ" from="S" to="J" priority="1">
        <lane id="SJ_0" index="0" speed="13.89" length="95.00" shape="1.60,-100.00 1.60,-5.00"/>
    </edge>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="30" state="GGr"/>
        <phase duration="30" state="rrG"/>
    </tlLogic>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="WJ_0 SJ_0 :J_w0_0" intLanes=":J_0_0 :J_1_0 :J_2_0 :J_c0_0" shape="-5.00,5.00 -5.00,-5.00 5.00,-5.00 5.00,5.00"/>
    <junction id="W" type="dead_end" x="-100.00" y="0.00" incLanes="" intLanes="" shape="-100.00,0.00 -100.00,-3.20"/>
    <junction id="E" type="dead_end" x="100.00" y="0.00" incLanes="JE_0" intLanes="" shape="100.00,-3.20 100.00,0.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-100.00" incLanes="JS_0" intLanes="" shape="-3.20,-100.00 3.20,-100.00"/>
    <connection from="WJ" to="JE" fromLane="0" toLane="0" via=":J_0_0" tl="J" linkIndex="0" dir="s" state="O"/>
    <connection from="WJ" to="JS" fromLane="0" toLane="0" via=":J_1_0" tl="J" linkIndex="1" dir="r" state="O"/>
    <connection from="SJ" to="JE" fromLane="0" toLane="0" via=":J_2_0" tl="J" linkIndex="2" dir="r" state="O"/>
    <connection from=":J_0" to="JE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_1" to="JS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_2" to="JE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J_w0" to=":J_c0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
