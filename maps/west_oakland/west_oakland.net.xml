<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-560356.38,-4184300.80" convBoundary="0.00,0.00,2065.21,1511.90" origBoundary="-122.314331,37.804014,-122.290784,37.817583" projParameter="+proj=utm +zone=10 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="27.78" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" oneway="0" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="0"/>
    <type id="highway.living_street" priority="2" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.path" priority="1" numLanes="1" speed="5.56" allow="pedestrian bicycle" oneway="0" width="2.00"/>
    <type id="highway.pedestrian" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.primary_link" priority="7" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.raceway" priority="15" numLanes="2" speed="83.33" allow="vip" oneway="0"/>
    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.secondary_link" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.service" priority="1" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="0"/>
    <type id="highway.stairs" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.step" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.tertiary_link" priority="5" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.track" priority="1" numLanes="1" speed="5.56" allow="pedestrian motorcycle moped bicycle" oneway="0"/>
    <type id="highway.trunk" priority="13" numLanes="2" speed="27.78" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.trunk_link" priority="8" numLanes="1" speed="22.22" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.unclassified" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.unsurfaced" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="railway.highspeed" priority="21" numLanes="1" speed="69.44" allow="rail_fast" oneway="1"/>
    <type id="railway.light_rail" priority="19" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.preserved" priority="16" numLanes="1" speed="27.78" allow="rail" oneway="1"/>
    <type id="railway.rail" priority="20" numLanes="1" speed="44.44" allow="rail" oneway="1"/>
    <type id="railway.subway" priority="18" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.tram" priority="17" numLanes="1" speed="13.89" allow="tram" oneway="1"/>

    <edge id=":1556168378_0" function="internal">
        <lane id=":1556168378_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.00" shape="1420.17,478.93 1417.53,474.68"/>
    </edge>
    <edge id=":1556168378_1" function="internal">
        <lane id=":1556168378_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.00" shape="1420.25,472.99 1422.89,477.24"/>
    </edge>
    <edge id=":1556168378_c0" function="crossing" crossingEdges="6340506#2 -6340506#2">
        <lane id=":1556168378_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1423.19,474.70 1417.75,478.07"/>
    </edge>
    <edge id=":1556168378_w0" function="walkingarea">
        <lane id=":1556168378_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.51" width="4.00" shape="1416.17,475.52 1414.47,476.57 1413.98,478.67 1415.05,480.35 1417.11,480.82 1418.81,479.77 1416.70,476.37"/>
    </edge>
    <edge id=":1556168378_w1" function="walkingarea">
        <lane id=":1556168378_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.47" width="4.00" shape="1422.14,473.00 1424.25,476.40 1425.95,475.34 1423.31,471.09 1421.61,472.15"/>
    </edge>
    <edge id=":1556168447_w0" function="walkingarea">
        <lane id=":1556168447_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.94" width="2.00" shape="1352.98,519.83 1354.43,518.46 1352.33,514.99 1350.42,515.61 1349.54,518.07 1350.76,519.66"/>
    </edge>
    <edge id=":1556168455_w0" function="walkingarea">
        <lane id=":1556168455_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.70" width="2.00" shape="1350.01,520.23 1348.80,518.65 1346.31,518.80 1345.30,520.53 1346.67,522.83 1348.67,522.85"/>
    </edge>
    <edge id=":1556168481_w0" function="walkingarea">
        <lane id=":1556168481_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.59" width="2.00" shape="1403.83,487.50 1402.76,485.82 1398.91,485.82 1398.32,487.73 1398.88,490.08 1400.70,490.90"/>
    </edge>
    <edge id=":1556168485_w0" function="walkingarea">
        <lane id=":1556168485_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.04" width="2.00" shape="1369.20,522.97 1370.90,521.92 1370.94,519.26 1369.42,517.95 1366.32,520.61 1366.80,522.56"/>
    </edge>
    <edge id=":1556168621_w0" function="walkingarea">
        <lane id=":1556168621_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.74" width="2.00" shape="1379.35,502.90 1380.25,501.12 1379.14,498.96 1377.16,498.66 1375.53,501.24 1376.59,502.94"/>
    </edge>
    <edge id=":1556168716_w0" function="walkingarea">
        <lane id=":1556168716_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.12" width="2.00" shape="1370.95,507.90 1372.89,507.39 1373.41,504.92 1372.35,503.22 1369.76,502.71 1368.62,504.35"/>
    </edge>
    <edge id=":1556168770_w0" function="walkingarea">
        <lane id=":1556168770_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.91" width="2.00" shape="1325.86,535.84 1326.39,533.91 1325.32,532.07 1323.38,531.56 1321.55,534.42 1322.62,536.11"/>
    </edge>
    <edge id=":2293870065_0" function="internal">
        <lane id=":2293870065_0_0" index="0" allow="pedestrian delivery bicycle" speed="3.65" length="4.67" shape="1044.71,385.89 1046.06,386.39 1046.64,387.07 1046.44,387.95 1045.46,389.00"/>
    </edge>
    <edge id=":2293870068_0" function="internal">
        <lane id=":2293870068_0_0" index="0" allow="pedestrian delivery bicycle" speed="3.65" length="4.67" shape="966.57,408.02 965.22,407.53 964.64,406.84 964.84,405.97 965.82,404.91"/>
    </edge>
    <edge id=":2351825761_0" function="internal">
        <lane id=":2351825761_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1098.06,554.50 1099.50,554.55 1100.26,555.02 1100.34,555.91 1099.74,557.22"/>
    </edge>
    <edge id=":2351825761_w0" function="walkingarea">
        <lane id=":2351825761_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1100.57,558.59 1101.62,560.29 1096.17,551.43 1097.22,553.14"/>
    </edge>
    <edge id=":2405775302_w0" function="walkingarea">
        <lane id=":2405775302_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.09" width="2.00" shape="1359.39,501.89 1359.21,499.90 1356.57,498.91 1354.88,499.97 1354.12,502.20 1355.58,503.56"/>
    </edge>
    <edge id=":3160526702_0" function="internal">
        <lane id=":3160526702_0_0" index="0" allow="delivery bicycle" speed="5.68" length="6.73" shape="1192.55,318.41 1191.88,317.16 1190.70,316.47 1189.01,316.34 1186.80,316.76"/>
    </edge>
    <edge id=":3160526702_1" function="internal">
        <lane id=":3160526702_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.43" shape="1192.55,318.41 1190.09,309.31"/>
    </edge>
    <edge id=":3160526702_2" function="internal">
        <lane id=":3160526702_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.45" shape="1193.18,308.47 1195.64,317.59"/>
    </edge>
    <edge id=":3160526702_3" function="internal">
        <lane id=":3160526702_3_0" index="0" allow="delivery bicycle" speed="7.38" length="2.95" shape="1193.18,308.47 1193.40,311.24 1193.33,311.40"/>
    </edge>
    <edge id=":3160526702_7" function="internal">
        <lane id=":3160526702_7_0" index="0" allow="delivery bicycle" speed="7.38" length="8.88" shape="1193.33,311.40 1192.41,313.54 1190.21,315.38 1186.80,316.76"/>
    </edge>
    <edge id=":3160526702_4" function="internal">
        <lane id=":3160526702_4_0" index="0" allow="delivery bicycle" speed="5.74" length="6.75" shape="1185.92,313.68 1188.05,312.88 1189.46,311.88 1190.14,310.69 1190.09,309.31"/>
    </edge>
    <edge id=":3160526702_5" function="internal">
        <lane id=":3160526702_5_0" index="0" allow="delivery bicycle" speed="7.34" length="11.93" shape="1185.92,313.68 1189.56,313.07 1192.39,313.51 1194.41,315.02 1195.64,317.59"/>
    </edge>
    <edge id=":3160526702_6" function="internal">
        <lane id=":3160526702_6_0" index="0" allow="pedestrian delivery bicycle" speed="3.65" length="4.67" shape="1185.92,313.68 1187.30,314.12 1187.90,314.78 1187.74,315.66 1186.80,316.76"/>
    </edge>
    <edge id=":3160526702_c0" function="crossing" crossingEdges="162921793#2 -162921793#2">
        <lane id=":3160526702_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1196.67,315.25 1190.49,316.89"/>
    </edge>
    <edge id=":3160526702_w0" function="walkingarea">
        <lane id=":3160526702_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.32" width="4.00" shape="1188.55,309.73 1186.62,310.26 1185.49,312.14 1186.36,315.22 1187.24,318.30 1189.07,319.34 1191.00,318.82 1189.97,314.96"/>
    </edge>
    <edge id=":3160526702_w1" function="walkingarea">
        <lane id=":3160526702_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.41" width="4.00" shape="1196.16,313.31 1197.19,317.18 1199.12,316.67 1196.65,307.52 1194.72,308.04"/>
    </edge>
    <edge id=":3160526703_0" function="internal">
        <lane id=":3160526703_0_0" index="0" allow="delivery bicycle" speed="5.72" length="6.70" shape="1195.66,329.97 1195.00,328.76 1193.82,328.08 1192.12,327.94 1189.90,328.33"/>
    </edge>
    <edge id=":3160526703_1" function="internal">
        <lane id=":3160526703_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.37" shape="1195.66,329.97 1193.22,320.93"/>
    </edge>
    <edge id=":3160526703_2" function="internal">
        <lane id=":3160526703_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.34" shape="1196.31,320.11 1198.75,329.12"/>
    </edge>
    <edge id=":3160526703_3" function="internal">
        <lane id=":3160526703_3_0" index="0" allow="delivery bicycle" speed="7.35" length="2.95" shape="1196.31,320.11 1196.52,322.91 1196.46,323.04"/>
    </edge>
    <edge id=":3160526703_7" function="internal">
        <lane id=":3160526703_7_0" index="0" allow="delivery bicycle" speed="7.35" length="8.87" shape="1196.46,323.04 1195.52,325.21 1193.31,327.02 1189.90,328.33"/>
    </edge>
    <edge id=":3160526703_4" function="internal">
        <lane id=":3160526703_4_0" index="0" allow="delivery bicycle" speed="5.70" length="6.69" shape="1189.08,325.23 1191.19,324.48 1192.58,323.51 1193.26,322.32 1193.22,320.93"/>
    </edge>
    <edge id=":3160526703_5" function="internal">
        <lane id=":3160526703_5_0" index="0" allow="delivery bicycle" speed="7.37" length="11.79" shape="1189.08,325.23 1192.69,324.68 1195.50,325.15 1197.52,326.63 1198.75,329.12"/>
    </edge>
    <edge id=":3160526703_6" function="internal">
        <lane id=":3160526703_6_0" index="0" allow="pedestrian delivery bicycle" speed="3.65" length="4.67" shape="1189.08,325.23 1190.45,325.70 1191.04,326.37 1190.86,327.25 1189.90,328.33"/>
    </edge>
    <edge id=":3160526703_c0" function="crossing" crossingEdges="162921793#3 -162921793#3">
        <lane id=":3160526703_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1199.76,326.77 1193.59,328.47"/>
    </edge>
    <edge id=":3160526703_w0" function="walkingarea">
        <lane id=":3160526703_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.31" width="4.00" shape="1191.67,321.34 1189.74,321.85 1188.67,323.69 1189.49,326.78 1190.31,329.87 1192.19,330.93 1194.12,330.40 1193.06,326.54"/>
    </edge>
    <edge id=":3160526703_w1" function="walkingarea">
        <lane id=":3160526703_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.31" width="4.00" shape="1199.23,324.84 1200.29,328.70 1202.22,328.17 1199.79,319.18 1197.86,319.70"/>
    </edge>
    <edge id=":3498029431_0" function="internal">
        <lane id=":3498029431_0_0" index="0" allow="bicycle" speed="4.81" length="5.15" width="1.00" shape="1058.55,362.09 1058.03,361.14 1057.13,360.73 1055.84,360.86 1054.18,361.52"/>
    </edge>
    <edge id=":3498029431_1" function="internal">
        <lane id=":3498029431_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.04" shape="1059.61,361.80 1058.29,356.93"/>
    </edge>
    <edge id=":3498029431_2" function="internal">
        <lane id=":3498029431_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.04" shape="1061.38,356.09 1062.70,360.96"/>
    </edge>
    <edge id=":3498029431_3" function="internal">
        <lane id=":3498029431_3_0" index="0" allow="bicycle" speed="6.76" length="2.14" width="1.00" shape="1060.31,356.38 1060.11,357.38 1059.35,358.21"/>
    </edge>
    <edge id=":3498029431_7" function="internal">
        <lane id=":3498029431_7_0" index="0" allow="bicycle" speed="6.76" length="6.17" width="1.00" shape="1059.35,358.21 1059.03,358.57 1057.05,359.95 1054.18,361.52"/>
    </edge>
    <edge id=":3498029431_4" function="internal">
        <lane id=":3498029431_4_0" index="0" allow="bicycle" speed="5.19" length="5.15" width="1.00" shape="1053.73,360.63 1055.41,359.68 1056.55,358.80 1057.16,357.98 1057.23,357.22"/>
    </edge>
    <edge id=":3498029431_5" function="internal">
        <lane id=":3498029431_5_0" index="0" allow="bicycle" speed="6.55" length="11.41" width="1.00" shape="1053.73,360.63 1057.66,358.97 1060.64,358.42 1062.68,358.99 1063.76,360.67"/>
    </edge>
    <edge id=":3498029431_6" function="internal">
        <lane id=":3498029431_6_0" index="0" allow="bicycle" speed="2.04" length="1.46" width="1.00" shape="1053.73,360.63 1054.18,360.68 1054.40,360.85 1054.40,361.13 1054.18,361.52"/>
    </edge>
    <edge id=":3498029431_c0" function="crossing" crossingEdges="202455444#1 -202455444#1">
        <lane id=":3498029431_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1063.72,358.61 1057.54,360.29"/>
    </edge>
    <edge id=":3498029431_c1" function="crossing" crossingEdges="-202455444#0 202455444#0">
        <lane id=":3498029431_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1057.27,359.28 1063.44,357.60"/>
    </edge>
    <edge id=":3498029431_c2" function="crossing" crossingEdges="-342852999 342852999">
        <lane id=":3498029431_c2_0" index="0" allow="pedestrian" speed="1.00" length="2.00" width="4.00" shape="1056.19,361.07 1055.29,359.28"/>
    </edge>
    <edge id=":3498029431_w0" function="walkingarea">
        <lane id=":3498029431_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.83" width="4.00" shape="1054.40,361.97 1056.14,362.74 1058.07,362.22 1057.82,361.70 1057.44,361.37 1056.90,361.24 1056.22,361.29 1055.38,361.53"/>
    </edge>
    <edge id=":3498029431_w1" function="walkingarea">
        <lane id=":3498029431_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.83" width="4.00" shape="1063.19,356.68 1064.24,360.54 1066.17,360.02 1064.85,355.15 1062.92,355.67 1063.97,359.53"/>
    </edge>
    <edge id=":3498029431_w2" function="walkingarea">
        <lane id=":3498029431_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.98" width="4.00" shape="1056.74,357.35 1054.81,357.88 1053.50,360.18 1054.57,359.61 1055.43,359.08 1056.08,358.59 1056.51,358.14 1056.73,357.73"/>
    </edge>
    <edge id=":3498029433_0" function="internal">
        <lane id=":3498029433_0_0" index="0" allow="bicycle" speed="2.04" length="1.46" width="1.00" shape="528.11,483.00 527.68,482.85 527.49,482.64 527.55,482.37 527.85,482.03"/>
    </edge>
    <edge id=":3694445462_0" function="internal">
        <lane id=":3694445462_0_0" index="0" allow="pedestrian delivery bicycle" speed="3.65" length="4.67" shape="1297.17,194.91 1296.71,196.28 1296.05,196.87 1295.17,196.69 1294.08,195.74"/>
    </edge>
    <edge id=":3982626979_0" function="internal">
        <lane id=":3982626979_0_0" index="0" allow="pedestrian delivery bicycle" speed="5.14" length="5.06" shape="1151.92,294.29 1153.15,293.73 1153.92,292.88 1154.23,291.76 1154.09,290.36"/>
    </edge>
    <edge id=":3982626979_1" function="internal">
        <lane id=":3982626979_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="6.20" shape="1151.92,294.29 1157.88,292.56"/>
    </edge>
    <edge id=":3982626979_w0" function="walkingarea">
        <lane id=":3982626979_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.02" width="3.20" shape="1158.32,294.10 1157.43,291.03 1155.64,289.99 1152.53,290.74 1151.48,292.75 1152.37,295.82"/>
    </edge>
    <edge id=":3982627017_0" function="internal">
        <lane id=":3982627017_0_0" index="0" allow="pedestrian delivery bicycle" speed="5.06" length="5.01" shape="1203.69,276.30 1204.26,277.56 1205.08,278.34 1206.17,278.64 1207.53,278.47"/>
    </edge>
    <edge id=":3982627017_1" function="internal">
        <lane id=":3982627017_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="6.20" shape="1201.55,280.12 1207.53,278.47"/>
    </edge>
    <edge id=":3982627017_w0" function="walkingarea">
        <lane id=":3982627017_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.00" width="3.20" shape="1207.95,280.01 1207.10,276.93 1205.23,275.86 1202.16,276.74 1201.12,278.58 1201.98,281.67"/>
    </edge>
    <edge id=":4182017345_0" function="internal">
        <lane id=":4182017345_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="8.54" shape="1095.81,325.84 1093.85,327.40 1092.97,329.08 1092.10,330.76 1090.14,332.32"/>
        <lane id=":4182017345_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="8.54" shape="1095.81,325.84 1088.68,329.47"/>
        <lane id=":4182017345_0_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="8.54" shape="1095.81,325.84 1093.39,326.51 1091.52,326.23 1089.65,325.94 1087.23,326.62"/>
    </edge>
    <edge id=":4182017345_w0" function="walkingarea">
        <lane id=":4182017345_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.62" width="3.20" shape="1096.54,327.26 1095.09,324.41 1086.50,325.19 1087.96,328.04 1089.41,330.89 1090.87,333.74"/>
    </edge>
    <edge id=":420944486_w0" function="walkingarea">
        <lane id=":420944486_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="529.01,479.94 528.19,476.84 527.37,473.75"/>
    </edge>
    <edge id=":429454715_0" function="internal">
        <lane id=":429454715_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="2066.58,1511.07 2066.52,1512.51 2066.04,1513.27 2065.15,1513.34 2063.85,1512.73"/>
    </edge>
    <edge id=":429454715_w0" function="walkingarea">
        <lane id=":429454715_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="2062.48,1513.56 2060.77,1514.60 2069.66,1509.20 2067.95,1510.24"/>
    </edge>
    <edge id=":436645472_w0" function="walkingarea">
        <lane id=":436645472_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="1014.11,362.54 1012.38,359.84 1010.66,357.15 1008.93,354.45"/>
    </edge>
    <edge id=":436645490_0" function="internal">
        <lane id=":436645490_0_0" index="0" allow="delivery bicycle" speed="9.72" length="2.94" shape="1043.49,302.44 1042.68,299.62"/>
    </edge>
    <edge id=":436645490_1" function="internal">
        <lane id=":436645490_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1043.49,302.44 1043.94,301.08"/>
    </edge>
    <edge id=":436645490_3" function="internal">
        <lane id=":436645490_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1043.94,301.08 1044.61,300.48 1045.49,300.66 1046.57,301.61"/>
    </edge>
    <edge id=":436645490_2" function="internal">
        <lane id=":436645490_2_0" index="0" allow="delivery bicycle" speed="9.72" length="3.01" shape="1045.75,298.71 1046.57,301.61"/>
    </edge>
    <edge id=":436645490_w0" function="walkingarea">
        <lane id=":436645490_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.42" width="3.20" shape="1048.12,301.19 1050.05,300.66 1047.29,298.26 1044.22,299.16 1041.15,300.07 1040.01,303.39 1041.94,302.86"/>
    </edge>
    <edge id=":53027353_0" function="internal">
        <lane id=":53027353_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.78" shape="1209.56,380.44 1208.57,378.18 1207.09,376.77 1206.83,376.70"/>
    </edge>
    <edge id=":53027353_1" function="internal">
        <lane id=":53027353_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.41" shape="1209.56,380.44 1205.74,366.55"/>
    </edge>
    <edge id=":53027353_2" function="internal">
        <lane id=":53027353_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1209.56,380.44 1210.01,379.08"/>
    </edge>
    <edge id=":53027353_9" function="internal">
        <lane id=":53027353_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.27" shape="1206.83,376.70 1205.11,376.22 1202.64,376.52"/>
    </edge>
    <edge id=":53027353_10" function="internal">
        <lane id=":53027353_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1210.01,379.08 1210.68,378.48 1211.55,378.65 1212.64,379.60"/>
    </edge>
    <edge id=":53027353_3" function="internal">
        <lane id=":53027353_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.41" shape="1208.83,365.70 1212.64,379.60"/>
    </edge>
    <edge id=":53027353_4" function="internal">
        <lane id=":53027353_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="4.08" shape="1208.83,365.70 1209.32,369.57 1209.27,369.75"/>
    </edge>
    <edge id=":53027353_5" function="internal">
        <lane id=":53027353_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1208.83,365.70 1208.37,367.07"/>
    </edge>
    <edge id=":53027353_11" function="internal">
        <lane id=":53027353_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.15" shape="1209.27,369.75 1208.45,372.67 1206.23,374.98 1202.64,376.52"/>
    </edge>
    <edge id=":53027353_12" function="internal">
        <lane id=":53027353_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1208.37,367.07 1207.71,367.67 1206.83,367.50 1205.74,366.55"/>
    </edge>
    <edge id=":53027353_6" function="internal">
        <lane id=":53027353_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.50" length="9.05" shape="1201.81,373.43 1204.09,372.46 1205.50,370.98 1206.06,369.01 1205.74,366.55"/>
    </edge>
    <edge id=":53027353_7" function="internal">
        <lane id=":53027353_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.02" length="14.20" shape="1201.81,373.43 1205.68,372.96 1208.78,373.83 1211.10,376.04 1212.64,379.60"/>
    </edge>
    <edge id=":53027353_8" function="internal">
        <lane id=":53027353_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1201.81,373.43 1203.17,373.89 1203.77,374.56 1203.59,375.44 1202.64,376.52"/>
    </edge>
    <edge id=":53027353_c0" function="crossing" crossingEdges="162921793#4 -162921793#4">
        <lane id=":53027353_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1213.66,377.25 1207.49,378.94"/>
    </edge>
    <edge id=":53027353_c1" function="crossing" crossingEdges="-162921793#3 162921793#3">
        <lane id=":53027353_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1204.73,368.91 1210.90,367.21"/>
    </edge>
    <edge id=":53027353_c2" function="crossing" crossingEdges="6329561#0 -6329561#0">
        <lane id=":53027353_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1204.99,377.55 1203.32,371.37"/>
    </edge>
    <edge id=":53027353_w0" function="walkingarea">
        <lane id=":53027353_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="1203.06,378.07 1203.58,380.00 1206.08,381.40 1208.01,380.87 1207.58,379.72 1206.99,378.84 1206.25,378.24 1205.34,377.91 1204.28,377.85"/>
    </edge>
    <edge id=":53027353_w1" function="walkingarea">
        <lane id=":53027353_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.03" width="4.00" shape="1213.13,375.32 1214.19,379.18 1216.12,378.65 1212.30,364.75 1210.37,365.28 1211.43,369.13"/>
    </edge>
    <edge id=":53027353_w2" function="walkingarea">
        <lane id=":53027353_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1204.20,366.98 1202.27,367.51 1200.87,369.96 1201.39,371.89 1202.55,371.46 1203.42,370.88 1204.03,370.14 1204.36,369.24 1204.42,368.19"/>
    </edge>
    <edge id=":53027354_0" function="internal">
        <lane id=":53027354_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.77" shape="1074.56,416.87 1073.58,414.59 1072.10,413.17 1071.87,413.11"/>
    </edge>
    <edge id=":53027354_1" function="internal">
        <lane id=":53027354_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.42" shape="1074.56,416.87 1070.78,402.96"/>
    </edge>
    <edge id=":53027354_2" function="internal">
        <lane id=":53027354_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="4.07" shape="1074.56,416.87 1074.08,413.01 1074.13,412.84"/>
    </edge>
    <edge id=":53027354_3" function="internal">
        <lane id=":53027354_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1074.56,416.87 1075.02,415.50"/>
    </edge>
    <edge id=":53027354_16" function="internal">
        <lane id=":53027354_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.28" shape="1071.87,413.11 1070.14,412.61 1067.67,412.92"/>
    </edge>
    <edge id=":53027354_17" function="internal">
        <lane id=":53027354_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.14" shape="1074.13,412.84 1074.96,409.92 1077.18,407.61 1080.76,406.07"/>
    </edge>
    <edge id=":53027354_18" function="internal">
        <lane id=":53027354_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1075.02,415.50 1075.69,414.91 1076.56,415.08 1077.65,416.03"/>
    </edge>
    <edge id=":53027354_4" function="internal">
        <lane id=":53027354_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.50" length="9.04" shape="1081.59,409.16 1079.32,410.14 1077.90,411.61 1077.35,413.57 1077.65,416.03"/>
    </edge>
    <edge id=":53027354_5" function="internal">
        <lane id=":53027354_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.42" shape="1081.59,409.16 1067.67,412.92"/>
    </edge>
    <edge id=":53027354_6" function="internal">
        <lane id=":53027354_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.01" length="14.21" shape="1081.59,409.16 1077.73,409.63 1074.64,408.75 1072.32,406.53 1070.78,402.96"/>
    </edge>
    <edge id=":53027354_7" function="internal">
        <lane id=":53027354_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1081.59,409.16 1080.23,408.70 1079.63,408.03 1079.81,407.16 1080.76,406.07"/>
    </edge>
    <edge id=":53027354_8" function="internal">
        <lane id=":53027354_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.78" shape="1073.87,402.12 1074.85,404.39 1076.33,405.81 1076.57,405.88"/>
    </edge>
    <edge id=":53027354_9" function="internal">
        <lane id=":53027354_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.42" shape="1073.87,402.12 1077.65,416.03"/>
    </edge>
    <edge id=":53027354_10" function="internal">
        <lane id=":53027354_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="4.07" shape="1073.87,402.12 1074.35,405.98 1074.30,406.15"/>
    </edge>
    <edge id=":53027354_11" function="internal">
        <lane id=":53027354_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1073.87,402.12 1073.41,403.48"/>
    </edge>
    <edge id=":53027354_19" function="internal">
        <lane id=":53027354_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.28" shape="1076.57,405.88 1078.30,406.37 1080.76,406.07"/>
    </edge>
    <edge id=":53027354_20" function="internal">
        <lane id=":53027354_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.13" shape="1074.30,406.15 1073.48,409.07 1071.25,411.38 1067.67,412.92"/>
    </edge>
    <edge id=":53027354_21" function="internal">
        <lane id=":53027354_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1073.41,403.48 1072.75,404.08 1071.87,403.90 1070.78,402.96"/>
    </edge>
    <edge id=":53027354_12" function="internal">
        <lane id=":53027354_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.04" shape="1066.84,409.83 1069.12,408.85 1070.53,407.38 1071.09,405.41 1070.78,402.96"/>
    </edge>
    <edge id=":53027354_13" function="internal">
        <lane id=":53027354_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.42" shape="1066.84,409.83 1080.76,406.07"/>
    </edge>
    <edge id=":53027354_14" function="internal">
        <lane id=":53027354_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.01" length="14.21" shape="1066.84,409.83 1070.70,409.35 1073.79,410.23 1076.11,412.46 1077.65,416.03"/>
    </edge>
    <edge id=":53027354_15" function="internal">
        <lane id=":53027354_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1066.84,409.83 1068.21,410.29 1068.80,410.95 1068.62,411.83 1067.67,412.92"/>
    </edge>
    <edge id=":53027354_c0" function="crossing" crossingEdges="202455444#2 -202455444#2">
        <lane id=":53027354_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1078.67,413.68 1072.49,415.36"/>
    </edge>
    <edge id=":53027354_c1" function="crossing" crossingEdges="-6329561#0 6329561#0">
        <lane id=":53027354_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1078.41,405.05 1080.08,411.23"/>
    </edge>
    <edge id=":53027354_c2" function="crossing" crossingEdges="-202455444#1 202455444#1">
        <lane id=":53027354_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1069.76,405.30 1075.94,403.63"/>
    </edge>
    <edge id=":53027354_c3" function="crossing" crossingEdges="6329561#1 -6329561#1">
        <lane id=":53027354_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1070.02,413.94 1068.35,407.76"/>
    </edge>
    <edge id=":53027354_w0" function="walkingarea">
        <lane id=":53027354_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.31" width="4.00" shape="1068.09,414.46 1068.61,416.39 1071.09,417.81 1073.02,417.29 1072.59,416.13 1072.00,415.25 1071.26,414.64 1070.36,414.31 1069.30,414.25"/>
    </edge>
    <edge id=":53027354_w1" function="walkingarea">
        <lane id=":53027354_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1079.19,415.61 1081.12,415.09 1082.53,412.64 1082.01,410.71 1080.86,411.13 1079.98,411.71 1079.37,412.45 1079.04,413.35 1078.98,414.40"/>
    </edge>
    <edge id=":53027354_w2" function="walkingarea">
        <lane id=":53027354_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.31" width="4.00" shape="1080.35,404.53 1079.83,402.59 1077.35,401.17 1075.42,401.70 1075.84,402.85 1076.43,403.73 1077.17,404.34 1078.07,404.68 1079.13,404.74"/>
    </edge>
    <edge id=":53027354_w3" function="walkingarea">
        <lane id=":53027354_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1069.24,403.37 1067.31,403.90 1065.90,406.35 1066.42,408.28 1067.57,407.85 1068.45,407.27 1069.06,406.53 1069.39,405.64 1069.45,404.58"/>
    </edge>
    <edge id=":53027357_0" function="internal">
        <lane id=":53027357_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="954.98,445.82 953.61,446.26 952.73,446.07 952.36,445.26 952.49,443.82"/>
    </edge>
    <edge id=":53027357_w0" function="walkingarea">
        <lane id=":53027357_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="951.24,442.82 949.68,441.57 957.79,448.07 956.23,446.82"/>
    </edge>
    <edge id=":53055512_0" function="internal">
        <lane id=":53055512_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="4.75" shape="1306.97,553.36 1305.38,551.47 1303.56,550.54 1303.32,550.54"/>
    </edge>
    <edge id=":53055512_1" function="internal">
        <lane id=":53055512_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="1306.97,553.36 1299.34,541.15"/>
    </edge>
    <edge id=":53055512_2" function="internal">
        <lane id=":53055512_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1306.97,553.36 1307.01,551.92"/>
    </edge>
    <edge id=":53055512_9" function="internal">
        <lane id=":53055512_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="4.28" shape="1303.32,550.54 1301.52,550.58 1299.25,551.58"/>
    </edge>
    <edge id=":53055512_10" function="internal">
        <lane id=":53055512_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1307.01,551.92 1307.48,551.15 1308.37,551.07 1309.68,551.66"/>
    </edge>
    <edge id=":53055512_3" function="internal">
        <lane id=":53055512_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="1302.06,539.45 1309.68,551.66"/>
    </edge>
    <edge id=":53055512_4" function="internal">
        <lane id=":53055512_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="4.07" shape="1302.06,539.45 1303.63,543.01 1303.63,543.18"/>
    </edge>
    <edge id=":53055512_5" function="internal">
        <lane id=":53055512_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1302.06,539.45 1302.01,540.89"/>
    </edge>
    <edge id=":53055512_11" function="internal">
        <lane id=":53055512_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.13" shape="1303.63,543.18 1303.69,546.21 1302.23,549.07 1299.25,551.58"/>
    </edge>
    <edge id=":53055512_12" function="internal">
        <lane id=":53055512_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1302.01,540.89 1301.55,541.66 1300.66,541.74 1299.34,541.15"/>
    </edge>
    <edge id=":53055512_6" function="internal">
        <lane id=":53055512_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="1297.56,548.86 1299.45,547.27 1300.38,545.45 1300.34,543.41 1299.34,541.15"/>
    </edge>
    <edge id=":53055512_7" function="internal">
        <lane id=":53055512_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="14.19" shape="1297.56,548.86 1301.11,547.29 1304.32,547.23 1307.18,548.69 1309.68,551.66"/>
    </edge>
    <edge id=":53055512_8" function="internal">
        <lane id=":53055512_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1297.56,548.86 1299.00,548.91 1299.76,549.37 1299.85,550.26 1299.25,551.58"/>
    </edge>
    <edge id=":53055512_c0" function="crossing" crossingEdges="162921793#7 -162921793#7">
        <lane id=":53055512_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1309.98,549.12 1304.55,552.51"/>
    </edge>
    <edge id=":53055512_c1" function="crossing" crossingEdges="-162921793#6 162921793#6">
        <lane id=":53055512_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1299.04,543.69 1304.47,540.30"/>
    </edge>
    <edge id=":53055512_c2" function="crossing" crossingEdges="6338259#0 -6338259#0">
        <lane id=":53055512_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1301.80,551.87 1298.41,546.45"/>
    </edge>
    <edge id=":53055512_w0" function="walkingarea">
        <lane id=":53055512_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1300.10,552.93 1301.16,554.63 1303.92,555.27 1305.61,554.21 1304.87,553.23 1304.06,552.56 1303.18,552.19 1302.22,552.13 1301.20,552.38"/>
    </edge>
    <edge id=":53055512_w1" function="walkingarea">
        <lane id=":53055512_w1_0" index="0" allow="pedestrian" speed="1.00" length="8.19" width="4.00" shape="1308.92,547.42 1311.04,550.82 1312.74,549.76 1310.71,543.66 1309.64,541.97 1305.11,537.54 1303.41,538.60 1305.53,542.00"/>
    </edge>
    <edge id=":53055512_w2" function="walkingarea">
        <lane id=":53055512_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1297.98,541.99 1296.29,543.05 1295.65,545.81 1296.71,547.51 1297.69,546.76 1298.36,545.95 1298.73,545.07 1298.78,544.11 1298.54,543.09"/>
    </edge>
    <edge id=":53055513_0" function="internal">
        <lane id=":53055513_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.78" shape="1193.83,624.08 1192.22,622.19 1190.40,621.26 1190.14,621.26"/>
    </edge>
    <edge id=":53055513_1" function="internal">
        <lane id=":53055513_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.42" shape="1193.83,624.08 1186.15,611.87"/>
    </edge>
    <edge id=":53055513_2" function="internal">
        <lane id=":53055513_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="4.07" shape="1193.83,624.08 1192.24,620.52 1192.24,620.35"/>
    </edge>
    <edge id=":53055513_3" function="internal">
        <lane id=":53055513_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1193.83,624.08 1193.87,622.64"/>
    </edge>
    <edge id=":53055513_16" function="internal">
        <lane id=":53055513_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.28" shape="1190.14,621.26 1188.35,621.30 1186.08,622.30"/>
    </edge>
    <edge id=":53055513_17" function="internal">
        <lane id=":53055513_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.14" shape="1192.24,620.35 1192.18,617.32 1193.64,614.46 1196.61,611.95"/>
    </edge>
    <edge id=":53055513_18" function="internal">
        <lane id=":53055513_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1193.87,622.64 1194.33,621.88 1195.22,621.79 1196.54,622.38"/>
    </edge>
    <edge id=":53055513_4" function="internal">
        <lane id=":53055513_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.04" shape="1198.31,614.66 1196.42,616.26 1195.49,618.08 1195.53,620.12 1196.54,622.38"/>
    </edge>
    <edge id=":53055513_5" function="internal">
        <lane id=":53055513_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.42" shape="1198.31,614.66 1186.08,622.30"/>
    </edge>
    <edge id=":53055513_6" function="internal">
        <lane id=":53055513_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.02" length="14.22" shape="1198.31,614.66 1194.75,616.23 1191.54,616.29 1188.67,614.84 1186.15,611.87"/>
    </edge>
    <edge id=":53055513_7" function="internal">
        <lane id=":53055513_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1198.31,614.66 1196.87,614.62 1196.11,614.15 1196.02,613.26 1196.61,611.95"/>
    </edge>
    <edge id=":53055513_8" function="internal">
        <lane id=":53055513_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.78" shape="1188.86,610.16 1190.47,612.06 1192.30,612.99 1192.55,612.98"/>
    </edge>
    <edge id=":53055513_9" function="internal">
        <lane id=":53055513_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.43" shape="1188.86,610.16 1196.54,622.38"/>
    </edge>
    <edge id=":53055513_10" function="internal">
        <lane id=":53055513_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="4.07" shape="1188.86,610.16 1190.45,613.72 1190.45,613.90"/>
    </edge>
    <edge id=":53055513_11" function="internal">
        <lane id=":53055513_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1188.86,610.16 1188.82,611.61"/>
    </edge>
    <edge id=":53055513_19" function="internal">
        <lane id=":53055513_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.52" length="4.28" shape="1192.55,612.98 1194.34,612.95 1196.61,611.95"/>
    </edge>
    <edge id=":53055513_20" function="internal">
        <lane id=":53055513_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.14" shape="1190.45,613.90 1190.51,616.93 1189.06,619.79 1186.08,622.30"/>
    </edge>
    <edge id=":53055513_21" function="internal">
        <lane id=":53055513_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1188.82,611.61 1188.36,612.37 1187.47,612.46 1186.15,611.87"/>
    </edge>
    <edge id=":53055513_12" function="internal">
        <lane id=":53055513_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.50" length="9.04" shape="1184.38,619.59 1186.28,617.99 1187.20,616.17 1187.16,614.13 1186.15,611.87"/>
    </edge>
    <edge id=":53055513_13" function="internal">
        <lane id=":53055513_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.42" shape="1184.38,619.59 1196.61,611.95"/>
    </edge>
    <edge id=":53055513_14" function="internal">
        <lane id=":53055513_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.01" length="14.22" shape="1184.38,619.59 1187.94,618.01 1191.16,617.95 1194.02,619.41 1196.54,622.38"/>
    </edge>
    <edge id=":53055513_15" function="internal">
        <lane id=":53055513_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1184.38,619.59 1185.82,619.63 1186.59,620.10 1186.67,620.99 1186.08,622.30"/>
    </edge>
    <edge id=":53055513_c0" function="crossing" crossingEdges="202455444#5 -202455444#5">
        <lane id=":53055513_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1196.83,619.84 1191.41,623.24"/>
    </edge>
    <edge id=":53055513_c1" function="crossing" crossingEdges="-6338259#0 6338259#0">
        <lane id=":53055513_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1194.07,611.65 1197.46,617.08"/>
    </edge>
    <edge id=":53055513_c2" function="crossing" crossingEdges="-202455444#4 202455444#4">
        <lane id=":53055513_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1185.86,614.41 1191.28,611.01"/>
    </edge>
    <edge id=":53055513_c3" function="crossing" crossingEdges="6338259#1 -6338259#1">
        <lane id=":53055513_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1188.62,622.60 1185.23,617.17"/>
    </edge>
    <edge id=":53055513_w0" function="walkingarea">
        <lane id=":53055513_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="1186.93,623.66 1187.98,625.36 1190.78,626.00 1192.47,624.93 1191.72,623.95 1190.91,623.28 1190.02,622.91 1189.06,622.85 1188.03,623.10"/>
    </edge>
    <edge id=":53055513_w1" function="walkingarea">
        <lane id=":53055513_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1197.89,621.53 1199.59,620.47 1200.22,617.71 1199.16,616.02 1198.18,616.76 1197.51,617.57 1197.14,618.46 1197.09,619.41 1197.34,620.43"/>
    </edge>
    <edge id=":53055513_w2" function="walkingarea">
        <lane id=":53055513_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="1195.77,610.59 1194.71,608.89 1191.91,608.25 1190.22,609.31 1190.97,610.29 1191.79,610.97 1192.68,611.33 1193.64,611.39 1194.67,611.14"/>
    </edge>
    <edge id=":53055513_w3" function="walkingarea">
        <lane id=":53055513_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1184.80,612.72 1183.11,613.78 1182.47,616.54 1183.53,618.23 1184.51,617.49 1185.18,616.68 1185.55,615.79 1185.61,614.84 1185.36,613.81"/>
    </edge>
    <edge id=":53055515_0" function="internal">
        <lane id=":53055515_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="969.44,757.69 967.99,757.65 967.23,757.18 967.15,756.29 967.74,754.97"/>
    </edge>
    <edge id=":53055515_w0" function="walkingarea">
        <lane id=":53055515_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="966.89,753.62 965.83,751.92 971.34,760.74 970.28,759.04"/>
    </edge>
    <edge id=":53060435_0" function="internal">
        <lane id=":53060435_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1083.47,571.96 1082.32,572.82 1081.43,572.93 1080.81,572.29 1080.45,570.89"/>
    </edge>
    <edge id=":53060435_w0" function="walkingarea">
        <lane id=":53060435_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1078.94,570.36 1077.05,569.70 1086.86,573.15 1084.98,572.49"/>
    </edge>
    <edge id=":53060438_0" function="internal">
        <lane id=":53060438_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="4.75" shape="1253.74,468.14 1252.15,466.25 1250.33,465.32 1250.09,465.33"/>
    </edge>
    <edge id=":53060438_1" function="internal">
        <lane id=":53060438_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="1253.74,468.14 1246.11,455.93"/>
    </edge>
    <edge id=":53060438_2" function="internal">
        <lane id=":53060438_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1253.74,468.14 1253.78,466.70"/>
    </edge>
    <edge id=":53060438_9" function="internal">
        <lane id=":53060438_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="4.28" shape="1250.09,465.33 1248.29,465.36 1246.02,466.36"/>
    </edge>
    <edge id=":53060438_10" function="internal">
        <lane id=":53060438_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1253.78,466.70 1254.25,465.94 1255.14,465.85 1256.46,466.45"/>
    </edge>
    <edge id=":53060438_3" function="internal">
        <lane id=":53060438_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="1248.83,454.24 1256.46,466.45"/>
    </edge>
    <edge id=":53060438_4" function="internal">
        <lane id=":53060438_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="4.07" shape="1248.83,454.24 1250.40,457.79 1250.40,457.97"/>
    </edge>
    <edge id=":53060438_5" function="internal">
        <lane id=":53060438_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1248.83,454.24 1248.78,455.68"/>
    </edge>
    <edge id=":53060438_11" function="internal">
        <lane id=":53060438_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.13" shape="1250.40,457.97 1250.46,461.00 1249.00,463.86 1246.02,466.36"/>
    </edge>
    <edge id=":53060438_12" function="internal">
        <lane id=":53060438_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1248.78,455.68 1248.32,456.44 1247.43,456.52 1246.11,455.93"/>
    </edge>
    <edge id=":53060438_6" function="internal">
        <lane id=":53060438_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="1244.33,463.65 1246.22,462.05 1247.15,460.23 1247.11,458.19 1246.11,455.93"/>
    </edge>
    <edge id=":53060438_7" function="internal">
        <lane id=":53060438_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="14.19" shape="1244.33,463.65 1247.89,462.07 1251.09,462.02 1253.95,463.47 1256.46,466.45"/>
    </edge>
    <edge id=":53060438_8" function="internal">
        <lane id=":53060438_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1244.33,463.65 1245.77,463.69 1246.53,464.16 1246.62,465.05 1246.02,466.36"/>
    </edge>
    <edge id=":53060438_c0" function="crossing" crossingEdges="162921793#6 -162921793#6">
        <lane id=":53060438_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1256.75,463.90 1251.32,467.29"/>
    </edge>
    <edge id=":53060438_c1" function="crossing" crossingEdges="-162921793#5 162921793#5">
        <lane id=":53060438_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1245.82,458.47 1251.24,455.08"/>
    </edge>
    <edge id=":53060438_c2" function="crossing" crossingEdges="6340097 -6340097">
        <lane id=":53060438_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1248.57,466.66 1245.18,461.23"/>
    </edge>
    <edge id=":53060438_w0" function="walkingarea">
        <lane id=":53060438_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1246.87,467.72 1247.93,469.41 1250.69,470.05 1252.38,468.99 1251.64,468.01 1250.83,467.34 1249.95,466.98 1248.99,466.92 1247.97,467.16"/>
    </edge>
    <edge id=":53060438_w1" function="walkingarea">
        <lane id=":53060438_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.02" width="4.00" shape="1255.69,462.21 1257.81,465.60 1259.51,464.54 1251.88,452.33 1250.18,453.39 1252.30,456.78"/>
    </edge>
    <edge id=":53060438_w2" function="walkingarea">
        <lane id=":53060438_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1244.76,456.78 1243.06,457.84 1242.42,460.59 1243.48,462.29 1244.46,461.55 1245.13,460.74 1245.50,459.85 1245.56,458.90 1245.31,457.87"/>
    </edge>
    <edge id=":53060439_0" function="internal">
        <lane id=":53060439_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.41" shape="1140.34,538.98 1132.68,526.77"/>
    </edge>
    <edge id=":53060439_1" function="internal">
        <lane id=":53060439_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="4.08" shape="1140.34,538.98 1138.75,535.42 1138.75,535.24"/>
    </edge>
    <edge id=":53060439_2" function="internal">
        <lane id=":53060439_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1140.34,538.98 1140.38,537.54"/>
    </edge>
    <edge id=":53060439_9" function="internal">
        <lane id=":53060439_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.00" length="10.14" shape="1138.75,535.24 1138.69,532.21 1140.15,529.35 1143.13,526.84"/>
    </edge>
    <edge id=":53060439_10" function="internal">
        <lane id=":53060439_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1140.38,537.54 1140.84,536.77 1141.73,536.69 1143.05,537.28"/>
    </edge>
    <edge id=":53060439_3" function="internal">
        <lane id=":53060439_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.50" length="9.04" shape="1144.82,529.55 1142.93,531.15 1142.00,532.97 1142.04,535.01 1143.05,537.28"/>
    </edge>
    <edge id=":53060439_4" function="internal">
        <lane id=":53060439_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.01" length="14.20" shape="1144.82,529.55 1141.26,531.13 1138.05,531.19 1135.19,529.74 1132.68,526.77"/>
    </edge>
    <edge id=":53060439_5" function="internal">
        <lane id=":53060439_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1144.82,529.55 1143.38,529.51 1142.62,529.05 1142.53,528.15 1143.13,526.84"/>
    </edge>
    <edge id=":53060439_6" function="internal">
        <lane id=":53060439_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="4.77" shape="1135.39,525.07 1136.99,526.96 1138.81,527.89 1139.06,527.88"/>
    </edge>
    <edge id=":53060439_7" function="internal">
        <lane id=":53060439_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.41" shape="1135.39,525.07 1143.05,537.28"/>
    </edge>
    <edge id=":53060439_8" function="internal">
        <lane id=":53060439_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1135.39,525.07 1135.35,526.52"/>
    </edge>
    <edge id=":53060439_11" function="internal">
        <lane id=":53060439_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="4.28" shape="1139.06,527.88 1140.86,527.85 1143.13,526.84"/>
    </edge>
    <edge id=":53060439_12" function="internal">
        <lane id=":53060439_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1135.35,526.52 1134.88,527.28 1133.99,527.36 1132.68,526.77"/>
    </edge>
    <edge id=":53060439_c0" function="crossing" crossingEdges="202455444#4 -202455444#4">
        <lane id=":53060439_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1143.34,534.73 1137.92,538.14"/>
    </edge>
    <edge id=":53060439_c1" function="crossing" crossingEdges="-6340097 6340097">
        <lane id=":53060439_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1140.58,526.54 1143.97,531.97"/>
    </edge>
    <edge id=":53060439_c2" function="crossing" crossingEdges="-202455444#3 202455444#3">
        <lane id=":53060439_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1132.39,529.32 1137.81,525.92"/>
    </edge>
    <edge id=":53060439_w0" function="walkingarea">
        <lane id=":53060439_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.04" width="4.00" shape="1133.45,531.01 1131.32,527.62 1129.63,528.68 1137.29,540.90 1138.98,539.83 1136.86,536.44"/>
    </edge>
    <edge id=":53060439_w1" function="walkingarea">
        <lane id=":53060439_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1144.40,536.43 1146.10,535.36 1146.73,532.61 1145.67,530.91 1144.69,531.65 1144.02,532.47 1143.65,533.35 1143.60,534.31 1143.85,535.33"/>
    </edge>
    <edge id=":53060439_w2" function="walkingarea">
        <lane id=":53060439_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.31" width="4.00" shape="1142.28,525.48 1141.22,523.79 1138.44,523.16 1136.75,524.22 1137.49,525.20 1138.31,525.87 1139.19,526.23 1140.15,526.29 1141.18,526.04"/>
    </edge>
    <edge id=":53061537_0" function="internal">
        <lane id=":53061537_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.97" length="7.52" shape="1324.65,261.09 1323.90,259.64 1322.60,258.82 1320.73,258.64 1318.30,259.08"/>
    </edge>
    <edge id=":53061537_1" function="internal">
        <lane id=":53061537_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1324.65,261.09 1325.12,259.73 1325.79,259.13 1326.66,259.32 1327.75,260.27"/>
    </edge>
    <edge id=":53061537_2" function="internal">
        <lane id=":53061537_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.00" length="7.54" shape="1332.23,255.31 1329.91,256.15 1328.40,257.26 1327.67,258.63 1327.75,260.27"/>
    </edge>
    <edge id=":53061537_3" function="internal">
        <lane id=":53061537_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="14.43" shape="1332.23,255.31 1318.30,259.08"/>
    </edge>
    <edge id=":53061537_w0" function="walkingarea">
        <lane id=":53061537_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.36" width="3.20" shape="1329.29,259.86 1331.23,259.35 1332.63,256.86 1331.83,253.76 1317.87,257.54 1318.73,260.62 1321.17,262.02 1323.11,261.50"/>
    </edge>
    <edge id=":53061539_0" function="internal">
        <lane id=":53061539_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.31" length="11.93" shape="1359.16,380.60 1357.02,377.82 1354.66,376.06 1352.08,375.31 1349.29,375.58"/>
    </edge>
    <edge id=":53061539_1" function="internal">
        <lane id=":53061539_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.60" shape="1359.16,380.60 1356.57,376.41 1354.95,373.44 1353.74,370.28 1352.41,365.56"/>
    </edge>
    <edge id=":53061539_2" function="internal">
        <lane id=":53061539_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.81" length="16.37" shape="1359.16,380.60 1357.28,376.30 1357.45,372.81 1359.69,370.12 1363.97,368.22"/>
    </edge>
    <edge id=":53061539_3" function="internal">
        <lane id=":53061539_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1359.16,380.60 1359.21,379.16 1359.68,378.39 1360.57,378.31 1361.88,378.91"/>
    </edge>
    <edge id=":53061539_4" function="internal">
        <lane id=":53061539_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.26" length="5.78" shape="1364.84,371.31 1362.20,372.47 1360.83,374.12 1360.79,374.88"/>
    </edge>
    <edge id=":53061539_5" function="internal">
        <lane id=":53061539_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.12" shape="1364.84,371.31 1349.29,375.58"/>
    </edge>
    <edge id=":53061539_6" function="internal">
        <lane id=":53061539_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="4.90" shape="1364.84,371.31 1360.26,372.02 1359.99,371.96"/>
    </edge>
    <edge id=":53061539_7" function="internal">
        <lane id=":53061539_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1364.84,371.31 1363.47,370.86"/>
    </edge>
    <edge id=":53061539_16" function="internal">
        <lane id=":53061539_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.26" length="4.28" shape="1360.79,374.88 1360.72,376.27 1361.88,378.91"/>
    </edge>
    <edge id=":53061539_17" function="internal">
        <lane id=":53061539_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="10.73" shape="1359.99,371.96 1356.66,371.29 1354.04,369.14 1352.41,365.56"/>
    </edge>
    <edge id=":53061539_18" function="internal">
        <lane id=":53061539_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1363.47,370.86 1362.87,370.20 1363.03,369.32 1363.97,368.22"/>
    </edge>
    <edge id=":53061539_8" function="internal">
        <lane id=":53061539_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.91" length="10.43" shape="1355.50,364.74 1356.57,367.00 1358.34,368.34 1360.81,368.75 1363.97,368.22"/>
    </edge>
    <edge id=":53061539_9" function="internal">
        <lane id=":53061539_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.65" shape="1355.50,364.74 1356.76,369.19 1357.90,372.16 1359.44,374.97 1361.88,378.91"/>
    </edge>
    <edge id=":53061539_10" function="internal">
        <lane id=":53061539_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.02" length="14.24" shape="1355.50,364.74 1355.97,368.63 1355.09,371.73 1352.86,374.05 1349.29,375.58"/>
    </edge>
    <edge id=":53061539_11" function="internal">
        <lane id=":53061539_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1355.50,364.74 1355.03,366.10 1354.36,366.69 1353.49,366.51 1352.41,365.56"/>
    </edge>
    <edge id=":53061539_12" function="internal">
        <lane id=":53061539_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="4.82" shape="1348.46,372.49 1350.74,371.52 1352.15,370.03 1352.23,369.74"/>
    </edge>
    <edge id=":53061539_13" function="internal">
        <lane id=":53061539_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.09" shape="1348.46,372.49 1363.97,368.22"/>
    </edge>
    <edge id=":53061539_14" function="internal">
        <lane id=":53061539_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.56" length="3.89" shape="1348.46,372.49 1352.34,372.08"/>
    </edge>
    <edge id=":53061539_15" function="internal">
        <lane id=":53061539_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1348.46,372.49 1349.83,372.96"/>
    </edge>
    <edge id=":53061539_19" function="internal">
        <lane id=":53061539_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="4.27" shape="1352.23,369.74 1352.71,368.05 1352.41,365.56"/>
    </edge>
    <edge id=":53061539_20" function="internal">
        <lane id=":53061539_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.56" length="12.16" shape="1352.34,372.08 1355.86,373.01 1359.05,375.29 1361.88,378.91"/>
    </edge>
    <edge id=":53061539_21" function="internal">
        <lane id=":53061539_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1349.83,372.96 1350.42,373.62 1350.25,374.50 1349.29,375.58"/>
    </edge>
    <edge id=":53061539_c0" function="crossing" crossingEdges="6340506#1 -6340506#1">
        <lane id=":53061539_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1362.19,376.37 1356.75,379.74"/>
    </edge>
    <edge id=":53061539_c1" function="crossing" crossingEdges="-6358365#0 6358365#0">
        <lane id=":53061539_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1361.62,367.23 1363.35,373.39"/>
    </edge>
    <edge id=":53061539_c2" function="crossing" crossingEdges="-6340506#0 6340506#0">
        <lane id=":53061539_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1351.37,367.90 1357.56,366.26"/>
    </edge>
    <edge id=":53061539_c3" function="crossing" crossingEdges="6358365#1 -6358365#1">
        <lane id=":53061539_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1351.64,376.61 1349.98,370.43"/>
    </edge>
    <edge id=":53061539_w0" function="walkingarea">
        <lane id=":53061539_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.50" width="4.00" shape="1349.71,377.13 1350.23,379.06 1356.10,382.49 1357.80,381.44 1356.62,379.78 1355.37,378.49 1354.06,377.58 1352.67,377.05 1351.22,376.90"/>
    </edge>
    <edge id=":53061539_w1" function="walkingarea">
        <lane id=":53061539_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="1363.24,378.07 1364.94,377.01 1365.81,374.77 1365.27,372.85 1363.97,373.34 1363.05,373.99 1362.52,374.78 1362.37,375.73 1362.62,376.82"/>
    </edge>
    <edge id=":53061539_w2" function="walkingarea">
        <lane id=":53061539_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.11" width="4.00" shape="1363.54,366.68 1363.00,364.76 1358.98,363.81 1357.05,364.32 1357.51,365.47 1358.23,366.32 1359.19,366.86 1360.39,367.10 1361.84,367.04"/>
    </edge>
    <edge id=":53061539_w3" function="walkingarea">
        <lane id=":53061539_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.34" width="4.00" shape="1350.86,365.97 1348.93,366.48 1347.53,369.02 1348.05,370.95 1349.20,370.52 1350.08,369.93 1350.68,369.19 1351.01,368.27 1351.07,367.20"/>
    </edge>
    <edge id=":53082833_0" function="internal">
        <lane id=":53082833_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1451.59,1030.18 1451.54,1031.63 1451.07,1032.39 1450.18,1032.47 1448.86,1031.87"/>
    </edge>
    <edge id=":53082833_w0" function="walkingarea">
        <lane id=":53082833_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1447.50,1032.71 1445.80,1033.76 1454.65,1028.29 1452.95,1029.34"/>
    </edge>
    <edge id=":53092170_0" function="internal">
        <lane id=":53092170_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.15" shape="1292.24,390.89 1287.27,392.25"/>
    </edge>
    <edge id=":53092170_1" function="internal">
        <lane id=":53092170_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.20" shape="1286.40,389.17 1291.41,387.80"/>
    </edge>
    <edge id=":53092170_c0" function="crossing" crossingEdges="-6358365#1 6358365#1">
        <lane id=":53092170_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1289.07,386.78 1290.73,392.96"/>
    </edge>
    <edge id=":53092170_w0" function="walkingarea">
        <lane id=":53092170_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.64" width="4.00" shape="1287.71,393.78 1288.26,395.71 1290.82,397.09 1292.52,396.03 1293.18,394.37 1292.66,392.44 1288.79,393.48"/>
    </edge>
    <edge id=":53092170_w1" function="walkingarea">
        <lane id=":53092170_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.62" width="4.00" shape="1287.14,387.30 1291.00,386.26 1290.48,384.33 1285.41,385.71 1285.96,387.63"/>
    </edge>
    <edge id=":53098249_0" function="internal">
        <lane id=":53098249_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="2030.93,183.68 2032.30,184.14 2032.90,184.80 2032.72,185.68 2031.78,186.77"/>
    </edge>
    <edge id=":53098249_w0" function="walkingarea">
        <lane id=":53098249_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="2032.20,188.31 2032.73,190.24 2029.98,180.21 2030.51,182.14"/>
    </edge>
    <edge id=":53098262_0" function="internal">
        <lane id=":53098262_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.27" length="11.89" shape="1222.67,418.39 1220.52,415.63 1218.16,413.89 1215.59,413.16 1212.82,413.45"/>
    </edge>
    <edge id=":53098262_1" function="internal">
        <lane id=":53098262_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.57" shape="1222.67,418.39 1220.07,414.22 1218.44,411.26 1217.22,408.12 1215.85,403.41"/>
    </edge>
    <edge id=":53098262_2" function="internal">
        <lane id=":53098262_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.81" length="16.36" shape="1222.67,418.39 1220.77,414.11 1220.94,410.62 1223.16,407.91 1227.43,406.00"/>
    </edge>
    <edge id=":53098262_3" function="internal">
        <lane id=":53098262_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1222.67,418.39 1222.71,416.95 1223.18,416.19 1224.07,416.10 1225.38,416.70"/>
    </edge>
    <edge id=":53098262_4" function="internal">
        <lane id=":53098262_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.26" length="5.78" shape="1228.31,409.08 1225.68,410.26 1224.32,411.92 1224.28,412.67"/>
    </edge>
    <edge id=":53098262_5" function="internal">
        <lane id=":53098262_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.10" shape="1228.31,409.08 1212.82,413.45"/>
    </edge>
    <edge id=":53098262_6" function="internal">
        <lane id=":53098262_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="4.88" shape="1228.31,409.08 1223.74,409.81 1223.49,409.76"/>
    </edge>
    <edge id=":53098262_7" function="internal">
        <lane id=":53098262_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1228.31,409.08 1226.94,408.64"/>
    </edge>
    <edge id=":53098262_16" function="internal">
        <lane id=":53098262_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.26" length="4.28" shape="1224.28,412.67 1224.22,414.06 1225.38,416.70"/>
    </edge>
    <edge id=":53098262_17" function="internal">
        <lane id=":53098262_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.34" length="10.74" shape="1223.49,409.76 1220.13,409.11 1217.50,406.98 1215.85,403.41"/>
    </edge>
    <edge id=":53098262_18" function="internal">
        <lane id=":53098262_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1226.94,408.64 1226.33,407.98 1226.50,407.10 1227.43,406.00"/>
    </edge>
    <edge id=":53098262_8" function="internal">
        <lane id=":53098262_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.92" length="10.43" shape="1218.93,402.57 1220.02,404.82 1221.80,406.15 1224.27,406.54 1227.43,406.00"/>
    </edge>
    <edge id=":53098262_9" function="internal">
        <lane id=":53098262_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.63" shape="1218.93,402.57 1220.23,407.01 1221.38,409.97 1222.93,412.76 1225.38,416.70"/>
    </edge>
    <edge id=":53098262_10" function="internal">
        <lane id=":53098262_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.02" length="14.23" shape="1218.93,402.57 1219.43,406.45 1218.57,409.56 1216.37,411.89 1212.82,413.45"/>
    </edge>
    <edge id=":53098262_11" function="internal">
        <lane id=":53098262_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1218.93,402.57 1218.48,403.94 1217.81,404.53 1216.94,404.36 1215.85,403.41"/>
    </edge>
    <edge id=":53098262_12" function="internal">
        <lane id=":53098262_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="4.81" shape="1211.96,410.37 1214.22,409.37 1215.62,407.88 1215.70,407.60"/>
    </edge>
    <edge id=":53098262_13" function="internal">
        <lane id=":53098262_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.08" shape="1211.96,410.37 1227.43,406.00"/>
    </edge>
    <edge id=":53098262_14" function="internal">
        <lane id=":53098262_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.52" length="3.89" shape="1211.96,410.37 1215.83,409.92"/>
    </edge>
    <edge id=":53098262_15" function="internal">
        <lane id=":53098262_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1211.96,410.37 1213.33,410.82"/>
    </edge>
    <edge id=":53098262_19" function="internal">
        <lane id=":53098262_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.53" length="4.27" shape="1215.70,407.60 1216.16,405.89 1215.85,403.41"/>
    </edge>
    <edge id=":53098262_20" function="internal">
        <lane id=":53098262_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.52" length="12.14" shape="1215.83,409.92 1219.35,410.83 1222.54,413.09 1225.38,416.70"/>
    </edge>
    <edge id=":53098262_21" function="internal">
        <lane id=":53098262_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1213.33,410.82 1213.93,411.48 1213.76,412.36 1212.82,413.45"/>
    </edge>
    <edge id=":53098262_c0" function="crossing" crossingEdges="162921793#5 -162921793#5">
        <lane id=":53098262_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1225.68,414.15 1220.25,417.54"/>
    </edge>
    <edge id=":53098262_c1" function="crossing" crossingEdges="-6358365#2 6358365#2">
        <lane id=":53098262_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1225.07,405.01 1226.83,411.17"/>
    </edge>
    <edge id=":53098262_c2" function="crossing" crossingEdges="-162921793#4 162921793#4">
        <lane id=":53098262_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1214.83,405.76 1221.00,404.07"/>
    </edge>
    <edge id=":53098262_c3" function="crossing" crossingEdges="-250665456 250665456">
        <lane id=":53098262_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1215.17,414.46 1213.46,408.29"/>
    </edge>
    <edge id=":53098262_w0" function="walkingarea">
        <lane id=":53098262_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.46" width="4.00" shape="1213.24,414.99 1213.78,416.92 1219.61,420.30 1221.31,419.24 1220.13,417.58 1218.88,416.31 1217.57,415.41 1216.19,414.90 1214.75,414.76"/>
    </edge>
    <edge id=":53098262_w1" function="walkingarea">
        <lane id=":53098262_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="1226.74,415.85 1228.44,414.79 1229.30,412.54 1228.75,410.62 1227.45,411.12 1226.54,411.77 1226.01,412.57 1225.87,413.51 1226.11,414.61"/>
    </edge>
    <edge id=":53098262_w2" function="walkingarea">
        <lane id=":53098262_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.12" width="4.00" shape="1226.99,404.47 1226.44,402.54 1222.41,401.62 1220.48,402.14 1220.95,403.29 1221.67,404.13 1222.64,404.66 1223.84,404.90 1225.30,404.83"/>
    </edge>
    <edge id=":53098262_w3" function="walkingarea">
        <lane id=":53098262_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.33" width="4.00" shape="1214.30,403.83 1212.37,404.36 1211.00,406.90 1211.53,408.83 1212.68,408.39 1213.55,407.80 1214.15,407.04 1214.47,406.13 1214.53,405.06"/>
    </edge>
    <edge id=":53104328_0" function="internal">
        <lane id=":53104328_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1705.56,1185.50 1705.52,1186.94 1705.05,1187.70 1704.16,1187.79 1702.85,1187.19"/>
    </edge>
    <edge id=":53104328_w0" function="walkingarea">
        <lane id=":53104328_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1701.49,1188.04 1699.79,1189.10 1708.62,1183.59 1706.92,1184.65"/>
    </edge>
    <edge id=":667607480_0" function="internal">
        <lane id=":667607480_0_0" index="0" allow="pedestrian delivery bicycle" speed="5.12" length="5.05" shape="1297.63,253.49 1298.86,252.94 1299.64,252.11 1299.96,250.99 1299.82,249.60"/>
    </edge>
    <edge id=":667607480_1" function="internal">
        <lane id=":667607480_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="6.21" shape="1297.63,253.49 1303.60,251.82"/>
    </edge>
    <edge id=":667607480_w0" function="walkingarea">
        <lane id=":667607480_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.02" width="3.20" shape="1304.04,253.36 1303.17,250.28 1301.38,249.22 1298.27,249.97 1297.20,251.94 1298.05,255.03"/>
    </edge>
    <edge id=":667607482_0" function="internal">
        <lane id=":667607482_0_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="6.30" shape="1298.46,243.92 1297.18,237.75"/>
    </edge>
    <edge id=":667607482_1" function="internal">
        <lane id=":667607482_1_0" index="0" allow="pedestrian delivery bicycle" speed="5.13" length="5.12" shape="1298.46,243.92 1298.34,242.57 1298.71,241.48 1299.55,240.66 1300.88,240.11"/>
    </edge>
    <edge id=":667607482_w0" function="walkingarea">
        <lane id=":667607482_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.07" width="3.20" shape="1296.90,244.29 1300.01,243.55 1301.29,241.65 1300.47,238.56 1298.76,237.47 1295.61,238.02"/>
    </edge>
    <edge id=":667607484_0" function="internal">
        <lane id=":667607484_0_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="6.27" shape="1353.77,222.71 1355.60,228.70"/>
    </edge>
    <edge id=":667607484_1" function="internal">
        <lane id=":667607484_1_0" index="0" allow="pedestrian delivery bicycle" speed="5.09" length="5.07" shape="1351.68,226.56 1353.08,226.39 1354.20,226.68 1355.04,227.46 1355.60,228.70"/>
    </edge>
    <edge id=":667607484_w0" function="walkingarea">
        <lane id=":667607484_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.04" width="3.20" shape="1354.06,229.13 1357.14,228.26 1355.30,222.21 1352.25,223.20 1351.27,225.01 1352.09,228.11"/>
    </edge>
    <edge id=":667607486_0" function="internal">
        <lane id=":667607486_0_0" index="0" allow="pedestrian delivery bicycle" speed="5.04" length="5.00" shape="1356.98,233.59 1357.54,234.85 1358.36,235.62 1359.45,235.92 1360.81,235.74"/>
    </edge>
    <edge id=":667607486_1" function="internal">
        <lane id=":667607486_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="6.20" shape="1354.84,237.42 1360.81,235.74"/>
    </edge>
    <edge id=":667607486_w0" function="walkingarea">
        <lane id=":667607486_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.99" width="3.20" shape="1361.24,237.28 1360.37,234.20 1358.52,233.16 1355.44,234.03 1354.40,235.88 1355.27,238.96"/>
    </edge>
    <edge id=":667744075_0" function="internal">
        <lane id=":667744075_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.63" length="5.38" shape="1087.99,455.15 1086.32,452.87 1084.42,451.67 1084.11,451.66"/>
    </edge>
    <edge id=":667744075_1" function="internal">
        <lane id=":667744075_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.01" shape="1087.99,455.15 1085.82,451.26 1084.39,448.56 1083.20,445.75 1081.72,441.56"/>
    </edge>
    <edge id=":667744075_2" function="internal">
        <lane id=":667744075_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.76" length="4.38" shape="1087.99,455.15 1086.46,451.05"/>
    </edge>
    <edge id=":667744075_3" function="internal">
        <lane id=":667744075_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1087.99,455.15 1088.19,453.72"/>
    </edge>
    <edge id=":667744075_16" function="internal">
        <lane id=":667744075_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.63" length="4.35" shape="1084.11,451.66 1082.29,451.57 1079.95,452.54"/>
    </edge>
    <edge id=":667744075_17" function="internal">
        <lane id=":667744075_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.76" length="11.32" shape="1086.46,451.05 1086.82,447.72 1089.09,445.15 1093.26,443.34"/>
    </edge>
    <edge id=":667744075_18" function="internal">
        <lane id=":667744075_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.24" shape="1088.19,453.72 1088.74,453.01 1089.63,453.02 1090.88,453.75"/>
    </edge>
    <edge id=":667744075_4" function="internal">
        <lane id=":667744075_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.25" length="9.73" shape="1094.12,446.42 1091.54,447.54 1090.14,449.13 1089.92,451.20 1090.88,453.75"/>
    </edge>
    <edge id=":667744075_5" function="internal">
        <lane id=":667744075_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="15.53" shape="1094.12,446.42 1089.69,447.68 1086.70,448.73 1083.88,450.16 1079.95,452.54"/>
    </edge>
    <edge id=":667744075_6" function="internal">
        <lane id=":667744075_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.37" length="14.95" shape="1094.12,446.42 1089.65,447.14 1086.10,446.57 1083.46,444.71 1081.72,441.56"/>
    </edge>
    <edge id=":667744075_7" function="internal">
        <lane id=":667744075_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1094.12,446.42 1092.75,445.97 1092.15,445.31 1092.32,444.43 1093.26,443.34"/>
    </edge>
    <edge id=":667744075_8" function="internal">
        <lane id=":667744075_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.00" length="6.08" shape="1084.68,440.35 1085.84,442.38 1087.66,443.55 1089.22,443.76"/>
    </edge>
    <edge id=":667744075_9" function="internal">
        <lane id=":667744075_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.80" shape="1084.68,440.35 1086.14,444.49 1087.32,447.25 1088.73,449.92 1090.88,453.75"/>
    </edge>
    <edge id=":667744075_10" function="internal">
        <lane id=":667744075_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.78" length="3.86" shape="1084.68,440.35 1085.36,443.99 1085.33,444.15"/>
    </edge>
    <edge id=":667744075_11" function="internal">
        <lane id=":667744075_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1084.68,440.35 1084.39,441.77"/>
    </edge>
    <edge id=":667744075_19" function="internal">
        <lane id=":667744075_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.00" length="4.09" shape="1089.22,443.76 1090.13,443.88 1093.26,443.34"/>
    </edge>
    <edge id=":667744075_20" function="internal">
        <lane id=":667744075_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.78" length="10.41" shape="1085.33,444.15 1084.79,447.23 1082.99,450.08 1079.95,452.54"/>
    </edge>
    <edge id=":667744075_21" function="internal">
        <lane id=":667744075_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1084.39,441.77 1083.80,442.44 1082.91,442.37 1081.72,441.56"/>
    </edge>
    <edge id=":667744075_12" function="internal">
        <lane id=":667744075_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="7.36" length="9.77" shape="1078.26,449.82 1080.42,448.11 1081.71,446.16 1082.14,443.97 1081.72,441.56"/>
    </edge>
    <edge id=":667744075_13" function="internal">
        <lane id=":667744075_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="16.44" shape="1078.26,449.82 1082.43,447.30 1085.41,445.79 1088.57,444.67 1093.26,443.34"/>
    </edge>
    <edge id=":667744075_14" function="internal">
        <lane id=":667744075_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.13" length="15.22" shape="1078.26,449.82 1081.96,448.27 1085.30,448.40 1088.27,450.23 1090.88,453.75"/>
    </edge>
    <edge id=":667744075_15" function="internal">
        <lane id=":667744075_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1078.26,449.82 1079.71,449.87 1080.47,450.34 1080.55,451.23 1079.95,452.54"/>
    </edge>
    <edge id=":667744075_c0" function="crossing" crossingEdges="202455444#3 -202455444#3">
        <lane id=":667744075_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1091.31,451.22 1085.62,454.18"/>
    </edge>
    <edge id=":667744075_c1" function="crossing" crossingEdges="250665456 -250665456">
        <lane id=":667744075_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1090.90,442.33 1092.62,448.50"/>
    </edge>
    <edge id=":667744075_c2" function="crossing" crossingEdges="-202455444#2 202455444#2">
        <lane id=":667744075_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1080.84,443.96 1086.84,441.74"/>
    </edge>
    <edge id=":667744075_c3" function="crossing" crossingEdges="-395356578 395356578">
        <lane id=":667744075_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1082.49,452.85 1079.12,447.41"/>
    </edge>
    <edge id=":667744075_w0" function="walkingarea">
        <lane id=":667744075_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.56" width="4.00" shape="1080.79,453.90 1081.84,455.60 1084.78,456.77 1086.53,455.80 1086.55,455.95 1085.79,454.71 1084.92,453.84 1083.98,453.33 1082.98,453.17 1081.92,453.36"/>
    </edge>
    <edge id=":667744075_w1" function="walkingarea">
        <lane id=":667744075_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.33" width="4.00" shape="1092.23,453.00 1092.35,453.10 1094.10,452.13 1095.08,449.89 1094.54,447.97 1093.27,448.44 1092.35,449.06 1091.79,449.82 1091.59,450.73 1091.76,451.78"/>
    </edge>
    <edge id=":667744075_w2" function="walkingarea">
        <lane id=":667744075_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.17" width="4.00" shape="1092.83,441.80 1092.30,439.87 1088.04,439.05 1086.15,439.69 1086.14,439.86 1086.71,440.86 1087.46,441.60 1088.44,442.07 1089.67,442.26 1091.13,442.17"/>
    </edge>
    <edge id=":667744075_w3" function="walkingarea">
        <lane id=":667744075_w3_0" index="0" allow="pedestrian" speed="1.00" length="4.01" width="4.00" shape="1080.15,442.09 1080.23,442.16 1078.38,442.91 1076.37,446.76 1077.42,448.46 1078.63,447.58 1079.55,446.63 1080.16,445.60 1080.47,444.50 1080.49,443.32"/>
    </edge>
    <edge id=":667744217_0" function="internal">
        <lane id=":667744217_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="964.18,524.26 962.73,524.22 961.97,523.75 961.89,522.86 962.48,521.55"/>
    </edge>
    <edge id=":667744217_w0" function="walkingarea">
        <lane id=":667744217_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="961.64,520.19 960.58,518.49 966.08,527.32 965.02,525.62"/>
    </edge>
    <edge id=":cluster_436645466_53127629_0" function="internal">
        <lane id=":cluster_436645466_53127629_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.97" length="7.52" shape="1187.46,299.69 1186.70,298.24 1185.38,297.43 1183.51,297.26 1181.09,297.73"/>
    </edge>
    <edge id=":cluster_436645466_53127629_1" function="internal">
        <lane id=":cluster_436645466_53127629_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.31" length="19.52" shape="1187.46,299.69 1186.24,293.17 1186.58,288.19 1188.47,284.73 1191.92,282.79"/>
    </edge>
    <edge id=":cluster_436645466_53127629_2" function="internal">
        <lane id=":cluster_436645466_53127629_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="1187.46,299.69 1187.91,298.32 1188.58,297.72 1189.46,297.90 1190.55,298.84"/>
    </edge>
    <edge id=":cluster_436645466_53127629_3" function="internal">
        <lane id=":cluster_436645466_53127629_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="6.03" length="7.57" shape="1194.96,293.77 1192.66,294.65 1191.16,295.79 1190.46,297.19 1190.55,298.84"/>
    </edge>
    <edge id=":cluster_436645466_53127629_4" function="internal">
        <lane id=":cluster_436645466_53127629_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="14.42" shape="1194.96,293.77 1181.09,297.73"/>
    </edge>
    <edge id=":cluster_436645466_53127629_5" function="internal">
        <lane id=":cluster_436645466_53127629_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.02" length="13.23" shape="1194.96,293.77 1190.08,292.16 1187.95,289.80 1188.56,286.68 1189.69,285.36"/>
    </edge>
    <edge id=":cluster_436645466_53127629_9" function="internal">
        <lane id=":cluster_436645466_53127629_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.02" length="3.40" shape="1189.69,285.36 1191.92,282.79"/>
    </edge>
    <edge id=":cluster_436645466_53127629_6" function="internal">
        <lane id=":cluster_436645466_53127629_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="14.57" shape="1177.90,286.76 1191.92,282.79"/>
    </edge>
    <edge id=":cluster_436645466_53127629_7" function="internal">
        <lane id=":cluster_436645466_53127629_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.27" length="13.12" shape="1177.90,286.76 1181.94,286.58 1185.39,288.53 1188.26,292.62 1188.30,292.73"/>
    </edge>
    <edge id=":cluster_436645466_53127629_8" function="internal">
        <lane id=":cluster_436645466_53127629_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.02" length="13.29" shape="1177.90,286.76 1182.81,288.31 1184.98,290.65 1184.41,293.79 1183.27,295.14"/>
    </edge>
    <edge id=":cluster_436645466_53127629_10" function="internal">
        <lane id=":cluster_436645466_53127629_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.27" length="6.51" shape="1188.30,292.73 1190.55,298.84"/>
    </edge>
    <edge id=":cluster_436645466_53127629_11" function="internal">
        <lane id=":cluster_436645466_53127629_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.02" length="3.38" shape="1183.27,295.14 1181.09,297.73"/>
    </edge>
    <edge id=":cluster_436645466_53127629_w0" function="walkingarea">
        <lane id=":cluster_436645466_53127629_w0_0" index="0" allow="pedestrian" speed="1.00" length="13.27" width="3.20" shape="1192.09,298.42 1194.02,297.89 1195.39,295.31 1194.52,292.22 1192.34,284.34 1191.49,281.25 1177.46,285.23 1178.35,288.30 1180.64,296.19 1181.54,299.27 1183.99,300.64 1185.92,300.11"/>
    </edge>
    <edge id=":cluster_436645469_53131081_0" function="internal">
        <lane id=":cluster_436645469_53131081_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.69" length="8.18" shape="1057.11,352.61 1056.23,350.80 1054.85,349.98 1052.96,350.16 1050.57,351.34"/>
    </edge>
    <edge id=":cluster_436645469_53131081_1" function="internal">
        <lane id=":cluster_436645469_53131081_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="27.96" shape="1057.11,352.61 1049.78,325.63"/>
    </edge>
    <edge id=":cluster_436645469_53131081_2" function="internal">
        <lane id=":cluster_436645469_53131081_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.96" length="10.43" shape="1057.11,352.61 1055.94,345.31 1055.93,342.27"/>
    </edge>
    <edge id=":cluster_436645469_53131081_3" function="internal">
        <lane id=":cluster_436645469_53131081_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1057.11,352.61 1057.57,351.24"/>
    </edge>
    <edge id=":cluster_436645469_53131081_17" function="internal">
        <lane id=":cluster_436645469_53131081_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.96" length="16.50" shape="1055.93,342.27 1055.90,337.29 1057.06,330.42 1059.49,326.57"/>
    </edge>
    <edge id=":cluster_436645469_53131081_18" function="internal">
        <lane id=":cluster_436645469_53131081_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1057.57,351.24 1058.23,350.64 1059.11,350.82 1060.20,351.77"/>
    </edge>
    <edge id=":cluster_436645469_53131081_4" function="internal">
        <lane id=":cluster_436645469_53131081_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.24" length="7.09" shape="1068.68,343.13 1064.58,345.46 1062.72,346.94"/>
    </edge>
    <edge id=":cluster_436645469_53131081_5" function="internal">
        <lane id=":cluster_436645469_53131081_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="20.02" shape="1068.68,343.13 1063.28,345.54 1059.44,346.91 1055.69,348.44 1050.57,351.34"/>
        <lane id=":cluster_436645469_53131081_5_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="20.02" shape="1067.13,340.33 1061.68,342.77 1057.80,344.16 1054.01,345.71 1048.86,348.63"/>
    </edge>
    <edge id=":cluster_436645469_53131081_7" function="internal">
        <lane id=":cluster_436645469_53131081_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.47" length="14.49" shape="1065.57,337.53 1060.44,338.86 1056.10,337.32 1053.23,333.76"/>
    </edge>
    <edge id=":cluster_436645469_53131081_8" function="internal">
        <lane id=":cluster_436645469_53131081_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.31" length="14.82" shape="1065.57,337.53 1059.94,337.07 1057.05,335.09 1056.90,331.59 1057.90,329.66"/>
    </edge>
    <edge id=":cluster_436645469_53131081_19" function="internal">
        <lane id=":cluster_436645469_53131081_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="8.24" length="5.74" shape="1062.72,346.94 1061.79,347.68 1060.33,349.78 1060.20,351.77"/>
    </edge>
    <edge id=":cluster_436645469_53131081_20" function="internal">
        <lane id=":cluster_436645469_53131081_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.47" length="8.87" shape="1053.23,333.76 1052.55,332.91 1049.78,325.63"/>
    </edge>
    <edge id=":cluster_436645469_53131081_21" function="internal">
        <lane id=":cluster_436645469_53131081_21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.31" length="3.48" shape="1057.90,329.66 1059.49,326.57"/>
    </edge>
    <edge id=":cluster_436645469_53131081_9" function="internal">
        <lane id=":cluster_436645469_53131081_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="5.82" length="8.29" shape="1052.87,324.79 1053.77,326.68 1055.17,327.60 1057.08,327.57 1059.49,326.57"/>
    </edge>
    <edge id=":cluster_436645469_53131081_10" function="internal">
        <lane id=":cluster_436645469_53131081_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="27.95" shape="1052.87,324.79 1060.20,351.77"/>
    </edge>
    <edge id=":cluster_436645469_53131081_11" function="internal">
        <lane id=":cluster_436645469_53131081_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.87" length="8.64" shape="1052.87,324.79 1053.77,331.40 1053.65,333.37"/>
    </edge>
    <edge id=":cluster_436645469_53131081_12" function="internal">
        <lane id=":cluster_436645469_53131081_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="1052.87,324.79 1052.41,326.16"/>
    </edge>
    <edge id=":cluster_436645469_53131081_22" function="internal">
        <lane id=":cluster_436645469_53131081_22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="11.87" length="16.42" shape="1053.65,333.37 1053.34,338.57 1051.67,344.81 1048.86,348.63"/>
    </edge>
    <edge id=":cluster_436645469_53131081_23" function="internal">
        <lane id=":cluster_436645469_53131081_23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="1052.41,326.16 1051.75,326.75 1050.87,326.58 1049.78,325.63"/>
    </edge>
    <edge id=":cluster_436645469_53131081_13" function="internal">
        <lane id=":cluster_436645469_53131081_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.00" length="13.68" shape="1040.18,334.91 1044.62,331.74 1047.71,329.14 1049.43,327.10 1049.78,325.63"/>
    </edge>
    <edge id=":cluster_436645469_53131081_14" function="internal">
        <lane id=":cluster_436645469_53131081_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="20.78" shape="1041.89,337.61 1059.49,326.57"/>
    </edge>
    <edge id=":cluster_436645469_53131081_15" function="internal">
        <lane id=":cluster_436645469_53131081_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.36" length="13.69" shape="1043.60,340.32 1048.91,338.16 1053.45,339.35 1055.53,341.86"/>
    </edge>
    <edge id=":cluster_436645469_53131081_16" function="internal">
        <lane id=":cluster_436645469_53131081_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.67" length="11.04" shape="1043.60,340.32 1048.03,340.43 1050.39,341.85 1050.66,344.58 1050.21,345.59"/>
    </edge>
    <edge id=":cluster_436645469_53131081_24" function="internal">
        <lane id=":cluster_436645469_53131081_24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="9.36" length="11.06" shape="1055.53,341.86 1057.21,343.88 1060.20,351.77"/>
    </edge>
    <edge id=":cluster_436645469_53131081_25" function="internal">
        <lane id=":cluster_436645469_53131081_25_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="5.67" length="3.33" shape="1050.21,345.59 1048.86,348.63"/>
    </edge>
    <edge id=":cluster_436645469_53131081_c0" function="crossing" crossingEdges="202455444#0 -202455444#0">
        <lane id=":cluster_436645469_53131081_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1061.22,349.42 1055.04,351.10"/>
    </edge>
    <edge id=":cluster_436645469_53131081_w0" function="walkingarea">
        <lane id=":cluster_436645469_53131081_w0_0" index="0" allow="pedestrian" speed="1.00" length="16.63" width="4.00" shape="1048.24,326.05 1046.31,326.57 1039.28,333.58 1041.07,336.24 1042.78,338.94 1044.49,341.65 1048.00,347.28 1049.71,349.99 1051.42,352.69 1053.64,353.55 1055.57,353.03 1054.52,349.17"/>
    </edge>
    <edge id=":cluster_436645469_53131081_w1" function="walkingarea">
        <lane id=":cluster_436645469_53131081_w1_0" index="0" allow="pedestrian" speed="1.00" length="17.05" width="4.00" shape="1060.69,347.49 1061.74,351.35 1063.67,350.82 1069.40,344.56 1067.96,341.70 1067.84,341.76 1066.41,338.90 1066.29,338.96 1064.86,336.10 1060.27,327.97 1058.72,325.17 1056.35,323.85 1054.42,324.37"/>
    </edge>

    <edge id="-11185523" from="436645490" to="3694445462" priority="1" type="highway.service" shape="1044.64,300.59 1017.33,208.17 1006.97,180.25 1006.28,171.22 1007.10,162.19 1008.68,153.18 1012.52,145.68 1062.20,69.30 1069.05,61.83 1076.66,55.11 1090.32,47.69 1189.17,5.13 1226.30,0.00 1250.27,2.20 1263.49,17.39 1292.23,106.35 1285.14,116.42 1276.27,123.79 1295.63,195.33">
        <lane id="-11185523_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="673.10" shape="1042.68,299.62 1015.81,208.67 1005.39,180.60 1004.67,171.20 1005.52,161.98 1007.15,152.67 1011.13,144.87 1060.93,68.31 1067.93,60.68 1075.74,53.79 1089.62,46.25 1188.74,3.57 1226.26,-1.61 1251.05,0.66 1264.91,16.58 1294.00,106.61 1286.33,117.52 1278.08,124.37 1297.17,194.91"/>
    </edge>
    <edge id="-162921793#1" from="3160526702" to="cluster_436645466_53127629" priority="3" type="highway.residential" shape="1192.86,313.37 1188.03,295.71">
        <lane id="-162921793#1_0" index="0" allow="pedestrian" speed="13.89" length="9.98" width="2.00" shape="1187.59,310.00 1184.95,300.37"/>
        <lane id="-162921793#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.98" shape="1190.09,309.31 1187.46,299.69"/>
    </edge>
    <edge id="-162921793#2" from="3160526703" to="3160526702" priority="3" type="highway.residential">
        <lane id="-162921793#2_0" index="0" allow="pedestrian" speed="13.89" length="2.60" width="2.00" shape="1190.70,321.60 1190.03,319.08"/>
        <lane id="-162921793#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.60" shape="1193.22,320.93 1192.55,318.41"/>
    </edge>
    <edge id="-162921793#3" from="53027353" to="3160526703" priority="3" type="highway.residential">
        <lane id="-162921793#3_0" index="0" allow="pedestrian" speed="13.89" length="37.94" width="2.00" shape="1203.23,367.24 1193.16,330.66"/>
        <lane id="-162921793#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.94" shape="1205.74,366.55 1195.66,329.97"/>
    </edge>
    <edge id="-162921793#4" from="53098262" to="53027353" priority="3" type="highway.residential">
        <lane id="-162921793#4_0" index="0" allow="pedestrian" speed="13.89" length="23.81" width="2.00" shape="1213.34,404.10 1207.05,381.13"/>
        <lane id="-162921793#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="23.81" shape="1215.85,403.41 1209.56,380.44"/>
    </edge>
    <edge id="-162921793#5" from="53060438" to="53098262" priority="3" type="highway.residential">
        <lane id="-162921793#5_0" index="0" allow="pedestrian" speed="13.89" length="44.26" width="2.00" shape="1243.91,457.31 1220.46,419.77"/>
        <lane id="-162921793#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="44.26" shape="1246.11,455.93 1222.67,418.39"/>
    </edge>
    <edge id="-162921793#6" from="53055512" to="53060438" priority="3" type="highway.residential">
        <lane id="-162921793#6_0" index="0" allow="pedestrian" speed="13.89" length="86.07" width="2.00" shape="1297.14,542.52 1251.54,469.52"/>
        <lane id="-162921793#6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="86.07" shape="1299.34,541.15 1253.74,468.14"/>
    </edge>
    <edge id="-162921793#7" from="53104328" to="53055512" priority="3" type="highway.residential" shape="1704.21,1186.35 1657.50,1111.55 1608.82,1033.62 1563.75,961.45 1517.74,887.79 1464.25,802.15 1411.00,716.90 1358.08,632.16 1304.51,546.40">
        <lane id="-162921793#7_0" index="0" allow="pedestrian" speed="13.89" length="747.31" width="2.00" shape="1700.64,1188.57 1653.94,1113.78 1605.26,1035.84 1560.19,963.68 1514.17,890.01 1460.69,804.37 1407.44,719.13 1354.52,634.39 1304.76,554.74"/>
        <lane id="-162921793#7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="747.31" shape="1702.85,1187.19 1656.14,1112.40 1607.46,1034.46 1562.39,962.30 1516.38,888.64 1462.89,803.00 1409.64,717.75 1356.72,633.01 1306.97,553.36"/>
    </edge>
    <edge id="-162921797" from="cluster_436645469_53131081" to="436645490" priority="4" type="highway.unclassified" shape="1052.72,330.33 1044.64,300.59">
        <lane id="-162921797_0" index="0" allow="pedestrian" speed="13.89" length="24.03" width="2.00" shape="1047.27,326.31 1040.98,303.13"/>
        <lane id="-162921797_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.03" shape="1049.78,325.63 1043.49,302.44"/>
    </edge>
    <edge id="-202455444#0" from="3498029431" to="cluster_436645469_53131081" priority="4" type="highway.unclassified" shape="1060.22,357.93 1056.83,345.48">
        <lane id="-202455444#0_0" index="0" allow="pedestrian" speed="13.89" length="4.48" width="2.00" shape="1055.78,357.62 1054.60,353.29"/>
        <lane id="-202455444#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.48" shape="1058.29,356.93 1057.11,352.61"/>
    </edge>
    <edge id="-202455444#1" from="53027354" to="3498029431" priority="4" type="highway.unclassified">
        <lane id="-202455444#1_0" index="0" allow="pedestrian" speed="13.89" length="42.65" width="2.00" shape="1068.27,403.64 1057.10,362.48"/>
        <lane id="-202455444#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="42.65" shape="1070.78,402.96 1059.61,361.80"/>
    </edge>
    <edge id="-202455444#2" from="667744075" to="53027354" priority="4" type="highway.unclassified" shape="1085.70,447.10 1083.19,440.93 1080.98,434.36 1074.22,409.49">
        <lane id="-202455444#2_0" index="0" allow="pedestrian" speed="13.89" length="25.87" width="2.00" shape="1079.31,442.53 1079.25,442.39 1076.96,435.59 1072.05,417.55"/>
        <lane id="-202455444#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="25.87" shape="1081.72,441.56 1079.44,434.83 1074.56,416.87"/>
    </edge>
    <edge id="-202455444#3" from="53060439" to="667744075" priority="4" type="highway.unclassified" shape="1137.85,532.02 1090.70,456.73 1088.01,451.88 1085.70,447.10">
        <lane id="-202455444#3_0" index="0" allow="pedestrian" speed="13.89" length="84.57" width="2.00" shape="1130.48,528.15 1087.08,458.86 1085.65,456.28"/>
        <lane id="-202455444#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="84.57" shape="1132.68,526.77 1089.32,457.54 1087.99,455.15"/>
    </edge>
    <edge id="-202455444#4" from="53055513" to="53060439" priority="4" type="highway.unclassified">
        <lane id="-202455444#4_0" index="0" allow="pedestrian" speed="13.89" length="86.09" width="2.00" shape="1183.95,613.25 1138.14,540.36"/>
        <lane id="-202455444#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="86.09" shape="1186.15,611.87 1140.34,538.98"/>
    </edge>
    <edge id="-202455444#5" from="53082833" to="53055513" priority="4" type="highway.unclassified" shape="1450.22,1031.03 1405.18,958.19 1403.73,955.89 1350.34,871.46 1298.05,787.32 1244.93,702.46 1191.35,617.12">
        <lane id="-202455444#5_0" index="0" allow="pedestrian" speed="13.89" length="480.96" width="2.00" shape="1446.65,1033.23 1401.61,960.40 1400.18,958.14 1346.78,873.69 1294.49,789.54 1241.37,704.69 1191.62,625.46"/>
        <lane id="-202455444#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="480.96" shape="1448.86,1031.87 1403.82,959.03 1402.38,956.75 1348.99,872.31 1296.69,788.17 1243.57,703.31 1193.83,624.08"/>
    </edge>
    <edge id="-220258193" from="2293870065" to="2293870068" priority="1" type="highway.service" shape="1045.08,387.45 985.24,401.88 966.20,406.47">
        <lane id="-220258193_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="81.15" shape="1045.46,389.00 985.61,403.44 966.57,408.02"/>
    </edge>
    <edge id="-226336485" from="53060435" to="2351825761" priority="3" type="highway.residential" shape="1081.96,571.42 1083.52,566.98 1086.62,563.47 1090.59,560.97 1098.90,555.86">
        <lane id="-226336485_0" index="0" allow="pedestrian" speed="13.89" length="25.83" width="2.00" shape="1078.00,570.03 1079.83,564.81 1083.87,560.24 1088.37,557.40 1096.70,552.28"/>
        <lane id="-226336485_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="25.83" shape="1080.45,570.89 1082.12,566.15 1085.58,562.24 1089.75,559.61 1098.06,554.50"/>
    </edge>
    <edge id="-250665456" from="53098262" to="667744075" priority="3" type="highway.residential">
        <lane id="-250665456_0" index="0" allow="pedestrian" speed="13.89" length="123.19" width="2.00" shape="1213.51,415.96 1094.81,448.93"/>
        <lane id="-250665456_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="123.19" shape="1212.82,413.45 1094.12,446.42"/>
    </edge>
    <edge id="-310613051" from="3160526702" to="3160526703" priority="1" type="highway.service" shape="1192.86,313.37 1155.21,324.11 1158.22,335.07 1195.97,325.06">
        <lane id="-310613051_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="69.78" shape="1186.80,316.76 1157.17,325.21 1159.34,333.12 1189.08,325.23"/>
    </edge>
    <edge id="-342852999" from="3498029431" to="3498029433" priority="1" type="highway.cycleway" shape="1060.22,357.93 1050.94,362.59 1047.64,361.60 1040.44,362.72 935.58,414.15 925.85,417.75 920.78,420.61 917.26,424.07 906.31,429.20 895.45,433.30 879.27,439.64 873.47,435.92 817.26,448.65 782.82,456.33 738.93,457.93 731.33,460.77 714.57,461.80 699.08,461.89 693.86,459.53 639.86,460.48 611.68,462.79 569.09,471.75 527.98,482.51">
        <lane id="-342852999_0" index="0" allow="bicycle" speed="5.56" length="551.39" width="1.00" shape="1054.18,361.52 1050.98,363.13 1047.61,362.12 1040.59,363.20 935.78,414.61 926.06,418.20 921.08,421.01 917.55,424.48 906.51,429.66 895.63,433.77 879.22,440.20 873.38,436.46 817.37,449.14 782.89,456.83 739.03,458.43 731.43,461.27 714.58,462.30 698.97,462.39 693.76,460.03 639.89,460.98 611.76,463.29 569.20,472.24 528.11,483.00"/>
    </edge>
    <edge id="-395356578" from="667744075" to="667744217" priority="3" type="highway.residential" shape="1085.70,447.10 971.58,517.76 963.33,522.91">
        <lane id="-395356578_0" index="0" allow="pedestrian" speed="13.89" length="136.19" width="2.00" shape="1081.32,454.75 973.79,521.33 965.55,526.47"/>
        <lane id="-395356578_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="136.19" shape="1079.95,452.54 972.42,519.12 964.18,524.26"/>
    </edge>
    <edge id="-6329561#0" from="53027354" to="53027353" priority="3" type="highway.residential" shape="1074.22,409.49 1083.95,406.87 1209.20,373.10">
        <lane id="-6329561#0_0" index="0" allow="pedestrian" speed="13.89" length="125.37" width="2.00" shape="1080.09,403.56 1082.86,402.81 1201.13,370.92"/>
        <lane id="-6329561#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="125.37" shape="1080.76,406.07 1083.54,405.32 1201.81,373.43"/>
    </edge>
    <edge id="-6329561#1" from="53027357" to="53027354" priority="3" type="highway.residential" shape="953.73,444.82 955.74,442.32 959.11,440.52 991.92,431.68 1065.14,411.94 1074.22,409.49">
        <lane id="-6329561#1_0" index="0" allow="pedestrian" speed="13.89" length="120.88" width="2.00" shape="950.46,442.19 953.01,439.02 957.56,436.59 990.82,427.62 1064.04,407.89 1066.16,407.32"/>
        <lane id="-6329561#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="120.88" shape="952.49,443.82 954.70,441.06 958.52,439.02 991.50,430.13 1064.72,410.40 1066.84,409.83"/>
    </edge>
    <edge id="-6338259#0" from="53055513" to="53055512" priority="3" type="highway.residential">
        <lane id="-6338259#0_0" index="0" allow="pedestrian" speed="13.89" length="119.03" width="2.00" shape="1195.24,609.74 1296.18,546.66"/>
        <lane id="-6338259#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="119.03" shape="1196.61,611.95 1297.56,548.86"/>
    </edge>
    <edge id="-6338259#1" from="53055515" to="53055513" priority="3" type="highway.residential" shape="968.59,756.33 1076.44,688.93 1133.00,653.58 1191.35,617.12">
        <lane id="-6338259#1_0" index="0" allow="pedestrian" speed="13.89" length="255.47" width="2.00" shape="966.36,752.77 1074.22,685.37 1130.78,650.02 1183.00,617.38"/>
        <lane id="-6338259#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="255.47" shape="967.74,754.97 1075.59,687.57 1132.15,652.22 1184.38,619.59"/>
    </edge>
    <edge id="-6340097" from="53060439" to="53060438" priority="3" type="highway.residential">
        <lane id="-6340097_0" index="0" allow="pedestrian" speed="13.89" length="119.31" width="2.00" shape="1141.75,524.64 1242.95,461.44"/>
        <lane id="-6340097_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="119.31" shape="1143.13,526.84 1244.33,463.65"/>
    </edge>
    <edge id="-6340506#0" from="53061539" to="53061537" priority="3" type="highway.residential">
        <lane id="-6340506#0_0" index="0" allow="pedestrian" speed="13.89" length="108.09" width="2.00" shape="1349.89,366.22 1322.14,261.76"/>
        <lane id="-6340506#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="108.09" shape="1352.41,365.56 1324.65,261.09"/>
    </edge>
    <edge id="-6340506#1" from="1556168378" to="53061539" priority="3" type="highway.residential">
        <lane id="-6340506#1_0" index="0" allow="pedestrian" speed="13.89" length="110.72" width="2.00" shape="1415.32,476.05 1356.95,381.97"/>
        <lane id="-6340506#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="110.72" shape="1417.53,474.68 1359.16,380.60"/>
    </edge>
    <edge id="-6340506#2" from="429454715" to="1556168378" priority="3" type="highway.residential" shape="2065.21,1511.90 2059.26,1502.09 1959.72,1342.41 1866.84,1193.79 1865.84,1192.19 1818.83,1116.48 1771.48,1040.41 1723.19,962.93 1678.40,890.17 1632.68,816.48 1578.93,730.65 1525.61,645.44 1472.87,560.85 1420.18,475.90">
        <lane id="-6340506#2_0" index="0" allow="pedestrian" speed="13.89" length="1217.80" width="2.00" shape="2061.62,1514.08 2055.68,1504.29 1956.16,1344.63 1863.27,1196.01 1862.28,1194.41 1815.26,1118.70 1767.91,1042.63 1719.62,965.15 1674.83,892.38 1629.12,818.70 1575.37,732.87 1522.05,647.67 1469.30,563.07 1417.96,480.30"/>
        <lane id="-6340506#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="1217.80" shape="2063.85,1512.73 2057.90,1502.93 1958.36,1343.26 1865.48,1194.64 1864.49,1193.04 1817.47,1117.32 1770.12,1041.26 1721.83,963.78 1677.04,891.02 1631.32,817.32 1577.57,731.49 1524.26,646.29 1471.51,561.69 1420.17,478.93"/>
    </edge>
    <edge id="-6358365#0" from="53061539" to="53098249" priority="3" type="highway.residential" shape="1355.82,372.18 1489.29,334.70 1555.00,316.56 1646.66,291.54 1742.52,264.87 1854.61,233.92 1868.44,229.69 1950.63,207.29 1968.66,202.38 2031.35,185.23">
        <lane id="-6358365#0_0" index="0" allow="pedestrian" speed="13.89" length="692.03" width="2.00" shape="1363.27,365.72 1488.16,330.65 1553.89,312.51 1645.54,287.50 1741.39,260.83 1853.43,229.89 1867.28,225.65 1949.53,203.24 1967.55,198.33 2030.24,181.18"/>
        <lane id="-6358365#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="692.03" shape="1363.97,368.22 1488.86,333.16 1554.58,315.02 1646.23,290.00 1742.09,263.33 1854.16,232.38 1868.00,228.15 1950.21,205.75 1968.23,200.84 2030.93,183.68"/>
    </edge>
    <edge id="-6358365#1" from="53092170" to="53061539" priority="3" type="highway.residential">
        <lane id="-6358365#1_0" index="0" allow="pedestrian" speed="13.89" length="59.07" width="2.00" shape="1290.74,385.29 1347.79,369.98"/>
        <lane id="-6358365#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="59.07" shape="1291.41,387.80 1348.46,372.49"/>
    </edge>
    <edge id="-6358365#2" from="53098262" to="53092170" priority="3" type="highway.residential">
        <lane id="-6358365#2_0" index="0" allow="pedestrian" speed="13.89" length="61.32" width="2.00" shape="1226.72,403.50 1285.68,386.67"/>
        <lane id="-6358365#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="61.32" shape="1227.43,406.00 1286.40,389.17"/>
    </edge>
    <edge id="11185523" from="3694445462" to="436645490" priority="1" type="highway.service" shape="1295.63,195.33 1276.27,123.79 1285.14,116.42 1292.23,106.35 1263.49,17.39 1250.27,2.20 1226.30,0.00 1189.17,5.13 1090.32,47.69 1076.66,55.11 1069.05,61.83 1062.20,69.30 1012.52,145.68 1008.68,153.18 1007.10,162.19 1006.28,171.22 1006.97,180.25 1017.33,208.17 1044.64,300.59">
        <lane id="11185523_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="663.03" shape="1294.08,195.74 1274.46,123.22 1283.96,115.33 1290.46,106.08 1262.07,18.19 1249.48,3.73 1226.34,1.61 1189.61,6.68 1091.02,49.13 1077.58,56.43 1070.18,62.97 1063.47,70.28 1013.90,146.48 1010.22,153.69 1008.69,162.40 1007.88,171.23 1008.55,179.91 1018.85,207.66 1045.75,298.71"/>
    </edge>
    <edge id="142178707#0" from="1556168378" to="1556168481" priority="1" type="highway.footway" spreadType="center">
        <lane id="142178707#0_0" index="0" allow="pedestrian" speed="2.78" length="13.31" width="2.00" shape="1414.52,479.51 1403.29,486.66"/>
    </edge>
    <edge id="142178707#1" from="1556168481" to="1556168621" priority="1" type="highway.footway" spreadType="center" shape="1401.64,487.72 1400.81,488.24 1397.93,494.58 1390.80,500.16 1385.59,502.24 1381.58,502.91 1377.81,501.01">
        <lane id="142178707#1_0" index="0" allow="pedestrian" speed="2.78" length="25.22" width="2.00" shape="1399.79,490.49 1397.93,494.58 1390.80,500.16 1385.59,502.24 1381.58,502.91 1379.80,502.01"/>
    </edge>
    <edge id="142178707#2" from="1556168621" to="1556168716" priority="1" type="highway.footway" spreadType="center">
        <lane id="142178707#2_0" index="0" allow="pedestrian" speed="2.78" length="3.74" width="2.00" shape="1376.06,502.09 1372.88,504.07"/>
    </edge>
    <edge id="142178731" from="1556168481" to="1556168621" priority="1" type="highway.footway" spreadType="center" shape="1401.64,487.72 1397.99,486.58 1391.38,486.76 1386.40,489.31 1381.65,492.80 1378.31,497.71 1377.81,501.01">
        <lane id="142178731_0" index="0" allow="pedestrian" speed="2.78" length="25.80" width="2.00" shape="1398.61,486.77 1397.99,486.58 1391.38,486.76 1386.40,489.31 1381.65,492.80 1378.31,497.71 1378.15,498.81"/>
    </edge>
    <edge id="142178733" from="1556168770" to="1556168455" priority="1" type="highway.footway" spreadType="center" shape="1323.72,534.22 1325.18,528.60 1329.01,523.21 1335.69,519.04 1340.85,518.59 1344.45,518.86 1347.68,520.76">
        <lane id="142178733_0" index="0" allow="pedestrian" speed="2.78" length="28.17" width="2.00" shape="1324.35,531.81 1325.18,528.60 1329.01,523.21 1335.69,519.04 1340.85,518.59 1344.45,518.86 1345.81,519.66"/>
    </edge>
    <edge id="142178752#0" from="1556168447" to="1556168455" priority="1" type="highway.footway" spreadType="center">
        <lane id="142178752#0_0" index="0" allow="pedestrian" speed="2.78" length="0.94" width="2.00" shape="1350.15,518.87 1349.41,519.44"/>
    </edge>
    <edge id="142178752#1" from="1556168455" to="1556168770" priority="1" type="highway.footway" spreadType="center" shape="1347.68,520.76 1347.66,523.35 1343.49,529.71 1334.58,535.25 1330.80,536.16 1323.72,534.22">
        <lane id="142178752#1_0" index="0" allow="pedestrian" speed="2.78" length="27.34" width="2.00" shape="1347.67,522.84 1347.66,523.35 1343.49,529.71 1334.58,535.25 1330.80,536.16 1326.12,534.88"/>
    </edge>
    <edge id="142178752#2" from="1556168770" to="53055512" priority="1" type="highway.footway" spreadType="center">
        <lane id="142178752#2_0" index="0" allow="pedestrian" speed="2.78" length="14.10" width="2.00" shape="1322.08,535.26 1310.18,542.81"/>
    </edge>
    <edge id="142178756#1" from="1556168485" to="1556168716" priority="1" type="highway.footway" spreadType="center" shape="1368.72,520.30 1371.25,517.38 1372.44,514.56 1372.80,510.94 1371.70,506.81 1370.69,505.42">
        <lane id="142178756#1_0" index="0" allow="pedestrian" speed="2.78" length="11.74" width="2.00" shape="1370.18,518.61 1371.25,517.38 1372.44,514.56 1372.80,510.94 1371.92,507.64"/>
    </edge>
    <edge id="142178756#2" from="1556168716" to="2405775302" priority="1" type="highway.footway" spreadType="center" shape="1370.69,505.42 1369.46,503.72 1366.49,501.64 1362.66,500.59 1358.66,500.95 1357.09,501.63">
        <lane id="142178756#2_0" index="0" allow="pedestrian" speed="2.78" length="10.64" width="2.00" shape="1369.19,503.53 1366.49,501.64 1362.66,500.59 1359.30,500.89"/>
    </edge>
    <edge id="142178756#3" from="2405775302" to="1556168447" priority="1" type="highway.footway" spreadType="center" shape="1357.09,501.63 1354.97,502.74 1352.23,505.67 1351.26,507.58 1350.51,512.63 1352.06,517.40">
        <lane id="142178756#3_0" index="0" allow="pedestrian" speed="2.78" length="13.89" width="2.00" shape="1354.85,502.88 1352.23,505.67 1351.26,507.58 1350.51,512.63 1351.37,515.30"/>
    </edge>
    <edge id="142178756#4" from="1556168447" to="1556168485" priority="1" type="highway.footway" spreadType="center" shape="1352.06,517.40 1355.32,520.85 1359.09,522.51 1361.52,522.81 1366.88,521.51 1368.72,520.30">
        <lane id="142178756#4_0" index="0" allow="pedestrian" speed="2.78" length="14.10" width="2.00" shape="1353.71,519.15 1355.32,520.85 1359.09,522.51 1361.52,522.81 1366.56,521.59"/>
    </edge>
    <edge id="162921793#1" from="cluster_436645466_53127629" to="3160526702" priority="3" type="highway.residential" shape="1188.03,295.71 1192.86,313.37">
        <lane id="162921793#1_0" index="0" allow="pedestrian" speed="13.89" length="9.98" width="2.00" shape="1193.05,298.16 1195.69,307.78"/>
        <lane id="162921793#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="9.98" shape="1190.55,298.84 1193.18,308.47"/>
    </edge>
    <edge id="162921793#2" from="3160526702" to="3160526703" priority="3" type="highway.residential">
        <lane id="162921793#2_0" index="0" allow="pedestrian" speed="13.89" length="2.60" width="2.00" shape="1198.15,316.92 1198.82,319.44"/>
        <lane id="162921793#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="2.60" shape="1195.64,317.59 1196.31,320.11"/>
    </edge>
    <edge id="162921793#3" from="3160526703" to="53027353" priority="3" type="highway.residential">
        <lane id="162921793#3_0" index="0" allow="pedestrian" speed="13.89" length="37.94" width="2.00" shape="1201.25,328.43 1211.33,365.01"/>
        <lane id="162921793#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="37.94" shape="1198.75,329.12 1208.83,365.70"/>
    </edge>
    <edge id="162921793#4" from="53027353" to="53098262" priority="3" type="highway.residential">
        <lane id="162921793#4_0" index="0" allow="pedestrian" speed="13.89" length="23.81" width="2.00" shape="1215.15,378.91 1221.44,401.88"/>
        <lane id="162921793#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="23.81" shape="1212.64,379.60 1218.93,402.57"/>
    </edge>
    <edge id="162921793#5" from="53098262" to="53060438" priority="3" type="highway.residential">
        <lane id="162921793#5_0" index="0" allow="pedestrian" speed="13.89" length="44.26" width="2.00" shape="1227.59,415.32 1251.03,452.86"/>
        <lane id="162921793#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="44.26" shape="1225.38,416.70 1248.83,454.24"/>
    </edge>
    <edge id="162921793#6" from="53060438" to="53055512" priority="3" type="highway.residential">
        <lane id="162921793#6_0" index="0" allow="pedestrian" speed="13.89" length="86.07" width="2.00" shape="1258.66,465.07 1304.26,538.07"/>
        <lane id="162921793#6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="86.07" shape="1256.46,466.45 1302.06,539.45"/>
    </edge>
    <edge id="162921793#7" from="53055512" to="53104328" priority="3" type="highway.residential" shape="1304.51,546.40 1358.08,632.16 1411.00,716.90 1464.25,802.15 1517.74,887.79 1563.75,961.45 1608.82,1033.62 1657.50,1111.55 1704.21,1186.35">
        <lane id="162921793#7_0" index="0" allow="pedestrian" speed="13.89" length="747.31" width="2.00" shape="1311.89,550.29 1361.64,629.94 1414.56,714.68 1467.81,799.92 1521.30,885.56 1567.31,959.23 1612.38,1031.39 1661.06,1109.33 1707.77,1184.12"/>
        <lane id="162921793#7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="747.31" shape="1309.68,551.66 1359.44,631.32 1412.36,716.05 1465.61,801.30 1519.09,886.94 1565.10,960.61 1610.18,1032.77 1658.86,1110.71 1705.56,1185.50"/>
    </edge>
    <edge id="162921797" from="436645490" to="cluster_436645469_53131081" priority="4" type="highway.unclassified" shape="1044.64,300.59 1052.72,330.33">
        <lane id="162921797_0" index="0" allow="pedestrian" speed="13.89" length="24.03" width="2.00" shape="1049.08,300.92 1055.38,324.11"/>
        <lane id="162921797_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="24.03" shape="1046.57,301.61 1052.87,324.79"/>
    </edge>
    <edge id="202455444#0" from="cluster_436645469_53131081" to="3498029431" priority="4" type="highway.unclassified" shape="1056.83,345.48 1060.22,357.93">
        <lane id="202455444#0_0" index="0" allow="pedestrian" speed="13.89" length="4.48" width="2.00" shape="1062.71,351.09 1063.88,355.41"/>
        <lane id="202455444#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="4.48" shape="1060.20,351.77 1061.38,356.09"/>
    </edge>
    <edge id="202455444#1" from="3498029431" to="53027354" priority="4" type="highway.unclassified">
        <lane id="202455444#1_0" index="0" allow="pedestrian" speed="13.89" length="42.65" width="2.00" shape="1065.21,360.28 1076.38,401.44"/>
        <lane id="202455444#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="42.65" shape="1062.70,360.96 1073.87,402.12"/>
    </edge>
    <edge id="202455444#2" from="53027354" to="667744075" priority="4" type="highway.unclassified" shape="1074.22,409.49 1080.98,434.36 1083.19,440.93 1085.70,447.10">
        <lane id="202455444#2_0" index="0" allow="pedestrian" speed="13.89" length="25.17" width="2.00" shape="1080.16,415.35 1085.00,433.14 1087.10,439.37"/>
        <lane id="202455444#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="25.17" shape="1077.65,416.03 1082.51,433.90 1084.68,440.35"/>
    </edge>
    <edge id="202455444#3" from="667744075" to="53060439" priority="4" type="highway.unclassified" shape="1085.70,447.10 1088.01,451.88 1090.70,456.73 1137.85,532.02">
        <lane id="202455444#3_0" index="0" allow="pedestrian" speed="13.89" length="83.94" width="2.00" shape="1093.22,452.61 1094.32,454.59 1137.60,523.69"/>
        <lane id="202455444#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="83.94" shape="1090.88,453.75 1092.08,455.91 1135.39,525.07"/>
    </edge>
    <edge id="202455444#4" from="53060439" to="53055513" priority="4" type="highway.unclassified">
        <lane id="202455444#4_0" index="0" allow="pedestrian" speed="13.89" length="86.09" width="2.00" shape="1145.25,535.89 1191.06,608.78"/>
        <lane id="202455444#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="86.09" shape="1143.05,537.28 1188.86,610.16"/>
    </edge>
    <edge id="202455444#5" from="53055513" to="53082833" priority="4" type="highway.unclassified" shape="1191.35,617.12 1244.93,702.46 1298.05,787.32 1350.34,871.46 1403.73,955.89 1405.18,958.19 1450.22,1031.03">
        <lane id="202455444#5_0" index="0" allow="pedestrian" speed="13.89" length="481.00" width="2.00" shape="1198.74,621.00 1248.48,700.23 1301.61,785.10 1353.90,869.23 1407.28,953.65 1408.74,955.96 1453.80,1028.82"/>
        <lane id="202455444#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="481.00" shape="1196.54,622.38 1246.28,701.61 1299.41,786.47 1351.70,870.61 1405.08,955.04 1406.54,957.34 1451.59,1030.18"/>
    </edge>
    <edge id="202455449#0" from="cluster_436645469_53131081" to="3982626979" priority="11" type="highway.secondary" spreadType="center" shape="1052.72,330.33 1075.46,317.71 1091.37,311.81 1154.83,293.45">
        <lane id="202455449#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="98.26" shape="1059.49,326.57 1075.46,317.71 1091.37,311.81 1151.92,294.29"/>
    </edge>
    <edge id="202455449#1" from="3982626979" to="cluster_436645466_53127629" priority="11" type="highway.secondary" spreadType="center" shape="1154.83,293.45 1185.01,284.71">
        <lane id="202455449#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="20.84" shape="1157.88,292.56 1177.90,286.76"/>
    </edge>
    <edge id="202455449#2" from="cluster_436645466_53127629" to="3982627017" priority="11" type="highway.secondary" spreadType="center" shape="1185.01,284.71 1204.55,279.29">
        <lane id="202455449#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="10.00" shape="1191.92,282.79 1201.55,280.12"/>
    </edge>
    <edge id="202455449#3" from="3982627017" to="667607480" priority="11" type="highway.secondary" spreadType="center">
        <lane id="202455449#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="93.50" shape="1207.53,278.47 1297.63,253.49"/>
    </edge>
    <edge id="202455449#4" from="667607480" to="667607486" priority="11" type="highway.secondary" spreadType="center">
        <lane id="202455449#4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="53.22" shape="1303.60,251.82 1354.84,237.42"/>
    </edge>
    <edge id="202455449#5" from="667607486" to="436645465" priority="11" type="highway.secondary" spreadType="center" shape="1357.82,236.58 1387.44,228.25 1417.06,218.69">
        <lane id="202455449#5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="58.79" shape="1360.81,235.74 1387.44,228.25 1417.06,218.69"/>
    </edge>
    <edge id="202455451#0" from="cluster_436645469_53131081" to="420944486" priority="11" type="highway.secondary" spreadType="center" shape="1056.83,345.48 1038.14,357.31 985.79,385.51 938.98,406.49 908.49,417.29 896.37,420.96 875.92,427.57 847.14,436.39 825.19,441.50 799.46,447.32 782.06,450.21 766.18,451.59 745.77,452.19 714.26,452.59 663.40,453.83 641.48,454.43 621.38,455.83 602.47,458.29 585.34,461.69 528.19,476.84">
        <lane id="202455451#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="544.09" shape="1050.57,351.34 1038.95,358.69 986.50,386.94 939.58,407.97 908.99,418.81 896.84,422.49 876.40,429.10 847.55,437.94 825.55,443.06 799.76,448.89 782.26,451.80 766.27,453.19 745.81,453.79 714.29,454.19 663.44,455.43 641.56,456.03 621.54,457.42 602.73,459.87 585.71,463.25 528.60,478.39"/>
        <lane id="202455451#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="544.09" shape="1048.86,348.63 1037.33,355.92 985.08,384.07 938.39,405.00 907.99,415.77 895.89,419.43 875.44,426.05 846.72,434.85 824.83,439.94 799.15,445.75 781.86,448.62 766.08,449.99 745.74,450.59 714.23,450.99 663.36,452.24 641.41,452.83 621.23,454.24 602.22,456.71 584.98,460.13 527.78,475.30"/>
    </edge>
    <edge id="202459252#0" from="53035727" to="53061537" priority="11" type="highway.secondary" spreadType="center">
        <lane id="202459252#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="95.71" shape="1424.84,231.16 1332.23,255.31"/>
    </edge>
    <edge id="202459252#1" from="53061537" to="cluster_436645466_53127629" priority="11" type="highway.secondary" spreadType="center" shape="1325.26,257.13 1188.03,295.71">
        <lane id="202459252#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="128.13" shape="1318.30,259.08 1194.96,293.77"/>
    </edge>
    <edge id="202459252#2" from="cluster_436645466_53127629" to="4182017345" priority="11" type="highway.secondary" spreadType="center" shape="1188.03,295.71 1121.57,315.04 1099.59,323.91 1092.25,327.65">
        <lane id="202459252#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="89.93" shape="1181.09,297.73 1121.57,315.04 1099.59,323.91 1095.81,325.84"/>
    </edge>
    <edge id="220258193" from="2293870068" to="2293870065" priority="1" type="highway.service" shape="966.20,406.47 985.24,401.88 1045.08,387.45">
        <lane id="220258193_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="81.15" shape="965.82,404.91 984.86,400.33 1044.71,385.89"/>
    </edge>
    <edge id="226336485" from="2351825761" to="53060435" priority="3" type="highway.residential" shape="1098.90,555.86 1090.59,560.97 1086.62,563.47 1083.52,566.98 1081.96,571.42">
        <lane id="226336485_0" index="0" allow="pedestrian" speed="13.89" length="21.84" width="2.00" shape="1101.10,559.44 1092.81,564.54 1089.37,566.70 1087.21,569.14 1085.92,572.82"/>
        <lane id="226336485_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="21.84" shape="1099.74,557.22 1091.44,562.33 1087.67,564.70 1084.93,567.80 1083.47,571.96"/>
    </edge>
    <edge id="232205131" from="1556168485" to="53030245" priority="1" type="highway.footway" spreadType="center">
        <lane id="232205131_0" index="0" allow="pedestrian" speed="2.78" length="86.87" width="2.00" shape="1370.05,522.44 1415.96,596.19"/>
    </edge>
    <edge id="250665456" from="667744075" to="53098262" priority="3" type="highway.residential">
        <lane id="250665456_0" index="0" allow="pedestrian" speed="13.89" length="123.19" width="2.00" shape="1092.56,440.84 1211.26,407.86"/>
        <lane id="250665456_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="123.19" shape="1093.26,443.34 1211.96,410.37"/>
    </edge>
    <edge id="310613051" from="3160526703" to="3160526702" priority="1" type="highway.service" shape="1195.97,325.06 1158.22,335.07 1155.21,324.11 1192.86,313.37">
        <lane id="310613051_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="82.46" shape="1189.90,328.33 1157.09,337.02 1153.25,323.00 1185.92,313.68"/>
    </edge>
    <edge id="342852999" from="3498029433" to="3498029431" priority="1" type="highway.cycleway" shape="527.98,482.51 569.09,471.75 611.68,462.79 639.86,460.48 693.86,459.53 699.08,461.89 714.57,461.80 731.33,460.77 738.93,457.93 782.82,456.33 817.26,448.65 873.47,435.92 879.27,439.64 895.45,433.30 906.31,429.20 917.26,424.07 920.78,420.61 925.85,417.75 935.58,414.15 1040.44,362.72 1047.64,361.60 1050.94,362.59 1060.22,357.93">
        <lane id="342852999_0" index="0" allow="bicycle" speed="5.56" length="551.12" width="1.00" shape="527.85,482.03 568.97,471.27 611.61,462.30 639.84,459.98 693.96,459.03 699.19,461.39 714.55,461.30 731.22,460.28 738.83,457.44 782.76,455.83 817.15,448.17 873.56,435.39 879.33,439.08 895.27,432.83 906.12,428.74 916.97,423.65 920.48,420.20 925.63,417.29 935.38,413.69 1040.29,362.23 1047.68,361.09 1050.89,362.06 1053.73,360.63"/>
    </edge>
    <edge id="393667837" from="436645472" to="cluster_436645469_53131081" priority="11" type="highway.secondary" spreadType="center" shape="1011.52,358.49 1029.90,346.71 1040.54,338.52 1052.72,330.33">
        <lane id="393667837_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="36.88" shape="1009.79,355.80 1028.06,344.09 1038.67,335.92 1040.18,334.91"/>
        <lane id="393667837_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="36.88" shape="1011.52,358.49 1029.90,346.71 1040.54,338.52 1041.89,337.61"/>
        <lane id="393667837_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="36.88" shape="1013.25,361.19 1031.74,349.33 1042.42,341.11 1043.60,340.32"/>
    </edge>
    <edge id="395354451" from="3982626979" to="3982627017" priority="1" type="highway.service" spreadType="center" shape="1154.83,293.45 1150.36,274.95 1156.77,269.58 1190.13,260.43 1194.39,260.23 1199.86,262.92 1204.55,279.29">
        <lane id="395354451_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="83.09" shape="1154.09,290.36 1150.36,274.95 1156.77,269.58 1190.13,260.43 1194.39,260.23 1199.86,262.92 1203.69,276.30"/>
    </edge>
    <edge id="395356578" from="667744217" to="667744075" priority="3" type="highway.residential" shape="963.33,522.91 971.58,517.76 1085.70,447.10">
        <lane id="395356578_0" index="0" allow="pedestrian" speed="13.89" length="136.20" width="2.00" shape="961.11,519.34 969.36,514.20 1076.90,447.61"/>
        <lane id="395356578_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="136.20" shape="962.48,521.55 970.74,516.40 1078.26,449.82"/>
    </edge>
    <edge id="417704456" from="4182017345" to="cluster_436645469_53131081" priority="11" type="highway.secondary" spreadType="center" shape="1092.25,327.65 1082.15,332.80 1056.83,345.48">
        <lane id="417704456_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="24.14" shape="1090.14,332.32 1083.59,335.66 1068.68,343.13"/>
        <lane id="417704456_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="24.14" shape="1088.68,329.47 1082.15,332.80 1067.13,340.33"/>
        <lane id="417704456_2" index="2" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="27.78" length="24.14" shape="1087.23,326.62 1080.70,329.95 1065.57,337.53"/>
    </edge>
    <edge id="50969015" from="649912459" to="649913245" priority="18" type="railway.subway" spreadType="center" shape="0.00,499.34 537.52,436.10 592.06,429.22 640.90,421.83 688.08,413.74 732.69,404.69 770.93,396.53 812.78,386.84 854.10,376.47 1349.69,242.64 1393.60,229.84 1431.32,217.48 1469.05,203.01 1504.41,188.06 1539.85,170.75 1590.08,145.51 1787.05,46.82">
        <lane id="50969015_0" index="0" allow="rail_urban" speed="27.78" length="1857.18" shape="0.00,499.34 537.52,436.10 592.06,429.22 640.90,421.83 688.08,413.74 732.69,404.69 770.93,396.53 812.78,386.84 854.10,376.47 1349.69,242.64 1393.60,229.84 1431.32,217.48 1469.05,203.01 1504.41,188.06 1539.85,170.75 1590.08,145.51 1787.05,46.82"/>
    </edge>
    <edge id="51049060" from="649910724" to="649910642" priority="18" type="railway.subway" spreadType="center" shape="1788.86,50.39 1591.89,149.07 1541.63,174.33 1506.09,191.69 1470.56,206.70 1432.66,221.24 1394.79,233.65 1350.78,246.49 855.09,380.34 813.22,390.85 771.83,400.42 733.52,408.59 688.82,417.66 641.54,425.78 592.61,433.17 538.01,440.06 96.09,491.82 0.61,504.29">
        <lane id="51049060_0" index="0" allow="rail_urban" speed="27.78" length="1858.57" shape="1788.86,50.39 1591.89,149.07 1541.63,174.33 1506.09,191.69 1470.56,206.70 1432.66,221.24 1394.79,233.65 1350.78,246.49 855.09,380.34 813.22,390.85 771.83,400.42 733.52,408.59 688.82,417.66 641.54,425.78 592.61,433.17 538.01,440.06 96.09,491.82 0.61,504.29"/>
    </edge>
    <edge id="52538632#0" from="667607480" to="667607482" priority="1" type="highway.service" spreadType="center">
        <lane id="52538632#0_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="5.84" shape="1299.82,249.60 1298.46,243.92"/>
    </edge>
    <edge id="52538632#1" from="667607482" to="667607484" priority="1" type="highway.service" spreadType="center">
        <lane id="52538632#1_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="52.58" shape="1300.88,240.11 1351.68,226.56"/>
    </edge>
    <edge id="52538632#2" from="667607484" to="667607486" priority="1" type="highway.service" spreadType="center">
        <lane id="52538632#2_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="5.09" shape="1355.60,228.70 1356.98,233.59"/>
    </edge>
    <edge id="52538633" from="667607482" to="667607484" priority="1" type="highway.service" spreadType="center" shape="1297.74,240.94 1296.84,235.77 1297.21,232.83 1300.32,228.03 1345.74,216.97 1349.98,218.41 1353.27,221.14 1354.76,225.74">
        <lane id="52538633_0" index="0" allow="pedestrian delivery bicycle" speed="5.56" length="67.83" shape="1297.18,237.75 1296.84,235.77 1297.21,232.83 1300.32,228.03 1345.74,216.97 1349.98,218.41 1353.27,221.14 1353.77,222.71"/>
    </edge>
    <edge id="6329561#0" from="53027353" to="53027354" priority="3" type="highway.residential" shape="1209.20,373.10 1083.95,406.87 1074.22,409.49">
        <lane id="6329561#0_0" index="0" allow="pedestrian" speed="13.89" length="125.37" width="2.00" shape="1203.32,379.03 1085.05,410.92 1082.27,411.67"/>
        <lane id="6329561#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="125.37" shape="1202.64,376.52 1084.37,408.41 1081.59,409.16"/>
    </edge>
    <edge id="6329561#1" from="53027354" to="53027357" priority="3" type="highway.residential" shape="1074.22,409.49 1065.14,411.94 991.92,431.68 959.11,440.52 955.74,442.32 953.73,444.82">
        <lane id="6329561#1_0" index="0" allow="pedestrian" speed="13.89" length="117.18" width="2.00" shape="1068.35,415.43 1066.23,416.00 993.01,435.73 960.66,444.45 958.48,445.62 957.01,447.45"/>
        <lane id="6329561#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="117.18" shape="1067.67,412.92 1065.55,413.49 992.33,433.22 959.70,442.02 956.79,443.57 954.98,445.82"/>
    </edge>
    <edge id="6338259#0" from="53055512" to="53055513" priority="3" type="highway.residential">
        <lane id="6338259#0_0" index="0" allow="pedestrian" speed="13.89" length="119.03" width="2.00" shape="1300.63,553.78 1199.69,616.86"/>
        <lane id="6338259#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="119.03" shape="1299.25,551.58 1198.31,614.66"/>
    </edge>
    <edge id="6338259#1" from="53055513" to="53055515" priority="3" type="highway.residential" shape="1191.35,617.12 1133.00,653.58 1076.44,688.93 968.59,756.33">
        <lane id="6338259#1_0" index="0" allow="pedestrian" speed="13.89" length="255.47" width="2.00" shape="1187.46,624.51 1135.23,657.14 1078.67,692.49 970.81,759.89"/>
        <lane id="6338259#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="255.47" shape="1186.08,622.30 1133.85,654.94 1077.29,690.29 969.44,757.69"/>
    </edge>
    <edge id="6340097" from="53060438" to="53060439" priority="3" type="highway.residential">
        <lane id="6340097_0" index="0" allow="pedestrian" speed="13.89" length="119.31" width="2.00" shape="1247.40,468.57 1146.20,531.76"/>
        <lane id="6340097_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="119.31" shape="1246.02,466.36 1144.82,529.55"/>
    </edge>
    <edge id="6340506#0" from="53061537" to="53061539" priority="3" type="highway.residential">
        <lane id="6340506#0_0" index="0" allow="pedestrian" speed="13.89" length="108.09" width="2.00" shape="1330.26,259.60 1358.01,364.07"/>
        <lane id="6340506#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="108.09" shape="1327.75,260.27 1355.50,364.74"/>
    </edge>
    <edge id="6340506#1" from="53061539" to="1556168378" priority="3" type="highway.residential">
        <lane id="6340506#1_0" index="0" allow="pedestrian" speed="13.89" length="110.72" width="2.00" shape="1364.09,377.54 1422.46,471.62"/>
        <lane id="6340506#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="110.72" shape="1361.88,378.91 1420.25,472.99"/>
    </edge>
    <edge id="6340506#2" from="1556168378" to="429454715" priority="3" type="highway.residential" shape="1420.18,475.90 1472.87,560.85 1525.61,645.44 1578.93,730.65 1632.68,816.48 1678.40,890.17 1723.19,962.93 1771.48,1040.41 1818.83,1116.48 1865.84,1192.19 1866.84,1193.79 1959.72,1342.41 2059.26,1502.09 2065.21,1511.90">
        <lane id="6340506#2_0" index="0" allow="pedestrian" speed="13.89" length="1217.86" width="2.00" shape="1425.10,475.87 1476.44,558.63 1529.18,643.22 1582.49,728.42 1636.25,814.25 1681.98,887.97 1726.76,960.72 1775.04,1038.19 1822.40,1114.26 1869.41,1189.98 1870.40,1191.57 1963.28,1340.19 2062.84,1499.89 2068.80,1509.72"/>
        <lane id="6340506#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="1217.86" shape="1422.89,477.24 1474.23,560.00 1526.97,644.59 1580.28,729.80 1634.04,815.63 1679.76,889.33 1724.55,962.09 1772.83,1039.57 1820.19,1115.63 1867.20,1191.35 1868.19,1192.94 1961.08,1341.56 2060.62,1501.25 2066.58,1511.07"/>
    </edge>
    <edge id="6353602" from="53092170" to="2405775302" priority="1" type="highway.footway" spreadType="center">
        <lane id="6353602_0" index="0" allow="pedestrian" speed="2.78" length="121.19" width="2.00" shape="1291.67,396.56 1355.73,499.44"/>
    </edge>
    <edge id="6358365#0" from="53098249" to="53061539" priority="3" type="highway.residential" shape="2031.35,185.23 1968.66,202.38 1950.63,207.29 1868.44,229.69 1854.61,233.92 1742.52,264.87 1646.66,291.54 1555.00,316.56 1489.29,334.70 1355.82,372.18">
        <lane id="6358365#0_0" index="0" allow="pedestrian" speed="13.89" length="691.99" width="2.00" shape="2032.46,189.28 1969.76,206.43 1951.74,211.35 1869.61,233.72 1855.78,237.95 1743.64,268.92 1647.77,295.59 1556.11,320.61 1490.41,338.74 1365.54,373.81"/>
        <lane id="6358365#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="691.99" shape="2031.78,186.77 1969.08,203.93 1951.05,208.84 1868.89,231.22 1855.05,235.46 1742.94,266.41 1647.08,293.09 1555.42,318.11 1489.72,336.24 1364.84,371.31"/>
    </edge>
    <edge id="6358365#1" from="53061539" to="53092170" priority="3" type="highway.residential">
        <lane id="6358365#1_0" index="0" allow="pedestrian" speed="13.89" length="59.07" width="2.00" shape="1349.97,378.10 1292.92,393.41"/>
        <lane id="6358365#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="59.07" shape="1349.29,375.58 1292.24,390.89"/>
    </edge>
    <edge id="6358365#2" from="53092170" to="53098262" priority="3" type="highway.residential">
        <lane id="6358365#2_0" index="0" allow="pedestrian" speed="13.89" length="61.32" width="2.00" shape="1287.99,394.75 1229.02,411.58"/>
        <lane id="6358365#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="61.32" shape="1287.27,392.25 1228.31,409.08"/>
    </edge>

    <tlLogic id="cluster_436645469_53131081" type="static" programID="0" offset="0">
        <phase duration="28" state="rrrrgGGrrrrrrGGrrG"/>
        <phase duration="5"  state="rrrrgGGrrrrrrGGrrr"/>
        <phase duration="6"  state="rrrryyyrrrrrryyrrr"/>
        <phase duration="6"  state="rrrrrrrGGrrrrrrGGr"/>
        <phase duration="6"  state="rrrrrrryyrrrrrryyr"/>
        <phase duration="33" state="GGggrrrrrGGggrrrrr"/>
        <phase duration="6"  state="yyyyrrrrryyyyrrrrr"/>
    </tlLogic>

    <junction id="1556168378" type="priority" x="1420.18" y="475.90" incLanes="-6340506#2_0 -6340506#2_1 6340506#1_0 6340506#1_1 :1556168378_w1_0" intLanes=":1556168378_0_0 :1556168378_1_0 :1556168378_c0_0" shape="1417.11,480.82 1425.95,475.34 1423.31,471.09 1414.47,476.57 1414.77,477.37 1414.75,477.73 1414.61,478.07 1414.35,478.38 1413.98,478.67 1415.05,480.35 1415.84,480.05 1416.20,480.07 1416.53,480.20 1416.83,480.46">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1556168447" type="dead_end" x="1352.06" y="517.40" incLanes="142178756#3_0" intLanes="" shape="1352.98,519.83 1354.43,518.46 1353.41,517.34 1353.09,516.90 1352.84,516.42 1352.60,515.82 1352.33,514.99 1350.42,515.61 1350.53,516.52 1350.43,516.94 1350.24,517.34 1349.94,517.72 1349.54,518.07 1350.76,519.66 1351.54,519.27 1351.91,519.25 1352.28,519.33 1352.63,519.53"/>
    <junction id="1556168455" type="dead_end" x="1347.68" y="520.76" incLanes="142178752#0_0 142178733_0" intLanes="" shape="1350.01,520.23 1348.80,518.65 1347.99,519.07 1347.58,519.14 1347.16,519.12 1346.74,519.01 1346.31,518.80 1345.30,520.53 1346.06,521.14 1346.33,521.51 1346.52,521.91 1346.63,522.35 1346.67,522.83 1348.67,522.85 1348.82,521.85 1349.01,521.40 1349.27,520.98 1349.61,520.59"/>
    <junction id="1556168481" type="dead_end" x="1401.64" y="487.72" incLanes="142178707#0_0" intLanes="" shape="1403.83,487.50 1402.76,485.82 1401.77,486.17 1401.16,486.22 1400.49,486.17 1399.73,486.04 1398.91,485.82 1398.32,487.73 1399.04,488.13 1399.23,488.40 1399.31,488.73 1399.28,489.11 1399.13,489.54 1400.46,491.44 1401.32,489.68 1401.73,489.11 1402.22,488.62 1402.90,488.11"/>
    <junction id="1556168485" type="dead_end" x="1368.72" y="520.30" incLanes="142178756#4_0" intLanes="" shape="1369.20,522.97 1370.90,521.92 1370.48,520.95 1370.44,520.49 1370.50,520.06 1370.66,519.65 1370.94,519.26 1369.42,517.95 1368.37,519.29 1367.97,519.75 1367.51,520.12 1366.88,520.43 1365.99,520.70 1367.13,522.48 1368.04,522.37 1368.41,522.41 1368.73,522.53 1368.99,522.72"/>
    <junction id="1556168621" type="dead_end" x="1377.81" y="501.01" incLanes="142178707#1_0 142178731_0" intLanes="" shape="1379.35,502.90 1380.25,501.12 1379.53,500.58 1379.30,500.24 1379.16,499.86 1379.10,499.43 1379.14,498.96 1377.16,498.66 1376.86,499.72 1376.62,500.18 1376.32,500.58 1375.96,500.94 1375.53,501.24 1376.59,502.94 1377.46,502.59 1377.92,502.54 1378.38,502.57 1378.86,502.70"/>
    <junction id="1556168716" type="dead_end" x="1370.69" y="505.42" incLanes="142178756#1_0 142178707#2_0" intLanes="" shape="1371.05,508.26 1372.79,507.03 1372.68,506.14 1372.75,505.76 1372.89,505.43 1373.11,505.15 1373.41,504.92 1372.35,503.22 1371.66,503.46 1371.28,503.45 1370.89,503.35 1370.47,503.17 1370.04,502.91 1368.34,504.16 1369.80,505.32 1370.21,505.85 1370.51,506.46 1370.77,507.23"/>
    <junction id="1556168770" type="dead_end" x="1323.72" y="534.22" incLanes="142178752#1_0" intLanes="" shape="1325.86,535.84 1326.39,533.91 1325.62,533.53 1325.40,533.25 1325.27,532.92 1325.24,532.52 1325.32,532.07 1323.38,531.56 1323.03,532.83 1322.84,533.26 1322.57,533.64 1322.15,534.00 1321.55,534.42 1322.62,536.11 1323.54,535.72 1324.06,535.64 1324.62,535.63 1325.22,535.70"/>
    <junction id="2293870065" type="priority" x="1045.08" y="387.45" incLanes="220258193_0" intLanes=":2293870065_0_0" shape="1045.08,387.45 1044.33,384.34 1045.08,387.45">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2293870068" type="priority" x="966.20" y="406.47" incLanes="-220258193_0" intLanes=":2293870068_0_0" shape="966.20,406.47 966.94,409.58 966.20,406.47">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2351825761" type="priority" x="1098.90" y="555.86" incLanes="-226336485_0 -226336485_1" intLanes=":2351825761_0_0" shape="1098.90,555.86 1096.17,551.43 1098.90,555.86">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2405775302" type="dead_end" x="1357.09" y="501.63" incLanes="142178756#2_0 6353602_0" intLanes="" shape="1359.71,501.86 1358.90,499.93 1357.93,499.88 1357.51,499.75 1357.15,499.54 1356.84,499.26 1356.57,498.91 1354.88,499.97 1355.13,500.70 1355.07,501.00 1354.91,501.29 1354.67,501.60 1354.35,501.95 1355.35,503.81 1356.68,502.57 1357.25,502.26 1357.89,502.07 1358.68,501.96"/>
    <junction id="3160526702" type="priority" x="1192.86" y="313.37" incLanes="-162921793#2_0 -162921793#2_1 162921793#1_0 162921793#1_1 310613051_0 :3160526702_w1_0" intLanes=":3160526702_0_0 :3160526702_1_0 :3160526702_2_0 :3160526702_7_0 :3160526702_4_0 :3160526702_5_0 :3160526702_6_0 :3160526702_c0_0" shape="1189.07,319.34 1199.12,316.67 1196.65,307.52 1186.62,310.26 1186.67,311.11 1186.54,311.46 1186.29,311.74 1185.94,311.97 1185.49,312.14 1187.24,318.30 1188.08,318.23 1188.42,318.35 1188.69,318.58 1188.91,318.91">
        <request index="0" response="00000000" foes="11001000" cont="0"/>
        <request index="1" response="00000000" foes="10111000" cont="0"/>
        <request index="2" response="00000000" foes="10100000" cont="0"/>
        <request index="3" response="00000011" foes="01100011" cont="1"/>
        <request index="4" response="00000010" foes="00000010" cont="0"/>
        <request index="5" response="10001110" foes="10001110" cont="0"/>
        <request index="6" response="00001001" foes="00001001" cont="0"/>
        <request index="7" response="00000111" foes="00100111" cont="0"/>
    </junction>
    <junction id="3160526703" type="priority" x="1195.97" y="325.06" incLanes="-162921793#3_0 -162921793#3_1 162921793#2_0 162921793#2_1 -310613051_0 :3160526703_w1_0" intLanes=":3160526703_0_0 :3160526703_1_0 :3160526703_2_0 :3160526703_7_0 :3160526703_4_0 :3160526703_5_0 :3160526703_6_0 :3160526703_c0_0" shape="1192.19,330.93 1202.22,328.17 1199.79,319.18 1189.74,321.85 1189.79,322.70 1189.66,323.04 1189.44,323.31 1189.10,323.53 1188.67,323.69 1190.31,329.87 1191.18,329.82 1191.52,329.94 1191.81,330.17 1192.03,330.50">
        <request index="0" response="00000000" foes="11001000" cont="0"/>
        <request index="1" response="00000000" foes="10111000" cont="0"/>
        <request index="2" response="00000000" foes="10100000" cont="0"/>
        <request index="3" response="00000011" foes="01100011" cont="1"/>
        <request index="4" response="00000010" foes="00000010" cont="0"/>
        <request index="5" response="10001110" foes="10001110" cont="0"/>
        <request index="6" response="00001001" foes="00001001" cont="0"/>
        <request index="7" response="00000111" foes="00100111" cont="0"/>
    </junction>
    <junction id="3498029431" type="priority" x="1060.22" y="357.93" incLanes="-202455444#1_0 -202455444#1_1 202455444#0_0 202455444#0_1 342852999_0 :3498029431_w1_0 :3498029431_w2_0 :3498029431_w0_0" intLanes=":3498029431_0_0 :3498029431_1_0 :3498029431_2_0 :3498029431_7_0 :3498029431_4_0 :3498029431_5_0 :3498029431_6_0 :3498029431_c0_0 :3498029431_c1_0 :3498029431_c2_0" shape="1056.14,362.74 1066.17,360.02 1064.85,355.15 1054.81,357.88 1054.84,358.78 1054.68,359.18 1054.41,359.55 1054.01,359.88 1053.50,360.18 1054.40,361.97 1055.19,361.76 1055.51,361.83 1055.77,362.01 1055.98,362.32">
        <request index="0" response="1000000000" foes="1011001000" cont="0"/>
        <request index="1" response="0000000000" foes="0110111000" cont="0"/>
        <request index="2" response="0000000000" foes="0110100000" cont="0"/>
        <request index="3" response="1000000011" foes="1101100011" cont="1"/>
        <request index="4" response="0100000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001110" foes="1010001110" cont="0"/>
        <request index="6" response="0000001001" foes="1000001001" cont="0"/>
        <request index="7" response="0000000111" foes="0000100111" cont="0"/>
        <request index="8" response="0000001110" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="3498029433" type="priority" x="527.98" y="482.51" incLanes="-342852999_0" intLanes=":3498029433_0_0" shape="527.98,482.51 528.23,483.48 527.98,482.51">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3694445462" type="priority" x="1295.63" y="195.33" incLanes="-11185523_0" intLanes=":3694445462_0_0" shape="1295.63,195.33 1298.72,194.49 1295.63,195.33">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3982626979" type="priority" x="1154.83" y="293.45" incLanes="202455449#0_0" intLanes=":3982626979_0_0 :3982626979_1_0" shape="1158.32,294.10 1157.43,291.03 1156.59,291.10 1156.27,290.97 1156.00,290.75 1155.79,290.42 1155.64,289.99 1152.53,290.74 1152.58,291.67 1152.46,292.04 1152.23,292.34 1151.91,292.58 1151.48,292.75 1152.37,295.82">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3982627017" type="priority" x="1204.55" y="279.29" incLanes="395354451_0 202455449#2_0" intLanes=":3982627017_0_0 :3982627017_1_0" shape="1207.95,280.01 1207.10,276.93 1206.25,276.99 1205.91,276.86 1205.63,276.63 1205.40,276.30 1205.23,275.86 1202.16,276.74 1202.23,277.59 1202.11,277.92 1201.88,278.20 1201.55,278.42 1201.12,278.58 1201.98,281.67">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="4182017345" type="priority" x="1092.25" y="327.65" incLanes="202459252#2_0" intLanes=":4182017345_0_0 :4182017345_0_1 :4182017345_0_2" shape="1096.54,327.26 1095.09,324.41 1092.01,325.05 1089.58,324.55 1088.21,324.59 1086.50,325.19 1090.87,333.74 1093.19,331.63 1094.21,329.38 1095.05,328.28">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="420944486" type="dead_end" x="528.19" y="476.84" incLanes="202455451#0_0 202455451#0_1" intLanes="" shape="529.01,479.94 527.37,473.75"/>
    <junction id="429454715" type="priority" x="2065.21" y="1511.90" incLanes="6340506#2_0 6340506#2_1" intLanes=":429454715_0_0" shape="2065.21,1511.90 2069.66,1509.20 2065.21,1511.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="436645465" type="dead_end" x="1417.06" y="218.69" incLanes="202455449#5_0" intLanes="" shape="1416.57,217.17 1417.56,220.22"/>
    <junction id="436645472" type="dead_end" x="1011.52" y="358.49" incLanes="" intLanes="" shape="1014.11,362.54 1008.93,354.45"/>
    <junction id="436645490" type="priority" x="1044.64" y="300.59" incLanes="-162921797_0 -162921797_1 11185523_0" intLanes=":436645490_0_0 :436645490_3_0 :436645490_2_0" shape="1040.01,303.39 1050.05,300.66 1047.29,298.26 1041.15,300.07">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="000" foes="010" cont="0"/>
    </junction>
    <junction id="53027353" type="priority" x="1209.20" y="373.10" incLanes="-162921793#4_0 -162921793#4_1 162921793#3_0 162921793#3_1 -6329561#0_0 -6329561#0_1 :53027353_w1_0 :53027353_w2_0 :53027353_w0_0" intLanes=":53027353_9_0 :53027353_1_0 :53027353_10_0 :53027353_3_0 :53027353_11_0 :53027353_12_0 :53027353_6_0 :53027353_7_0 :53027353_8_0 :53027353_c0_0 :53027353_c1_0 :53027353_c2_0" shape="1206.08,381.40 1216.12,378.65 1212.30,364.75 1202.27,367.51 1202.35,368.64 1202.19,369.09 1201.88,369.45 1201.45,369.75 1200.87,369.96 1203.58,380.00 1204.74,379.92 1205.19,380.08 1205.57,380.38 1205.87,380.82">
        <request index="0"  response="100000000000" foes="101100010000" cont="1"/>
        <request index="1"  response="000000000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="000000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="1"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="1"/>
        <request index="6"  response="010000000010" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011010" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000001111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111010" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="53027354" type="priority" x="1074.22" y="409.49" incLanes="-202455444#2_0 -202455444#2_1 6329561#0_0 6329561#0_1 202455444#1_0 202455444#1_1 -6329561#1_0 -6329561#1_1 :53027354_w1_0 :53027354_w2_0 :53027354_w3_0 :53027354_w0_0" intLanes=":53027354_16_0 :53027354_1_0 :53027354_17_0 :53027354_18_0 :53027354_4_0 :53027354_5_0 :53027354_6_0 :53027354_7_0 :53027354_19_0 :53027354_9_0 :53027354_20_0 :53027354_21_0 :53027354_12_0 :53027354_13_0 :53027354_14_0 :53027354_15_0 :53027354_c0_0 :53027354_c1_0 :53027354_c2_0 :53027354_c3_0" shape="1071.09,417.81 1081.12,415.09 1081.05,413.96 1081.21,413.51 1081.52,413.14 1081.96,412.85 1082.53,412.64 1079.83,402.59 1078.68,402.67 1078.23,402.50 1077.86,402.20 1077.56,401.75 1077.35,401.17 1067.31,403.90 1067.39,405.03 1067.22,405.48 1066.92,405.85 1066.48,406.14 1065.90,406.35 1068.61,416.39 1069.75,416.32 1070.20,416.48 1070.58,416.79 1070.87,417.23">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100000011100000000" foes="00110110011111100000" cont="1"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="1"/>
        <request index="4"  response="00010000001000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000011000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011011000000110" foes="01100111111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000000000011" foes="11001110000001100111" cont="1"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="1"/>
        <request index="12" response="01000000000000000010" foes="11000000100001000010" cont="0"/>
        <request index="13" response="00000000011100000110" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000011001110110" foes="10010000011001111110" cont="0"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="0"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="53027357" type="priority" x="953.73" y="444.82" incLanes="6329561#1_0 6329561#1_1" intLanes=":53027357_0_0" shape="953.73,444.82 957.79,448.07 953.73,444.82">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="53030245" type="dead_end" x="1415.96" y="596.19" incLanes="232205131_0" intLanes="" shape="1416.81,595.67 1415.12,596.72"/>
    <junction id="53035727" type="dead_end" x="1424.84" y="231.16" incLanes="" intLanes="" shape="1424.44,229.61 1425.25,232.71"/>
    <junction id="53055512" type="priority" x="1304.51" y="546.40" incLanes="-162921793#7_0 -162921793#7_1 142178752#2_0 162921793#6_0 162921793#6_1 -6338259#0_0 -6338259#0_1 :53055512_w1_0 :53055512_w2_0 :53055512_w0_0" intLanes=":53055512_9_0 :53055512_1_0 :53055512_10_0 :53055512_3_0 :53055512_11_0 :53055512_12_0 :53055512_6_0 :53055512_7_0 :53055512_8_0 :53055512_c0_0 :53055512_c1_0 :53055512_c2_0" shape="1303.92,555.27 1312.74,549.76 1311.04,546.73 1310.58,545.59 1310.37,544.69 1310.41,544.05 1310.71,543.66 1309.64,541.97 1308.57,541.83 1307.87,541.26 1307.06,540.36 1306.14,539.12 1305.11,537.54 1296.29,543.05 1296.69,544.11 1296.66,544.59 1296.48,545.03 1296.14,545.44 1295.65,545.81 1301.16,554.63 1302.22,554.23 1302.70,554.26 1303.14,554.44 1303.55,554.78">
        <request index="0"  response="100000000000" foes="101100010000" cont="1"/>
        <request index="1"  response="000000000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="000000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="1"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="1"/>
        <request index="6"  response="010000000010" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011010" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000001111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111010" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="53055513" type="priority" x="1191.35" y="617.12" incLanes="-202455444#5_0 -202455444#5_1 6338259#0_0 6338259#0_1 202455444#4_0 202455444#4_1 -6338259#1_0 -6338259#1_1 :53055513_w1_0 :53055513_w2_0 :53055513_w3_0 :53055513_w0_0" intLanes=":53055513_16_0 :53055513_1_0 :53055513_17_0 :53055513_18_0 :53055513_4_0 :53055513_5_0 :53055513_6_0 :53055513_7_0 :53055513_19_0 :53055513_9_0 :53055513_20_0 :53055513_21_0 :53055513_12_0 :53055513_13_0 :53055513_14_0 :53055513_15_0 :53055513_c0_0 :53055513_c1_0 :53055513_c2_0 :53055513_c3_0" shape="1190.78,626.00 1199.59,620.47 1199.18,619.41 1199.21,618.93 1199.39,618.49 1199.73,618.08 1200.22,617.71 1194.71,608.89 1193.63,609.30 1193.15,609.27 1192.70,609.08 1192.29,608.74 1191.91,608.25 1183.11,613.78 1183.51,614.84 1183.48,615.32 1183.30,615.76 1182.96,616.17 1182.47,616.54 1187.98,625.36 1189.06,624.95 1189.54,624.98 1189.99,625.16 1190.40,625.50">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100000011100000000" foes="00110110011111100000" cont="1"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="1"/>
        <request index="4"  response="00010000001000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000011000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011011000000110" foes="01100111111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000000000011" foes="11001110000001100111" cont="1"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="1"/>
        <request index="12" response="01000000000000000010" foes="11000000100001000010" cont="0"/>
        <request index="13" response="00000000011100000110" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000011001110110" foes="10010000011001111110" cont="0"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="0"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="53055515" type="priority" x="968.59" y="756.33" incLanes="6338259#1_0 6338259#1_1" intLanes=":53055515_0_0" shape="968.59,756.33 971.34,760.74 968.59,756.33">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="53060435" type="priority" x="1081.96" y="571.42" incLanes="226336485_0 226336485_1" intLanes=":53060435_0_0" shape="1081.96,571.42 1086.86,573.15 1081.96,571.42">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="53060438" type="priority" x="1251.28" y="461.19" incLanes="-162921793#6_0 -162921793#6_1 162921793#5_0 162921793#5_1 -6340097_0 -6340097_1 :53060438_w1_0 :53060438_w2_0 :53060438_w0_0" intLanes=":53060438_9_0 :53060438_1_0 :53060438_10_0 :53060438_3_0 :53060438_11_0 :53060438_12_0 :53060438_6_0 :53060438_7_0 :53060438_8_0 :53060438_c0_0 :53060438_c1_0 :53060438_c2_0" shape="1250.69,470.05 1259.51,464.54 1251.88,452.33 1243.06,457.84 1243.46,458.90 1243.43,459.37 1243.25,459.82 1242.91,460.22 1242.42,460.59 1247.93,469.41 1248.99,469.01 1249.47,469.04 1249.91,469.23 1250.32,469.56">
        <request index="0"  response="100000000000" foes="101100010000" cont="1"/>
        <request index="1"  response="000000000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="000000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="1"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="1"/>
        <request index="6"  response="010000000010" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011010" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000001111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111010" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="53060439" type="priority" x="1137.85" y="532.02" incLanes="-202455444#4_0 -202455444#4_1 6340097_0 6340097_1 202455444#3_0 202455444#3_1 :53060439_w1_0 :53060439_w2_0 :53060439_w0_0" intLanes=":53060439_0_0 :53060439_9_0 :53060439_10_0 :53060439_3_0 :53060439_4_0 :53060439_5_0 :53060439_11_0 :53060439_7_0 :53060439_12_0 :53060439_c0_0 :53060439_c1_0 :53060439_c2_0" shape="1137.29,540.90 1146.10,535.36 1145.69,534.30 1145.72,533.83 1145.90,533.39 1146.24,532.98 1146.73,532.61 1141.22,523.79 1140.15,524.19 1139.67,524.17 1139.22,523.99 1138.81,523.65 1138.44,523.16 1129.63,528.68">
        <request index="0"  response="000000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="1"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="001010000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100010000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="1"/>
        <request index="7"  response="000000000000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="1"/>
        <request index="9"  response="000010000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000001" foes="000111010001" cont="0"/>
    </junction>
    <junction id="53061537" type="priority" x="1325.26" y="257.13" incLanes="-6340506#0_0 -6340506#0_1 202459252#0_0" intLanes=":53061537_0_0 :53061537_1_0 :53061537_2_0 :53061537_3_0" shape="1321.17,262.02 1331.23,259.35 1331.15,258.19 1331.31,257.73 1331.62,257.36 1332.06,257.07 1332.63,256.86 1331.83,253.76 1317.87,257.54 1318.73,260.62 1319.86,260.54 1320.31,260.70 1320.67,261.00 1320.96,261.44">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="53061539" type="priority" x="1355.82" y="372.18" incLanes="-6340506#1_0 -6340506#1_1 6358365#0_0 6358365#0_1 6340506#0_0 6340506#0_1 -6358365#1_0 -6358365#1_1 :53061539_w1_0 :53061539_w2_0 :53061539_w3_0 :53061539_w0_0" intLanes=":53061539_0_0 :53061539_1_0 :53061539_2_0 :53061539_3_0 :53061539_16_0 :53061539_5_0 :53061539_17_0 :53061539_18_0 :53061539_8_0 :53061539_9_0 :53061539_10_0 :53061539_11_0 :53061539_19_0 :53061539_13_0 :53061539_20_0 :53061539_21_0 :53061539_c0_0 :53061539_c1_0 :53061539_c2_0 :53061539_c3_0" shape="1356.10,382.49 1364.94,377.01 1364.57,376.01 1364.63,375.60 1364.86,375.26 1365.25,374.98 1365.81,374.77 1363.00,364.76 1360.99,365.09 1360.24,365.01 1359.65,364.78 1359.23,364.37 1358.98,363.81 1348.93,366.48 1349.01,367.66 1348.85,368.12 1348.55,368.50 1348.11,368.80 1347.53,369.02 1350.23,379.06 1352.31,379.06 1353.30,379.49 1354.27,380.20 1355.20,381.21">
        <request index="0"  response="10000000000000100000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000001100000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110001101100000" foes="00110110001111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011000000000000" foes="01100111111000000110" cont="1"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="1"/>
        <request index="8"  response="00100010000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000110000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000110000001100011" foes="11001110000001100111" cont="0"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000100001000010" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000000001110000" foes="10010000011001111110" cont="1"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="1"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="53082833" type="priority" x="1450.22" y="1031.03" incLanes="202455444#5_0 202455444#5_1" intLanes=":53082833_0_0" shape="1450.22,1031.03 1454.65,1028.29 1450.22,1031.03">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="53092170" type="priority" x="1287.85" y="390.42" incLanes="6358365#1_0 6358365#1_1 -6358365#2_0 -6358365#2_1 :53092170_w1_0" intLanes=":53092170_0_0 :53092170_1_0 :53092170_c0_0" shape="1290.82,397.09 1292.52,396.03 1292.24,395.28 1292.29,394.98 1292.46,394.73 1292.76,394.53 1293.18,394.37 1290.48,384.33 1285.41,385.71 1288.26,395.71 1289.19,395.68 1289.62,395.85 1290.04,396.14 1290.44,396.55">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="53098249" type="priority" x="2031.35" y="185.23" incLanes="-6358365#0_0 -6358365#0_1" intLanes=":53098249_0_0" shape="2031.35,185.23 2029.98,180.21 2031.35,185.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="53098262" type="priority" x="1219.31" y="409.99" incLanes="-162921793#5_0 -162921793#5_1 6358365#2_0 6358365#2_1 162921793#4_0 162921793#4_1 250665456_0 250665456_1 :53098262_w1_0 :53098262_w2_0 :53098262_w3_0 :53098262_w0_0" intLanes=":53098262_0_0 :53098262_1_0 :53098262_2_0 :53098262_3_0 :53098262_16_0 :53098262_5_0 :53098262_17_0 :53098262_18_0 :53098262_8_0 :53098262_9_0 :53098262_10_0 :53098262_11_0 :53098262_19_0 :53098262_13_0 :53098262_20_0 :53098262_21_0 :53098262_c0_0 :53098262_c1_0 :53098262_c2_0 :53098262_c3_0" shape="1219.61,420.30 1228.44,414.79 1228.06,413.78 1228.12,413.38 1228.35,413.04 1228.74,412.76 1229.30,412.54 1226.44,402.54 1224.44,402.88 1223.68,402.81 1223.09,402.58 1222.66,402.18 1222.41,401.62 1212.37,404.36 1212.47,405.53 1212.30,406.00 1212.01,406.38 1211.57,406.68 1211.00,406.90 1213.78,416.92 1215.84,416.90 1216.83,417.32 1217.78,418.03 1218.71,419.02">
        <request index="0"  response="10000000000000100000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000001100000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110001101100000" foes="00110110001111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011000000000000" foes="01100111111000000110" cont="1"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="1"/>
        <request index="8"  response="00100010000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000110000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000110000001100011" foes="11001110000001100111" cont="0"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000100001000010" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000000001110000" foes="10010000011001111110" cont="1"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="1"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="53104328" type="priority" x="1704.21" y="1186.35" incLanes="162921793#7_0 162921793#7_1" intLanes=":53104328_0_0" shape="1704.21,1186.35 1708.62,1183.59 1704.21,1186.35">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="649910642" type="dead_end" x="0.61" y="504.29" incLanes="51049060_0" intLanes="" shape="0.81,505.88 0.40,502.70"/>
    <junction id="649910724" type="dead_end" x="1788.86" y="50.39" incLanes="" intLanes="" shape="1788.14,48.96 1789.57,51.82"/>
    <junction id="649912459" type="dead_end" x="0.00" y="499.34" incLanes="" intLanes="" shape="0.19,500.93 -0.19,497.75"/>
    <junction id="649913245" type="dead_end" x="1787.05" y="46.82" incLanes="50969015_0" intLanes="" shape="1786.34,45.39 1787.77,48.25"/>
    <junction id="667607480" type="priority" x="1300.56" y="252.67" incLanes="202455449#3_0" intLanes=":667607480_0_0 :667607480_1_0" shape="1304.04,253.36 1303.17,250.28 1302.33,250.34 1302.00,250.22 1301.73,249.99 1301.52,249.66 1301.38,249.22 1298.27,249.97 1298.32,250.89 1298.19,251.25 1297.96,251.55 1297.63,251.78 1297.20,251.94 1298.05,255.03">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="667607482" type="priority" x="1297.74" y="240.94" incLanes="52538632#0_0" intLanes=":667607482_0_0 :667607482_1_0" shape="1296.90,244.29 1300.01,243.55 1300.00,242.69 1300.16,242.34 1300.43,242.06 1300.80,241.83 1301.29,241.65 1300.47,238.56 1299.63,238.61 1299.32,238.48 1299.07,238.25 1298.88,237.91 1298.76,237.47 1295.61,238.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="667607484" type="right_before_left" x="1354.76" y="225.74" incLanes="52538633_0 52538632#1_0" intLanes=":667607484_0_0 :667607484_1_0" shape="1354.06,229.13 1357.14,228.26 1355.30,222.21 1352.25,223.20 1352.35,224.04 1352.24,224.37 1352.02,224.64 1351.70,224.86 1351.27,225.01 1352.09,228.11 1353.00,228.04 1353.36,228.16 1353.66,228.38 1353.89,228.70">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="667607486" type="priority" x="1357.82" y="236.58" incLanes="52538632#2_0 202455449#4_0" intLanes=":667607486_0_0 :667607486_1_0" shape="1361.24,237.28 1360.37,234.20 1359.53,234.27 1359.19,234.14 1358.91,233.92 1358.69,233.59 1358.52,233.16 1355.44,234.03 1355.51,234.88 1355.39,235.21 1355.16,235.49 1354.83,235.71 1354.40,235.88 1355.27,238.96">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="667744075" type="priority" x="1085.70" y="447.10" incLanes="-202455444#3_0 -202455444#3_1 -250665456_0 -250665456_1 202455444#2_0 202455444#2_1 395356578_0 395356578_1 :667744075_w1_0 :667744075_w2_0 :667744075_w3_0 :667744075_w0_0" intLanes=":667744075_16_0 :667744075_1_0 :667744075_17_0 :667744075_18_0 :667744075_4_0 :667744075_5_0 :667744075_6_0 :667744075_7_0 :667744075_19_0 :667744075_9_0 :667744075_20_0 :667744075_21_0 :667744075_12_0 :667744075_13_0 :667744075_14_0 :667744075_15_0 :667744075_c0_0 :667744075_c1_0 :667744075_c2_0 :667744075_c3_0" shape="1084.75,456.72 1094.12,452.18 1093.80,451.15 1093.88,450.73 1094.12,450.38 1094.52,450.11 1095.08,449.89 1092.30,439.87 1090.21,440.22 1089.41,440.16 1088.78,439.93 1088.32,439.54 1088.03,439.00 1078.38,442.91 1078.53,444.26 1078.30,444.91 1077.86,445.55 1077.22,446.16 1076.37,446.76 1081.84,455.60 1082.92,455.26 1083.42,455.36 1083.89,455.63 1084.33,456.09">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100000011100000000" foes="00110110011111100000" cont="1"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="1"/>
        <request index="4"  response="00010000001000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000011000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000111011000000110" foes="01100111111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000000000011" foes="11001110000001100111" cont="1"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="1"/>
        <request index="12" response="01000000000000000010" foes="11000000100001000010" cont="0"/>
        <request index="13" response="00000000011100000110" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000011000110110" foes="10010000011001111110" cont="0"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="0"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="667744217" type="priority" x="963.33" y="522.91" incLanes="-395356578_0 -395356578_1" intLanes=":667744217_0_0" shape="963.33,522.91 966.08,527.32 963.33,522.91">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_436645466_53127629" type="priority" x="1186.52" y="290.21" incLanes="-162921793#1_0 -162921793#1_1 202459252#1_0 202455449#1_0" intLanes=":cluster_436645466_53127629_0_0 :cluster_436645466_53127629_1_0 :cluster_436645466_53127629_2_0 :cluster_436645466_53127629_3_0 :cluster_436645466_53127629_4_0 :cluster_436645466_53127629_9_0 :cluster_436645466_53127629_6_0 :cluster_436645466_53127629_10_0 :cluster_436645466_53127629_11_0" shape="1183.99,300.64 1194.02,297.89 1193.92,296.70 1194.08,296.22 1194.38,295.83 1194.81,295.53 1195.38,295.31 1191.49,281.25 1177.45,285.23 1181.54,299.27 1182.66,299.17 1183.11,299.33 1183.48,299.63 1183.77,300.06">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="cluster_436645469_53131081" type="traffic_light" x="1054.77" y="337.91" incLanes="-202455444#0_0 -202455444#0_1 417704456_0 417704456_1 417704456_2 162921797_0 162921797_1 393667837_0 393667837_1 393667837_2 :cluster_436645469_53131081_w1_0" intLanes=":cluster_436645469_53131081_0_0 :cluster_436645469_53131081_1_0 :cluster_436645469_53131081_17_0 :cluster_436645469_53131081_18_0 :cluster_436645469_53131081_19_0 :cluster_436645469_53131081_5_0 :cluster_436645469_53131081_5_1 :cluster_436645469_53131081_20_0 :cluster_436645469_53131081_21_0 :cluster_436645469_53131081_9_0 :cluster_436645469_53131081_10_0 :cluster_436645469_53131081_22_0 :cluster_436645469_53131081_23_0 :cluster_436645469_53131081_13_0 :cluster_436645469_53131081_14_0 :cluster_436645469_53131081_24_0 :cluster_436645469_53131081_25_0 :cluster_436645469_53131081_c0_0" shape="1053.64,353.55 1063.67,350.82 1063.95,348.79 1064.71,347.75 1065.88,346.70 1067.46,345.62 1069.46,344.53 1058.72,325.17 1057.68,325.45 1057.25,325.32 1056.89,325.01 1056.58,324.52 1056.35,323.85 1046.31,326.57 1045.77,328.21 1044.82,329.28 1043.44,330.53 1041.60,331.96 1039.32,333.55 1051.42,352.69 1052.42,352.31 1052.82,352.37 1053.16,352.60 1053.43,352.99">
        <request index="0"  response="100000000001100000" foes="100000000001100000" cont="0"/>
        <request index="1"  response="101110000011100000" foes="101111100011100000" cont="0"/>
        <request index="2"  response="101100111011100000" foes="101100111111100000" cont="1"/>
        <request index="3"  response="101000010000010000" foes="101000010000010000" cont="1"/>
        <request index="4"  response="100000000000000000" foes="101000010000001000" cont="1"/>
        <request index="5"  response="000000100000000100" foes="011000110000000111" cont="0"/>
        <request index="6"  response="000000100000000100" foes="011000110000000111" cont="0"/>
        <request index="7"  response="000110100000000100" foes="000111110000000110" cont="1"/>
        <request index="8"  response="000100001000000100" foes="000100001000000100" cont="1"/>
        <request index="9"  response="000100000000000000" foes="000100000100000100" cont="0"/>
        <request index="10" response="101100000011110000" foes="101100000011111100" cont="0"/>
        <request index="11" response="001100000011100010" foes="011100000011100110" cont="1"/>
        <request index="12" response="000010000010000010" foes="000010000010000010" cont="1"/>
        <request index="13" response="000000000000000000" foes="000001000010000010" cont="0"/>
        <request index="14" response="000000100000000100" foes="000000111110000110" cont="0"/>
        <request index="15" response="100000100001110100" foes="100000110001111110" cont="1"/>
        <request index="16" response="000000100001100000" foes="000000100001100000" cont="1"/>
        <request index="17" response="000000000000000000" foes="001000010000011111" cont="0"/>
    </junction>

    <junction id=":3160526702_7_0" type="internal" x="1193.33" y="311.40" incLanes=":3160526702_3_0 -162921793#2_1" intLanes=":3160526702_0_0 :3160526702_1_0 :3160526702_5_0 :3160526702_6_0"/>
    <junction id=":3160526703_7_0" type="internal" x="1196.46" y="323.04" incLanes=":3160526703_3_0 -162921793#3_1" intLanes=":3160526703_0_0 :3160526703_1_0 :3160526703_5_0 :3160526703_6_0"/>
    <junction id=":3498029431_7_0" type="internal" x="1059.35" y="358.21" incLanes=":3498029431_3_0 -202455444#1_1" intLanes=":3498029431_0_0 :3498029431_1_0 :3498029431_5_0 :3498029431_6_0 :3498029431_c1_0 :3498029431_c2_0"/>
    <junction id=":436645490_3_0" type="internal" x="1043.94" y="301.08" incLanes=":436645490_1_0 11185523_0" intLanes=":436645490_2_0"/>
    <junction id=":53027353_9_0" type="internal" x="1206.83" y="376.70" incLanes=":53027353_0_0" intLanes=":53027353_4_0 :53027353_8_0 :53027353_c0_0 :53027353_c2_0"/>
    <junction id=":53027353_10_0" type="internal" x="1210.01" y="379.08" incLanes=":53027353_2_0 -6329561#0_1 162921793#3_1" intLanes=":53027353_3_0 :53027353_7_0 :53027353_c0_0 :53027353_c0_0"/>
    <junction id=":53027353_11_0" type="internal" x="1209.27" y="369.75" incLanes=":53027353_4_0 -162921793#4_1" intLanes=":53027353_0_0 :53027353_1_0 :53027353_7_0 :53027353_8_0 :53027353_c1_0 :53027353_c2_0"/>
    <junction id=":53027353_12_0" type="internal" x="1208.37" y="367.07" incLanes=":53027353_5_0 -162921793#4_1 -6329561#0_1" intLanes=":53027353_1_0 :53027353_6_0 :53027353_c1_0 :53027353_c1_0"/>
    <junction id=":53027354_16_0" type="internal" x="1071.87" y="413.11" incLanes=":53027354_0_0" intLanes=":53027354_5_0 :53027354_10_0 :53027354_15_0 :53027354_c0_0 :53027354_c3_0"/>
    <junction id=":53027354_17_0" type="internal" x="1074.13" y="412.84" incLanes=":53027354_2_0 202455444#1_1" intLanes=":53027354_5_0 :53027354_6_0 :53027354_7_0 :53027354_8_0 :53027354_9_0 :53027354_13_0 :53027354_14_0 :53027354_c0_0 :53027354_c1_0"/>
    <junction id=":53027354_18_0" type="internal" x="1075.02" y="415.50" incLanes=":53027354_3_0 -6329561#1_1 202455444#1_1 6329561#0_1" intLanes=":53027354_4_0 :53027354_9_0 :53027354_14_0 :53027354_c0_0 :53027354_c0_0"/>
    <junction id=":53027354_19_0" type="internal" x="1076.57" y="405.88" incLanes=":53027354_8_0" intLanes=":53027354_2_0 :53027354_7_0 :53027354_13_0 :53027354_c1_0 :53027354_c2_0"/>
    <junction id=":53027354_20_0" type="internal" x="1074.30" y="406.15" incLanes=":53027354_10_0 -202455444#2_1" intLanes=":53027354_0_0 :53027354_1_0 :53027354_5_0 :53027354_6_0 :53027354_13_0 :53027354_14_0 :53027354_15_0 :53027354_c2_0 :53027354_c3_0"/>
    <junction id=":53027354_21_0" type="internal" x="1073.41" y="403.48" incLanes=":53027354_11_0 -202455444#2_1 -6329561#1_1 6329561#0_1" intLanes=":53027354_1_0 :53027354_6_0 :53027354_12_0 :53027354_c2_0 :53027354_c2_0"/>
    <junction id=":53055512_9_0" type="internal" x="1303.32" y="550.54" incLanes=":53055512_0_0" intLanes=":53055512_4_0 :53055512_8_0 :53055512_c0_0 :53055512_c2_0"/>
    <junction id=":53055512_10_0" type="internal" x="1307.01" y="551.92" incLanes=":53055512_2_0 -6338259#0_1 162921793#6_1" intLanes=":53055512_3_0 :53055512_7_0 :53055512_c0_0 :53055512_c0_0"/>
    <junction id=":53055512_11_0" type="internal" x="1303.63" y="543.18" incLanes=":53055512_4_0 -162921793#7_1" intLanes=":53055512_0_0 :53055512_1_0 :53055512_7_0 :53055512_8_0 :53055512_c1_0 :53055512_c2_0"/>
    <junction id=":53055512_12_0" type="internal" x="1302.01" y="540.89" incLanes=":53055512_5_0 -162921793#7_1 -6338259#0_1" intLanes=":53055512_1_0 :53055512_6_0 :53055512_c1_0 :53055512_c1_0"/>
    <junction id=":53055513_16_0" type="internal" x="1190.14" y="621.26" incLanes=":53055513_0_0" intLanes=":53055513_5_0 :53055513_10_0 :53055513_15_0 :53055513_c0_0 :53055513_c3_0"/>
    <junction id=":53055513_17_0" type="internal" x="1192.24" y="620.35" incLanes=":53055513_2_0 202455444#4_1" intLanes=":53055513_5_0 :53055513_6_0 :53055513_7_0 :53055513_8_0 :53055513_9_0 :53055513_13_0 :53055513_14_0 :53055513_c0_0 :53055513_c1_0"/>
    <junction id=":53055513_18_0" type="internal" x="1193.87" y="622.64" incLanes=":53055513_3_0 -6338259#1_1 202455444#4_1 6338259#0_1" intLanes=":53055513_4_0 :53055513_9_0 :53055513_14_0 :53055513_c0_0 :53055513_c0_0"/>
    <junction id=":53055513_19_0" type="internal" x="1192.55" y="612.98" incLanes=":53055513_8_0" intLanes=":53055513_2_0 :53055513_7_0 :53055513_13_0 :53055513_c1_0 :53055513_c2_0"/>
    <junction id=":53055513_20_0" type="internal" x="1190.45" y="613.90" incLanes=":53055513_10_0 -202455444#5_1" intLanes=":53055513_0_0 :53055513_1_0 :53055513_5_0 :53055513_6_0 :53055513_13_0 :53055513_14_0 :53055513_15_0 :53055513_c2_0 :53055513_c3_0"/>
    <junction id=":53055513_21_0" type="internal" x="1188.82" y="611.61" incLanes=":53055513_11_0 -202455444#5_1 -6338259#1_1 6338259#0_1" intLanes=":53055513_1_0 :53055513_6_0 :53055513_12_0 :53055513_c2_0 :53055513_c2_0"/>
    <junction id=":53060438_9_0" type="internal" x="1250.09" y="465.33" incLanes=":53060438_0_0" intLanes=":53060438_4_0 :53060438_8_0 :53060438_c0_0 :53060438_c2_0"/>
    <junction id=":53060438_10_0" type="internal" x="1253.78" y="466.70" incLanes=":53060438_2_0 -6340097_1 162921793#5_1" intLanes=":53060438_3_0 :53060438_7_0 :53060438_c0_0 :53060438_c0_0"/>
    <junction id=":53060438_11_0" type="internal" x="1250.40" y="457.97" incLanes=":53060438_4_0 -162921793#6_1" intLanes=":53060438_0_0 :53060438_1_0 :53060438_7_0 :53060438_8_0 :53060438_c1_0 :53060438_c2_0"/>
    <junction id=":53060438_12_0" type="internal" x="1248.78" y="455.68" incLanes=":53060438_5_0 -162921793#6_1 -6340097_1" intLanes=":53060438_1_0 :53060438_6_0 :53060438_c1_0 :53060438_c1_0"/>
    <junction id=":53060439_9_0" type="internal" x="1138.75" y="535.24" incLanes=":53060439_1_0 202455444#3_1" intLanes=":53060439_4_0 :53060439_5_0 :53060439_6_0 :53060439_7_0 :53060439_c0_0 :53060439_c1_0"/>
    <junction id=":53060439_10_0" type="internal" x="1140.38" y="537.54" incLanes=":53060439_2_0 202455444#3_1 6340097_1" intLanes=":53060439_3_0 :53060439_7_0 :53060439_c0_0 :53060439_c0_0"/>
    <junction id=":53060439_11_0" type="internal" x="1139.06" y="527.88" incLanes=":53060439_6_0" intLanes=":53060439_1_0 :53060439_5_0 :53060439_c1_0 :53060439_c2_0"/>
    <junction id=":53060439_12_0" type="internal" x="1135.35" y="526.52" incLanes=":53060439_8_0 -202455444#4_1 6340097_1" intLanes=":53060439_0_0 :53060439_4_0 :53060439_c2_0 :53060439_c2_0"/>
    <junction id=":53061539_16_0" type="internal" x="1360.79" y="374.88" incLanes=":53061539_4_0" intLanes=":53061539_3_0 :53061539_9_0 :53061539_14_0 :53061539_c0_0 :53061539_c1_0"/>
    <junction id=":53061539_17_0" type="internal" x="1359.99" y="371.96" incLanes=":53061539_6_0 -6358365#1_1" intLanes=":53061539_1_0 :53061539_2_0 :53061539_9_0 :53061539_10_0 :53061539_11_0 :53061539_12_0 :53061539_13_0 :53061539_c1_0 :53061539_c2_0"/>
    <junction id=":53061539_18_0" type="internal" x="1363.47" y="370.86" incLanes=":53061539_7_0 -6340506#1_1 -6358365#1_1 6340506#0_1" intLanes=":53061539_2_0 :53061539_8_0 :53061539_13_0 :53061539_c1_0 :53061539_c1_0"/>
    <junction id=":53061539_19_0" type="internal" x="1352.23" y="369.74" incLanes=":53061539_12_0" intLanes=":53061539_1_0 :53061539_6_0 :53061539_11_0 :53061539_c2_0 :53061539_c3_0"/>
    <junction id=":53061539_20_0" type="internal" x="1352.34" y="372.08" incLanes=":53061539_14_0 6358365#0_1" intLanes=":53061539_1_0 :53061539_2_0 :53061539_3_0 :53061539_4_0 :53061539_5_0 :53061539_9_0 :53061539_10_0 :53061539_c0_0 :53061539_c3_0"/>
    <junction id=":53061539_21_0" type="internal" x="1349.83" y="372.96" incLanes=":53061539_15_0 -6340506#1_1 6340506#0_1 6358365#0_1" intLanes=":53061539_0_0 :53061539_5_0 :53061539_10_0 :53061539_c3_0 :53061539_c3_0"/>
    <junction id=":53098262_16_0" type="internal" x="1224.28" y="412.67" incLanes=":53098262_4_0" intLanes=":53098262_3_0 :53098262_9_0 :53098262_14_0 :53098262_c0_0 :53098262_c1_0"/>
    <junction id=":53098262_17_0" type="internal" x="1223.49" y="409.76" incLanes=":53098262_6_0 250665456_1" intLanes=":53098262_1_0 :53098262_2_0 :53098262_9_0 :53098262_10_0 :53098262_11_0 :53098262_12_0 :53098262_13_0 :53098262_c1_0 :53098262_c2_0"/>
    <junction id=":53098262_18_0" type="internal" x="1226.94" y="408.64" incLanes=":53098262_7_0 -162921793#5_1 162921793#4_1 250665456_1" intLanes=":53098262_2_0 :53098262_8_0 :53098262_13_0 :53098262_c1_0 :53098262_c1_0"/>
    <junction id=":53098262_19_0" type="internal" x="1215.70" y="407.60" incLanes=":53098262_12_0" intLanes=":53098262_1_0 :53098262_6_0 :53098262_11_0 :53098262_c2_0 :53098262_c3_0"/>
    <junction id=":53098262_20_0" type="internal" x="1215.83" y="409.92" incLanes=":53098262_14_0 6358365#2_1" intLanes=":53098262_1_0 :53098262_2_0 :53098262_3_0 :53098262_4_0 :53098262_5_0 :53098262_9_0 :53098262_10_0 :53098262_c0_0 :53098262_c3_0"/>
    <junction id=":53098262_21_0" type="internal" x="1213.33" y="410.82" incLanes=":53098262_15_0 -162921793#5_1 162921793#4_1 6358365#2_1" intLanes=":53098262_0_0 :53098262_5_0 :53098262_10_0 :53098262_c3_0 :53098262_c3_0"/>
    <junction id=":667744075_16_0" type="internal" x="1084.11" y="451.66" incLanes=":667744075_0_0" intLanes=":667744075_5_0 :667744075_10_0 :667744075_15_0 :667744075_c0_0 :667744075_c3_0"/>
    <junction id=":667744075_17_0" type="internal" x="1086.46" y="451.05" incLanes=":667744075_2_0 202455444#2_1" intLanes=":667744075_5_0 :667744075_6_0 :667744075_7_0 :667744075_8_0 :667744075_9_0 :667744075_13_0 :667744075_14_0 :667744075_c0_0 :667744075_c1_0"/>
    <junction id=":667744075_18_0" type="internal" x="1088.19" y="453.72" incLanes=":667744075_3_0 -250665456_1 202455444#2_1 395356578_1" intLanes=":667744075_4_0 :667744075_9_0 :667744075_14_0 :667744075_c0_0 :667744075_c0_0"/>
    <junction id=":667744075_19_0" type="internal" x="1089.22" y="443.76" incLanes=":667744075_8_0" intLanes=":667744075_2_0 :667744075_7_0 :667744075_13_0 :667744075_c1_0 :667744075_c2_0"/>
    <junction id=":667744075_20_0" type="internal" x="1085.33" y="444.15" incLanes=":667744075_10_0 -202455444#3_1" intLanes=":667744075_0_0 :667744075_1_0 :667744075_5_0 :667744075_6_0 :667744075_13_0 :667744075_14_0 :667744075_15_0 :667744075_c2_0 :667744075_c3_0"/>
    <junction id=":667744075_21_0" type="internal" x="1084.39" y="441.77" incLanes=":667744075_11_0 -202455444#3_1 -250665456_1 395356578_1" intLanes=":667744075_1_0 :667744075_6_0 :667744075_12_0 :667744075_c2_0 :667744075_c2_0"/>
    <junction id=":cluster_436645466_53127629_9_0" type="internal" x="1189.69" y="285.36" incLanes=":cluster_436645466_53127629_5_0 -162921793#1_1 202455449#1_0" intLanes=":cluster_436645466_53127629_1_0 :cluster_436645466_53127629_6_0"/>
    <junction id=":cluster_436645466_53127629_10_0" type="internal" x="1188.30" y="292.73" incLanes=":cluster_436645466_53127629_7_0 202459252#1_0" intLanes=":cluster_436645466_53127629_1_0 :cluster_436645466_53127629_2_0 :cluster_436645466_53127629_3_0 :cluster_436645466_53127629_4_0"/>
    <junction id=":cluster_436645466_53127629_11_0" type="internal" x="1183.27" y="295.14" incLanes=":cluster_436645466_53127629_8_0 -162921793#1_1 202459252#1_0" intLanes=":cluster_436645466_53127629_0_0 :cluster_436645466_53127629_4_0"/>
    <junction id=":cluster_436645469_53131081_17_0" type="internal" x="1055.93" y="342.27" incLanes=":cluster_436645469_53131081_2_0 162921797_1" intLanes=":cluster_436645469_53131081_5_0 :cluster_436645469_53131081_5_1 :cluster_436645469_53131081_7_0 :cluster_436645469_53131081_8_0 :cluster_436645469_53131081_9_0 :cluster_436645469_53131081_10_0 :cluster_436645469_53131081_14_0 :cluster_436645469_53131081_15_0 :cluster_436645469_53131081_c0_0"/>
    <junction id=":cluster_436645469_53131081_18_0" type="internal" x="1057.57" y="351.24" incLanes=":cluster_436645469_53131081_3_0 162921797_1 393667837_2 417704456_0" intLanes=":cluster_436645469_53131081_4_0 :cluster_436645469_53131081_10_0 :cluster_436645469_53131081_15_0 :cluster_436645469_53131081_c0_0 :cluster_436645469_53131081_c0_0"/>
    <junction id=":cluster_436645469_53131081_19_0" type="internal" x="1062.72" y="346.94" incLanes=":cluster_436645469_53131081_4_0" intLanes=":cluster_436645469_53131081_3_0 :cluster_436645469_53131081_10_0 :cluster_436645469_53131081_15_0 :cluster_436645469_53131081_c0_0"/>
    <junction id=":cluster_436645469_53131081_20_0" type="internal" x="1053.23" y="333.76" incLanes=":cluster_436645469_53131081_7_0 393667837_0 393667837_1" intLanes=":cluster_436645469_53131081_1_0 :cluster_436645469_53131081_2_0 :cluster_436645469_53131081_10_0 :cluster_436645469_53131081_11_0 :cluster_436645469_53131081_12_0 :cluster_436645469_53131081_13_0 :cluster_436645469_53131081_14_0"/>
    <junction id=":cluster_436645469_53131081_21_0" type="internal" x="1057.90" y="329.66" incLanes=":cluster_436645469_53131081_8_0 -202455444#0_1 162921797_1 393667837_1" intLanes=":cluster_436645469_53131081_2_0 :cluster_436645469_53131081_9_0 :cluster_436645469_53131081_14_0"/>
    <junction id=":cluster_436645469_53131081_22_0" type="internal" x="1053.65" y="333.37" incLanes=":cluster_436645469_53131081_11_0 -202455444#0_1" intLanes=":cluster_436645469_53131081_0_0 :cluster_436645469_53131081_1_0 :cluster_436645469_53131081_5_0 :cluster_436645469_53131081_5_1 :cluster_436645469_53131081_7_0 :cluster_436645469_53131081_14_0 :cluster_436645469_53131081_15_0 :cluster_436645469_53131081_16_0"/>
    <junction id=":cluster_436645469_53131081_23_0" type="internal" x="1052.41" y="326.16" incLanes=":cluster_436645469_53131081_12_0 -202455444#0_1 393667837_0 417704456_2" intLanes=":cluster_436645469_53131081_1_0 :cluster_436645469_53131081_7_0 :cluster_436645469_53131081_13_0"/>
    <junction id=":cluster_436645469_53131081_24_0" type="internal" x="1055.53" y="341.86" incLanes=":cluster_436645469_53131081_15_0 417704456_0 417704456_1" intLanes=":cluster_436645469_53131081_1_0 :cluster_436645469_53131081_2_0 :cluster_436645469_53131081_3_0 :cluster_436645469_53131081_4_0 :cluster_436645469_53131081_5_0 :cluster_436645469_53131081_5_1 :cluster_436645469_53131081_10_0 :cluster_436645469_53131081_11_0 :cluster_436645469_53131081_c0_0"/>
    <junction id=":cluster_436645469_53131081_25_0" type="internal" x="1050.21" y="345.59" incLanes=":cluster_436645469_53131081_16_0 -202455444#0_1 162921797_1 417704456_0 417704456_1" intLanes=":cluster_436645469_53131081_0_0 :cluster_436645469_53131081_5_0 :cluster_436645469_53131081_5_1 :cluster_436645469_53131081_11_0"/>

    <connection from="-11185523" to="11185523" fromLane="0" toLane="0" via=":3694445462_0_0" dir="t" state="M"/>
    <connection from="-162921793#1" to="202459252#2" fromLane="1" toLane="0" via=":cluster_436645466_53127629_0_0" dir="r" state="m"/>
    <connection from="-162921793#1" to="202455449#2" fromLane="1" toLane="0" via=":cluster_436645466_53127629_1_0" dir="l" state="m"/>
    <connection from="-162921793#1" to="162921793#1" fromLane="1" toLane="1" via=":cluster_436645466_53127629_2_0" dir="t" state="m"/>
    <connection from="-162921793#2" to="-310613051" fromLane="1" toLane="0" via=":3160526702_0_0" dir="r" state="M"/>
    <connection from="-162921793#2" to="-162921793#1" fromLane="1" toLane="1" via=":3160526702_1_0" dir="s" state="M"/>
    <connection from="-162921793#3" to="310613051" fromLane="1" toLane="0" via=":3160526703_0_0" dir="r" state="M"/>
    <connection from="-162921793#3" to="-162921793#2" fromLane="1" toLane="1" via=":3160526703_1_0" dir="s" state="M"/>
    <connection from="-162921793#4" to="6329561#0" fromLane="1" toLane="1" via=":53027353_0_0" dir="r" state="m"/>
    <connection from="-162921793#4" to="-162921793#3" fromLane="1" toLane="1" via=":53027353_1_0" dir="s" state="M"/>
    <connection from="-162921793#4" to="162921793#4" fromLane="1" toLane="1" via=":53027353_2_0" dir="t" state="m"/>
    <connection from="-162921793#5" to="-250665456" fromLane="1" toLane="1" via=":53098262_0_0" dir="r" state="m"/>
    <connection from="-162921793#5" to="-162921793#4" fromLane="1" toLane="1" via=":53098262_1_0" dir="s" state="m"/>
    <connection from="-162921793#5" to="-6358365#2" fromLane="1" toLane="1" via=":53098262_2_0" dir="l" state="m"/>
    <connection from="-162921793#5" to="162921793#5" fromLane="1" toLane="1" via=":53098262_3_0" dir="t" state="m"/>
    <connection from="-162921793#6" to="6340097" fromLane="1" toLane="1" via=":53060438_0_0" dir="r" state="m"/>
    <connection from="-162921793#6" to="-162921793#5" fromLane="1" toLane="1" via=":53060438_1_0" dir="s" state="M"/>
    <connection from="-162921793#6" to="162921793#6" fromLane="1" toLane="1" via=":53060438_2_0" dir="t" state="m"/>
    <connection from="-162921793#7" to="6338259#0" fromLane="1" toLane="1" via=":53055512_0_0" dir="r" state="m"/>
    <connection from="-162921793#7" to="-162921793#6" fromLane="1" toLane="1" via=":53055512_1_0" dir="s" state="M"/>
    <connection from="-162921793#7" to="162921793#7" fromLane="1" toLane="1" via=":53055512_2_0" dir="t" state="m"/>
    <connection from="-162921797" to="-11185523" fromLane="1" toLane="0" via=":436645490_0_0" dir="s" state="M"/>
    <connection from="-162921797" to="162921797" fromLane="1" toLane="1" via=":436645490_1_0" dir="t" state="m"/>
    <connection from="-202455444#0" to="202455451#0" fromLane="1" toLane="0" via=":cluster_436645469_53131081_0_0" tl="cluster_436645469_53131081" linkIndex="0" dir="r" state="o"/>
    <connection from="-202455444#0" to="-162921797" fromLane="1" toLane="1" via=":cluster_436645469_53131081_1_0" tl="cluster_436645469_53131081" linkIndex="1" dir="s" state="o"/>
    <connection from="-202455444#0" to="202455449#0" fromLane="1" toLane="0" via=":cluster_436645469_53131081_2_0" tl="cluster_436645469_53131081" linkIndex="2" dir="l" state="o"/>
    <connection from="-202455444#0" to="202455444#0" fromLane="1" toLane="1" via=":cluster_436645469_53131081_3_0" tl="cluster_436645469_53131081" linkIndex="3" dir="t" state="o"/>
    <connection from="-202455444#1" to="-342852999" fromLane="1" toLane="0" via=":3498029431_0_0" dir="r" state="m"/>
    <connection from="-202455444#1" to="-202455444#0" fromLane="1" toLane="1" via=":3498029431_1_0" dir="s" state="M"/>
    <connection from="-202455444#2" to="6329561#1" fromLane="1" toLane="1" via=":53027354_0_0" dir="r" state="m"/>
    <connection from="-202455444#2" to="-202455444#1" fromLane="1" toLane="1" via=":53027354_1_0" dir="s" state="M"/>
    <connection from="-202455444#2" to="-6329561#0" fromLane="1" toLane="1" via=":53027354_2_0" dir="l" state="m"/>
    <connection from="-202455444#2" to="202455444#2" fromLane="1" toLane="1" via=":53027354_3_0" dir="t" state="m"/>
    <connection from="-202455444#3" to="-395356578" fromLane="1" toLane="1" via=":667744075_0_0" dir="r" state="m"/>
    <connection from="-202455444#3" to="-202455444#2" fromLane="1" toLane="1" via=":667744075_1_0" dir="s" state="M"/>
    <connection from="-202455444#3" to="250665456" fromLane="1" toLane="1" via=":667744075_2_0" dir="l" state="m"/>
    <connection from="-202455444#3" to="202455444#3" fromLane="1" toLane="1" via=":667744075_3_0" dir="t" state="m"/>
    <connection from="-202455444#4" to="-202455444#3" fromLane="1" toLane="1" via=":53060439_0_0" dir="s" state="M"/>
    <connection from="-202455444#4" to="-6340097" fromLane="1" toLane="1" via=":53060439_1_0" dir="l" state="m"/>
    <connection from="-202455444#4" to="202455444#4" fromLane="1" toLane="1" via=":53060439_2_0" dir="t" state="m"/>
    <connection from="-202455444#5" to="6338259#1" fromLane="1" toLane="1" via=":53055513_0_0" dir="r" state="m"/>
    <connection from="-202455444#5" to="-202455444#4" fromLane="1" toLane="1" via=":53055513_1_0" dir="s" state="M"/>
    <connection from="-202455444#5" to="-6338259#0" fromLane="1" toLane="1" via=":53055513_2_0" dir="l" state="m"/>
    <connection from="-202455444#5" to="202455444#5" fromLane="1" toLane="1" via=":53055513_3_0" dir="t" state="m"/>
    <connection from="-220258193" to="220258193" fromLane="0" toLane="0" via=":2293870068_0_0" dir="t" state="M"/>
    <connection from="-226336485" to="226336485" fromLane="1" toLane="1" via=":2351825761_0_0" dir="t" state="M"/>
    <connection from="-250665456" to="202455444#3" fromLane="1" toLane="1" via=":667744075_4_0" dir="r" state="m"/>
    <connection from="-250665456" to="-395356578" fromLane="1" toLane="1" via=":667744075_5_0" dir="s" state="m"/>
    <connection from="-250665456" to="-202455444#2" fromLane="1" toLane="1" via=":667744075_6_0" dir="l" state="m"/>
    <connection from="-250665456" to="250665456" fromLane="1" toLane="1" via=":667744075_7_0" dir="t" state="m"/>
    <connection from="-310613051" to="-162921793#2" fromLane="0" toLane="1" via=":3160526703_4_0" dir="r" state="m"/>
    <connection from="-310613051" to="162921793#3" fromLane="0" toLane="1" via=":3160526703_5_0" dir="l" state="m"/>
    <connection from="-310613051" to="310613051" fromLane="0" toLane="0" via=":3160526703_6_0" dir="t" state="m"/>
    <connection from="-342852999" to="342852999" fromLane="0" toLane="0" via=":3498029433_0_0" dir="t" state="M"/>
    <connection from="-395356578" to="395356578" fromLane="1" toLane="1" via=":667744217_0_0" dir="t" state="M"/>
    <connection from="-6329561#0" to="-162921793#3" fromLane="1" toLane="1" via=":53027353_6_0" dir="r" state="m"/>
    <connection from="-6329561#0" to="162921793#4" fromLane="1" toLane="1" via=":53027353_7_0" dir="l" state="m"/>
    <connection from="-6329561#0" to="6329561#0" fromLane="1" toLane="1" via=":53027353_8_0" dir="t" state="m"/>
    <connection from="-6329561#1" to="-202455444#1" fromLane="1" toLane="1" via=":53027354_12_0" dir="r" state="m"/>
    <connection from="-6329561#1" to="-6329561#0" fromLane="1" toLane="1" via=":53027354_13_0" dir="s" state="m"/>
    <connection from="-6329561#1" to="202455444#2" fromLane="1" toLane="1" via=":53027354_14_0" dir="l" state="m"/>
    <connection from="-6329561#1" to="6329561#1" fromLane="1" toLane="1" via=":53027354_15_0" dir="t" state="m"/>
    <connection from="-6338259#0" to="-162921793#6" fromLane="1" toLane="1" via=":53055512_6_0" dir="r" state="m"/>
    <connection from="-6338259#0" to="162921793#7" fromLane="1" toLane="1" via=":53055512_7_0" dir="l" state="m"/>
    <connection from="-6338259#0" to="6338259#0" fromLane="1" toLane="1" via=":53055512_8_0" dir="t" state="m"/>
    <connection from="-6338259#1" to="-202455444#4" fromLane="1" toLane="1" via=":53055513_12_0" dir="r" state="m"/>
    <connection from="-6338259#1" to="-6338259#0" fromLane="1" toLane="1" via=":53055513_13_0" dir="s" state="m"/>
    <connection from="-6338259#1" to="202455444#5" fromLane="1" toLane="1" via=":53055513_14_0" dir="l" state="m"/>
    <connection from="-6338259#1" to="6338259#1" fromLane="1" toLane="1" via=":53055513_15_0" dir="t" state="m"/>
    <connection from="-6340097" to="-162921793#5" fromLane="1" toLane="1" via=":53060438_6_0" dir="r" state="m"/>
    <connection from="-6340097" to="162921793#6" fromLane="1" toLane="1" via=":53060438_7_0" dir="l" state="m"/>
    <connection from="-6340097" to="6340097" fromLane="1" toLane="1" via=":53060438_8_0" dir="t" state="m"/>
    <connection from="-6340506#0" to="202459252#1" fromLane="1" toLane="0" via=":53061537_0_0" dir="r" state="m"/>
    <connection from="-6340506#0" to="6340506#0" fromLane="1" toLane="1" via=":53061537_1_0" dir="t" state="m"/>
    <connection from="-6340506#1" to="6358365#1" fromLane="1" toLane="1" via=":53061539_0_0" dir="r" state="m"/>
    <connection from="-6340506#1" to="-6340506#0" fromLane="1" toLane="1" via=":53061539_1_0" dir="s" state="m"/>
    <connection from="-6340506#1" to="-6358365#0" fromLane="1" toLane="1" via=":53061539_2_0" dir="l" state="m"/>
    <connection from="-6340506#1" to="6340506#1" fromLane="1" toLane="1" via=":53061539_3_0" dir="t" state="m"/>
    <connection from="-6340506#2" to="-6340506#1" fromLane="1" toLane="1" via=":1556168378_0_0" dir="s" state="M"/>
    <connection from="-6358365#0" to="6358365#0" fromLane="1" toLane="1" via=":53098249_0_0" dir="t" state="M"/>
    <connection from="-6358365#1" to="-6340506#0" fromLane="1" toLane="1" via=":53061539_12_0" dir="r" state="m"/>
    <connection from="-6358365#1" to="-6358365#0" fromLane="1" toLane="1" via=":53061539_13_0" dir="s" state="M"/>
    <connection from="-6358365#1" to="6340506#1" fromLane="1" toLane="1" via=":53061539_14_0" dir="l" state="m"/>
    <connection from="-6358365#1" to="6358365#1" fromLane="1" toLane="1" via=":53061539_15_0" dir="t" state="m"/>
    <connection from="-6358365#2" to="-6358365#1" fromLane="1" toLane="1" via=":53092170_1_0" dir="s" state="M"/>
    <connection from="11185523" to="162921797" fromLane="0" toLane="1" keepClear="0" via=":436645490_2_0" dir="s" state="M"/>
    <connection from="162921793#1" to="162921793#2" fromLane="1" toLane="1" via=":3160526702_2_0" dir="s" state="M"/>
    <connection from="162921793#1" to="-310613051" fromLane="1" toLane="0" via=":3160526702_3_0" dir="l" state="m"/>
    <connection from="162921793#2" to="162921793#3" fromLane="1" toLane="1" via=":3160526703_2_0" dir="s" state="M"/>
    <connection from="162921793#2" to="310613051" fromLane="1" toLane="0" via=":3160526703_3_0" dir="l" state="m"/>
    <connection from="162921793#3" to="162921793#4" fromLane="1" toLane="1" via=":53027353_3_0" dir="s" state="M"/>
    <connection from="162921793#3" to="6329561#0" fromLane="1" toLane="1" via=":53027353_4_0" dir="l" state="m"/>
    <connection from="162921793#3" to="-162921793#3" fromLane="1" toLane="1" via=":53027353_5_0" dir="t" state="m"/>
    <connection from="162921793#4" to="-6358365#2" fromLane="1" toLane="1" via=":53098262_8_0" dir="r" state="m"/>
    <connection from="162921793#4" to="162921793#5" fromLane="1" toLane="1" via=":53098262_9_0" dir="s" state="m"/>
    <connection from="162921793#4" to="-250665456" fromLane="1" toLane="1" via=":53098262_10_0" dir="l" state="m"/>
    <connection from="162921793#4" to="-162921793#4" fromLane="1" toLane="1" via=":53098262_11_0" dir="t" state="m"/>
    <connection from="162921793#5" to="162921793#6" fromLane="1" toLane="1" via=":53060438_3_0" dir="s" state="M"/>
    <connection from="162921793#5" to="6340097" fromLane="1" toLane="1" via=":53060438_4_0" dir="l" state="m"/>
    <connection from="162921793#5" to="-162921793#5" fromLane="1" toLane="1" via=":53060438_5_0" dir="t" state="m"/>
    <connection from="162921793#6" to="162921793#7" fromLane="1" toLane="1" via=":53055512_3_0" dir="s" state="M"/>
    <connection from="162921793#6" to="6338259#0" fromLane="1" toLane="1" via=":53055512_4_0" dir="l" state="m"/>
    <connection from="162921793#6" to="-162921793#6" fromLane="1" toLane="1" via=":53055512_5_0" dir="t" state="m"/>
    <connection from="162921793#7" to="-162921793#7" fromLane="1" toLane="1" via=":53104328_0_0" dir="t" state="M"/>
    <connection from="162921797" to="202455449#0" fromLane="1" toLane="0" via=":cluster_436645469_53131081_9_0" tl="cluster_436645469_53131081" linkIndex="9" dir="r" state="o"/>
    <connection from="162921797" to="202455444#0" fromLane="1" toLane="1" via=":cluster_436645469_53131081_10_0" tl="cluster_436645469_53131081" linkIndex="10" dir="s" state="o"/>
    <connection from="162921797" to="202455451#0" fromLane="1" toLane="1" via=":cluster_436645469_53131081_11_0" tl="cluster_436645469_53131081" linkIndex="11" dir="l" state="o"/>
    <connection from="162921797" to="-162921797" fromLane="1" toLane="1" via=":cluster_436645469_53131081_12_0" tl="cluster_436645469_53131081" linkIndex="12" dir="t" state="o"/>
    <connection from="202455444#0" to="202455444#1" fromLane="1" toLane="1" via=":3498029431_2_0" dir="s" state="M"/>
    <connection from="202455444#0" to="-342852999" fromLane="1" toLane="0" via=":3498029431_3_0" dir="l" state="m"/>
    <connection from="202455444#1" to="-6329561#0" fromLane="1" toLane="1" via=":53027354_8_0" dir="r" state="m"/>
    <connection from="202455444#1" to="202455444#2" fromLane="1" toLane="1" via=":53027354_9_0" dir="s" state="M"/>
    <connection from="202455444#1" to="6329561#1" fromLane="1" toLane="1" via=":53027354_10_0" dir="l" state="m"/>
    <connection from="202455444#1" to="-202455444#1" fromLane="1" toLane="1" via=":53027354_11_0" dir="t" state="m"/>
    <connection from="202455444#2" to="250665456" fromLane="1" toLane="1" via=":667744075_8_0" dir="r" state="m"/>
    <connection from="202455444#2" to="202455444#3" fromLane="1" toLane="1" via=":667744075_9_0" dir="s" state="M"/>
    <connection from="202455444#2" to="-395356578" fromLane="1" toLane="1" via=":667744075_10_0" dir="l" state="m"/>
    <connection from="202455444#2" to="-202455444#2" fromLane="1" toLane="1" via=":667744075_11_0" dir="t" state="m"/>
    <connection from="202455444#3" to="-6340097" fromLane="1" toLane="1" via=":53060439_6_0" dir="r" state="m"/>
    <connection from="202455444#3" to="202455444#4" fromLane="1" toLane="1" via=":53060439_7_0" dir="s" state="M"/>
    <connection from="202455444#3" to="-202455444#3" fromLane="1" toLane="1" via=":53060439_8_0" dir="t" state="m"/>
    <connection from="202455444#4" to="-6338259#0" fromLane="1" toLane="1" via=":53055513_8_0" dir="r" state="m"/>
    <connection from="202455444#4" to="202455444#5" fromLane="1" toLane="1" via=":53055513_9_0" dir="s" state="M"/>
    <connection from="202455444#4" to="6338259#1" fromLane="1" toLane="1" via=":53055513_10_0" dir="l" state="m"/>
    <connection from="202455444#4" to="-202455444#4" fromLane="1" toLane="1" via=":53055513_11_0" dir="t" state="m"/>
    <connection from="202455444#5" to="-202455444#5" fromLane="1" toLane="1" via=":53082833_0_0" dir="t" state="M"/>
    <connection from="202455449#0" to="395354451" fromLane="0" toLane="0" via=":3982626979_0_0" dir="r" state="M"/>
    <connection from="202455449#0" to="202455449#1" fromLane="0" toLane="0" via=":3982626979_1_0" dir="s" state="M"/>
    <connection from="202455449#1" to="202455449#2" fromLane="0" toLane="0" via=":cluster_436645466_53127629_6_0" dir="s" state="M"/>
    <connection from="202455449#1" to="162921793#1" fromLane="0" toLane="1" via=":cluster_436645466_53127629_7_0" dir="l" state="m"/>
    <connection from="202455449#1" to="202459252#2" fromLane="0" toLane="0" via=":cluster_436645466_53127629_8_0" dir="t" state="m"/>
    <connection from="202455449#2" to="202455449#3" fromLane="0" toLane="0" via=":3982627017_1_0" dir="s" state="M"/>
    <connection from="202455449#3" to="52538632#0" fromLane="0" toLane="0" via=":667607480_0_0" dir="r" state="M"/>
    <connection from="202455449#3" to="202455449#4" fromLane="0" toLane="0" via=":667607480_1_0" dir="s" state="M"/>
    <connection from="202455449#4" to="202455449#5" fromLane="0" toLane="0" via=":667607486_1_0" dir="s" state="M"/>
    <connection from="202459252#0" to="6340506#0" fromLane="0" toLane="1" via=":53061537_2_0" dir="r" state="M"/>
    <connection from="202459252#0" to="202459252#1" fromLane="0" toLane="0" via=":53061537_3_0" dir="s" state="M"/>
    <connection from="202459252#1" to="162921793#1" fromLane="0" toLane="1" via=":cluster_436645466_53127629_3_0" dir="r" state="M"/>
    <connection from="202459252#1" to="202459252#2" fromLane="0" toLane="0" via=":cluster_436645466_53127629_4_0" dir="s" state="M"/>
    <connection from="202459252#1" to="202455449#2" fromLane="0" toLane="0" via=":cluster_436645466_53127629_5_0" dir="t" state="m"/>
    <connection from="202459252#2" to="417704456" fromLane="0" toLane="0" via=":4182017345_0_0" dir="s" state="M"/>
    <connection from="202459252#2" to="417704456" fromLane="0" toLane="1" via=":4182017345_0_1" dir="s" state="M"/>
    <connection from="202459252#2" to="417704456" fromLane="0" toLane="2" via=":4182017345_0_2" dir="s" state="M"/>
    <connection from="220258193" to="-220258193" fromLane="0" toLane="0" via=":2293870065_0_0" dir="t" state="M"/>
    <connection from="226336485" to="-226336485" fromLane="1" toLane="1" via=":53060435_0_0" dir="t" state="M"/>
    <connection from="250665456" to="-162921793#4" fromLane="1" toLane="1" via=":53098262_12_0" dir="r" state="m"/>
    <connection from="250665456" to="-6358365#2" fromLane="1" toLane="1" via=":53098262_13_0" dir="s" state="M"/>
    <connection from="250665456" to="162921793#5" fromLane="1" toLane="1" via=":53098262_14_0" dir="l" state="m"/>
    <connection from="250665456" to="-250665456" fromLane="1" toLane="1" via=":53098262_15_0" dir="t" state="m"/>
    <connection from="310613051" to="-162921793#1" fromLane="0" toLane="1" via=":3160526702_4_0" dir="r" state="m"/>
    <connection from="310613051" to="162921793#2" fromLane="0" toLane="1" via=":3160526702_5_0" dir="l" state="m"/>
    <connection from="310613051" to="-310613051" fromLane="0" toLane="0" via=":3160526702_6_0" dir="t" state="m"/>
    <connection from="342852999" to="-202455444#0" fromLane="0" toLane="1" via=":3498029431_4_0" dir="r" state="m"/>
    <connection from="342852999" to="202455444#1" fromLane="0" toLane="1" via=":3498029431_5_0" dir="l" state="m"/>
    <connection from="342852999" to="-342852999" fromLane="0" toLane="0" via=":3498029431_6_0" dir="t" state="m"/>
    <connection from="393667837" to="-162921797" fromLane="0" toLane="1" via=":cluster_436645469_53131081_13_0" tl="cluster_436645469_53131081" linkIndex="13" dir="r" state="O"/>
    <connection from="393667837" to="202455449#0" fromLane="1" toLane="0" via=":cluster_436645469_53131081_14_0" tl="cluster_436645469_53131081" linkIndex="14" dir="s" state="O"/>
    <connection from="393667837" to="202455444#0" fromLane="2" toLane="1" via=":cluster_436645469_53131081_15_0" tl="cluster_436645469_53131081" linkIndex="15" dir="l" state="o"/>
    <connection from="393667837" to="202455451#0" fromLane="2" toLane="1" via=":cluster_436645469_53131081_16_0" tl="cluster_436645469_53131081" linkIndex="16" dir="t" state="o"/>
    <connection from="395354451" to="202455449#3" fromLane="0" toLane="0" via=":3982627017_0_0" dir="r" state="m"/>
    <connection from="395356578" to="-202455444#2" fromLane="1" toLane="1" via=":667744075_12_0" dir="r" state="m"/>
    <connection from="395356578" to="250665456" fromLane="1" toLane="1" via=":667744075_13_0" dir="s" state="m"/>
    <connection from="395356578" to="202455444#3" fromLane="1" toLane="1" via=":667744075_14_0" dir="l" state="m"/>
    <connection from="395356578" to="-395356578" fromLane="1" toLane="1" via=":667744075_15_0" dir="t" state="m"/>
    <connection from="417704456" to="202455444#0" fromLane="0" toLane="1" via=":cluster_436645469_53131081_4_0" tl="cluster_436645469_53131081" linkIndex="4" dir="r" state="o"/>
    <connection from="417704456" to="202455451#0" fromLane="0" toLane="0" via=":cluster_436645469_53131081_5_0" tl="cluster_436645469_53131081" linkIndex="5" dir="s" state="O"/>
    <connection from="417704456" to="202455451#0" fromLane="1" toLane="1" via=":cluster_436645469_53131081_5_1" tl="cluster_436645469_53131081" linkIndex="6" dir="s" state="O"/>
    <connection from="417704456" to="-162921797" fromLane="2" toLane="1" via=":cluster_436645469_53131081_7_0" tl="cluster_436645469_53131081" linkIndex="7" dir="l" state="o"/>
    <connection from="417704456" to="202455449#0" fromLane="2" toLane="0" via=":cluster_436645469_53131081_8_0" tl="cluster_436645469_53131081" linkIndex="8" dir="t" state="o"/>
    <connection from="52538632#0" to="52538633" fromLane="0" toLane="0" via=":667607482_0_0" dir="s" state="M"/>
    <connection from="52538632#0" to="52538632#1" fromLane="0" toLane="0" via=":667607482_1_0" dir="l" state="M"/>
    <connection from="52538632#1" to="52538632#2" fromLane="0" toLane="0" via=":667607484_1_0" dir="l" state="="/>
    <connection from="52538632#2" to="202455449#5" fromLane="0" toLane="0" via=":667607486_0_0" dir="r" state="m"/>
    <connection from="52538633" to="52538632#2" fromLane="0" toLane="0" via=":667607484_0_0" dir="s" state="M"/>
    <connection from="6329561#0" to="202455444#2" fromLane="1" toLane="1" via=":53027354_4_0" dir="r" state="m"/>
    <connection from="6329561#0" to="6329561#1" fromLane="1" toLane="1" via=":53027354_5_0" dir="s" state="m"/>
    <connection from="6329561#0" to="-202455444#1" fromLane="1" toLane="1" via=":53027354_6_0" dir="l" state="m"/>
    <connection from="6329561#0" to="-6329561#0" fromLane="1" toLane="1" via=":53027354_7_0" dir="t" state="m"/>
    <connection from="6329561#1" to="-6329561#1" fromLane="1" toLane="1" via=":53027357_0_0" dir="t" state="M"/>
    <connection from="6338259#0" to="202455444#5" fromLane="1" toLane="1" via=":53055513_4_0" dir="r" state="m"/>
    <connection from="6338259#0" to="6338259#1" fromLane="1" toLane="1" via=":53055513_5_0" dir="s" state="m"/>
    <connection from="6338259#0" to="-202455444#4" fromLane="1" toLane="1" via=":53055513_6_0" dir="l" state="m"/>
    <connection from="6338259#0" to="-6338259#0" fromLane="1" toLane="1" via=":53055513_7_0" dir="t" state="m"/>
    <connection from="6338259#1" to="-6338259#1" fromLane="1" toLane="1" via=":53055515_0_0" dir="t" state="M"/>
    <connection from="6340097" to="202455444#4" fromLane="1" toLane="1" via=":53060439_3_0" dir="r" state="m"/>
    <connection from="6340097" to="-202455444#3" fromLane="1" toLane="1" via=":53060439_4_0" dir="l" state="m"/>
    <connection from="6340097" to="-6340097" fromLane="1" toLane="1" via=":53060439_5_0" dir="t" state="m"/>
    <connection from="6340506#0" to="-6358365#0" fromLane="1" toLane="1" via=":53061539_8_0" dir="r" state="m"/>
    <connection from="6340506#0" to="6340506#1" fromLane="1" toLane="1" via=":53061539_9_0" dir="s" state="m"/>
    <connection from="6340506#0" to="6358365#1" fromLane="1" toLane="1" via=":53061539_10_0" dir="l" state="m"/>
    <connection from="6340506#0" to="-6340506#0" fromLane="1" toLane="1" via=":53061539_11_0" dir="t" state="m"/>
    <connection from="6340506#1" to="6340506#2" fromLane="1" toLane="1" via=":1556168378_1_0" dir="s" state="M"/>
    <connection from="6340506#2" to="-6340506#2" fromLane="1" toLane="1" via=":429454715_0_0" dir="t" state="M"/>
    <connection from="6358365#0" to="6340506#1" fromLane="1" toLane="1" via=":53061539_4_0" dir="r" state="m"/>
    <connection from="6358365#0" to="6358365#1" fromLane="1" toLane="1" via=":53061539_5_0" dir="s" state="M"/>
    <connection from="6358365#0" to="-6340506#0" fromLane="1" toLane="1" via=":53061539_6_0" dir="l" state="m"/>
    <connection from="6358365#0" to="-6358365#0" fromLane="1" toLane="1" via=":53061539_7_0" dir="t" state="m"/>
    <connection from="6358365#1" to="6358365#2" fromLane="1" toLane="1" via=":53092170_0_0" dir="s" state="M"/>
    <connection from="6358365#2" to="162921793#5" fromLane="1" toLane="1" via=":53098262_4_0" dir="r" state="m"/>
    <connection from="6358365#2" to="-250665456" fromLane="1" toLane="1" via=":53098262_5_0" dir="s" state="M"/>
    <connection from="6358365#2" to="-162921793#4" fromLane="1" toLane="1" via=":53098262_6_0" dir="l" state="m"/>
    <connection from="6358365#2" to="-6358365#2" fromLane="1" toLane="1" via=":53098262_7_0" dir="t" state="m"/>

    <connection from=":1556168378_0" to="-6340506#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1556168378_1" to="6340506#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2293870065_0" to="-220258193" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2293870068_0" to="220258193" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2351825761_0" to="226336485" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":3160526702_0" to="-310613051" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3160526702_1" to="-162921793#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3160526702_2" to="162921793#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3160526702_3" to="-310613051" fromLane="0" toLane="0" via=":3160526702_7_0" dir="l" state="m"/>
    <connection from=":3160526702_7" to="-310613051" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3160526702_4" to="-162921793#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":3160526702_5" to="162921793#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3160526702_6" to="-310613051" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3160526703_0" to="310613051" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3160526703_1" to="-162921793#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3160526703_2" to="162921793#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3160526703_3" to="310613051" fromLane="0" toLane="0" via=":3160526703_7_0" dir="l" state="m"/>
    <connection from=":3160526703_7" to="310613051" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3160526703_4" to="-162921793#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":3160526703_5" to="162921793#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3160526703_6" to="310613051" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3498029431_0" to="-342852999" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3498029431_1" to="-202455444#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3498029431_2" to="202455444#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3498029431_3" to="-342852999" fromLane="0" toLane="0" via=":3498029431_7_0" dir="l" state="m"/>
    <connection from=":3498029431_7" to="-342852999" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":3498029431_4" to="-202455444#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":3498029431_5" to="202455444#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3498029431_6" to="-342852999" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3498029433_0" to="342852999" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3694445462_0" to="11185523" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3982626979_0" to="395354451" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3982626979_1" to="202455449#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3982627017_0" to="202455449#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3982627017_1" to="202455449#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4182017345_0" to="417704456" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4182017345_0" to="417704456" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4182017345_0" to="417704456" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":429454715_0" to="-6340506#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":436645490_0" to="-11185523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436645490_1" to="162921797" fromLane="0" toLane="1" via=":436645490_3_0" dir="t" state="m"/>
    <connection from=":436645490_3" to="162921797" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":436645490_2" to="162921797" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53027353_0" to="6329561#0" fromLane="0" toLane="1" via=":53027353_9_0" dir="r" state="m"/>
    <connection from=":53027353_9" to="6329561#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53027353_1" to="-162921793#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53027353_2" to="162921793#4" fromLane="0" toLane="1" via=":53027353_10_0" dir="t" state="m"/>
    <connection from=":53027353_10" to="162921793#4" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53027353_3" to="162921793#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53027353_4" to="6329561#0" fromLane="0" toLane="1" via=":53027353_11_0" dir="l" state="m"/>
    <connection from=":53027353_11" to="6329561#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53027353_5" to="-162921793#3" fromLane="0" toLane="1" via=":53027353_12_0" dir="t" state="m"/>
    <connection from=":53027353_12" to="-162921793#3" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53027353_6" to="-162921793#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53027353_7" to="162921793#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53027353_8" to="6329561#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53027354_0" to="6329561#1" fromLane="0" toLane="1" via=":53027354_16_0" dir="r" state="m"/>
    <connection from=":53027354_16" to="6329561#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53027354_1" to="-202455444#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53027354_2" to="-6329561#0" fromLane="0" toLane="1" via=":53027354_17_0" dir="l" state="m"/>
    <connection from=":53027354_17" to="-6329561#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53027354_3" to="202455444#2" fromLane="0" toLane="1" via=":53027354_18_0" dir="t" state="m"/>
    <connection from=":53027354_18" to="202455444#2" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53027354_4" to="202455444#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53027354_5" to="6329561#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53027354_6" to="-202455444#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53027354_7" to="-6329561#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53027354_8" to="-6329561#0" fromLane="0" toLane="1" via=":53027354_19_0" dir="r" state="m"/>
    <connection from=":53027354_19" to="-6329561#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53027354_9" to="202455444#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53027354_10" to="6329561#1" fromLane="0" toLane="1" via=":53027354_20_0" dir="l" state="m"/>
    <connection from=":53027354_20" to="6329561#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53027354_11" to="-202455444#1" fromLane="0" toLane="1" via=":53027354_21_0" dir="t" state="m"/>
    <connection from=":53027354_21" to="-202455444#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53027354_12" to="-202455444#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53027354_13" to="-6329561#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53027354_14" to="202455444#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53027354_15" to="6329561#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53027357_0" to="-6329561#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53055512_0" to="6338259#0" fromLane="0" toLane="1" via=":53055512_9_0" dir="r" state="m"/>
    <connection from=":53055512_9" to="6338259#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53055512_1" to="-162921793#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53055512_2" to="162921793#7" fromLane="0" toLane="1" via=":53055512_10_0" dir="t" state="m"/>
    <connection from=":53055512_10" to="162921793#7" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53055512_3" to="162921793#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53055512_4" to="6338259#0" fromLane="0" toLane="1" via=":53055512_11_0" dir="l" state="m"/>
    <connection from=":53055512_11" to="6338259#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53055512_5" to="-162921793#6" fromLane="0" toLane="1" via=":53055512_12_0" dir="t" state="m"/>
    <connection from=":53055512_12" to="-162921793#6" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53055512_6" to="-162921793#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53055512_7" to="162921793#7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53055512_8" to="6338259#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53055513_0" to="6338259#1" fromLane="0" toLane="1" via=":53055513_16_0" dir="r" state="m"/>
    <connection from=":53055513_16" to="6338259#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53055513_1" to="-202455444#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53055513_2" to="-6338259#0" fromLane="0" toLane="1" via=":53055513_17_0" dir="l" state="m"/>
    <connection from=":53055513_17" to="-6338259#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53055513_3" to="202455444#5" fromLane="0" toLane="1" via=":53055513_18_0" dir="t" state="m"/>
    <connection from=":53055513_18" to="202455444#5" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53055513_4" to="202455444#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53055513_5" to="6338259#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53055513_6" to="-202455444#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53055513_7" to="-6338259#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53055513_8" to="-6338259#0" fromLane="0" toLane="1" via=":53055513_19_0" dir="r" state="m"/>
    <connection from=":53055513_19" to="-6338259#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53055513_9" to="202455444#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53055513_10" to="6338259#1" fromLane="0" toLane="1" via=":53055513_20_0" dir="l" state="m"/>
    <connection from=":53055513_20" to="6338259#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53055513_11" to="-202455444#4" fromLane="0" toLane="1" via=":53055513_21_0" dir="t" state="m"/>
    <connection from=":53055513_21" to="-202455444#4" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53055513_12" to="-202455444#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53055513_13" to="-6338259#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53055513_14" to="202455444#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53055513_15" to="6338259#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53055515_0" to="-6338259#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53060435_0" to="-226336485" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53060438_0" to="6340097" fromLane="0" toLane="1" via=":53060438_9_0" dir="r" state="m"/>
    <connection from=":53060438_9" to="6340097" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53060438_1" to="-162921793#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53060438_2" to="162921793#6" fromLane="0" toLane="1" via=":53060438_10_0" dir="t" state="m"/>
    <connection from=":53060438_10" to="162921793#6" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53060438_3" to="162921793#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53060438_4" to="6340097" fromLane="0" toLane="1" via=":53060438_11_0" dir="l" state="m"/>
    <connection from=":53060438_11" to="6340097" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53060438_5" to="-162921793#5" fromLane="0" toLane="1" via=":53060438_12_0" dir="t" state="m"/>
    <connection from=":53060438_12" to="-162921793#5" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53060438_6" to="-162921793#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53060438_7" to="162921793#6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53060438_8" to="6340097" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53060439_0" to="-202455444#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53060439_1" to="-6340097" fromLane="0" toLane="1" via=":53060439_9_0" dir="l" state="m"/>
    <connection from=":53060439_9" to="-6340097" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53060439_2" to="202455444#4" fromLane="0" toLane="1" via=":53060439_10_0" dir="t" state="m"/>
    <connection from=":53060439_10" to="202455444#4" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53060439_3" to="202455444#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53060439_4" to="-202455444#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53060439_5" to="-6340097" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53060439_6" to="-6340097" fromLane="0" toLane="1" via=":53060439_11_0" dir="r" state="m"/>
    <connection from=":53060439_11" to="-6340097" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53060439_7" to="202455444#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53060439_8" to="-202455444#3" fromLane="0" toLane="1" via=":53060439_12_0" dir="t" state="m"/>
    <connection from=":53060439_12" to="-202455444#3" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53061537_0" to="202459252#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":53061537_1" to="6340506#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53061537_2" to="6340506#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53061537_3" to="202459252#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_0" to="6358365#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53061539_1" to="-6340506#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53061539_2" to="-6358365#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53061539_3" to="6340506#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53061539_4" to="6340506#1" fromLane="0" toLane="1" via=":53061539_16_0" dir="r" state="m"/>
    <connection from=":53061539_16" to="6340506#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53061539_5" to="6358365#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53061539_6" to="-6340506#0" fromLane="0" toLane="1" via=":53061539_17_0" dir="l" state="m"/>
    <connection from=":53061539_17" to="-6340506#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53061539_7" to="-6358365#0" fromLane="0" toLane="1" via=":53061539_18_0" dir="t" state="m"/>
    <connection from=":53061539_18" to="-6358365#0" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53061539_8" to="-6358365#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53061539_9" to="6340506#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53061539_10" to="6358365#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53061539_11" to="-6340506#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53061539_12" to="-6340506#0" fromLane="0" toLane="1" via=":53061539_19_0" dir="r" state="m"/>
    <connection from=":53061539_19" to="-6340506#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53061539_13" to="-6358365#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53061539_14" to="6340506#1" fromLane="0" toLane="1" via=":53061539_20_0" dir="l" state="m"/>
    <connection from=":53061539_20" to="6340506#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53061539_15" to="6358365#1" fromLane="0" toLane="1" via=":53061539_21_0" dir="t" state="m"/>
    <connection from=":53061539_21" to="6358365#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53082833_0" to="-202455444#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53092170_0" to="6358365#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53092170_1" to="-6358365#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53098249_0" to="6358365#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53098262_0" to="-250665456" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53098262_1" to="-162921793#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53098262_2" to="-6358365#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53098262_3" to="162921793#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53098262_4" to="162921793#5" fromLane="0" toLane="1" via=":53098262_16_0" dir="r" state="m"/>
    <connection from=":53098262_16" to="162921793#5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53098262_5" to="-250665456" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53098262_6" to="-162921793#4" fromLane="0" toLane="1" via=":53098262_17_0" dir="l" state="m"/>
    <connection from=":53098262_17" to="-162921793#4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53098262_7" to="-6358365#2" fromLane="0" toLane="1" via=":53098262_18_0" dir="t" state="m"/>
    <connection from=":53098262_18" to="-6358365#2" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53098262_8" to="-6358365#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53098262_9" to="162921793#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53098262_10" to="-250665456" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53098262_11" to="-162921793#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53098262_12" to="-162921793#4" fromLane="0" toLane="1" via=":53098262_19_0" dir="r" state="m"/>
    <connection from=":53098262_19" to="-162921793#4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":53098262_13" to="-6358365#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":53098262_14" to="162921793#5" fromLane="0" toLane="1" via=":53098262_20_0" dir="l" state="m"/>
    <connection from=":53098262_20" to="162921793#5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":53098262_15" to="-250665456" fromLane="0" toLane="1" via=":53098262_21_0" dir="t" state="m"/>
    <connection from=":53098262_21" to="-250665456" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":53104328_0" to="-162921793#7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":667607480_0" to="52538632#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":667607480_1" to="202455449#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607482_0" to="52538633" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607482_1" to="52538632#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":667607484_0" to="52538632#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607484_1" to="52538632#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":667607486_0" to="202455449#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":667607486_1" to="202455449#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_0" to="-395356578" fromLane="0" toLane="1" via=":667744075_16_0" dir="r" state="m"/>
    <connection from=":667744075_16" to="-395356578" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":667744075_1" to="-202455444#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667744075_2" to="250665456" fromLane="0" toLane="1" via=":667744075_17_0" dir="l" state="m"/>
    <connection from=":667744075_17" to="250665456" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":667744075_3" to="202455444#3" fromLane="0" toLane="1" via=":667744075_18_0" dir="t" state="m"/>
    <connection from=":667744075_18" to="202455444#3" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":667744075_4" to="202455444#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":667744075_5" to="-395356578" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667744075_6" to="-202455444#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":667744075_7" to="250665456" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":667744075_8" to="250665456" fromLane="0" toLane="1" via=":667744075_19_0" dir="r" state="m"/>
    <connection from=":667744075_19" to="250665456" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":667744075_9" to="202455444#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667744075_10" to="-395356578" fromLane="0" toLane="1" via=":667744075_20_0" dir="l" state="m"/>
    <connection from=":667744075_20" to="-395356578" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":667744075_11" to="-202455444#2" fromLane="0" toLane="1" via=":667744075_21_0" dir="t" state="m"/>
    <connection from=":667744075_21" to="-202455444#2" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":667744075_12" to="-202455444#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":667744075_13" to="250665456" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667744075_14" to="202455444#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":667744075_15" to="-395356578" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":667744217_0" to="395356578" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_436645466_53127629_0" to="202459252#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_436645466_53127629_1" to="202455449#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_436645466_53127629_2" to="162921793#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_436645466_53127629_3" to="162921793#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_436645466_53127629_4" to="202459252#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645466_53127629_5" to="202455449#2" fromLane="0" toLane="0" via=":cluster_436645466_53127629_9_0" dir="t" state="m"/>
    <connection from=":cluster_436645466_53127629_9" to="202455449#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_436645466_53127629_6" to="202455449#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645466_53127629_7" to="162921793#1" fromLane="0" toLane="1" via=":cluster_436645466_53127629_10_0" dir="l" state="m"/>
    <connection from=":cluster_436645466_53127629_10" to="162921793#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_436645466_53127629_8" to="202459252#2" fromLane="0" toLane="0" via=":cluster_436645466_53127629_11_0" dir="t" state="m"/>
    <connection from=":cluster_436645466_53127629_11" to="202459252#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_436645469_53131081_0" to="202455451#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_436645469_53131081_1" to="-162921797" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_2" to="202455449#0" fromLane="0" toLane="0" via=":cluster_436645469_53131081_17_0" dir="l" state="m"/>
    <connection from=":cluster_436645469_53131081_17" to="202455449#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_436645469_53131081_3" to="202455444#0" fromLane="0" toLane="1" via=":cluster_436645469_53131081_18_0" dir="t" state="m"/>
    <connection from=":cluster_436645469_53131081_18" to="202455444#0" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":cluster_436645469_53131081_4" to="202455444#0" fromLane="0" toLane="1" via=":cluster_436645469_53131081_19_0" dir="r" state="m"/>
    <connection from=":cluster_436645469_53131081_19" to="202455444#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_436645469_53131081_5" to="202455451#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_5" to="202455451#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_7" to="-162921797" fromLane="0" toLane="1" via=":cluster_436645469_53131081_20_0" dir="l" state="m"/>
    <connection from=":cluster_436645469_53131081_20" to="-162921797" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_436645469_53131081_8" to="202455449#0" fromLane="0" toLane="0" via=":cluster_436645469_53131081_21_0" dir="t" state="m"/>
    <connection from=":cluster_436645469_53131081_21" to="202455449#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_436645469_53131081_9" to="202455449#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_436645469_53131081_10" to="202455444#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_11" to="202455451#0" fromLane="0" toLane="1" via=":cluster_436645469_53131081_22_0" dir="l" state="m"/>
    <connection from=":cluster_436645469_53131081_22" to="202455451#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_436645469_53131081_12" to="-162921797" fromLane="0" toLane="1" via=":cluster_436645469_53131081_23_0" dir="t" state="m"/>
    <connection from=":cluster_436645469_53131081_23" to="-162921797" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_436645469_53131081_13" to="-162921797" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_436645469_53131081_14" to="202455449#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_15" to="202455444#0" fromLane="0" toLane="1" via=":cluster_436645469_53131081_24_0" dir="l" state="m"/>
    <connection from=":cluster_436645469_53131081_24" to="202455444#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_436645469_53131081_16" to="202455451#0" fromLane="0" toLane="1" via=":cluster_436645469_53131081_25_0" dir="t" state="m"/>
    <connection from=":cluster_436645469_53131081_25" to="202455451#0" fromLane="0" toLane="1" dir="t" state="M"/>

    <connection from=":1556168378_c0" to=":1556168378_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168378_w0" to="-6340506#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168378_w0" to="142178707#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6340506#2" to=":1556168378_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168378_w1" to=":1556168378_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1556168378_w1" to="6340506#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6340506#1" to=":1556168378_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168447_w0" to="142178756#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168447_w0" to="142178752#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178756#3" to=":1556168447_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168455_w0" to="142178752#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178752#0" to=":1556168455_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178733" to=":1556168455_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168481_w0" to="142178731" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168481_w0" to="142178707#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178707#0" to=":1556168481_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168485_w0" to="232205131" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168485_w0" to="142178756#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178756#4" to=":1556168485_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168621_w0" to="142178707#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178707#1" to=":1556168621_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178731" to=":1556168621_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168716_w0" to="142178756#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178756#1" to=":1556168716_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178707#2" to=":1556168716_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168770_w0" to="142178733" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1556168770_w0" to="142178752#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178752#1" to=":1556168770_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2351825761_w0" to="226336485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-226336485" to=":2351825761_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2405775302_w0" to="142178756#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178756#2" to=":2405775302_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6353602" to=":2405775302_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3160526702_c0" to=":3160526702_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3160526702_w0" to="-162921793#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3160526702_w0" to="-310613051" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="310613051" to=":3160526702_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-162921793#2" to=":3160526702_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3160526702_w1" to=":3160526702_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3160526702_w1" to="162921793#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="162921793#1" to=":3160526702_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3160526703_c0" to=":3160526703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3160526703_w0" to="-162921793#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3160526703_w0" to="310613051" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-310613051" to=":3160526703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-162921793#3" to=":3160526703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3160526703_w1" to=":3160526703_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3160526703_w1" to="162921793#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="162921793#2" to=":3160526703_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3498029431_c0" to=":3498029431_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3498029431_c1" to=":3498029431_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3498029431_c2" to=":3498029431_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3498029431_w0" to=":3498029431_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-202455444#1" to=":3498029431_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3498029431_w1" to=":3498029431_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3498029431_w1" to="202455444#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455444#0" to=":3498029431_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3498029431_w2" to=":3498029431_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3498029431_w2" to="-202455444#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3982626979_w0" to="202455449#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3982626979_w0" to="395354451" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455449#0" to=":3982626979_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3982627017_w0" to="202455449#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="395354451" to=":3982627017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455449#2" to=":3982627017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4182017345_w0" to="417704456" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202459252#2" to=":4182017345_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455451#0" to=":420944486_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429454715_w0" to="-6340506#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6340506#2" to=":429454715_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436645472_w0" to="393667837" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436645490_w0" to="162921797" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436645490_w0" to="-11185523" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11185523" to=":436645490_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-162921797" to=":436645490_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027353_c0" to=":53027353_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027353_c1" to=":53027353_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027353_c2" to=":53027353_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027353_w0" to=":53027353_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53027353_w0" to="6329561#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-162921793#4" to=":53027353_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027353_w1" to=":53027353_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53027353_w1" to="162921793#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="162921793#3" to=":53027353_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027353_w2" to=":53027353_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53027353_w2" to="-162921793#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6329561#0" to=":53027353_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027354_c0" to=":53027354_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027354_c1" to=":53027354_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027354_c2" to=":53027354_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027354_c3" to=":53027354_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027354_w0" to=":53027354_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53027354_w0" to="6329561#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-202455444#2" to=":53027354_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027354_w1" to=":53027354_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53027354_w1" to="202455444#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6329561#0" to=":53027354_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027354_w2" to=":53027354_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53027354_w2" to="-6329561#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455444#1" to=":53027354_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027354_w3" to=":53027354_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53027354_w3" to="-202455444#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6329561#1" to=":53027354_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53027357_w0" to="-6329561#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6329561#1" to=":53027357_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055512_c0" to=":53055512_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055512_c1" to=":53055512_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055512_c2" to=":53055512_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055512_w0" to=":53055512_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53055512_w0" to="6338259#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-162921793#7" to=":53055512_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055512_w1" to=":53055512_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53055512_w1" to="162921793#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142178752#2" to=":53055512_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="162921793#6" to=":53055512_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055512_w2" to=":53055512_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53055512_w2" to="-162921793#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6338259#0" to=":53055512_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055513_c0" to=":53055513_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055513_c1" to=":53055513_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055513_c2" to=":53055513_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055513_c3" to=":53055513_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055513_w0" to=":53055513_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53055513_w0" to="6338259#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-202455444#5" to=":53055513_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055513_w1" to=":53055513_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53055513_w1" to="202455444#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6338259#0" to=":53055513_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055513_w2" to=":53055513_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53055513_w2" to="-6338259#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455444#4" to=":53055513_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055513_w3" to=":53055513_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53055513_w3" to="-202455444#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6338259#1" to=":53055513_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53055515_w0" to="-6338259#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6338259#1" to=":53055515_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060435_w0" to="-226336485" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="226336485" to=":53060435_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060438_c0" to=":53060438_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060438_c1" to=":53060438_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060438_c2" to=":53060438_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060438_w0" to=":53060438_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53060438_w0" to="6340097" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-162921793#6" to=":53060438_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060438_w1" to=":53060438_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53060438_w1" to="162921793#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="162921793#5" to=":53060438_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060438_w2" to=":53060438_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53060438_w2" to="-162921793#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6340097" to=":53060438_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060439_c0" to=":53060439_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060439_c1" to=":53060439_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060439_c2" to=":53060439_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060439_w0" to=":53060439_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53060439_w0" to="-202455444#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-202455444#4" to=":53060439_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060439_w1" to=":53060439_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53060439_w1" to="202455444#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6340097" to=":53060439_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53060439_w2" to=":53060439_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53060439_w2" to="-6340097" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455444#3" to=":53060439_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061537_w0" to="6340506#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061537_w0" to="202459252#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202459252#0" to=":53061537_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6340506#0" to=":53061537_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_c0" to=":53061539_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_c1" to=":53061539_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_c2" to=":53061539_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_c3" to=":53061539_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_w0" to=":53061539_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53061539_w0" to="6358365#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6340506#1" to=":53061539_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_w1" to=":53061539_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53061539_w1" to="6340506#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6358365#0" to=":53061539_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_w2" to=":53061539_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53061539_w2" to="-6358365#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6340506#0" to=":53061539_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53061539_w3" to=":53061539_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53061539_w3" to="-6340506#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6358365#1" to=":53061539_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53082833_w0" to="-202455444#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455444#5" to=":53082833_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53092170_c0" to=":53092170_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53092170_w0" to="6358365#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53092170_w0" to="6353602" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6358365#1" to=":53092170_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53092170_w1" to=":53092170_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53092170_w1" to="-6358365#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6358365#2" to=":53092170_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098249_w0" to="6358365#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-6358365#0" to=":53098249_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098262_c0" to=":53098262_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098262_c1" to=":53098262_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098262_c2" to=":53098262_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098262_c3" to=":53098262_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098262_w0" to=":53098262_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53098262_w0" to="-250665456" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-162921793#5" to=":53098262_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098262_w1" to=":53098262_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53098262_w1" to="162921793#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6358365#2" to=":53098262_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098262_w2" to=":53098262_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53098262_w2" to="-6358365#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="162921793#4" to=":53098262_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53098262_w3" to=":53098262_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53098262_w3" to="-162921793#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="250665456" to=":53098262_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53104328_w0" to="-162921793#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="162921793#7" to=":53104328_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607480_w0" to="202455449#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607480_w0" to="52538632#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455449#3" to=":667607480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607482_w0" to="52538632#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607482_w0" to="52538633" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52538632#0" to=":667607482_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607484_w0" to="52538632#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52538633" to=":667607484_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52538632#1" to=":667607484_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667607486_w0" to="202455449#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52538632#2" to=":667607486_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455449#4" to=":667607486_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_c0" to=":667744075_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_c1" to=":667744075_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_c2" to=":667744075_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_c3" to=":667744075_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_w0" to=":667744075_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":667744075_w0" to="-395356578" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-202455444#3" to=":667744075_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_w1" to=":667744075_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":667744075_w1" to="202455444#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-250665456" to=":667744075_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_w2" to=":667744075_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":667744075_w2" to="250665456" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455444#2" to=":667744075_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744075_w3" to=":667744075_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":667744075_w3" to="-202455444#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="395356578" to=":667744075_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667744217_w0" to="395356578" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-395356578" to=":667744217_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645466_53127629_w0" to="162921793#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645466_53127629_w0" to="202455449#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645466_53127629_w0" to="202459252#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202459252#1" to=":cluster_436645466_53127629_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="202455449#1" to=":cluster_436645466_53127629_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-162921793#1" to=":cluster_436645466_53127629_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_c0" to=":cluster_436645469_53131081_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_w0" to="-162921797" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_w0" to="202455451#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="393667837" to=":cluster_436645469_53131081_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-202455444#0" to=":cluster_436645469_53131081_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_w1" to=":cluster_436645469_53131081_c0" fromLane="0" toLane="0" tl="cluster_436645469_53131081" linkIndex="17" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_w1" to="202455444#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_436645469_53131081_w1" to="202455449#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="417704456" to=":cluster_436645469_53131081_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="162921797" to=":cluster_436645469_53131081_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
