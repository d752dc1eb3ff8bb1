<?xml version="1.0" encoding="UTF-8"?>
<!-- Junction J's shape is a bow tie: (-5,-5) (5,5) (5,-5) (-5,5). By the even-odd rule it covers
     the two triangles left and right of the origin, not the ones above and below. -->
<net version="1.9">
    <edge id="WJ" from="W" to="J" priority="1">
        <lane id="WJ_0" index="0" speed="13.89" length="95.00" shape="-100.00,0.00 -5.00,0.00"/>
    </edge>
    <junction id="W" type="dead_end" x="-100.00" y="0.00" incLanes="" intLanes=""/>
    <junction id="J" type="priority" x="0.00" y="0.00" incLanes="WJ_0" intLanes="" shape="-5.00,-5.00 5.00,5.00 5.00,-5.00 -5.00,5.00"/>
</net>
