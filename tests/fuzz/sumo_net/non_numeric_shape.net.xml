<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
    <edge id="E" from="A" to="B" priority="1">
        <lane id="E_0" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,abc"/>
    </edge>
</net>
