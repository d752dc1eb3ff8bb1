<?xml version="1.0" encoding="UTF-8"?>
<!-- Two one-way roads in a row, A -> B -> C: lane 0 is for buses only, lane 1 for everyone.
     No internal lanes: lanes connect directly. -->
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,0.00" origBoundary="0.00,0.00,200.00,0.00" projParameter="!"/>
    <edge id="AB" from="A" to="B" priority="1">
        <lane id="AB_0" index="0" allow="bus" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
        <lane id="AB_1" index="1" speed="13.89" length="100.00" shape="0.00,1.60 100.00,1.60"/>
    </edge>
    <edge id="BC" from="B" to="C" priority="1">
        <lane id="BC_0" index="0" allow="bus" speed="13.89" length="100.00" shape="100.00,-1.60 200.00,-1.60"/>
        <lane id="BC_1" index="1" speed="13.89" length="100.00" shape="100.00,1.60 200.00,1.60"/>
    </edge>
    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,3.20 0.00,-3.20"/>
    <junction id="B" type="priority" x="100.00" y="0.00" incLanes="AB_0 AB_1" intLanes="" shape="100.00,3.20 100.00,-3.20"/>
    <junction id="C" type="dead_end" x="200.00" y="0.00" incLanes="BC_0 BC_1" intLanes="" shape="200.00,-3.20 200.00,3.20"/>
    <connection from="AB" to="BC" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="AB" to="BC" fromLane="1" toLane="1" dir="s" state="M"/>
</net>
