<?xml version="1.0" encoding="UTF-8"?>
<!-- Lanes with bends. "B": one 3.2 m lane (0,0) -> (50,0) -> (50,50), a 90 degree left bend, with a
     repeated point. "H": a hairpin (0,100) -> (50,100) -> (0,105), a 174.3 degree turn whose
     mitre would be 20x the half width. "Z": a lane whose points are all equal. -->
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,50.00,105.00" origBoundary="0.00,0.00,50.00,105.00" projParameter="!"/>
    <edge id="B" from="A" to="C" priority="1">
        <lane id="B_0" index="0" speed="10.00" length="100.00" shape="0.00,0.00 50.00,0.00 50.00,0.00 50.00,50.00"/>
    </edge>
    <edge id="H" from="D" to="F" priority="1">
        <lane id="H_0" index="0" speed="10.00" length="100.25" shape="0.00,100.00 50.00,100.00 0.00,105.00"/>
    </edge>
    <edge id="Z" from="G" to="K" priority="1">
        <lane id="Z_0" index="0" speed="10.00" length="0.00" shape="200.00,0.00 200.00,0.00"/>
    </edge>
    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,1.60 0.00,-1.60"/>
    <junction id="C" type="dead_end" x="50.00" y="50.00" incLanes="B_0" intLanes="" shape="48.40,50.00 51.60,50.00"/>
    <junction id="D" type="dead_end" x="0.00" y="100.00" incLanes="" intLanes=""/>
    <junction id="F" type="dead_end" x="0.00" y="105.00" incLanes="H_0" intLanes=""/>
    <junction id="G" type="dead_end" x="200.00" y="0.00" incLanes="" intLanes=""/>
    <junction id="K" type="dead_end" x="200.00" y="0.00" incLanes="Z_0" intLanes=""/>
</net>
