<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight one-way road, 100 m, two 3.2 m lanes centred at y = -1.6 and y = +1.6. -->
<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,0.00" origBoundary="0.00,0.00,100.00,0.00" projParameter="!"/>
    <edge id="E" from="A" to="B" priority="1">
        <lane id="E_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
        <lane id="E_1" index="1" speed="20.00" length="100.00" shape="0.00,1.60 100.00,1.60"/>
    </edge>
    <junction id="A" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,3.20 0.00,-3.20"/>
    <junction id="B" type="dead_end" x="100.00" y="0.00" incLanes="E_0 E_1" intLanes="" shape="100.00,-3.20 100.00,3.20"/>
</net>
