<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T15:58:27.939305+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="GCLP.nod.xml"/>
        <edge-files value="GCLP.edg.xml"/>
        <connection-files value="GCLP.con.xml"/>
    </input>

    <output>
        <output-file value="GCLP.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <geometry.avoid-overlap value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.guess value="false"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.join value="false"/>
        <junctions.corner-detail value="5"/>
        <internal-junctions.vehicle-width value="36.00"/>
    </junctions>

    <report>
        <xml-validation value="never"/>
        <no-warnings value="false"/>
        <aggregate-warnings value="5"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" avoidOverlap="0" internalJunctionsVehicleWidth="36.00" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-837.17,-1720.41,711.03,1552.19" origBoundary="-15.393859,27.916031,-15.378365,27.945508" projParameter="+proj=tmerc +lat_0=27.9315400 +lon_0=-15.3855900 +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m +no_defs"/>

    <edge id=":102_0" function="internal">
        <lane id=":102_0_0" index="0" allow="aircraft" speed="15.62" length="21.63" width="15.00" shape="-446.07,-1422.85 -448.63,-1427.80 -452.05,-1431.80 -456.33,-1434.85 -461.46,-1436.94"/>
    </edge>
    <edge id=":102_1" function="internal">
        <lane id=":102_1_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-446.07,-1422.85 -454.59,-1444.57"/>
    </edge>
    <edge id=":102_2" function="internal">
        <lane id=":102_2_0" index="0" allow="aircraft" speed="13.31" length="20.40" width="15.00" shape="-446.07,-1422.85 -447.38,-1428.08 -447.06,-1432.89 -445.10,-1437.29 -441.51,-1441.28"/>
    </edge>
    <edge id=":102_3" function="internal">
        <lane id=":102_3_0" index="0" allow="aircraft" speed="13.25" length="20.36" width="15.00" shape="-446.07,-1422.85 -447.38,-1428.07 -447.04,-1432.87 -445.05,-1437.24 -441.42,-1441.19"/>
    </edge>
    <edge id=":102_4" function="internal">
        <lane id=":102_4_0" index="0" allow="aircraft" speed="11.92" length="18.89" width="15.00" shape="-446.07,-1422.85 -447.26,-1427.88 -446.56,-1432.10 -443.98,-1435.51 -439.51,-1438.11"/>
    </edge>
    <edge id=":102_5" function="internal">
        <lane id=":102_5_0" index="0" allow="aircraft" speed="10.58" length="15.06" width="15.00" shape="-446.07,-1422.85 -446.21,-1426.37 -444.57,-1430.00 -441.77,-1432.86 -438.43,-1434.09"/>
    </edge>
    <edge id=":102_6" function="internal">
        <lane id=":102_6_0" index="0" allow="aircraft" speed="8.81" length="17.12" width="45.00" shape="-438.43,-1434.09 -443.37,-1433.24 -446.29,-1431.09 -447.19,-1427.63 -446.07,-1422.85"/>
    </edge>
    <edge id=":102_7" function="internal">
        <lane id=":102_7_0" index="0" allow="aircraft" speed="9.00" length="23.25" width="15.00" shape="-438.43,-1434.09 -443.46,-1434.27 -450.02,-1434.93 -456.54,-1435.88 -461.46,-1436.94"/>
    </edge>
    <edge id=":102_8" function="internal">
        <lane id=":102_8_0" index="0" allow="aircraft" speed="11.76" length="20.68" width="45.00" shape="-438.43,-1434.09 -443.90,-1434.60 -448.42,-1436.52 -451.98,-1439.84 -454.59,-1444.57"/>
    </edge>
    <edge id=":102_9" function="internal">
        <lane id=":102_9_0" index="0" allow="aircraft" speed="5.14" length="9.01" width="15.00" shape="-438.43,-1434.09 -440.29,-1434.94 -441.69,-1437.02 -442.23,-1439.43 -441.51,-1441.28"/>
    </edge>
    <edge id=":102_10" function="internal">
        <lane id=":102_10_0" index="0" allow="aircraft" speed="5.14" length="13.94" width="15.00" shape="-438.43,-1434.09 -443.08,-1434.39 -445.13,-1435.67 -444.57,-1437.94 -441.42,-1441.19"/>
    </edge>
    <edge id=":102_11" function="internal">
        <lane id=":102_11_0" index="0" allow="aircraft" speed="5.14" length="4.88" width="15.00" shape="-438.43,-1434.09 -439.37,-1434.62 -439.97,-1435.89 -440.08,-1437.26 -439.51,-1438.11"/>
    </edge>
    <edge id=":102_12" function="internal">
        <lane id=":102_12_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-438.43,-1434.09 -438.43,-1434.09"/>
    </edge>
    <edge id=":102_13" function="internal">
        <lane id=":102_13_0" index="0" allow="aircraft" speed="5.14" length="12.52" width="15.00" shape="-439.51,-1438.11 -443.50,-1436.21 -444.65,-1434.90 -442.96,-1434.20 -438.43,-1434.09"/>
    </edge>
    <edge id=":102_14" function="internal">
        <lane id=":102_14_0" index="0" allow="aircraft" speed="10.04" length="18.89" width="45.00" shape="-439.51,-1438.11 -443.98,-1435.51 -446.56,-1432.10 -447.26,-1427.88 -446.07,-1422.85"/>
    </edge>
    <edge id=":102_15" function="internal">
        <lane id=":102_15_0" index="0" allow="aircraft" speed="9.00" length="22.18" width="15.00" shape="-439.51,-1438.11 -444.22,-1436.94 -450.42,-1436.30 -456.66,-1436.27 -461.46,-1436.94"/>
    </edge>
    <edge id=":102_16" function="internal">
        <lane id=":102_16_0" index="0" allow="aircraft" speed="9.72" length="17.74" width="45.00" shape="-439.51,-1438.11 -443.72,-1437.54 -448.20,-1438.66 -452.11,-1441.13 -454.59,-1444.57"/>
    </edge>
    <edge id=":102_17" function="internal">
        <lane id=":102_17_0" index="0" allow="aircraft" speed="5.14" length="4.40" width="15.00" shape="-439.51,-1438.11 -440.44,-1438.29 -441.30,-1439.22 -441.76,-1440.38 -441.51,-1441.28"/>
    </edge>
    <edge id=":102_18" function="internal">
        <lane id=":102_18_0" index="0" allow="aircraft" speed="5.14" length="12.23" width="15.00" shape="-439.51,-1438.11 -443.69,-1436.65 -445.40,-1436.68 -444.64,-1438.19 -441.42,-1441.19"/>
    </edge>
    <edge id=":102_19" function="internal">
        <lane id=":102_19_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-439.51,-1438.11 -439.51,-1438.11"/>
    </edge>
    <edge id=":102_20" function="internal">
        <lane id=":102_20_0" index="0" allow="aircraft" speed="5.14" length="11.63" width="15.00" shape="-441.51,-1441.28 -444.81,-1438.44 -445.90,-1437.47 -444.77,-1438.39 -441.42,-1441.19"/>
    </edge>
    <edge id=":102_21" function="internal">
        <lane id=":102_21_0" index="0" allow="aircraft" speed="5.14" length="12.26" width="15.00" shape="-441.51,-1441.28 -444.69,-1438.24 -445.42,-1436.70 -443.69,-1436.66 -439.51,-1438.11"/>
    </edge>
    <edge id=":102_22" function="internal">
        <lane id=":102_22_0" index="0" allow="aircraft" speed="5.14" length="13.99" width="15.00" shape="-441.51,-1441.28 -444.62,-1437.99 -445.15,-1435.70 -443.09,-1434.39 -438.43,-1434.09"/>
    </edge>
    <edge id=":102_23" function="internal">
        <lane id=":102_23_0" index="0" allow="aircraft" speed="11.66" length="20.40" width="45.00" shape="-441.51,-1441.28 -445.10,-1437.29 -447.06,-1432.89 -447.38,-1428.08 -446.07,-1422.85"/>
    </edge>
    <edge id=":102_24" function="internal">
        <lane id=":102_24_0" index="0" allow="aircraft" speed="9.00" length="21.32" width="15.00" shape="-441.51,-1441.28 -446.06,-1438.17 -450.91,-1436.41 -456.04,-1436.00 -461.46,-1436.94"/>
    </edge>
    <edge id=":102_25" function="internal">
        <lane id=":102_25_0" index="0" allow="aircraft" speed="8.40" length="14.95" width="45.00" shape="-441.51,-1441.28 -444.76,-1439.97 -448.71,-1440.26 -452.33,-1441.88 -454.59,-1444.57"/>
    </edge>
    <edge id=":102_26" function="internal">
        <lane id=":102_26_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-441.51,-1441.28 -441.51,-1441.28"/>
    </edge>
    <edge id=":102_27" function="internal">
        <lane id=":102_27_0" index="0" allow="aircraft" speed="5.14" length="12.23" width="15.00" shape="-441.42,-1441.19 -444.64,-1438.19 -445.40,-1436.68 -443.69,-1436.65 -439.51,-1438.11"/>
    </edge>
    <edge id=":102_28" function="internal">
        <lane id=":102_28_0" index="0" allow="aircraft" speed="5.14" length="13.94" width="15.00" shape="-441.42,-1441.19 -444.57,-1437.94 -445.13,-1435.67 -443.08,-1434.39 -438.43,-1434.09"/>
    </edge>
    <edge id=":102_29" function="internal">
        <lane id=":102_29_0" index="0" allow="aircraft" speed="11.59" length="20.36" width="45.00" shape="-441.42,-1441.19 -445.05,-1437.24 -447.04,-1432.87 -447.38,-1428.07 -446.07,-1422.85"/>
    </edge>
    <edge id=":102_30" function="internal">
        <lane id=":102_30_0" index="0" allow="aircraft" speed="9.00" length="21.37" width="15.00" shape="-441.42,-1441.19 -446.01,-1438.12 -450.89,-1436.39 -456.04,-1435.99 -461.46,-1436.94"/>
    </edge>
    <edge id=":102_31" function="internal">
        <lane id=":102_31_0" index="0" allow="aircraft" speed="8.45" length="15.06" width="45.00" shape="-441.42,-1441.19 -444.71,-1439.90 -448.69,-1440.21 -452.32,-1441.85 -454.59,-1444.57"/>
    </edge>
    <edge id=":102_32" function="internal">
        <lane id=":102_32_0" index="0" allow="aircraft" speed="5.14" length="11.63" width="15.00" shape="-441.42,-1441.19 -444.77,-1438.39 -445.90,-1437.47 -444.81,-1438.44 -441.51,-1441.28"/>
    </edge>
    <edge id=":102_33" function="internal">
        <lane id=":102_33_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-441.42,-1441.19 -441.42,-1441.19"/>
    </edge>
    <edge id=":102_34" function="internal">
        <lane id=":102_34_0" index="0" allow="aircraft" speed="10.89" length="16.96" width="15.00" shape="-454.59,-1444.57 -452.18,-1440.29 -449.19,-1438.32 -445.63,-1438.65 -441.51,-1441.28"/>
    </edge>
    <edge id=":102_35" function="internal">
        <lane id=":102_35_0" index="0" allow="aircraft" speed="10.92" length="17.03" width="15.00" shape="-454.59,-1444.57 -452.17,-1440.29 -449.17,-1438.30 -445.58,-1438.60 -441.42,-1441.19"/>
    </edge>
    <edge id=":102_36" function="internal">
        <lane id=":102_36_0" index="0" allow="aircraft" speed="11.83" length="18.76" width="15.00" shape="-454.59,-1444.57 -452.05,-1440.10 -448.69,-1437.53 -444.51,-1436.86 -439.51,-1438.11"/>
    </edge>
    <edge id=":102_37" function="internal">
        <lane id=":102_37_0" index="0" allow="aircraft" speed="13.40" length="20.68" width="15.00" shape="-454.59,-1444.57 -451.98,-1439.84 -448.42,-1436.52 -443.90,-1434.60 -438.43,-1434.09"/>
    </edge>
    <edge id=":102_38" function="internal">
        <lane id=":102_38_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-454.59,-1444.57 -446.07,-1422.85"/>
    </edge>
    <edge id=":102_39" function="internal">
        <lane id=":102_39_0" index="0" allow="aircraft" speed="10.21" length="15.12" width="15.00" shape="-454.59,-1444.57 -453.42,-1440.02 -454.18,-1437.23 -456.86,-1436.20 -461.46,-1436.94"/>
    </edge>
    <edge id=":102_40" function="internal">
        <lane id=":102_40_0" index="0" allow="aircraft" speed="7.93" length="15.12" width="45.00" shape="-461.46,-1436.94 -456.86,-1436.20 -454.18,-1437.23 -453.42,-1440.02 -454.59,-1444.57"/>
    </edge>
    <edge id=":102_41" function="internal">
        <lane id=":102_41_0" index="0" allow="aircraft" speed="9.00" length="21.32" width="15.00" shape="-461.46,-1436.94 -456.04,-1436.00 -450.91,-1436.41 -446.06,-1438.17 -441.51,-1441.28"/>
    </edge>
    <edge id=":102_42" function="internal">
        <lane id=":102_42_0" index="0" allow="aircraft" speed="9.00" length="21.37" width="15.00" shape="-461.46,-1436.94 -456.04,-1435.99 -450.89,-1436.39 -446.01,-1438.12 -441.42,-1441.19"/>
    </edge>
    <edge id=":102_43" function="internal">
        <lane id=":102_43_0" index="0" allow="aircraft" speed="9.00" length="22.18" width="15.00" shape="-461.46,-1436.94 -456.66,-1436.27 -450.42,-1436.30 -444.22,-1436.94 -439.51,-1438.11"/>
    </edge>
    <edge id=":102_44" function="internal">
        <lane id=":102_44_0" index="0" allow="aircraft" speed="9.00" length="23.25" width="15.00" shape="-461.46,-1436.94 -456.54,-1435.88 -450.02,-1434.93 -443.46,-1434.27 -438.43,-1434.09"/>
    </edge>
    <edge id=":102_45" function="internal">
        <lane id=":102_45_0" index="0" allow="aircraft" speed="14.16" length="21.34" width="45.00" shape="-461.46,-1436.94 -457.01,-1434.82 -452.48,-1431.33 -448.59,-1427.12 -446.07,-1422.85"/>
    </edge>
    <edge id=":103_0" function="internal">
        <lane id=":103_0_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="438.27,1404.80 429.75,1383.08"/>
    </edge>
    <edge id=":103_1" function="internal">
        <lane id=":103_1_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="429.75,1383.08 438.27,1404.80"/>
    </edge>
    <edge id=":104_0" function="internal">
        <lane id=":104_0_0" index="0" allow="aircraft" speed="12.86" length="22.88" width="15.00" shape="373.53,1541.13 369.20,1543.58 363.29,1546.20 357.22,1548.42 352.40,1549.66"/>
    </edge>
    <edge id=":104_1" function="internal">
        <lane id=":104_1_0" index="0" allow="aircraft" speed="12.86" length="22.88" width="15.00" shape="352.40,1549.66 357.22,1548.42 363.29,1546.20 369.20,1543.58 373.53,1541.13"/>
    </edge>
    <edge id=":105_0" function="internal">
        <lane id=":105_0_0" index="0" allow="aircraft" speed="12.86" length="3.89" width="15.00" shape="389.69,1528.89 389.00,1529.82 388.48,1530.41 387.88,1530.93 386.94,1531.60"/>
    </edge>
    <edge id=":105_1" function="internal">
        <lane id=":105_1_0" index="0" allow="aircraft" speed="12.86" length="3.90" width="15.00" shape="389.64,1528.84 388.98,1529.79 388.48,1530.40 387.88,1530.93 386.94,1531.60"/>
    </edge>
    <edge id=":105_2" function="internal">
        <lane id=":105_2_0" index="0" allow="aircraft" speed="12.86" length="3.90" width="15.00" shape="386.94,1531.60 387.88,1530.93 388.48,1530.40 388.98,1529.79 389.64,1528.84"/>
    </edge>
    <edge id=":105_3" function="internal">
        <lane id=":105_3_0" index="0" allow="aircraft" speed="12.86" length="3.89" width="15.00" shape="386.94,1531.60 387.88,1530.93 388.48,1530.41 389.00,1529.82 389.69,1528.89"/>
    </edge>
    <edge id=":106_0" function="internal">
        <lane id=":106_0_0" index="0" allow="aircraft" speed="10.32" length="15.55" width="15.00" shape="455.32,1448.25 453.05,1444.11 450.48,1442.56 447.62,1443.58 444.47,1447.19"/>
    </edge>
    <edge id=":106_1" function="internal">
        <lane id=":106_1_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="455.32,1448.25 446.80,1426.53"/>
    </edge>
    <edge id=":106_2" function="internal">
        <lane id=":106_2_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="446.80,1426.53 455.32,1448.25"/>
    </edge>
    <edge id=":106_3" function="internal">
        <lane id=":106_3_0" index="0" allow="aircraft" speed="15.20" length="21.65" width="15.00" shape="446.80,1426.53 448.25,1431.90 448.35,1437.13 447.09,1442.23 444.47,1447.19"/>
    </edge>
    <edge id=":106_4" function="internal">
        <lane id=":106_4_0" index="0" allow="aircraft" speed="13.78" length="21.65" width="45.00" shape="444.47,1447.19 447.09,1442.23 448.35,1437.13 448.25,1431.90 446.80,1426.53"/>
    </edge>
    <edge id=":106_5" function="internal">
        <lane id=":106_5_0" index="0" allow="aircraft" speed="8.08" length="15.55" width="45.00" shape="444.47,1447.19 447.62,1443.58 450.48,1442.56 453.05,1444.11 455.32,1448.25"/>
    </edge>
    <edge id=":107_0" function="internal">
        <lane id=":107_0_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-630.56,-1317.69 -639.08,-1339.41"/>
    </edge>
    <edge id=":107_1" function="internal">
        <lane id=":107_1_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-639.08,-1339.41 -630.56,-1317.69"/>
    </edge>
    <edge id=":108_0" function="internal">
        <lane id=":108_0_0" index="0" allow="aircraft" speed="12.86" length="22.42" width="15.00" shape="-772.88,-1385.55 -777.60,-1384.22 -783.47,-1381.92 -789.18,-1379.23 -793.39,-1376.72"/>
    </edge>
    <edge id=":108_1" function="internal">
        <lane id=":108_1_0" index="0" allow="aircraft" speed="7.29" length="13.30" width="15.00" shape="-772.88,-1385.55 -777.31,-1385.19 -779.34,-1386.10 -778.98,-1388.28 -776.22,-1391.74"/>
    </edge>
    <edge id=":108_2" function="internal">
        <lane id=":108_2_0" index="0" allow="aircraft" speed="7.29" length="13.30" width="15.00" shape="-776.22,-1391.74 -778.98,-1388.28 -779.34,-1386.10 -777.31,-1385.19 -772.88,-1385.55"/>
    </edge>
    <edge id=":108_3" function="internal">
        <lane id=":108_3_0" index="0" allow="aircraft" speed="12.86" length="22.82" width="15.00" shape="-776.22,-1391.74 -779.80,-1388.29 -784.60,-1383.99 -789.50,-1379.81 -793.39,-1376.72"/>
    </edge>
    <edge id=":108_4" function="internal">
        <lane id=":108_4_0" index="0" allow="aircraft" speed="12.86" length="22.82" width="15.00" shape="-793.39,-1376.72 -789.50,-1379.81 -784.60,-1383.99 -779.80,-1388.29 -776.22,-1391.74"/>
    </edge>
    <edge id=":108_5" function="internal">
        <lane id=":108_5_0" index="0" allow="aircraft" speed="12.86" length="12.13" width="15.00" shape="-793.39,-1376.72 -789.18,-1379.23 -783.47,-1381.92 -782.62,-1382.26"/>
    </edge>
    <edge id=":108_6" function="internal">
        <lane id=":108_6_0" index="0" allow="aircraft" speed="12.86" length="10.29" width="15.00" shape="-782.62,-1382.26 -777.60,-1384.22 -772.88,-1385.55"/>
    </edge>
    <edge id=":110_0" function="internal">
        <lane id=":110_0_0" index="0" allow="aircraft" speed="15.45" length="21.57" width="15.00" shape="-644.52,-1353.25 -647.08,-1358.19 -650.51,-1362.15 -654.81,-1365.14 -659.97,-1367.14"/>
    </edge>
    <edge id=":110_1" function="internal">
        <lane id=":110_1_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-644.52,-1353.25 -653.04,-1374.97"/>
    </edge>
    <edge id=":110_2" function="internal">
        <lane id=":110_2_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-653.04,-1374.97 -644.52,-1353.25"/>
    </edge>
    <edge id=":110_3" function="internal">
        <lane id=":110_3_0" index="0" allow="aircraft" speed="10.24" length="15.22" width="15.00" shape="-653.04,-1374.97 -651.88,-1370.41 -652.64,-1367.58 -655.34,-1366.49 -659.97,-1367.14"/>
    </edge>
    <edge id=":110_4" function="internal">
        <lane id=":110_4_0" index="0" allow="aircraft" speed="7.98" length="15.22" width="45.00" shape="-659.97,-1367.14 -655.34,-1366.49 -652.64,-1367.58 -651.88,-1370.41 -653.04,-1374.97"/>
    </edge>
    <edge id=":110_5" function="internal">
        <lane id=":110_5_0" index="0" allow="aircraft" speed="14.06" length="21.57" width="45.00" shape="-659.97,-1367.14 -654.81,-1365.14 -650.51,-1362.15 -647.08,-1358.19 -644.52,-1353.25"/>
    </edge>
    <edge id=":116_0" function="internal">
        <lane id=":116_0_0" index="0" allow="aircraft" speed="9.12" length="15.81" width="15.00" shape="-275.27,69.26 -277.42,65.47 -280.25,63.40 -283.77,63.04 -287.96,64.39"/>
    </edge>
    <edge id=":116_1" function="internal">
        <lane id=":116_1_0" index="0" allow="aircraft" speed="12.86" length="19.93" width="15.00" shape="-275.27,69.26 -282.41,50.66"/>
    </edge>
    <edge id=":116_2" function="internal">
        <lane id=":116_2_0" index="0" allow="aircraft" speed="12.86" length="19.93" width="15.00" shape="-282.41,50.66 -275.27,69.26"/>
    </edge>
    <edge id=":116_3" function="internal">
        <lane id=":116_3_0" index="0" allow="aircraft" speed="9.77" length="9.56" width="15.00" shape="-282.41,50.66 -281.44,55.01 -282.04,58.75 -282.79,59.83"/>
    </edge>
    <edge id=":116_6" function="internal">
        <lane id=":116_6_0" index="0" allow="aircraft" speed="9.77" length="7.00" width="15.00" shape="-282.79,59.83 -284.21,61.87 -287.96,64.39"/>
    </edge>
    <edge id=":116_4" function="internal">
        <lane id=":116_4_0" index="0" allow="aircraft" speed="9.77" length="16.56" width="15.00" shape="-287.96,64.39 -284.21,61.87 -282.04,58.75 -281.44,55.01 -282.41,50.66"/>
    </edge>
    <edge id=":116_5" function="internal">
        <lane id=":116_5_0" index="0" allow="aircraft" speed="9.12" length="15.81" width="15.00" shape="-287.96,64.39 -283.77,63.04 -280.25,63.40 -277.42,65.47 -275.27,69.26"/>
    </edge>
    <edge id=":117_0" function="internal">
        <lane id=":117_0_0" index="0" allow="aircraft" speed="9.73" length="17.43" width="15.00" shape="-233.40,176.53 -235.76,172.38 -238.88,169.96 -242.76,169.26 -247.41,170.30"/>
    </edge>
    <edge id=":117_1" function="internal">
        <lane id=":117_1_0" index="0" allow="aircraft" speed="12.86" length="21.55" width="15.00" shape="-233.40,176.53 -241.26,156.46"/>
    </edge>
    <edge id=":117_2" function="internal">
        <lane id=":117_2_0" index="0" allow="aircraft" speed="12.86" length="21.55" width="15.00" shape="-241.26,156.46 -233.40,176.53"/>
    </edge>
    <edge id=":117_3" function="internal">
        <lane id=":117_3_0" index="0" allow="aircraft" speed="9.63" length="10.33" width="15.00" shape="-241.26,156.46 -240.18,161.09 -240.84,164.94 -241.87,166.25"/>
    </edge>
    <edge id=":117_6" function="internal">
        <lane id=":117_6_0" index="0" allow="aircraft" speed="9.63" length="6.98" width="15.00" shape="-241.87,166.25 -243.26,168.01 -247.41,170.30"/>
    </edge>
    <edge id=":117_4" function="internal">
        <lane id=":117_4_0" index="0" allow="aircraft" speed="9.63" length="17.31" width="15.00" shape="-247.41,170.30 -243.26,168.01 -240.84,164.94 -240.18,161.09 -241.26,156.46"/>
    </edge>
    <edge id=":117_5" function="internal">
        <lane id=":117_5_0" index="0" allow="aircraft" speed="9.73" length="17.43" width="15.00" shape="-247.41,170.30 -242.76,169.26 -238.88,169.96 -235.76,172.38 -233.40,176.53"/>
    </edge>
    <edge id=":118_0" function="internal">
        <lane id=":118_0_0" index="0" allow="aircraft" speed="9.80" length="17.25" width="15.00" shape="-143.42,405.18 -145.73,401.08 -148.80,398.63 -152.65,397.82 -157.25,398.67"/>
    </edge>
    <edge id=":118_1" function="internal">
        <lane id=":118_1_0" index="0" allow="aircraft" speed="12.86" length="21.15" width="15.00" shape="-143.42,405.18 -151.14,385.49"/>
    </edge>
    <edge id=":118_2" function="internal">
        <lane id=":118_2_0" index="0" allow="aircraft" speed="12.86" length="21.15" width="15.00" shape="-151.14,385.49 -143.42,405.18"/>
    </edge>
    <edge id=":118_3" function="internal">
        <lane id=":118_3_0" index="0" allow="aircraft" speed="9.40" length="10.05" width="15.00" shape="-151.14,385.49 -150.07,390.00 -150.73,393.70 -151.79,394.98"/>
    </edge>
    <edge id=":118_6" function="internal">
        <lane id=":118_6_0" index="0" allow="aircraft" speed="9.40" length="6.71" width="15.00" shape="-151.79,394.98 -153.13,396.59 -157.25,398.67"/>
    </edge>
    <edge id=":118_4" function="internal">
        <lane id=":118_4_0" index="0" allow="aircraft" speed="9.40" length="16.77" width="15.00" shape="-157.25,398.67 -153.13,396.59 -150.73,393.70 -150.07,390.00 -151.14,385.49"/>
    </edge>
    <edge id=":118_5" function="internal">
        <lane id=":118_5_0" index="0" allow="aircraft" speed="9.80" length="17.25" width="15.00" shape="-157.25,398.67 -152.65,397.82 -148.80,398.63 -145.73,401.08 -143.42,405.18"/>
    </edge>
    <edge id=":119_0" function="internal">
        <lane id=":119_0_0" index="0" allow="aircraft" speed="9.92" length="18.20" width="15.00" shape="-110.30,489.75 -112.77,485.43 -116.03,482.89 -120.09,482.16 -124.94,483.21"/>
    </edge>
    <edge id=":119_1" function="internal">
        <lane id=":119_1_0" index="0" allow="aircraft" speed="12.86" length="22.45" width="15.00" shape="-110.30,489.75 -118.53,468.86"/>
    </edge>
    <edge id=":119_2" function="internal">
        <lane id=":119_2_0" index="0" allow="aircraft" speed="12.86" length="22.45" width="15.00" shape="-118.53,468.86 -110.30,489.75"/>
    </edge>
    <edge id=":119_3" function="internal">
        <lane id=":119_3_0" index="0" allow="aircraft" speed="9.76" length="10.80" width="15.00" shape="-118.53,468.86 -117.39,473.68 -118.09,477.67 -119.20,479.08"/>
    </edge>
    <edge id=":119_6" function="internal">
        <lane id=":119_6_0" index="0" allow="aircraft" speed="9.76" length="7.20" width="15.00" shape="-119.20,479.08 -120.60,480.85 -124.94,483.21"/>
    </edge>
    <edge id=":119_4" function="internal">
        <lane id=":119_4_0" index="0" allow="aircraft" speed="9.76" length="17.99" width="15.00" shape="-124.94,483.21 -120.60,480.85 -118.09,477.67 -117.39,473.68 -118.53,468.86"/>
    </edge>
    <edge id=":119_5" function="internal">
        <lane id=":119_5_0" index="0" allow="aircraft" speed="9.92" length="18.20" width="15.00" shape="-124.94,483.21 -120.09,482.16 -116.03,482.89 -112.77,485.43 -110.30,489.75"/>
    </edge>
    <edge id=":120_0" function="internal">
        <lane id=":120_0_0" index="0" allow="aircraft" speed="10.20" length="19.04" width="15.00" shape="-76.06,576.12 -78.63,571.60 -82.03,568.91 -86.27,568.03 -91.36,568.97"/>
    </edge>
    <edge id=":120_1" function="internal">
        <lane id=":120_1_0" index="0" allow="aircraft" speed="12.86" length="23.34" width="15.00" shape="-76.06,576.12 -84.65,554.42"/>
    </edge>
    <edge id=":120_2" function="internal">
        <lane id=":120_2_0" index="0" allow="aircraft" speed="8.77" length="1.92" width="15.00" shape="-76.06,576.12 -76.51,574.26"/>
    </edge>
    <edge id=":120_13" function="internal">
        <lane id=":120_13_0" index="0" allow="aircraft" speed="8.77" length="15.14" width="15.00" shape="-76.51,574.26 -77.19,571.36 -76.29,567.93 -73.36,565.84 -68.40,565.07"/>
    </edge>
    <edge id=":120_3" function="internal">
        <lane id=":120_3_0" index="0" allow="aircraft" speed="8.77" length="17.06" width="15.00" shape="-68.40,565.07 -73.36,565.84 -76.29,567.93 -77.19,571.36 -76.06,576.12"/>
    </edge>
    <edge id=":120_4" function="internal">
        <lane id=":120_4_0" index="0" allow="aircraft" speed="9.00" length="23.32" width="15.00" shape="-68.40,565.07 -73.43,565.49 -79.98,566.45 -86.48,567.70 -91.36,568.97"/>
    </edge>
    <edge id=":120_5" function="internal">
        <lane id=":120_5_0" index="0" allow="aircraft" speed="9.00" length="20.28" width="15.00" shape="-68.40,565.07 -73.16,564.21 -77.96,561.82 -82.05,558.39 -84.65,554.42"/>
    </edge>
    <edge id=":120_6" function="internal">
        <lane id=":120_6_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-68.40,565.07 -68.40,565.07"/>
    </edge>
    <edge id=":120_7" function="internal">
        <lane id=":120_7_0" index="0" allow="aircraft" speed="9.00" length="20.80" width="15.00" shape="-84.65,554.42 -82.02,559.15 -78.44,562.51 -73.90,564.48 -68.40,565.07"/>
    </edge>
    <edge id=":120_8" function="internal">
        <lane id=":120_8_0" index="0" allow="aircraft" speed="12.86" length="23.34" width="15.00" shape="-84.65,554.42 -76.06,576.12"/>
    </edge>
    <edge id=":120_9" function="internal">
        <lane id=":120_9_0" index="0" allow="aircraft" speed="9.76" length="11.23" width="15.00" shape="-84.65,554.42 -83.46,559.40 -84.18,563.48 -85.43,565.00"/>
    </edge>
    <edge id=":120_14" function="internal">
        <lane id=":120_14_0" index="0" allow="aircraft" speed="9.76" length="7.26" width="15.00" shape="-85.43,565.00 -86.81,566.67 -91.36,568.97"/>
    </edge>
    <edge id=":120_10" function="internal">
        <lane id=":120_10_0" index="0" allow="aircraft" speed="9.76" length="18.50" width="15.00" shape="-91.36,568.97 -86.81,566.67 -84.18,563.48 -83.46,559.40 -84.65,554.42"/>
    </edge>
    <edge id=":120_11" function="internal">
        <lane id=":120_11_0" index="0" allow="aircraft" speed="9.00" length="23.32" width="15.00" shape="-91.36,568.97 -86.48,567.70 -79.98,566.45 -73.43,565.49 -68.40,565.07"/>
    </edge>
    <edge id=":120_12" function="internal">
        <lane id=":120_12_0" index="0" allow="aircraft" speed="10.01" length="18.16" width="15.00" shape="-91.36,568.97 -87.01,568.59 -82.49,569.91 -78.58,572.54 -76.06,576.12"/>
    </edge>
    <edge id=":121_0" function="internal">
        <lane id=":121_0_0" index="0" allow="aircraft" speed="9.97" length="18.45" width="15.00" shape="-41.57,663.38 -44.08,659.00 -47.39,656.44 -51.51,655.69 -56.43,656.77"/>
    </edge>
    <edge id=":121_1" function="internal">
        <lane id=":121_1_0" index="0" allow="aircraft" speed="12.86" length="22.77" width="15.00" shape="-41.57,663.38 -49.96,642.21"/>
    </edge>
    <edge id=":121_2" function="internal">
        <lane id=":121_2_0" index="0" allow="aircraft" speed="12.86" length="22.77" width="15.00" shape="-49.96,642.21 -41.57,663.38"/>
    </edge>
    <edge id=":121_3" function="internal">
        <lane id=":121_3_0" index="0" allow="aircraft" speed="9.81" length="10.98" width="15.00" shape="-49.96,642.21 -48.80,647.09 -49.49,651.15 -50.63,652.60"/>
    </edge>
    <edge id=":121_6" function="internal">
        <lane id=":121_6_0" index="0" allow="aircraft" speed="9.81" length="7.26" width="15.00" shape="-50.63,652.60 -52.03,654.37 -56.43,656.77"/>
    </edge>
    <edge id=":121_4" function="internal">
        <lane id=":121_4_0" index="0" allow="aircraft" speed="9.81" length="18.24" width="15.00" shape="-56.43,656.77 -52.03,654.37 -49.49,651.15 -48.80,647.09 -49.96,642.21"/>
    </edge>
    <edge id=":121_5" function="internal">
        <lane id=":121_5_0" index="0" allow="aircraft" speed="9.97" length="18.45" width="15.00" shape="-56.43,656.77 -51.51,655.69 -47.39,656.44 -44.08,659.00 -41.57,663.38"/>
    </edge>
    <edge id=":122_0" function="internal">
        <lane id=":122_0_0" index="0" allow="aircraft" speed="10.11" length="18.96" width="15.00" shape="-8.52,746.54 -11.09,742.05 -14.49,739.40 -18.72,738.60 -23.77,739.64"/>
    </edge>
    <edge id=":122_1" function="internal">
        <lane id=":122_1_0" index="0" allow="aircraft" speed="12.86" length="23.34" width="15.00" shape="-8.52,746.54 -17.14,724.86"/>
    </edge>
    <edge id=":122_2" function="internal">
        <lane id=":122_2_0" index="0" allow="aircraft" speed="12.86" length="23.34" width="15.00" shape="-17.14,724.86 -8.52,746.54"/>
    </edge>
    <edge id=":122_3" function="internal">
        <lane id=":122_3_0" index="0" allow="aircraft" speed="9.85" length="11.27" width="15.00" shape="-17.14,724.86 -15.94,729.85 -16.64,733.97 -17.86,735.50"/>
    </edge>
    <edge id=":122_6" function="internal">
        <lane id=":122_6_0" index="0" allow="aircraft" speed="9.85" length="7.35" width="15.00" shape="-17.86,735.50 -19.25,737.24 -23.77,739.64"/>
    </edge>
    <edge id=":122_4" function="internal">
        <lane id=":122_4_0" index="0" allow="aircraft" speed="9.85" length="18.62" width="15.00" shape="-23.77,739.64 -19.25,737.24 -16.64,733.97 -15.94,729.85 -17.14,724.86"/>
    </edge>
    <edge id=":122_5" function="internal">
        <lane id=":122_5_0" index="0" allow="aircraft" speed="10.11" length="18.96" width="15.00" shape="-23.77,739.64 -18.72,738.60 -14.49,739.40 -11.09,742.05 -8.52,746.54"/>
    </edge>
    <edge id=":123_0" function="internal">
        <lane id=":123_0_0" index="0" allow="aircraft" speed="10.32" length="19.16" width="15.00" shape="26.36,834.67 23.84,830.11 20.46,827.32 16.20,826.29 11.07,827.02"/>
    </edge>
    <edge id=":123_1" function="internal">
        <lane id=":123_1_0" index="0" allow="aircraft" speed="12.86" length="23.32" width="15.00" shape="26.36,834.67 17.89,812.95"/>
    </edge>
    <edge id=":123_2" function="internal">
        <lane id=":123_2_0" index="0" allow="aircraft" speed="12.86" length="23.32" width="15.00" shape="17.89,812.95 26.36,834.67"/>
    </edge>
    <edge id=":123_3" function="internal">
        <lane id=":123_3_0" index="0" allow="aircraft" speed="9.59" length="11.18" width="15.00" shape="17.89,812.95 19.08,817.89 18.34,821.89 17.00,823.41"/>
    </edge>
    <edge id=":123_6" function="internal">
        <lane id=":123_6_0" index="0" allow="aircraft" speed="9.59" length="7.07" width="15.00" shape="17.00,823.41 15.67,824.93 11.07,827.02"/>
    </edge>
    <edge id=":123_4" function="internal">
        <lane id=":123_4_0" index="0" allow="aircraft" speed="9.59" length="18.25" width="15.00" shape="11.07,827.02 15.67,824.93 18.34,821.89 19.08,817.89 17.89,812.95"/>
    </edge>
    <edge id=":123_5" function="internal">
        <lane id=":123_5_0" index="0" allow="aircraft" speed="10.32" length="19.16" width="15.00" shape="11.07,827.02 16.20,826.29 20.46,827.32 23.84,830.11 26.36,834.67"/>
    </edge>
    <edge id=":124_0" function="internal">
        <lane id=":124_0_0" index="0" allow="aircraft" speed="10.18" length="18.99" width="15.00" shape="58.99,920.59 56.55,916.02 53.23,913.25 49.02,912.27 43.92,913.09"/>
    </edge>
    <edge id=":124_1" function="internal">
        <lane id=":124_1_0" index="0" allow="aircraft" speed="12.86" length="23.29" width="15.00" shape="58.99,920.59 50.84,898.78"/>
    </edge>
    <edge id=":124_2" function="internal">
        <lane id=":124_2_0" index="0" allow="aircraft" speed="12.86" length="23.29" width="15.00" shape="50.84,898.78 58.99,920.59"/>
    </edge>
    <edge id=":124_3" function="internal">
        <lane id=":124_3_0" index="0" allow="aircraft" speed="9.71" length="11.23" width="15.00" shape="50.84,898.78 51.97,903.75 51.19,907.80 49.88,909.32"/>
    </edge>
    <edge id=":124_6" function="internal">
        <lane id=":124_6_0" index="0" allow="aircraft" speed="9.71" length="7.18" width="15.00" shape="49.88,909.32 48.51,910.91 43.92,913.09"/>
    </edge>
    <edge id=":124_4" function="internal">
        <lane id=":124_4_0" index="0" allow="aircraft" speed="9.71" length="18.41" width="15.00" shape="43.92,913.09 48.51,910.91 51.19,907.80 51.97,903.75 50.84,898.78"/>
    </edge>
    <edge id=":124_5" function="internal">
        <lane id=":124_5_0" index="0" allow="aircraft" speed="10.18" length="18.99" width="15.00" shape="43.92,913.09 49.02,912.27 53.23,913.25 56.55,916.02 58.99,920.59"/>
    </edge>
    <edge id=":127_0" function="internal">
        <lane id=":127_0_0" index="0" allow="aircraft" speed="8.19" length="11.64" width="15.00" shape="-599.77,-736.12 -601.35,-738.91 -603.43,-740.45 -606.02,-740.75 -609.12,-739.80"/>
    </edge>
    <edge id=":127_1" function="internal">
        <lane id=":127_1_0" index="0" allow="aircraft" speed="12.86" length="14.64" width="15.00" shape="-599.77,-736.12 -605.07,-749.77"/>
    </edge>
    <edge id=":127_2" function="internal">
        <lane id=":127_2_0" index="0" allow="aircraft" speed="7.57" length="0.43" width="15.00" shape="-599.77,-736.12 -599.81,-736.55"/>
    </edge>
    <edge id=":127_13" function="internal">
        <lane id=":127_13_0" index="0" allow="aircraft" speed="7.57" length="9.68" width="15.00" shape="-599.81,-736.55 -599.95,-738.51 -599.04,-741.01 -597.36,-743.07 -595.21,-744.12"/>
    </edge>
    <edge id=":127_3" function="internal">
        <lane id=":127_3_0" index="0" allow="aircraft" speed="7.80" length="11.09" width="15.00" shape="-595.21,-744.12 -598.20,-743.18 -599.95,-741.53 -600.48,-739.18 -599.77,-736.12"/>
    </edge>
    <edge id=":127_4" function="internal">
        <lane id=":127_4_0" index="0" allow="aircraft" speed="9.00" length="14.61" width="15.00" shape="-595.21,-744.12 -598.83,-743.40 -602.32,-742.45 -605.73,-741.26 -609.12,-739.80"/>
    </edge>
    <edge id=":127_5" function="internal">
        <lane id=":127_5_0" index="0" allow="aircraft" speed="8.99" length="12.04" width="15.00" shape="-595.21,-744.12 -598.08,-744.28 -600.99,-745.44 -603.48,-747.36 -605.07,-749.77"/>
    </edge>
    <edge id=":127_6" function="internal">
        <lane id=":127_6_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-595.21,-744.12 -595.21,-744.12"/>
    </edge>
    <edge id=":127_7" function="internal">
        <lane id=":127_7_0" index="0" allow="aircraft" speed="9.00" length="12.45" width="15.00" shape="-605.07,-749.77 -603.46,-746.85 -601.28,-744.94 -598.53,-744.03 -595.21,-744.12"/>
    </edge>
    <edge id=":127_8" function="internal">
        <lane id=":127_8_0" index="0" allow="aircraft" speed="12.86" length="14.64" width="15.00" shape="-605.07,-749.77 -599.77,-736.12"/>
    </edge>
    <edge id=":127_9" function="internal">
        <lane id=":127_9_0" index="0" allow="aircraft" speed="8.48" length="1.62" width="15.00" shape="-605.07,-749.77 -604.86,-748.16"/>
    </edge>
    <edge id=":127_14" function="internal">
        <lane id=":127_14_0" index="0" allow="aircraft" speed="8.48" length="9.94" width="15.00" shape="-604.86,-748.16 -604.70,-747.01 -605.39,-744.10 -606.93,-741.53 -609.12,-739.80"/>
    </edge>
    <edge id=":127_10" function="internal">
        <lane id=":127_10_0" index="0" allow="aircraft" speed="8.61" length="12.09" width="15.00" shape="-609.12,-739.80 -606.35,-741.60 -604.76,-743.86 -604.33,-746.58 -605.07,-749.77"/>
    </edge>
    <edge id=":127_11" function="internal">
        <lane id=":127_11_0" index="0" allow="aircraft" speed="9.00" length="14.61" width="15.00" shape="-609.12,-739.80 -605.73,-741.26 -602.32,-742.45 -598.83,-743.40 -595.21,-744.12"/>
    </edge>
    <edge id=":127_12" function="internal">
        <lane id=":127_12_0" index="0" allow="aircraft" speed="8.01" length="10.90" width="15.00" shape="-609.12,-739.80 -606.55,-740.26 -603.76,-739.66 -601.32,-738.21 -599.77,-736.12"/>
    </edge>
    <edge id=":128_0" function="internal">
        <lane id=":128_0_0" index="0" allow="aircraft" speed="8.49" length="12.40" width="15.00" shape="-571.24,-662.67 -572.92,-665.63 -575.14,-667.33 -577.90,-667.77 -581.20,-666.94"/>
    </edge>
    <edge id=":128_1" function="internal">
        <lane id=":128_1_0" index="0" allow="aircraft" speed="12.86" length="15.43" width="15.00" shape="-571.24,-662.67 -576.84,-677.05"/>
    </edge>
    <edge id=":128_2" function="internal">
        <lane id=":128_2_0" index="0" allow="aircraft" speed="12.86" length="15.43" width="15.00" shape="-576.84,-677.05 -571.24,-662.67"/>
    </edge>
    <edge id=":128_3" function="internal">
        <lane id=":128_3_0" index="0" allow="aircraft" speed="8.60" length="2.30" width="15.00" shape="-576.84,-677.05 -576.32,-674.81"/>
    </edge>
    <edge id=":128_6" function="internal">
        <lane id=":128_6_0" index="0" allow="aircraft" speed="8.60" length="10.21" width="15.00" shape="-576.32,-674.81 -576.07,-673.72 -576.54,-670.93 -578.25,-668.66 -581.20,-666.94"/>
    </edge>
    <edge id=":128_4" function="internal">
        <lane id=":128_4_0" index="0" allow="aircraft" speed="8.60" length="12.51" width="15.00" shape="-581.20,-666.94 -578.25,-668.66 -576.54,-670.93 -576.07,-673.72 -576.84,-677.05"/>
    </edge>
    <edge id=":128_5" function="internal">
        <lane id=":128_5_0" index="0" allow="aircraft" speed="8.49" length="12.40" width="15.00" shape="-581.20,-666.94 -577.90,-667.77 -575.14,-667.33 -572.92,-665.63 -571.24,-662.67"/>
    </edge>
    <edge id=":129_0" function="internal">
        <lane id=":129_0_0" index="0" allow="aircraft" speed="8.58" length="13.34" width="15.00" shape="-544.61,-594.49 -546.42,-597.69 -548.80,-599.45 -551.77,-599.78 -555.31,-598.67"/>
    </edge>
    <edge id=":129_1" function="internal">
        <lane id=":129_1_0" index="0" allow="aircraft" speed="12.86" length="16.81" width="15.00" shape="-544.61,-594.49 -550.71,-610.15"/>
    </edge>
    <edge id=":129_2" function="internal">
        <lane id=":129_2_0" index="0" allow="aircraft" speed="12.86" length="16.81" width="15.00" shape="-550.71,-610.15 -544.61,-594.49"/>
    </edge>
    <edge id=":129_3" function="internal">
        <lane id=":129_3_0" index="0" allow="aircraft" speed="9.08" length="7.83" width="15.00" shape="-550.71,-610.15 -549.85,-606.50 -550.33,-603.36 -550.85,-602.61"/>
    </edge>
    <edge id=":129_6" function="internal">
        <lane id=":129_6_0" index="0" allow="aircraft" speed="9.08" length="6.05" width="15.00" shape="-550.85,-602.61 -552.15,-600.76 -555.31,-598.67"/>
    </edge>
    <edge id=":129_4" function="internal">
        <lane id=":129_4_0" index="0" allow="aircraft" speed="9.08" length="13.89" width="15.00" shape="-555.31,-598.67 -552.15,-600.76 -550.33,-603.36 -549.85,-606.50 -550.71,-610.15"/>
    </edge>
    <edge id=":129_5" function="internal">
        <lane id=":129_5_0" index="0" allow="aircraft" speed="8.58" length="13.34" width="15.00" shape="-555.31,-598.67 -551.77,-599.78 -548.80,-599.45 -546.42,-597.69 -544.61,-594.49"/>
    </edge>
    <edge id=":130_0" function="internal">
        <lane id=":130_0_0" index="0" allow="aircraft" speed="6.49" length="9.73" width="15.00" shape="-517.01,-523.52 -518.44,-526.59 -519.50,-527.48 -520.17,-526.18 -520.46,-522.69"/>
    </edge>
    <edge id=":130_1" function="internal">
        <lane id=":130_1_0" index="0" allow="aircraft" speed="9.26" length="14.66" width="15.00" shape="-517.01,-523.52 -518.96,-527.00 -521.57,-529.10 -524.83,-529.84 -528.75,-529.20"/>
    </edge>
    <edge id=":130_2" function="internal">
        <lane id=":130_2_0" index="0" allow="aircraft" speed="12.86" length="17.89" width="15.00" shape="-517.01,-523.52 -523.50,-540.19"/>
    </edge>
    <edge id=":130_3" function="internal">
        <lane id=":130_3_0" index="0" allow="aircraft" speed="12.86" length="17.89" width="15.00" shape="-523.50,-540.19 -517.01,-523.52"/>
    </edge>
    <edge id=":130_4" function="internal">
        <lane id=":130_4_0" index="0" allow="aircraft" speed="9.00" length="10.26" width="15.00" shape="-523.50,-540.19 -522.25,-536.19 -521.26,-531.57 -521.08,-530.23"/>
    </edge>
    <edge id=":130_5" function="internal">
        <lane id=":130_5_0" index="0" allow="aircraft" speed="8.57" length="2.80" width="15.00" shape="-523.50,-540.19 -523.19,-537.40"/>
    </edge>
    <edge id=":130_12" function="internal">
        <lane id=":130_12_0" index="0" allow="aircraft" speed="9.00" length="7.57" width="15.00" shape="-521.08,-530.23 -520.64,-526.88 -520.46,-522.69"/>
    </edge>
    <edge id=":130_13" function="internal">
        <lane id=":130_13_0" index="0" allow="aircraft" speed="8.57" length="10.41" width="15.00" shape="-523.19,-537.40 -523.16,-537.04 -524.12,-533.73 -526.09,-530.90 -528.75,-529.20"/>
    </edge>
    <edge id=":130_6" function="internal">
        <lane id=":130_6_0" index="0" allow="aircraft" speed="8.77" length="14.11" width="15.00" shape="-528.75,-529.20 -525.24,-530.88 -523.19,-533.27 -522.61,-536.37 -523.50,-540.19"/>
    </edge>
    <edge id=":130_7" function="internal">
        <lane id=":130_7_0" index="0" allow="aircraft" speed="9.26" length="14.66" width="15.00" shape="-528.75,-529.20 -524.83,-529.84 -521.57,-529.10 -518.96,-527.00 -517.01,-523.52"/>
    </edge>
    <edge id=":130_8" function="internal">
        <lane id=":130_8_0" index="0" allow="aircraft" speed="8.06" length="13.19" width="15.00" shape="-528.75,-529.20 -525.05,-529.79 -522.43,-528.90 -520.91,-526.53 -520.46,-522.69"/>
    </edge>
    <edge id=":130_9" function="internal">
        <lane id=":130_9_0" index="0" allow="aircraft" speed="8.06" length="13.19" width="15.00" shape="-520.46,-522.69 -520.91,-526.53 -522.43,-528.90 -525.05,-529.79 -528.75,-529.20"/>
    </edge>
    <edge id=":130_10" function="internal">
        <lane id=":130_10_0" index="0" allow="aircraft" speed="9.00" length="17.83" width="15.00" shape="-520.46,-522.69 -520.64,-526.88 -521.26,-531.57 -522.25,-536.19 -523.50,-540.19"/>
    </edge>
    <edge id=":130_11" function="internal">
        <lane id=":130_11_0" index="0" allow="aircraft" speed="5.46" length="4.15" width="15.00" shape="-520.46,-522.69 -519.97,-523.48 -518.89,-523.96 -517.72,-524.02 -517.01,-523.52"/>
    </edge>
    <edge id=":131_0" function="internal">
        <lane id=":131_0_0" index="0" allow="aircraft" speed="6.86" length="11.84" width="15.00" shape="-487.26,-447.31 -489.01,-451.04 -490.33,-452.13 -491.21,-450.57 -491.65,-446.37"/>
    </edge>
    <edge id=":131_1" function="internal">
        <lane id=":131_1_0" index="0" allow="aircraft" speed="9.78" length="17.57" width="15.00" shape="-487.26,-447.31 -489.62,-451.50 -492.76,-453.96 -496.67,-454.69 -501.36,-453.70"/>
    </edge>
    <edge id=":131_2" function="internal">
        <lane id=":131_2_0" index="0" allow="aircraft" speed="9.00" length="19.11" width="15.00" shape="-487.26,-447.31 -489.67,-451.70 -492.97,-454.76 -497.15,-456.49 -502.22,-456.89"/>
    </edge>
    <edge id=":131_3" function="internal">
        <lane id=":131_3_0" index="0" allow="aircraft" speed="12.86" length="21.67" width="15.00" shape="-487.26,-447.31 -495.14,-467.50"/>
    </edge>
    <edge id=":131_4" function="internal">
        <lane id=":131_4_0" index="0" allow="aircraft" speed="12.86" length="21.67" width="15.00" shape="-495.14,-467.50 -487.26,-447.31"/>
    </edge>
    <edge id=":131_5" function="internal">
        <lane id=":131_5_0" index="0" allow="aircraft" speed="9.00" length="4.15" width="15.00" shape="-495.14,-467.50 -493.97,-463.52"/>
    </edge>
    <edge id=":131_6" function="internal">
        <lane id=":131_6_0" index="0" allow="aircraft" speed="9.40" length="9.96" width="15.00" shape="-495.14,-467.50 -494.67,-463.61 -495.79,-459.49 -496.76,-458.01"/>
    </edge>
    <edge id=":131_7" function="internal">
        <lane id=":131_7_0" index="0" allow="aircraft" speed="8.26" length="3.30" width="15.00" shape="-495.14,-467.50 -495.00,-464.20"/>
    </edge>
    <edge id=":131_18" function="internal">
        <lane id=":131_18_0" index="0" allow="aircraft" speed="9.00" length="17.34" width="15.00" shape="-493.97,-463.52 -493.80,-462.94 -492.64,-457.06 -491.86,-451.13 -491.65,-446.37"/>
    </edge>
    <edge id=":131_19" function="internal">
        <lane id=":131_19_0" index="0" allow="aircraft" speed="9.40" length="6.42" width="15.00" shape="-496.76,-458.01 -498.13,-455.93 -501.36,-453.70"/>
    </edge>
    <edge id=":131_20" function="internal">
        <lane id=":131_20_0" index="0" allow="aircraft" speed="8.26" length="10.82" width="15.00" shape="-495.00,-464.20 -496.51,-460.79 -499.10,-458.08 -502.22,-456.89"/>
    </edge>
    <edge id=":131_8" function="internal">
        <lane id=":131_8_0" index="0" allow="aircraft" speed="8.63" length="15.97" width="15.00" shape="-502.22,-456.89 -497.65,-457.75 -494.94,-459.80 -494.10,-463.05 -495.14,-467.50"/>
    </edge>
    <edge id=":131_9" function="internal">
        <lane id=":131_9_0" index="0" allow="aircraft" speed="9.00" length="19.11" width="15.00" shape="-502.22,-456.89 -497.15,-456.49 -492.97,-454.76 -489.67,-451.70 -487.26,-447.31"/>
    </edge>
    <edge id=":131_10" function="internal">
        <lane id=":131_10_0" index="0" allow="aircraft" speed="5.38" length="3.88" width="15.00" shape="-502.22,-456.89 -501.48,-456.47 -500.99,-455.46 -500.91,-454.37 -501.36,-453.70"/>
    </edge>
    <edge id=":131_11" function="internal">
        <lane id=":131_11_0" index="0" allow="aircraft" speed="6.71" length="11.43" width="15.00" shape="-501.36,-453.70 -497.61,-455.29 -496.50,-456.35 -498.03,-456.89 -502.22,-456.89"/>
    </edge>
    <edge id=":131_12" function="internal">
        <lane id=":131_12_0" index="0" allow="aircraft" speed="9.61" length="17.35" width="15.00" shape="-501.36,-453.70 -497.16,-455.95 -494.73,-459.01 -494.05,-462.85 -495.14,-467.50"/>
    </edge>
    <edge id=":131_13" function="internal">
        <lane id=":131_13_0" index="0" allow="aircraft" speed="9.78" length="17.57" width="15.00" shape="-501.36,-453.70 -496.67,-454.69 -492.76,-453.96 -489.62,-451.50 -487.26,-447.31"/>
    </edge>
    <edge id=":131_14" function="internal">
        <lane id=":131_14_0" index="0" allow="aircraft" speed="8.03" length="13.54" width="15.00" shape="-501.36,-453.70 -498.22,-453.71 -495.02,-452.08 -492.56,-449.42 -491.65,-446.37"/>
    </edge>
    <edge id=":131_15" function="internal">
        <lane id=":131_15_0" index="0" allow="aircraft" speed="8.44" length="15.63" width="15.00" shape="-491.65,-446.37 -492.09,-450.97 -493.85,-453.72 -496.95,-454.63 -501.36,-453.70"/>
    </edge>
    <edge id=":131_16" function="internal">
        <lane id=":131_16_0" index="0" allow="aircraft" speed="9.00" length="21.49" width="15.00" shape="-491.65,-446.37 -491.86,-451.13 -492.64,-457.06 -493.80,-462.94 -495.14,-467.50"/>
    </edge>
    <edge id=":131_17" function="internal">
        <lane id=":131_17_0" index="0" allow="aircraft" speed="5.69" length="5.25" width="15.00" shape="-491.65,-446.37 -491.02,-447.35 -489.64,-447.93 -488.17,-447.96 -487.26,-447.31"/>
    </edge>
    <edge id=":132_0" function="internal">
        <lane id=":132_0_0" index="0" allow="aircraft" speed="9.00" length="17.77" width="15.00" shape="-460.70,-372.03 -462.13,-376.85 -464.71,-379.74 -468.46,-380.71 -473.36,-379.76"/>
    </edge>
    <edge id=":132_1" function="internal">
        <lane id=":132_1_0" index="0" allow="aircraft" speed="9.00" length="23.21" width="15.00" shape="-460.70,-372.03 -461.68,-376.97 -463.26,-383.35 -465.04,-389.68 -466.63,-394.45"/>
    </edge>
    <edge id=":132_2" function="internal">
        <lane id=":132_2_0" index="0" allow="aircraft" speed="6.74" length="11.97" width="15.00" shape="-460.70,-372.03 -461.18,-376.41 -460.91,-377.98 -459.91,-376.75 -458.17,-372.71"/>
    </edge>
    <edge id=":132_3" function="internal">
        <lane id=":132_3_0" index="0" allow="aircraft" speed="6.74" length="11.97" width="15.00" shape="-458.17,-372.71 -459.91,-376.75 -460.91,-377.98 -461.18,-376.41 -460.70,-372.03"/>
    </edge>
    <edge id=":132_4" function="internal">
        <lane id=":132_4_0" index="0" allow="aircraft" speed="10.12" length="18.95" width="15.00" shape="-458.17,-372.71 -460.70,-377.23 -464.08,-379.91 -468.30,-380.75 -473.36,-379.76"/>
    </edge>
    <edge id=":132_5" function="internal">
        <lane id=":132_5_0" index="0" allow="aircraft" speed="9.00" length="21.91" width="15.00" shape="-458.17,-372.71 -460.63,-376.84 -464.60,-381.53 -469.10,-385.74 -473.10,-388.40"/>
    </edge>
    <edge id=":132_6" function="internal">
        <lane id=":132_6_0" index="0" allow="aircraft" speed="12.86" length="23.33" width="15.00" shape="-458.17,-372.71 -466.63,-394.45"/>
    </edge>
    <edge id=":132_7" function="internal">
        <lane id=":132_7_0" index="0" allow="aircraft" speed="12.86" length="23.33" width="15.00" shape="-466.63,-394.45 -458.17,-372.71"/>
    </edge>
    <edge id=":132_8" function="internal">
        <lane id=":132_8_0" index="0" allow="aircraft" speed="9.00" length="1.82" width="15.00" shape="-466.63,-394.45 -466.05,-392.72"/>
    </edge>
    <edge id=":132_9" function="internal">
        <lane id=":132_9_0" index="0" allow="aircraft" speed="9.60" length="8.62" width="15.00" shape="-466.63,-394.45 -466.14,-390.29 -467.32,-386.02"/>
    </edge>
    <edge id=":132_10" function="internal">
        <lane id=":132_10_0" index="0" allow="aircraft" speed="6.86" length="6.20" width="15.00" shape="-466.63,-394.45 -466.81,-392.17 -468.45,-389.94 -469.42,-389.32"/>
    </edge>
    <edge id=":132_18" function="internal">
        <lane id=":132_18_0" index="0" allow="aircraft" speed="9.00" length="21.39" width="15.00" shape="-466.05,-392.72 -465.04,-389.68 -463.26,-383.35 -461.68,-376.97 -460.70,-372.03"/>
    </edge>
    <edge id=":132_19" function="internal">
        <lane id=":132_19_0" index="0" allow="aircraft" speed="9.60" length="8.89" width="15.00" shape="-467.32,-386.02 -467.36,-385.89 -469.89,-382.09 -473.36,-379.76"/>
    </edge>
    <edge id=":132_20" function="internal">
        <lane id=":132_20_0" index="0" allow="aircraft" speed="6.86" length="3.93" width="15.00" shape="-469.42,-389.32 -470.80,-388.44 -473.10,-388.40"/>
    </edge>
    <edge id=":132_11" function="internal">
        <lane id=":132_11_0" index="0" allow="aircraft" speed="7.64" length="14.44" width="15.00" shape="-473.10,-388.40 -468.68,-386.97 -466.13,-387.50 -465.44,-389.99 -466.63,-394.45"/>
    </edge>
    <edge id=":132_12" function="internal">
        <lane id=":132_12_0" index="0" allow="aircraft" speed="9.00" length="21.91" width="15.00" shape="-473.10,-388.40 -469.10,-385.74 -464.60,-381.53 -460.63,-376.84 -458.17,-372.71"/>
    </edge>
    <edge id=":132_13" function="internal">
        <lane id=":132_13_0" index="0" allow="aircraft" speed="6.80" length="9.91" width="15.00" shape="-473.10,-388.40 -471.65,-386.68 -471.22,-383.99 -471.80,-381.34 -473.36,-379.76"/>
    </edge>
    <edge id=":132_14" function="internal">
        <lane id=":132_14_0" index="0" allow="aircraft" speed="7.60" length="14.32" width="15.00" shape="-473.36,-379.76 -469.23,-381.73 -467.81,-383.83 -469.10,-386.05 -473.10,-388.40"/>
    </edge>
    <edge id=":132_15" function="internal">
        <lane id=":132_15_0" index="0" allow="aircraft" speed="9.83" length="18.59" width="15.00" shape="-473.36,-379.76 -468.83,-382.11 -466.19,-385.34 -465.46,-389.45 -466.63,-394.45"/>
    </edge>
    <edge id=":132_16" function="internal">
        <lane id=":132_16_0" index="0" allow="aircraft" speed="10.12" length="18.95" width="15.00" shape="-473.36,-379.76 -468.30,-380.75 -464.08,-379.91 -460.70,-377.23 -458.17,-372.71"/>
    </edge>
    <edge id=":132_17" function="internal">
        <lane id=":132_17_0" index="0" allow="aircraft" speed="8.96" length="16.25" width="15.00" shape="-473.36,-379.76 -469.52,-379.92 -465.55,-378.34 -462.33,-375.53 -460.70,-372.03"/>
    </edge>
    <edge id=":133_0" function="internal">
        <lane id=":133_0_0" index="0" allow="aircraft" speed="8.98" length="17.39" width="15.00" shape="-432.71,-296.36 -433.59,-301.32 -435.79,-304.35 -439.31,-305.43 -444.15,-304.56"/>
    </edge>
    <edge id=":133_1" function="internal">
        <lane id=":133_1_0" index="0" allow="aircraft" speed="9.00" length="23.27" width="15.00" shape="-432.71,-296.36 -433.26,-301.36 -434.42,-307.86 -435.89,-314.29 -437.36,-319.11"/>
    </edge>
    <edge id=":133_2" function="internal">
        <lane id=":133_2_0" index="0" allow="aircraft" speed="6.90" length="12.47" width="15.00" shape="-432.71,-296.36 -432.63,-300.88 -431.95,-302.56 -430.68,-301.40 -428.82,-297.40"/>
    </edge>
    <edge id=":133_3" function="internal">
        <lane id=":133_3_0" index="0" allow="aircraft" speed="6.90" length="12.47" width="15.00" shape="-428.82,-297.40 -430.68,-301.40 -431.95,-302.56 -432.63,-300.88 -432.71,-296.36"/>
    </edge>
    <edge id=":133_4" function="internal">
        <lane id=":133_4_0" index="0" allow="aircraft" speed="10.22" length="19.07" width="15.00" shape="-428.82,-297.40 -431.40,-301.91 -434.81,-304.61 -439.06,-305.49 -444.15,-304.56"/>
    </edge>
    <edge id=":133_5" function="internal">
        <lane id=":133_5_0" index="0" allow="aircraft" speed="9.00" length="21.91" width="15.00" shape="-428.82,-297.40 -431.31,-301.51 -435.32,-306.16 -439.85,-310.32 -443.88,-312.95"/>
    </edge>
    <edge id=":133_6" function="internal">
        <lane id=":133_6_0" index="0" allow="aircraft" speed="12.86" length="23.33" width="15.00" shape="-428.82,-297.40 -437.36,-319.11"/>
    </edge>
    <edge id=":133_7" function="internal">
        <lane id=":133_7_0" index="0" allow="aircraft" speed="12.86" length="23.33" width="15.00" shape="-437.36,-319.11 -428.82,-297.40"/>
    </edge>
    <edge id=":133_8" function="internal">
        <lane id=":133_8_0" index="0" allow="aircraft" speed="9.00" length="1.90" width="15.00" shape="-437.36,-319.11 -436.81,-317.29"/>
    </edge>
    <edge id=":133_9" function="internal">
        <lane id=":133_9_0" index="0" allow="aircraft" speed="9.55" length="8.58" width="15.00" shape="-437.36,-319.11 -436.89,-314.97 -438.09,-310.72"/>
    </edge>
    <edge id=":133_10" function="internal">
        <lane id=":133_10_0" index="0" allow="aircraft" speed="6.90" length="3.01" width="15.00" shape="-437.36,-319.11 -437.54,-316.80 -437.94,-316.24"/>
    </edge>
    <edge id=":133_18" function="internal">
        <lane id=":133_18_0" index="0" allow="aircraft" speed="9.00" length="21.37" width="15.00" shape="-436.81,-317.29 -435.89,-314.29 -434.42,-307.86 -433.26,-301.36 -432.71,-296.36"/>
    </edge>
    <edge id=":133_19" function="internal">
        <lane id=":133_19_0" index="0" allow="aircraft" speed="9.55" length="8.82" width="15.00" shape="-438.09,-310.72 -438.13,-310.60 -440.68,-306.85 -444.15,-304.56"/>
    </edge>
    <edge id=":133_20" function="internal">
        <lane id=":133_20_0" index="0" allow="aircraft" speed="6.90" length="7.25" width="15.00" shape="-437.94,-316.24 -439.19,-314.53 -441.55,-313.01 -443.88,-312.95"/>
    </edge>
    <edge id=":133_11" function="internal">
        <lane id=":133_11_0" index="0" allow="aircraft" speed="7.66" length="14.49" width="15.00" shape="-443.88,-312.95 -439.44,-311.57 -436.88,-312.13 -436.18,-314.65 -437.36,-319.11"/>
    </edge>
    <edge id=":133_12" function="internal">
        <lane id=":133_12_0" index="0" allow="aircraft" speed="9.00" length="21.91" width="15.00" shape="-443.88,-312.95 -439.85,-310.32 -435.32,-306.16 -431.31,-301.51 -428.82,-297.40"/>
    </edge>
    <edge id=":133_13" function="internal">
        <lane id=":133_13_0" index="0" allow="aircraft" speed="6.73" length="9.63" width="15.00" shape="-443.88,-312.95 -442.47,-311.29 -442.06,-308.67 -442.63,-306.09 -444.15,-304.56"/>
    </edge>
    <edge id=":133_14" function="internal">
        <lane id=":133_14_0" index="0" allow="aircraft" speed="7.55" length="14.18" width="15.00" shape="-444.15,-304.56 -440.01,-306.47 -438.58,-308.50 -439.87,-310.66 -443.88,-312.95"/>
    </edge>
    <edge id=":133_15" function="internal">
        <lane id=":133_15_0" index="0" allow="aircraft" speed="9.78" length="18.51" width="15.00" shape="-444.15,-304.56 -439.60,-306.85 -436.95,-310.04 -436.20,-314.12 -437.36,-319.11"/>
    </edge>
    <edge id=":133_16" function="internal">
        <lane id=":133_16_0" index="0" allow="aircraft" speed="10.22" length="19.07" width="15.00" shape="-444.15,-304.56 -439.06,-305.49 -434.81,-304.61 -431.40,-301.91 -428.82,-297.40"/>
    </edge>
    <edge id=":133_17" function="internal">
        <lane id=":133_17_0" index="0" allow="aircraft" speed="8.62" length="15.55" width="15.00" shape="-444.15,-304.56 -440.51,-304.57 -436.83,-302.78 -433.94,-299.83 -432.71,-296.36"/>
    </edge>
    <edge id=":134_0" function="internal">
        <lane id=":134_0_0" index="0" allow="aircraft" speed="8.87" length="17.24" width="15.00" shape="-403.38,-221.79 -404.10,-226.79 -406.18,-229.83 -409.63,-230.90 -414.44,-230.00"/>
    </edge>
    <edge id=":134_1" function="internal">
        <lane id=":134_1_0" index="0" allow="aircraft" speed="9.00" length="23.30" width="15.00" shape="-403.38,-221.79 -403.82,-226.81 -404.89,-233.33 -406.31,-239.79 -407.77,-244.61"/>
    </edge>
    <edge id=":134_2" function="internal">
        <lane id=":134_2_0" index="0" allow="aircraft" speed="6.94" length="12.58" width="15.00" shape="-403.38,-221.79 -403.15,-226.35 -402.38,-228.05 -401.08,-226.90 -399.25,-222.89"/>
    </edge>
    <edge id=":134_3" function="internal">
        <lane id=":134_3_0" index="0" allow="aircraft" speed="6.94" length="12.58" width="15.00" shape="-399.25,-222.89 -401.08,-226.90 -402.38,-228.05 -403.15,-226.35 -403.38,-221.79"/>
    </edge>
    <edge id=":134_4" function="internal">
        <lane id=":134_4_0" index="0" allow="aircraft" speed="10.13" length="18.97" width="15.00" shape="-399.25,-222.89 -401.77,-227.41 -405.15,-230.11 -409.37,-230.97 -414.44,-230.00"/>
    </edge>
    <edge id=":134_5" function="internal">
        <lane id=":134_5_0" index="0" allow="aircraft" speed="9.00" length="21.96" width="15.00" shape="-399.25,-222.89 -401.70,-227.03 -405.66,-231.76 -410.14,-236.00 -414.13,-238.70"/>
    </edge>
    <edge id=":134_6" function="internal">
        <lane id=":134_6_0" index="0" allow="aircraft" speed="12.86" length="23.33" width="15.00" shape="-399.25,-222.89 -407.77,-244.61"/>
    </edge>
    <edge id=":134_7" function="internal">
        <lane id=":134_7_0" index="0" allow="aircraft" speed="12.86" length="23.33" width="15.00" shape="-407.77,-244.61 -399.25,-222.89"/>
    </edge>
    <edge id=":134_8" function="internal">
        <lane id=":134_8_0" index="0" allow="aircraft" speed="9.00" length="1.52" width="15.00" shape="-407.77,-244.61 -407.33,-243.15"/>
    </edge>
    <edge id=":134_9" function="internal">
        <lane id=":134_9_0" index="0" allow="aircraft" speed="9.78" length="10.46" width="15.00" shape="-407.77,-244.61 -406.57,-239.63 -407.28,-235.54 -408.03,-234.62"/>
    </edge>
    <edge id=":134_10" function="internal">
        <lane id=":134_10_0" index="0" allow="aircraft" speed="6.81" length="2.96" width="15.00" shape="-407.77,-244.61 -407.94,-242.38 -408.37,-241.80"/>
    </edge>
    <edge id=":134_18" function="internal">
        <lane id=":134_18_0" index="0" allow="aircraft" speed="9.00" length="21.78" width="15.00" shape="-407.33,-243.15 -406.31,-239.79 -404.89,-233.33 -403.82,-226.81 -403.38,-221.79"/>
    </edge>
    <edge id=":134_19" function="internal">
        <lane id=":134_19_0" index="0" allow="aircraft" speed="9.78" length="8.06" width="15.00" shape="-408.03,-234.62 -409.90,-232.33 -414.44,-230.00"/>
    </edge>
    <edge id=":134_20" function="internal">
        <lane id=":134_20_0" index="0" allow="aircraft" speed="6.81" length="6.99" width="15.00" shape="-408.37,-241.80 -409.56,-240.19 -411.88,-238.73 -414.13,-238.70"/>
    </edge>
    <edge id=":134_11" function="internal">
        <lane id=":134_11_0" index="0" allow="aircraft" speed="7.61" length="14.37" width="15.00" shape="-414.13,-238.70 -409.73,-237.22 -407.20,-237.71 -406.55,-240.18 -407.77,-244.61"/>
    </edge>
    <edge id=":134_12" function="internal">
        <lane id=":134_12_0" index="0" allow="aircraft" speed="9.00" length="21.96" width="15.00" shape="-414.13,-238.70 -410.14,-236.00 -405.66,-231.76 -401.70,-227.03 -399.25,-222.89"/>
    </edge>
    <edge id=":134_13" function="internal">
        <lane id=":134_13_0" index="0" allow="aircraft" speed="6.82" length="9.97" width="15.00" shape="-414.13,-238.70 -412.68,-236.96 -412.27,-234.25 -412.86,-231.59 -414.44,-230.00"/>
    </edge>
    <edge id=":134_14" function="internal">
        <lane id=":134_14_0" index="0" allow="aircraft" speed="7.61" length="14.35" width="15.00" shape="-414.44,-230.00 -410.30,-231.96 -408.87,-234.06 -410.14,-236.31 -414.13,-238.70"/>
    </edge>
    <edge id=":134_15" function="internal">
        <lane id=":134_15_0" index="0" allow="aircraft" speed="9.78" length="18.52" width="15.00" shape="-414.44,-230.00 -409.90,-232.33 -407.28,-235.54 -406.57,-239.63 -407.77,-244.61"/>
    </edge>
    <edge id=":134_16" function="internal">
        <lane id=":134_16_0" index="0" allow="aircraft" speed="10.13" length="18.97" width="15.00" shape="-414.44,-230.00 -409.37,-230.97 -405.15,-230.11 -401.77,-227.41 -399.25,-222.89"/>
    </edge>
    <edge id=":134_17" function="internal">
        <lane id=":134_17_0" index="0" allow="aircraft" speed="8.48" length="15.25" width="15.00" shape="-414.44,-230.00 -410.88,-229.99 -407.29,-228.18 -404.51,-225.22 -403.38,-221.79"/>
    </edge>
    <edge id=":135_0" function="internal">
        <lane id=":135_0_0" index="0" allow="aircraft" speed="6.99" length="12.71" width="15.00" shape="-370.98,-149.97 -372.88,-153.96 -374.28,-155.12 -375.17,-153.42 -375.55,-148.88"/>
    </edge>
    <edge id=":135_1" function="internal">
        <lane id=":135_1_0" index="0" allow="aircraft" speed="10.13" length="18.97" width="15.00" shape="-370.98,-149.97 -373.55,-154.47 -376.95,-157.13 -381.18,-157.94 -386.24,-156.91"/>
    </edge>
    <edge id=":135_2" function="internal">
        <lane id=":135_2_0" index="0" allow="aircraft" speed="9.00" length="21.92" width="15.00" shape="-370.98,-149.97 -373.55,-154.96 -376.94,-159.10 -381.17,-162.39 -386.21,-164.82"/>
    </edge>
    <edge id=":135_3" function="internal">
        <lane id=":135_3_0" index="0" allow="aircraft" speed="12.86" length="23.32" width="15.00" shape="-370.98,-149.97 -379.49,-171.68"/>
    </edge>
    <edge id=":135_4" function="internal">
        <lane id=":135_4_0" index="0" allow="aircraft" speed="12.86" length="23.32" width="15.00" shape="-379.49,-171.68 -370.98,-149.97"/>
    </edge>
    <edge id=":135_5" function="internal">
        <lane id=":135_5_0" index="0" allow="aircraft" speed="9.00" length="2.15" width="15.00" shape="-379.49,-171.68 -378.89,-169.62"/>
    </edge>
    <edge id=":135_6" function="internal">
        <lane id=":135_6_0" index="0" allow="aircraft" speed="9.87" length="9.65" width="15.00" shape="-379.49,-171.68 -378.34,-166.68 -379.08,-162.55 -379.28,-162.30"/>
    </edge>
    <edge id=":135_7" function="internal">
        <lane id=":135_7_0" index="0" allow="aircraft" speed="7.09" length="3.09" width="15.00" shape="-379.49,-171.68 -379.63,-169.20 -379.96,-168.70"/>
    </edge>
    <edge id=":135_18" function="internal">
        <lane id=":135_18_0" index="0" allow="aircraft" speed="9.00" length="21.06" width="15.00" shape="-378.89,-169.62 -378.10,-166.86 -376.80,-160.41 -375.86,-153.89 -375.55,-148.88"/>
    </edge>
    <edge id=":135_19" function="internal">
        <lane id=":135_19_0" index="0" allow="aircraft" speed="9.87" length="8.99" width="15.00" shape="-379.28,-162.30 -381.71,-159.30 -386.24,-156.91"/>
    </edge>
    <edge id=":135_20" function="internal">
        <lane id=":135_20_0" index="0" allow="aircraft" speed="7.09" length="7.85" width="15.00" shape="-379.96,-168.70 -381.29,-166.72 -383.73,-165.01 -386.21,-164.82"/>
    </edge>
    <edge id=":135_8" function="internal">
        <lane id=":135_8_0" index="0" allow="aircraft" speed="7.79" length="14.78" width="15.00" shape="-386.21,-164.82 -381.70,-163.75 -379.07,-164.53 -378.33,-167.18 -379.49,-171.68"/>
    </edge>
    <edge id=":135_9" function="internal">
        <lane id=":135_9_0" index="0" allow="aircraft" speed="9.00" length="21.92" width="15.00" shape="-386.21,-164.82 -381.17,-162.39 -376.94,-159.10 -373.55,-154.96 -370.98,-149.97"/>
    </edge>
    <edge id=":135_10" function="internal">
        <lane id=":135_10_0" index="0" allow="aircraft" speed="6.60" length="9.10" width="15.00" shape="-386.21,-164.82 -384.82,-163.33 -384.37,-160.86 -384.84,-158.40 -386.24,-156.91"/>
    </edge>
    <edge id=":135_11" function="internal">
        <lane id=":135_11_0" index="0" allow="aircraft" speed="7.46" length="13.92" width="15.00" shape="-386.24,-156.91 -382.13,-158.87 -380.76,-160.84 -382.12,-162.82 -386.21,-164.82"/>
    </edge>
    <edge id=":135_12" function="internal">
        <lane id=":135_12_0" index="0" allow="aircraft" speed="9.87" length="18.64" width="15.00" shape="-386.24,-156.91 -381.71,-159.30 -379.08,-162.55 -378.34,-166.68 -379.49,-171.68"/>
    </edge>
    <edge id=":135_13" function="internal">
        <lane id=":135_13_0" index="0" allow="aircraft" speed="10.13" length="18.97" width="15.00" shape="-386.24,-156.91 -381.18,-157.94 -376.95,-157.13 -373.55,-154.47 -370.98,-149.97"/>
    </edge>
    <edge id=":135_14" function="internal">
        <lane id=":135_14_0" index="0" allow="aircraft" speed="8.34" length="14.86" width="15.00" shape="-386.24,-156.91 -382.79,-156.92 -379.28,-155.13 -376.59,-152.23 -375.55,-148.88"/>
    </edge>
    <edge id=":135_15" function="internal">
        <lane id=":135_15_0" index="0" allow="aircraft" speed="8.75" length="17.00" width="15.00" shape="-375.55,-148.88 -376.12,-153.86 -378.09,-156.85 -381.47,-157.87 -386.24,-156.91"/>
    </edge>
    <edge id=":135_16" function="internal">
        <lane id=":135_16_0" index="0" allow="aircraft" speed="9.00" length="23.21" width="15.00" shape="-375.55,-148.88 -375.86,-153.89 -376.80,-160.41 -378.10,-166.86 -379.49,-171.68"/>
    </edge>
    <edge id=":135_17" function="internal">
        <lane id=":135_17_0" index="0" allow="aircraft" speed="6.99" length="12.71" width="15.00" shape="-375.55,-148.88 -375.17,-153.42 -374.28,-155.12 -372.88,-153.96 -370.98,-149.97"/>
    </edge>
    <edge id=":136_0" function="internal">
        <lane id=":136_0_0" index="0" allow="aircraft" speed="10.17" length="19.03" width="15.00" shape="-340.10,-72.48 -342.71,-76.97 -346.15,-79.62 -350.40,-80.42 -355.47,-79.38"/>
    </edge>
    <edge id=":136_1" function="internal">
        <lane id=":136_1_0" index="0" allow="aircraft" speed="9.00" length="21.94" width="15.00" shape="-340.10,-72.48 -342.62,-76.58 -346.67,-81.22 -351.22,-85.37 -355.26,-87.98"/>
    </edge>
    <edge id=":136_2" function="internal">
        <lane id=":136_2_0" index="0" allow="aircraft" speed="12.86" length="23.35" width="15.00" shape="-340.10,-72.48 -348.82,-94.14"/>
    </edge>
    <edge id=":136_3" function="internal">
        <lane id=":136_3_0" index="0" allow="aircraft" speed="12.86" length="23.35" width="15.00" shape="-348.82,-94.14 -340.10,-72.48"/>
    </edge>
    <edge id=":136_4" function="internal">
        <lane id=":136_4_0" index="0" allow="aircraft" speed="9.84" length="10.46" width="15.00" shape="-348.82,-94.14 -347.62,-89.16 -348.33,-85.03 -349.04,-84.14"/>
    </edge>
    <edge id=":136_5" function="internal">
        <lane id=":136_5_0" index="0" allow="aircraft" speed="6.88" length="1.34" width="15.00" shape="-348.82,-94.14 -348.91,-92.81"/>
    </edge>
    <edge id=":136_12" function="internal">
        <lane id=":136_12_0" index="0" allow="aircraft" speed="9.84" length="8.15" width="15.00" shape="-349.04,-84.14 -350.94,-81.77 -355.47,-79.38"/>
    </edge>
    <edge id=":136_13" function="internal">
        <lane id=":136_13_0" index="0" allow="aircraft" speed="6.88" length="8.86" width="15.00" shape="-348.91,-92.81 -348.98,-91.85 -350.61,-89.58 -352.95,-88.06 -355.26,-87.98"/>
    </edge>
    <edge id=":136_6" function="internal">
        <lane id=":136_6_0" index="0" allow="aircraft" speed="7.65" length="14.47" width="15.00" shape="-355.26,-87.98 -350.83,-86.61 -348.27,-87.18 -347.60,-89.69 -348.82,-94.14"/>
    </edge>
    <edge id=":136_7" function="internal">
        <lane id=":136_7_0" index="0" allow="aircraft" speed="9.00" length="21.94" width="15.00" shape="-355.26,-87.98 -351.22,-85.37 -346.67,-81.22 -342.62,-76.58 -340.10,-72.48"/>
    </edge>
    <edge id=":136_8" function="internal">
        <lane id=":136_8_0" index="0" allow="aircraft" speed="7.59" length="14.30" width="15.00" shape="-355.26,-87.98 -351.24,-85.69 -349.94,-83.49 -351.34,-81.39 -355.47,-79.38"/>
    </edge>
    <edge id=":136_9" function="internal">
        <lane id=":136_9_0" index="0" allow="aircraft" speed="7.59" length="14.30" width="15.00" shape="-355.47,-79.38 -351.34,-81.39 -349.94,-83.49 -351.24,-85.69 -355.26,-87.98"/>
    </edge>
    <edge id=":136_10" function="internal">
        <lane id=":136_10_0" index="0" allow="aircraft" speed="9.84" length="18.61" width="15.00" shape="-355.47,-79.38 -350.94,-81.77 -348.33,-85.03 -347.62,-89.16 -348.82,-94.14"/>
    </edge>
    <edge id=":136_11" function="internal">
        <lane id=":136_11_0" index="0" allow="aircraft" speed="9.97" length="18.13" width="15.00" shape="-355.47,-79.38 -351.13,-79.83 -346.60,-78.59 -342.65,-76.02 -340.10,-72.48"/>
    </edge>
    <edge id=":138_0" function="internal">
        <lane id=":138_0_0" index="0" allow="aircraft" speed="9.00" length="14.45" width="15.00" shape="-612.78,-738.08 -615.98,-736.30 -618.81,-734.13 -621.28,-731.57 -623.42,-728.59"/>
    </edge>
    <edge id=":138_1" function="internal">
        <lane id=":138_1_0" index="0" allow="aircraft" speed="9.00" length="14.61" width="15.00" shape="-612.78,-738.08 -616.17,-736.62 -619.57,-735.39 -623.05,-734.40 -626.65,-733.61"/>
    </edge>
    <edge id=":138_2" function="internal">
        <lane id=":138_2_0" index="0" allow="aircraft" speed="9.00" length="14.36" width="15.00" shape="-612.78,-738.08 -616.18,-736.75 -619.61,-735.93 -623.13,-735.62 -626.78,-735.81"/>
    </edge>
    <edge id=":138_3" function="internal">
        <lane id=":138_3_0" index="0" allow="aircraft" speed="9.00" length="13.85" width="15.00" shape="-612.78,-738.08 -616.13,-736.89 -619.49,-736.48 -622.84,-736.83 -626.20,-737.95"/>
    </edge>
    <edge id=":138_4" function="internal">
        <lane id=":138_4_0" index="0" allow="aircraft" speed="9.00" length="13.85" width="15.00" shape="-626.20,-737.95 -622.84,-736.83 -619.49,-736.48 -616.13,-736.89 -612.78,-738.08"/>
    </edge>
    <edge id=":138_5" function="internal">
        <lane id=":138_5_0" index="0" allow="aircraft" speed="9.00" length="14.36" width="15.00" shape="-626.78,-735.81 -623.13,-735.62 -619.61,-735.93 -616.18,-736.75 -612.78,-738.08"/>
    </edge>
    <edge id=":138_6" function="internal">
        <lane id=":138_6_0" index="0" allow="aircraft" speed="9.00" length="14.61" width="15.00" shape="-626.65,-733.61 -623.05,-734.40 -619.57,-735.39 -616.17,-736.62 -612.78,-738.08"/>
    </edge>
    <edge id=":138_7" function="internal">
        <lane id=":138_7_0" index="0" allow="aircraft" speed="9.00" length="14.45" width="15.00" shape="-623.42,-728.59 -621.28,-731.57 -618.81,-734.13 -615.98,-736.30 -612.78,-738.08"/>
    </edge>
    <edge id=":139_0" function="internal">
        <lane id=":139_0_0" index="0" allow="aircraft" speed="9.00" length="15.08" width="15.00" shape="-585.26,-665.28 -588.64,-663.62 -591.77,-661.51 -594.60,-659.01 -597.06,-656.16"/>
    </edge>
    <edge id=":139_1" function="internal">
        <lane id=":139_1_0" index="0" allow="aircraft" speed="9.00" length="15.37" width="15.00" shape="-585.26,-665.28 -588.83,-663.96 -592.56,-662.86 -596.34,-662.01 -600.10,-661.42"/>
    </edge>
    <edge id=":139_2" function="internal">
        <lane id=":139_2_0" index="0" allow="aircraft" speed="9.00" length="15.00" width="15.00" shape="-585.26,-665.28 -588.82,-664.11 -592.52,-663.44 -596.27,-663.30 -599.99,-663.68"/>
    </edge>
    <edge id=":139_3" function="internal">
        <lane id=":139_3_0" index="0" allow="aircraft" speed="9.00" length="15.00" width="15.00" shape="-599.99,-663.68 -596.27,-663.30 -592.52,-663.44 -588.82,-664.11 -585.26,-665.28"/>
    </edge>
    <edge id=":139_4" function="internal">
        <lane id=":139_4_0" index="0" allow="aircraft" speed="9.00" length="15.37" width="15.00" shape="-600.10,-661.42 -596.34,-662.01 -592.56,-662.86 -588.83,-663.96 -585.26,-665.28"/>
    </edge>
    <edge id=":139_5" function="internal">
        <lane id=":139_5_0" index="0" allow="aircraft" speed="9.00" length="15.08" width="15.00" shape="-597.06,-656.16 -594.60,-659.01 -591.77,-661.51 -588.64,-663.62 -585.26,-665.28"/>
    </edge>
    <edge id=":140_0" function="internal">
        <lane id=":140_0_0" index="0" allow="aircraft" speed="9.00" length="16.56" width="15.00" shape="-559.49,-596.68 -562.95,-594.69 -566.39,-592.13 -569.53,-589.20 -572.09,-586.15"/>
    </edge>
    <edge id=":140_1" function="internal">
        <lane id=":140_1_0" index="0" allow="aircraft" speed="9.00" length="16.82" width="15.00" shape="-559.49,-596.68 -563.24,-595.19 -567.45,-594.01 -571.76,-593.21 -575.78,-592.90"/>
    </edge>
    <edge id=":140_2" function="internal">
        <lane id=":140_2_0" index="0" allow="aircraft" speed="9.00" length="16.28" width="15.00" shape="-559.49,-596.68 -563.19,-595.30 -567.30,-594.45 -571.48,-594.16 -575.41,-594.50"/>
    </edge>
    <edge id=":140_3" function="internal">
        <lane id=":140_3_0" index="0" allow="aircraft" speed="9.00" length="16.28" width="15.00" shape="-575.41,-594.50 -571.48,-594.16 -567.30,-594.45 -563.19,-595.30 -559.49,-596.68"/>
    </edge>
    <edge id=":140_4" function="internal">
        <lane id=":140_4_0" index="0" allow="aircraft" speed="9.00" length="16.82" width="15.00" shape="-575.78,-592.90 -571.76,-593.21 -567.45,-594.01 -563.24,-595.19 -559.49,-596.68"/>
    </edge>
    <edge id=":140_5" function="internal">
        <lane id=":140_5_0" index="0" allow="aircraft" speed="9.00" length="16.56" width="15.00" shape="-572.09,-586.15 -569.53,-589.20 -566.39,-592.13 -562.95,-594.69 -559.49,-596.68"/>
    </edge>
    <edge id=":141_0" function="internal">
        <lane id=":141_0_0" index="0" allow="aircraft" speed="9.00" length="17.79" width="15.00" shape="-533.73,-527.65 -537.79,-526.64 -542.45,-525.89 -547.14,-525.47 -551.32,-525.43"/>
    </edge>
    <edge id=":141_1" function="internal">
        <lane id=":141_1_0" index="0" allow="aircraft" speed="9.00" length="17.36" width="15.00" shape="-533.73,-527.65 -537.75,-526.75 -542.29,-526.31 -546.86,-526.34 -550.94,-526.87"/>
    </edge>
    <edge id=":141_2" function="internal">
        <lane id=":141_2_0" index="0" allow="aircraft" speed="9.00" length="17.36" width="15.00" shape="-550.94,-526.87 -546.86,-526.34 -542.29,-526.31 -537.75,-526.75 -533.73,-527.65"/>
    </edge>
    <edge id=":141_3" function="internal">
        <lane id=":141_3_0" index="0" allow="aircraft" speed="9.00" length="17.79" width="15.00" shape="-551.32,-525.43 -547.14,-525.47 -542.45,-525.89 -537.79,-526.64 -533.73,-527.65"/>
    </edge>
    <edge id=":142_0" function="internal">
        <lane id=":142_0_0" index="0" allow="aircraft" speed="9.00" length="21.62" width="15.00" shape="-507.24,-451.56 -511.82,-450.20 -517.70,-448.85 -523.63,-447.76 -528.37,-447.20"/>
    </edge>
    <edge id=":142_1" function="internal">
        <lane id=":142_1_0" index="0" allow="aircraft" speed="9.00" length="21.62" width="15.00" shape="-528.37,-447.20 -523.63,-447.76 -517.70,-448.85 -511.82,-450.20 -507.24,-451.56"/>
    </edge>
    <edge id=":143_0" function="internal">
        <lane id=":143_0_0" index="0" allow="aircraft" speed="9.00" length="23.26" width="15.00" shape="-481.32,-376.98 -503.19,-369.08"/>
    </edge>
    <edge id=":143_1" function="internal">
        <lane id=":143_1_0" index="0" allow="aircraft" speed="9.00" length="23.19" width="15.00" shape="-481.32,-376.98 -486.11,-375.45 -492.41,-373.61 -498.74,-371.88 -503.62,-370.67"/>
    </edge>
    <edge id=":143_2" function="internal">
        <lane id=":143_2_0" index="0" allow="aircraft" speed="9.00" length="23.22" width="15.00" shape="-481.32,-376.98 -486.15,-375.57 -492.54,-374.04 -498.99,-372.71 -503.96,-371.94"/>
    </edge>
    <edge id=":143_3" function="internal">
        <lane id=":143_3_0" index="0" allow="aircraft" speed="9.00" length="23.22" width="15.00" shape="-503.96,-371.94 -498.99,-372.71 -492.54,-374.04 -486.15,-375.57 -481.32,-376.98"/>
    </edge>
    <edge id=":143_4" function="internal">
        <lane id=":143_4_0" index="0" allow="aircraft" speed="9.00" length="23.19" width="15.00" shape="-503.62,-370.67 -498.74,-371.88 -492.41,-373.61 -486.11,-375.45 -481.32,-376.98"/>
    </edge>
    <edge id=":143_5" function="internal">
        <lane id=":143_5_0" index="0" allow="aircraft" speed="9.00" length="23.26" width="15.00" shape="-503.19,-369.08 -481.32,-376.98"/>
    </edge>
    <edge id=":144_0" function="internal">
        <lane id=":144_0_0" index="0" allow="aircraft" speed="9.00" length="23.21" width="15.00" shape="-454.65,-301.06 -476.71,-293.83"/>
    </edge>
    <edge id=":144_1" function="internal">
        <lane id=":144_1_0" index="0" allow="aircraft" speed="9.00" length="23.19" width="15.00" shape="-454.65,-301.06 -459.46,-299.61 -465.81,-297.91 -472.18,-296.34 -477.10,-295.28"/>
    </edge>
    <edge id=":144_2" function="internal">
        <lane id=":144_2_0" index="0" allow="aircraft" speed="9.00" length="23.35" width="15.00" shape="-454.65,-301.06 -459.54,-299.81 -466.05,-298.62 -472.62,-297.71 -477.65,-297.35"/>
    </edge>
    <edge id=":144_3" function="internal">
        <lane id=":144_3_0" index="0" allow="aircraft" speed="9.00" length="23.22" width="15.00" shape="-454.65,-301.06 -459.53,-299.85 -466.01,-298.74 -472.55,-297.96 -477.57,-297.72"/>
    </edge>
    <edge id=":144_4" function="internal">
        <lane id=":144_4_0" index="0" allow="aircraft" speed="9.00" length="23.22" width="15.00" shape="-477.57,-297.72 -472.55,-297.96 -466.01,-298.74 -459.53,-299.85 -454.65,-301.06"/>
    </edge>
    <edge id=":144_5" function="internal">
        <lane id=":144_5_0" index="0" allow="aircraft" speed="9.00" length="23.35" width="15.00" shape="-477.65,-297.35 -472.62,-297.71 -466.05,-298.62 -459.54,-299.81 -454.65,-301.06"/>
    </edge>
    <edge id=":144_6" function="internal">
        <lane id=":144_6_0" index="0" allow="aircraft" speed="9.00" length="23.19" width="15.00" shape="-477.10,-295.28 -472.18,-296.34 -465.81,-297.91 -459.46,-299.61 -454.65,-301.06"/>
    </edge>
    <edge id=":144_7" function="internal">
        <lane id=":144_7_0" index="0" allow="aircraft" speed="9.00" length="23.21" width="15.00" shape="-476.71,-293.83 -454.65,-301.06"/>
    </edge>
    <edge id=":145_0" function="internal">
        <lane id=":145_0_0" index="0" allow="aircraft" speed="9.00" length="23.21" width="15.00" shape="-425.42,-226.24 -447.51,-219.12"/>
    </edge>
    <edge id=":145_1" function="internal">
        <lane id=":145_1_0" index="0" allow="aircraft" speed="9.00" length="23.23" width="15.00" shape="-425.42,-226.24 -430.26,-224.85 -436.66,-223.34 -443.11,-222.03 -448.09,-221.27"/>
    </edge>
    <edge id=":145_2" function="internal">
        <lane id=":145_2_0" index="0" allow="aircraft" speed="9.00" length="23.20" width="15.00" shape="-425.42,-226.24 -430.29,-225.00 -436.77,-223.87 -443.29,-223.07 -448.31,-222.83"/>
    </edge>
    <edge id=":145_3" function="internal">
        <lane id=":145_3_0" index="0" allow="aircraft" speed="9.00" length="23.20" width="15.00" shape="-448.31,-222.83 -443.29,-223.07 -436.77,-223.87 -430.29,-225.00 -425.42,-226.24"/>
    </edge>
    <edge id=":145_4" function="internal">
        <lane id=":145_4_0" index="0" allow="aircraft" speed="9.00" length="23.23" width="15.00" shape="-448.09,-221.27 -443.11,-222.03 -436.66,-223.34 -430.26,-224.85 -425.42,-226.24"/>
    </edge>
    <edge id=":145_5" function="internal">
        <lane id=":145_5_0" index="0" allow="aircraft" speed="9.00" length="23.21" width="15.00" shape="-447.51,-219.12 -425.42,-226.24"/>
    </edge>
    <edge id=":146_0" function="internal">
        <lane id=":146_0_0" index="0" allow="aircraft" speed="9.00" length="23.31" width="15.00" shape="-397.30,-152.99 -402.16,-151.65 -408.64,-150.34 -415.17,-149.33 -420.20,-148.89"/>
    </edge>
    <edge id=":146_1" function="internal">
        <lane id=":146_1_0" index="0" allow="aircraft" speed="9.00" length="22.89" width="15.00" shape="-397.30,-152.99 -402.12,-151.78 -408.52,-150.80 -414.97,-150.23 -419.94,-150.24"/>
    </edge>
    <edge id=":146_2" function="internal">
        <lane id=":146_2_0" index="0" allow="aircraft" speed="9.00" length="22.89" width="15.00" shape="-419.94,-150.24 -414.97,-150.23 -408.52,-150.80 -402.12,-151.78 -397.30,-152.99"/>
    </edge>
    <edge id=":146_3" function="internal">
        <lane id=":146_3_0" index="0" allow="aircraft" speed="9.00" length="23.31" width="15.00" shape="-420.20,-148.89 -415.17,-149.33 -408.64,-150.34 -402.16,-151.65 -397.30,-152.99"/>
    </edge>
    <edge id=":147_0" function="internal">
        <lane id=":147_0_0" index="0" allow="aircraft" speed="9.00" length="23.25" width="15.00" shape="-363.73,-76.43 -385.68,-68.73"/>
    </edge>
    <edge id=":147_1" function="internal">
        <lane id=":147_1_0" index="0" allow="aircraft" speed="9.00" length="23.01" width="15.00" shape="-363.73,-76.43 -368.57,-75.19 -374.99,-74.12 -381.47,-73.44 -386.46,-73.35"/>
    </edge>
    <edge id=":147_2" function="internal">
        <lane id=":147_2_0" index="0" allow="aircraft" speed="9.00" length="23.01" width="15.00" shape="-386.46,-73.35 -381.47,-73.44 -374.99,-74.12 -368.57,-75.19 -363.73,-76.43"/>
    </edge>
    <edge id=":147_3" function="internal">
        <lane id=":147_3_0" index="0" allow="aircraft" speed="9.00" length="23.25" width="15.00" shape="-385.68,-68.73 -363.73,-76.43"/>
    </edge>
    <edge id=":148_0" function="internal">
        <lane id=":148_0_0" index="0" allow="aircraft" speed="9.00" length="17.86" width="15.00" shape="-301.22,81.27 -300.97,76.59 -299.49,72.61 -296.79,69.34 -292.86,66.78"/>
    </edge>
    <edge id=":148_1" function="internal">
        <lane id=":148_1_0" index="0" allow="aircraft" speed="9.00" length="17.86" width="15.00" shape="-292.86,66.78 -296.79,69.34 -299.49,72.61 -300.97,76.59 -301.22,81.27"/>
    </edge>
    <edge id=":148_2" function="internal">
        <lane id=":148_2_0" index="0" allow="aircraft" speed="9.00" length="19.89" width="15.00" shape="-292.86,66.78 -297.01,68.56 -302.11,70.43 -307.28,72.08 -311.65,73.20"/>
    </edge>
    <edge id=":148_3" function="internal">
        <lane id=":148_3_0" index="0" allow="aircraft" speed="9.00" length="19.46" width="15.00" shape="-292.86,66.78 -297.03,68.29 -302.20,69.46 -307.45,70.10 -311.89,70.07"/>
    </edge>
    <edge id=":148_4" function="internal">
        <lane id=":148_4_0" index="0" allow="aircraft" speed="9.00" length="19.46" width="15.00" shape="-311.89,70.07 -307.45,70.10 -302.20,69.46 -297.03,68.29 -292.86,66.78"/>
    </edge>
    <edge id=":148_5" function="internal">
        <lane id=":148_5_0" index="0" allow="aircraft" speed="9.00" length="19.89" width="15.00" shape="-311.65,73.20 -307.28,72.08 -302.11,70.43 -297.01,68.56 -292.86,66.78"/>
    </edge>
    <edge id=":149_0" function="internal">
        <lane id=":149_0_0" index="0" allow="aircraft" speed="9.00" length="19.05" width="15.00" shape="-262.95,187.29 -262.47,182.24 -260.68,178.09 -257.60,174.84 -253.21,172.49"/>
    </edge>
    <edge id=":149_1" function="internal">
        <lane id=":149_1_0" index="0" allow="aircraft" speed="9.00" length="19.05" width="15.00" shape="-253.21,172.49 -257.60,174.84 -260.68,178.09 -262.47,182.24 -262.95,187.29"/>
    </edge>
    <edge id=":149_2" function="internal">
        <lane id=":149_2_0" index="0" allow="aircraft" speed="9.00" length="21.01" width="15.00" shape="-253.21,172.49 -257.42,174.53 -262.38,177.59 -267.11,180.99 -270.62,184.09"/>
    </edge>
    <edge id=":149_3" function="internal">
        <lane id=":149_3_0" index="0" allow="aircraft" speed="9.00" length="21.52" width="15.00" shape="-253.21,172.49 -273.34,180.09"/>
    </edge>
    <edge id=":149_4" function="internal">
        <lane id=":149_4_0" index="0" allow="aircraft" speed="9.00" length="21.51" width="15.00" shape="-253.21,172.49 -257.77,173.86 -263.62,175.16 -269.53,176.16 -274.27,176.61"/>
    </edge>
    <edge id=":149_5" function="internal">
        <lane id=":149_5_0" index="0" allow="aircraft" speed="9.00" length="21.22" width="15.00" shape="-253.21,172.49 -257.75,173.75 -263.56,174.78 -269.42,175.41 -274.14,175.46"/>
    </edge>
    <edge id=":149_6" function="internal">
        <lane id=":149_6_0" index="0" allow="aircraft" speed="9.00" length="21.22" width="15.00" shape="-274.14,175.46 -269.42,175.41 -263.56,174.78 -257.75,173.75 -253.21,172.49"/>
    </edge>
    <edge id=":149_7" function="internal">
        <lane id=":149_7_0" index="0" allow="aircraft" speed="9.00" length="21.51" width="15.00" shape="-274.27,176.61 -269.53,176.16 -263.62,175.16 -257.77,173.86 -253.21,172.49"/>
    </edge>
    <edge id=":149_8" function="internal">
        <lane id=":149_8_0" index="0" allow="aircraft" speed="9.00" length="21.52" width="15.00" shape="-273.34,180.09 -253.21,172.49"/>
    </edge>
    <edge id=":149_9" function="internal">
        <lane id=":149_9_0" index="0" allow="aircraft" speed="9.00" length="21.01" width="15.00" shape="-270.62,184.09 -267.11,180.99 -262.38,177.59 -257.42,174.53 -253.21,172.49"/>
    </edge>
    <edge id=":150_0" function="internal">
        <lane id=":150_0_0" index="0" allow="aircraft" speed="9.00" length="18.43" width="15.00" shape="-172.64,414.71 -172.20,409.79 -170.47,405.80 -167.43,402.75 -163.09,400.61"/>
    </edge>
    <edge id=":150_1" function="internal">
        <lane id=":150_1_0" index="0" allow="aircraft" speed="9.00" length="18.43" width="15.00" shape="-163.09,400.61 -167.43,402.75 -170.47,405.80 -172.20,409.79 -172.64,414.71"/>
    </edge>
    <edge id=":150_2" function="internal">
        <lane id=":150_2_0" index="0" allow="aircraft" speed="9.00" length="21.02" width="15.00" shape="-163.09,400.61 -183.17,406.82"/>
    </edge>
    <edge id=":150_3" function="internal">
        <lane id=":150_3_0" index="0" allow="aircraft" speed="9.00" length="21.03" width="15.00" shape="-163.09,400.61 -183.13,406.98"/>
    </edge>
    <edge id=":150_4" function="internal">
        <lane id=":150_4_0" index="0" allow="aircraft" speed="9.00" length="20.83" width="15.00" shape="-163.09,400.61 -167.61,401.72 -173.30,402.58 -179.04,403.06 -183.70,403.03"/>
    </edge>
    <edge id=":150_5" function="internal">
        <lane id=":150_5_0" index="0" allow="aircraft" speed="9.00" length="20.11" width="15.00" shape="-163.09,400.61 -167.53,401.48 -173.05,401.72 -178.56,401.34 -182.98,400.37"/>
    </edge>
    <edge id=":150_6" function="internal">
        <lane id=":150_6_0" index="0" allow="aircraft" speed="9.00" length="18.60" width="15.00" shape="-163.09,400.61 -167.87,401.56 -172.25,401.08 -176.23,399.16 -179.79,395.80"/>
    </edge>
    <edge id=":150_7" function="internal">
        <lane id=":150_7_0" index="0" allow="aircraft" speed="9.00" length="18.60" width="15.00" shape="-179.79,395.80 -176.23,399.16 -172.25,401.08 -167.87,401.56 -163.09,400.61"/>
    </edge>
    <edge id=":150_8" function="internal">
        <lane id=":150_8_0" index="0" allow="aircraft" speed="9.00" length="20.11" width="15.00" shape="-182.98,400.37 -178.56,401.34 -173.05,401.72 -167.53,401.48 -163.09,400.61"/>
    </edge>
    <edge id=":150_9" function="internal">
        <lane id=":150_9_0" index="0" allow="aircraft" speed="9.00" length="20.83" width="15.00" shape="-183.70,403.03 -179.04,403.06 -173.30,402.58 -167.61,401.72 -163.09,400.61"/>
    </edge>
    <edge id=":150_10" function="internal">
        <lane id=":150_10_0" index="0" allow="aircraft" speed="9.00" length="21.02" width="15.00" shape="-183.17,406.82 -163.09,400.61"/>
    </edge>
    <edge id=":150_11" function="internal">
        <lane id=":150_11_0" index="0" allow="aircraft" speed="9.00" length="21.03" width="15.00" shape="-183.13,406.98 -163.09,400.61"/>
    </edge>
    <edge id=":151_0" function="internal">
        <lane id=":151_0_0" index="0" allow="aircraft" speed="9.00" length="19.46" width="15.00" shape="-140.54,500.65 -140.30,495.47 -138.64,491.21 -135.53,487.87 -131.00,485.46"/>
    </edge>
    <edge id=":151_1" function="internal">
        <lane id=":151_1_0" index="0" allow="aircraft" speed="9.00" length="19.46" width="15.00" shape="-131.00,485.46 -135.53,487.87 -138.64,491.21 -140.30,495.47 -140.54,500.65"/>
    </edge>
    <edge id=":151_2" function="internal">
        <lane id=":151_2_0" index="0" allow="aircraft" speed="9.00" length="22.40" width="15.00" shape="-131.00,485.46 -152.00,493.24"/>
    </edge>
    <edge id=":151_3" function="internal">
        <lane id=":151_3_0" index="0" allow="aircraft" speed="9.00" length="22.32" width="15.00" shape="-131.00,485.46 -135.63,487.05 -141.60,488.93 -147.61,490.71 -152.34,491.98"/>
    </edge>
    <edge id=":151_4" function="internal">
        <lane id=":151_4_0" index="0" allow="aircraft" speed="9.00" length="22.43" width="15.00" shape="-131.00,485.46 -135.72,486.80 -141.90,488.06 -148.14,488.99 -153.04,489.35"/>
    </edge>
    <edge id=":151_5" function="internal">
        <lane id=":151_5_0" index="0" allow="aircraft" speed="9.00" length="22.43" width="15.00" shape="-153.04,489.35 -148.14,488.99 -141.90,488.06 -135.72,486.80 -131.00,485.46"/>
    </edge>
    <edge id=":151_6" function="internal">
        <lane id=":151_6_0" index="0" allow="aircraft" speed="9.00" length="22.32" width="15.00" shape="-152.34,491.98 -147.61,490.71 -141.60,488.93 -135.63,487.05 -131.00,485.46"/>
    </edge>
    <edge id=":151_7" function="internal">
        <lane id=":151_7_0" index="0" allow="aircraft" speed="9.00" length="22.40" width="15.00" shape="-152.00,493.24 -131.00,485.46"/>
    </edge>
    <edge id=":152_0" function="internal">
        <lane id=":152_0_0" index="0" allow="aircraft" speed="9.00" length="19.56" width="15.00" shape="-108.39,586.81 -108.53,581.55 -107.06,577.27 -103.98,573.96 -99.28,571.62"/>
    </edge>
    <edge id=":152_1" function="internal">
        <lane id=":152_1_0" index="0" allow="aircraft" speed="9.00" length="19.56" width="15.00" shape="-99.28,571.62 -103.98,573.96 -107.06,577.27 -108.53,581.55 -108.39,586.81"/>
    </edge>
    <edge id=":152_2" function="internal">
        <lane id=":152_2_0" index="0" allow="aircraft" speed="9.00" length="23.30" width="15.00" shape="-99.28,571.62 -104.04,573.30 -110.24,575.57 -116.41,577.93 -121.08,579.83"/>
    </edge>
    <edge id=":152_3" function="internal">
        <lane id=":152_3_0" index="0" allow="aircraft" speed="9.00" length="23.21" width="15.00" shape="-99.28,571.62 -121.38,578.73"/>
    </edge>
    <edge id=":152_4" function="internal">
        <lane id=":152_4_0" index="0" allow="aircraft" speed="9.00" length="23.34" width="15.00" shape="-99.28,571.62 -104.17,572.88 -110.68,574.09 -117.24,575.01 -122.27,575.38"/>
    </edge>
    <edge id=":152_5" function="internal">
        <lane id=":152_5_0" index="0" allow="aircraft" speed="9.00" length="23.34" width="15.00" shape="-122.27,575.38 -117.24,575.01 -110.68,574.09 -104.17,572.88 -99.28,571.62"/>
    </edge>
    <edge id=":152_6" function="internal">
        <lane id=":152_6_0" index="0" allow="aircraft" speed="9.00" length="23.21" width="15.00" shape="-121.38,578.73 -99.28,571.62"/>
    </edge>
    <edge id=":152_7" function="internal">
        <lane id=":152_7_0" index="0" allow="aircraft" speed="9.00" length="23.30" width="15.00" shape="-121.08,579.83 -116.41,577.93 -110.24,575.57 -104.04,573.30 -99.28,571.62"/>
    </edge>
    <edge id=":153_0" function="internal">
        <lane id=":153_0_0" index="0" allow="aircraft" speed="9.00" length="19.94" width="15.00" shape="-72.58,674.58 -72.19,669.28 -70.39,664.93 -67.18,661.52 -62.57,659.06"/>
    </edge>
    <edge id=":153_1" function="internal">
        <lane id=":153_1_0" index="0" allow="aircraft" speed="9.00" length="19.94" width="15.00" shape="-62.57,659.06 -67.18,661.52 -70.39,664.93 -72.19,669.28 -72.58,674.58"/>
    </edge>
    <edge id=":153_2" function="internal">
        <lane id=":153_2_0" index="0" allow="aircraft" speed="9.00" length="22.69" width="15.00" shape="-62.57,659.06 -83.96,666.61"/>
    </edge>
    <edge id=":153_3" function="internal">
        <lane id=":153_3_0" index="0" allow="aircraft" speed="9.00" length="22.66" width="15.00" shape="-62.57,659.06 -67.29,660.53 -73.48,662.09 -79.72,663.42 -84.61,664.19"/>
    </edge>
    <edge id=":153_4" function="internal">
        <lane id=":153_4_0" index="0" allow="aircraft" speed="9.00" length="22.72" width="15.00" shape="-62.57,659.06 -67.32,660.45 -73.57,661.83 -79.89,662.91 -84.82,663.41"/>
    </edge>
    <edge id=":153_5" function="internal">
        <lane id=":153_5_0" index="0" allow="aircraft" speed="9.00" length="22.72" width="15.00" shape="-84.82,663.41 -79.89,662.91 -73.57,661.83 -67.32,660.45 -62.57,659.06"/>
    </edge>
    <edge id=":153_6" function="internal">
        <lane id=":153_6_0" index="0" allow="aircraft" speed="9.00" length="22.66" width="15.00" shape="-84.61,664.19 -79.72,663.42 -73.48,662.09 -67.29,660.53 -62.57,659.06"/>
    </edge>
    <edge id=":153_7" function="internal">
        <lane id=":153_7_0" index="0" allow="aircraft" speed="9.00" length="22.69" width="15.00" shape="-83.96,666.61 -62.57,659.06"/>
    </edge>
    <edge id=":154_0" function="internal">
        <lane id=":154_0_0" index="0" allow="aircraft" speed="9.00" length="19.82" width="15.00" shape="-40.42,757.79 -40.45,752.49 -38.91,748.13 -35.79,744.73 -31.11,742.29"/>
    </edge>
    <edge id=":154_1" function="internal">
        <lane id=":154_1_0" index="0" allow="aircraft" speed="9.00" length="19.82" width="15.00" shape="-31.11,742.29 -35.79,744.73 -38.91,748.13 -40.45,752.49 -40.42,757.79"/>
    </edge>
    <edge id=":154_2" function="internal">
        <lane id=":154_2_0" index="0" allow="aircraft" speed="9.00" length="23.25" width="15.00" shape="-31.11,742.29 -53.04,750.00"/>
    </edge>
    <edge id=":154_3" function="internal">
        <lane id=":154_3_0" index="0" allow="aircraft" speed="9.00" length="23.22" width="15.00" shape="-31.11,742.29 -35.93,743.73 -42.32,745.29 -48.76,746.63 -53.74,747.40"/>
    </edge>
    <edge id=":154_4" function="internal">
        <lane id=":154_4_0" index="0" allow="aircraft" speed="9.00" length="23.22" width="15.00" shape="-53.74,747.40 -48.76,746.63 -42.32,745.29 -35.93,743.73 -31.11,742.29"/>
    </edge>
    <edge id=":154_5" function="internal">
        <lane id=":154_5_0" index="0" allow="aircraft" speed="9.00" length="23.25" width="15.00" shape="-53.04,750.00 -31.11,742.29"/>
    </edge>
    <edge id=":155_0" function="internal">
        <lane id=":155_0_0" index="0" allow="aircraft" speed="9.00" length="19.38" width="15.00" shape="-9.23,844.94 -9.32,839.70 -7.80,835.50 -4.66,832.33 0.09,830.20"/>
    </edge>
    <edge id=":155_1" function="internal">
        <lane id=":155_1_0" index="0" allow="aircraft" speed="9.00" length="19.38" width="15.00" shape="0.09,830.20 -4.66,832.33 -7.80,835.50 -9.32,839.70 -9.23,844.94"/>
    </edge>
    <edge id=":155_2" function="internal">
        <lane id=":155_2_0" index="0" allow="aircraft" speed="9.00" length="23.26" width="15.00" shape="0.09,830.20 -4.71,831.72 -10.94,833.86 -17.14,836.10 -21.84,837.92"/>
    </edge>
    <edge id=":155_3" function="internal">
        <lane id=":155_3_0" index="0" allow="aircraft" speed="9.00" length="23.20" width="15.00" shape="0.09,830.20 -4.78,831.47 -11.16,833.07 -17.50,834.77 -22.25,836.39"/>
    </edge>
    <edge id=":155_4" function="internal">
        <lane id=":155_4_0" index="0" allow="aircraft" speed="9.00" length="23.25" width="15.00" shape="0.09,830.20 -4.80,831.41 -11.24,832.76 -17.72,833.95 -22.71,834.68"/>
    </edge>
    <edge id=":155_5" function="internal">
        <lane id=":155_5_0" index="0" allow="aircraft" speed="9.00" length="22.88" width="15.00" shape="0.09,830.20 -4.79,831.15 -11.22,831.84 -17.68,832.14 -22.65,831.95"/>
    </edge>
    <edge id=":155_6" function="internal">
        <lane id=":155_6_0" index="0" allow="aircraft" speed="9.00" length="22.88" width="15.00" shape="-22.65,831.95 -17.68,832.14 -11.22,831.84 -4.79,831.15 0.09,830.20"/>
    </edge>
    <edge id=":155_7" function="internal">
        <lane id=":155_7_0" index="0" allow="aircraft" speed="9.00" length="23.25" width="15.00" shape="-22.71,834.68 -17.72,833.95 -11.24,832.76 -4.80,831.41 0.09,830.20"/>
    </edge>
    <edge id=":155_8" function="internal">
        <lane id=":155_8_0" index="0" allow="aircraft" speed="9.00" length="23.20" width="15.00" shape="-22.25,836.39 -17.50,834.77 -11.16,833.07 -4.78,831.47 0.09,830.20"/>
    </edge>
    <edge id=":155_9" function="internal">
        <lane id=":155_9_0" index="0" allow="aircraft" speed="9.00" length="23.26" width="15.00" shape="-21.84,837.92 -17.14,836.10 -10.94,833.86 -4.71,831.72 0.09,830.20"/>
    </edge>
    <edge id=":156_0" function="internal">
        <lane id=":156_0_0" index="0" allow="aircraft" speed="9.00" length="23.20" width="15.00" shape="32.54,916.61 27.68,917.93 21.30,919.53 14.96,921.24 10.21,922.86"/>
    </edge>
    <edge id=":156_1" function="internal">
        <lane id=":156_1_0" index="0" allow="aircraft" speed="9.00" length="23.20" width="15.00" shape="10.21,922.86 14.96,921.24 21.30,919.53 27.68,917.93 32.54,916.61"/>
    </edge>
    <edge id=":91_0" function="internal">
        <lane id=":91_0_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="644.79,1356.93 636.27,1335.21"/>
    </edge>
    <edge id=":91_1" function="internal">
        <lane id=":91_1_0" index="0" allow="aircraft" speed="34.13" length="23.29" width="15.00" shape="644.79,1356.93 643.36,1352.10 641.99,1345.63 640.97,1339.11 640.58,1334.08"/>
    </edge>
    <edge id=":91_2" function="internal">
        <lane id=":91_2_0" index="0" allow="aircraft" speed="32.28" length="23.22" width="15.00" shape="644.79,1356.93 643.38,1352.10 642.05,1345.66 641.08,1339.14 640.75,1334.13"/>
    </edge>
    <edge id=":91_3" function="internal">
        <lane id=":91_3_0" index="0" allow="aircraft" speed="29.18" length="23.08" width="15.00" shape="644.79,1356.93 643.41,1352.12 642.17,1345.70 641.32,1339.22 641.10,1334.22"/>
    </edge>
    <edge id=":91_4" function="internal">
        <lane id=":91_4_0" index="0" allow="aircraft" speed="28.34" length="23.03" width="15.00" shape="644.79,1356.93 643.42,1352.12 642.21,1345.72 641.40,1339.25 641.22,1334.25"/>
    </edge>
    <edge id=":91_5" function="internal">
        <lane id=":91_5_0" index="0" allow="aircraft" speed="26.00" length="22.88" width="15.00" shape="644.79,1356.93 643.46,1352.14 642.35,1345.76 641.66,1339.33 641.62,1334.36"/>
    </edge>
    <edge id=":91_6" function="internal">
        <lane id=":91_6_0" index="0" allow="aircraft" speed="25.20" length="22.88" width="45.00" shape="641.62,1334.36 641.66,1339.33 642.35,1345.76 643.46,1352.14 644.79,1356.93"/>
    </edge>
    <edge id=":91_7" function="internal">
        <lane id=":91_7_0" index="0" allow="aircraft" speed="5.92" length="6.31" width="45.00" shape="641.62,1334.36 640.80,1335.49 639.13,1336.09 637.36,1336.04 636.27,1335.21"/>
    </edge>
    <edge id=":91_8" function="internal">
        <lane id=":91_8_0" index="0" allow="aircraft" speed="5.14" length="11.92" width="15.00" shape="641.62,1334.36 641.14,1338.73 640.81,1340.15 640.62,1338.59 640.58,1334.08"/>
    </edge>
    <edge id=":91_9" function="internal">
        <lane id=":91_9_0" index="0" allow="aircraft" speed="5.14" length="11.89" width="15.00" shape="641.62,1334.36 641.16,1338.74 640.86,1340.16 640.72,1338.62 640.75,1334.13"/>
    </edge>
    <edge id=":91_10" function="internal">
        <lane id=":91_10_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="641.62,1334.36 641.62,1334.36"/>
    </edge>
    <edge id=":91_11" function="internal">
        <lane id=":91_11_0" index="0" allow="aircraft" speed="5.14" length="11.82" width="15.00" shape="641.62,1334.36 641.18,1338.74 640.95,1340.18 640.92,1338.67 641.10,1334.22"/>
    </edge>
    <edge id=":91_12" function="internal">
        <lane id=":91_12_0" index="0" allow="aircraft" speed="5.14" length="11.81" width="15.00" shape="641.62,1334.36 641.18,1338.74 640.97,1340.19 640.99,1338.69 641.22,1334.25"/>
    </edge>
    <edge id=":91_13" function="internal">
        <lane id=":91_13_0" index="0" allow="aircraft" speed="5.14" length="11.85" width="15.00" shape="641.10,1334.22 640.90,1338.67 640.85,1340.15 640.96,1338.68 641.22,1334.25"/>
    </edge>
    <edge id=":91_14" function="internal">
        <lane id=":91_14_0" index="0" allow="aircraft" speed="5.14" length="11.82" width="15.00" shape="641.10,1334.22 640.92,1338.67 640.95,1340.18 641.18,1338.74 641.62,1334.36"/>
    </edge>
    <edge id=":91_15" function="internal">
        <lane id=":91_15_0" index="0" allow="aircraft" speed="28.46" length="23.08" width="45.00" shape="641.10,1334.22 641.32,1339.22 642.17,1345.70 643.41,1352.12 644.79,1356.93"/>
    </edge>
    <edge id=":91_16" function="internal">
        <lane id=":91_16_0" index="0" allow="aircraft" speed="5.79" length="5.76" width="45.00" shape="641.10,1334.22 640.40,1335.29 638.88,1335.91 637.27,1335.93 636.27,1335.21"/>
    </edge>
    <edge id=":91_17" function="internal">
        <lane id=":91_17_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="641.10,1334.22 641.10,1334.22"/>
    </edge>
    <edge id=":91_18" function="internal">
        <lane id=":91_18_0" index="0" allow="aircraft" speed="5.14" length="11.94" width="15.00" shape="641.10,1334.22 640.86,1338.66 640.69,1340.11 640.59,1338.59 640.58,1334.08"/>
    </edge>
    <edge id=":91_19" function="internal">
        <lane id=":91_19_0" index="0" allow="aircraft" speed="5.14" length="11.91" width="15.00" shape="641.10,1334.22 640.87,1338.66 640.73,1340.12 640.69,1338.61 640.75,1334.13"/>
    </edge>
    <edge id=":91_20" function="internal">
        <lane id=":91_20_0" index="0" allow="aircraft" speed="5.14" length="11.81" width="15.00" shape="641.22,1334.25 640.99,1338.69 640.97,1340.19 641.18,1338.74 641.62,1334.36"/>
    </edge>
    <edge id=":91_21" function="internal">
        <lane id=":91_21_0" index="0" allow="aircraft" speed="27.61" length="23.03" width="45.00" shape="641.22,1334.25 641.40,1339.25 642.21,1345.72 643.42,1352.12 644.79,1356.93"/>
    </edge>
    <edge id=":91_22" function="internal">
        <lane id=":91_22_0" index="0" allow="aircraft" speed="5.82" length="5.89" width="45.00" shape="641.22,1334.25 640.49,1335.33 638.94,1335.95 637.29,1335.95 636.27,1335.21"/>
    </edge>
    <edge id=":91_23" function="internal">
        <lane id=":91_23_0" index="0" allow="aircraft" speed="5.14" length="11.93" width="15.00" shape="641.22,1334.25 640.92,1338.67 640.71,1340.12 640.60,1338.59 640.58,1334.08"/>
    </edge>
    <edge id=":91_24" function="internal">
        <lane id=":91_24_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="641.22,1334.25 641.22,1334.25"/>
    </edge>
    <edge id=":91_25" function="internal">
        <lane id=":91_25_0" index="0" allow="aircraft" speed="5.14" length="11.90" width="15.00" shape="641.22,1334.25 640.93,1338.68 640.76,1340.13 640.69,1338.61 640.75,1334.13"/>
    </edge>
    <edge id=":91_26" function="internal">
        <lane id=":91_26_0" index="0" allow="aircraft" speed="5.14" length="11.85" width="15.00" shape="641.22,1334.25 640.96,1338.68 640.85,1340.15 640.90,1338.67 641.10,1334.22"/>
    </edge>
    <edge id=":91_27" function="internal">
        <lane id=":91_27_0" index="0" allow="aircraft" speed="5.14" length="11.97" width="15.00" shape="640.58,1334.08 640.57,1338.58 640.60,1340.09 640.65,1338.60 640.75,1334.13"/>
    </edge>
    <edge id=":91_28" function="internal">
        <lane id=":91_28_0" index="0" allow="aircraft" speed="5.14" length="11.94" width="15.00" shape="640.58,1334.08 640.59,1338.59 640.69,1340.11 640.86,1338.66 641.10,1334.22"/>
    </edge>
    <edge id=":91_29" function="internal">
        <lane id=":91_29_0" index="0" allow="aircraft" speed="5.14" length="11.93" width="15.00" shape="640.58,1334.08 640.60,1338.59 640.71,1340.12 640.92,1338.67 641.22,1334.25"/>
    </edge>
    <edge id=":91_30" function="internal">
        <lane id=":91_30_0" index="0" allow="aircraft" speed="5.14" length="11.92" width="15.00" shape="640.58,1334.08 640.62,1338.59 640.81,1340.15 641.14,1338.73 641.62,1334.36"/>
    </edge>
    <edge id=":91_31" function="internal">
        <lane id=":91_31_0" index="0" allow="aircraft" speed="33.52" length="23.29" width="45.00" shape="640.58,1334.08 640.97,1339.11 641.99,1345.63 643.36,1352.10 644.79,1356.93"/>
    </edge>
    <edge id=":91_32" function="internal">
        <lane id=":91_32_0" index="0" allow="aircraft" speed="5.66" length="5.21" width="45.00" shape="640.58,1334.08 639.98,1335.08 638.62,1335.72 637.17,1335.82 636.27,1335.21"/>
    </edge>
    <edge id=":91_33" function="internal">
        <lane id=":91_33_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="640.58,1334.08 640.58,1334.08"/>
    </edge>
    <edge id=":91_34" function="internal">
        <lane id=":91_34_0" index="0" allow="aircraft" speed="5.14" length="11.91" width="15.00" shape="640.75,1334.13 640.69,1338.61 640.73,1340.12 640.87,1338.66 641.10,1334.22"/>
    </edge>
    <edge id=":91_35" function="internal">
        <lane id=":91_35_0" index="0" allow="aircraft" speed="5.14" length="11.90" width="15.00" shape="640.75,1334.13 640.69,1338.61 640.76,1340.13 640.93,1338.68 641.22,1334.25"/>
    </edge>
    <edge id=":91_36" function="internal">
        <lane id=":91_36_0" index="0" allow="aircraft" speed="5.14" length="11.89" width="15.00" shape="640.75,1334.13 640.72,1338.62 640.86,1340.16 641.16,1338.74 641.62,1334.36"/>
    </edge>
    <edge id=":91_37" function="internal">
        <lane id=":91_37_0" index="0" allow="aircraft" speed="31.63" length="23.22" width="45.00" shape="640.75,1334.13 641.08,1339.14 642.05,1345.66 643.38,1352.10 644.79,1356.93"/>
    </edge>
    <edge id=":91_38" function="internal">
        <lane id=":91_38_0" index="0" allow="aircraft" speed="5.70" length="5.39" width="45.00" shape="640.75,1334.13 640.11,1335.14 638.71,1335.78 637.20,1335.86 636.27,1335.21"/>
    </edge>
    <edge id=":91_39" function="internal">
        <lane id=":91_39_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="640.75,1334.13 640.75,1334.13"/>
    </edge>
    <edge id=":91_40" function="internal">
        <lane id=":91_40_0" index="0" allow="aircraft" speed="5.14" length="11.97" width="15.00" shape="640.75,1334.13 640.65,1338.60 640.60,1340.09 640.57,1338.58 640.58,1334.08"/>
    </edge>
    <edge id=":91_41" function="internal">
        <lane id=":91_41_0" index="0" allow="aircraft" speed="9.47" length="12.65" width="15.00" shape="636.27,1335.21 638.13,1339.21 639.48,1340.36 640.29,1338.65 640.58,1334.08"/>
    </edge>
    <edge id=":91_42" function="internal">
        <lane id=":91_42_0" index="0" allow="aircraft" speed="9.48" length="12.68" width="15.00" shape="636.27,1335.21 638.15,1339.21 639.52,1340.37 640.38,1338.67 640.75,1334.13"/>
    </edge>
    <edge id=":91_43" function="internal">
        <lane id=":91_43_0" index="0" allow="aircraft" speed="9.51" length="12.76" width="15.00" shape="636.27,1335.21 638.17,1339.22 639.61,1340.39 640.59,1338.73 641.10,1334.22"/>
    </edge>
    <edge id=":91_44" function="internal">
        <lane id=":91_44_0" index="0" allow="aircraft" speed="9.52" length="12.79" width="15.00" shape="636.27,1335.21 638.18,1339.22 639.64,1340.40 640.65,1338.74 641.22,1334.25"/>
    </edge>
    <edge id=":91_45" function="internal">
        <lane id=":91_45_0" index="0" allow="aircraft" speed="9.55" length="12.90" width="15.00" shape="636.27,1335.21 638.20,1339.23 639.74,1340.43 640.88,1338.80 641.62,1334.36"/>
    </edge>
    <edge id=":91_46" function="internal">
        <lane id=":91_46_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="636.27,1335.21 644.79,1356.93"/>
    </edge>
    <edge id=":92_0" function="internal">
        <lane id=":92_0_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-425.75,-1371.07 -434.27,-1392.79"/>
    </edge>
    <edge id=":92_1" function="internal">
        <lane id=":92_1_0" index="0" allow="aircraft" speed="10.52" length="14.87" width="15.00" shape="-425.75,-1371.07 -425.86,-1374.52 -424.17,-1378.08 -421.35,-1380.87 -418.03,-1382.01"/>
    </edge>
    <edge id=":92_2" function="internal">
        <lane id=":92_2_0" index="0" allow="aircraft" speed="10.20" length="13.69" width="15.00" shape="-425.75,-1371.07 -425.78,-1374.24 -424.11,-1377.49 -421.40,-1379.96 -418.32,-1380.78"/>
    </edge>
    <edge id=":92_3" function="internal">
        <lane id=":92_3_0" index="0" allow="aircraft" speed="9.69" length="11.53" width="15.00" shape="-425.75,-1371.07 -425.66,-1373.71 -424.01,-1376.37 -421.52,-1378.26 -418.90,-1378.57"/>
    </edge>
    <edge id=":92_4" function="internal">
        <lane id=":92_4_0" index="0" allow="aircraft" speed="9.67" length="11.43" width="15.00" shape="-425.75,-1371.07 -425.65,-1373.68 -424.00,-1376.31 -421.52,-1378.17 -418.93,-1378.47"/>
    </edge>
    <edge id=":92_5" function="internal">
        <lane id=":92_5_0" index="0" allow="aircraft" speed="9.19" length="9.06" width="15.00" shape="-425.75,-1371.07 -425.51,-1373.05 -423.89,-1374.92 -421.65,-1376.10 -419.60,-1375.97"/>
    </edge>
    <edge id=":92_6" function="internal">
        <lane id=":92_6_0" index="0" allow="aircraft" speed="8.93" length="7.52" width="15.00" shape="-425.75,-1371.07 -425.52,-1372.71 -424.11,-1374.26 -422.22,-1375.19 -420.57,-1374.97"/>
    </edge>
    <edge id=":92_7" function="internal">
        <lane id=":92_7_0" index="0" allow="aircraft" speed="7.23" length="13.33" width="45.00" shape="-420.57,-1374.97 -424.43,-1377.34 -426.58,-1377.48 -427.02,-1375.38 -425.75,-1371.07"/>
    </edge>
    <edge id=":92_8" function="internal">
        <lane id=":92_8_0" index="0" allow="aircraft" speed="20.85" length="22.61" width="45.00" shape="-420.57,-1374.97 -424.15,-1378.35 -428.24,-1383.25 -431.92,-1388.46 -434.27,-1392.79"/>
    </edge>
    <edge id=":92_9" function="internal">
        <lane id=":92_9_0" index="0" allow="aircraft" speed="5.14" length="13.91" width="15.00" shape="-420.57,-1374.97 -423.95,-1378.02 -424.65,-1380.21 -422.68,-1381.54 -418.03,-1382.01"/>
    </edge>
    <edge id=":92_10" function="internal">
        <lane id=":92_10_0" index="0" allow="aircraft" speed="5.14" length="13.25" width="15.00" shape="-420.57,-1374.97 -423.97,-1377.94 -424.73,-1379.90 -422.84,-1380.85 -418.32,-1380.78"/>
    </edge>
    <edge id=":92_11" function="internal">
        <lane id=":92_11_0" index="0" allow="aircraft" speed="5.14" length="4.65" width="15.00" shape="-420.57,-1374.97 -420.93,-1375.92 -420.61,-1377.21 -419.85,-1378.28 -418.90,-1378.57"/>
    </edge>
    <edge id=":92_12" function="internal">
        <lane id=":92_12_0" index="0" allow="aircraft" speed="5.14" length="4.52" width="15.00" shape="-420.57,-1374.97 -420.92,-1375.90 -420.60,-1377.15 -419.85,-1378.19 -418.93,-1378.47"/>
    </edge>
    <edge id=":92_13" function="internal">
        <lane id=":92_13_0" index="0" allow="aircraft" speed="4.89" length="1.64" width="15.00" shape="-420.57,-1374.97 -420.63,-1375.28 -420.37,-1375.66 -419.97,-1375.95 -419.60,-1375.97"/>
    </edge>
    <edge id=":92_14" function="internal">
        <lane id=":92_14_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-420.57,-1374.97 -420.57,-1374.97"/>
    </edge>
    <edge id=":92_15" function="internal">
        <lane id=":92_15_0" index="0" allow="aircraft" speed="5.14" length="11.95" width="15.00" shape="-419.60,-1375.97 -423.56,-1378.14 -425.05,-1378.70 -424.05,-1377.64 -420.57,-1374.97"/>
    </edge>
    <edge id=":92_16" function="internal">
        <lane id=":92_16_0" index="0" allow="aircraft" speed="7.47" length="14.07" width="45.00" shape="-419.60,-1375.97 -423.89,-1377.90 -426.34,-1377.72 -426.96,-1375.45 -425.75,-1371.07"/>
    </edge>
    <edge id=":92_17" function="internal">
        <lane id=":92_17_0" index="0" allow="aircraft" speed="17.86" length="22.51" width="45.00" shape="-419.60,-1375.97 -423.47,-1378.99 -427.88,-1383.56 -431.82,-1388.54 -434.27,-1392.79"/>
    </edge>
    <edge id=":92_18" function="internal">
        <lane id=":92_18_0" index="0" allow="aircraft" speed="5.14" length="13.48" width="15.00" shape="-419.60,-1375.97 -423.41,-1378.58 -424.41,-1380.46 -422.62,-1381.60 -418.03,-1382.01"/>
    </edge>
    <edge id=":92_19" function="internal">
        <lane id=":92_19_0" index="0" allow="aircraft" speed="5.14" length="12.88" width="15.00" shape="-419.60,-1375.97 -423.42,-1378.51 -424.48,-1380.15 -422.78,-1380.91 -418.32,-1380.78"/>
    </edge>
    <edge id=":92_20" function="internal">
        <lane id=":92_20_0" index="0" allow="aircraft" speed="5.14" length="3.17" width="15.00" shape="-419.60,-1375.97 -419.94,-1376.60 -419.87,-1377.54 -419.49,-1378.34 -418.90,-1378.57"/>
    </edge>
    <edge id=":92_21" function="internal">
        <lane id=":92_21_0" index="0" allow="aircraft" speed="5.14" length="3.04" width="15.00" shape="-419.60,-1375.97 -419.93,-1376.58 -419.85,-1377.48 -419.49,-1378.25 -418.93,-1378.47"/>
    </edge>
    <edge id=":92_22" function="internal">
        <lane id=":92_22_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-419.60,-1375.97 -419.60,-1375.97"/>
    </edge>
    <edge id=":92_23" function="internal">
        <lane id=":92_23_0" index="0" allow="aircraft" speed="5.14" length="11.60" width="15.00" shape="-418.90,-1378.57 -423.07,-1379.83 -424.46,-1380.23 -423.09,-1379.77 -418.93,-1378.47"/>
    </edge>
    <edge id=":92_24" function="internal">
        <lane id=":92_24_0" index="0" allow="aircraft" speed="5.14" length="12.11" width="15.00" shape="-418.90,-1378.57 -423.11,-1379.67 -424.63,-1379.60 -423.46,-1378.37 -419.60,-1375.97"/>
    </edge>
    <edge id=":92_25" function="internal">
        <lane id=":92_25_0" index="0" allow="aircraft" speed="5.14" length="12.34" width="15.00" shape="-418.90,-1378.57 -423.17,-1379.61 -424.87,-1379.35 -424.00,-1377.81 -420.57,-1374.97"/>
    </edge>
    <edge id=":92_26" function="internal">
        <lane id=":92_26_0" index="0" allow="aircraft" speed="7.91" length="15.06" width="45.00" shape="-418.90,-1378.57 -423.50,-1379.36 -426.17,-1378.38 -426.92,-1375.61 -425.75,-1371.07"/>
    </edge>
    <edge id=":92_27" function="internal">
        <lane id=":92_27_0" index="0" allow="aircraft" speed="14.37" length="21.68" width="45.00" shape="-418.90,-1378.57 -424.03,-1380.72 -428.30,-1383.81 -431.71,-1387.83 -434.27,-1392.79"/>
    </edge>
    <edge id=":92_28" function="internal">
        <lane id=":92_28_0" index="0" allow="aircraft" speed="5.14" length="4.16" width="15.00" shape="-418.90,-1378.57 -419.41,-1379.25 -419.33,-1380.42 -418.82,-1381.52 -418.03,-1382.01"/>
    </edge>
    <edge id=":92_29" function="internal">
        <lane id=":92_29_0" index="0" allow="aircraft" speed="5.11" length="2.69" width="15.00" shape="-418.90,-1378.57 -419.23,-1379.02 -419.17,-1379.79 -418.83,-1380.49 -418.32,-1380.78"/>
    </edge>
    <edge id=":92_30" function="internal">
        <lane id=":92_30_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-418.90,-1378.57 -418.90,-1378.57"/>
    </edge>
    <edge id=":92_31" function="internal">
        <lane id=":92_31_0" index="0" allow="aircraft" speed="5.14" length="12.09" width="15.00" shape="-418.93,-1378.47 -423.13,-1379.61 -424.64,-1379.57 -423.46,-1378.36 -419.60,-1375.97"/>
    </edge>
    <edge id=":92_32" function="internal">
        <lane id=":92_32_0" index="0" allow="aircraft" speed="5.14" length="12.31" width="15.00" shape="-418.93,-1378.47 -423.19,-1379.55 -424.88,-1379.33 -424.01,-1377.80 -420.57,-1374.97"/>
    </edge>
    <edge id=":92_33" function="internal">
        <lane id=":92_33_0" index="0" allow="aircraft" speed="7.89" length="15.01" width="45.00" shape="-418.93,-1378.47 -423.51,-1379.30 -426.18,-1378.35 -426.92,-1375.60 -425.75,-1371.07"/>
    </edge>
    <edge id=":92_34" function="internal">
        <lane id=":92_34_0" index="0" allow="aircraft" speed="14.48" length="21.71" width="45.00" shape="-418.93,-1378.47 -424.05,-1380.66 -428.31,-1383.78 -431.71,-1387.82 -434.27,-1392.79"/>
    </edge>
    <edge id=":92_35" function="internal">
        <lane id=":92_35_0" index="0" allow="aircraft" speed="5.14" length="4.29" width="15.00" shape="-418.93,-1378.47 -419.45,-1379.17 -419.37,-1380.37 -418.85,-1381.50 -418.03,-1382.01"/>
    </edge>
    <edge id=":92_36" function="internal">
        <lane id=":92_36_0" index="0" allow="aircraft" speed="5.14" length="2.82" width="15.00" shape="-418.93,-1378.47 -419.27,-1378.94 -419.21,-1379.74 -418.85,-1380.48 -418.32,-1380.78"/>
    </edge>
    <edge id=":92_37" function="internal">
        <lane id=":92_37_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-418.93,-1378.47 -418.93,-1378.47"/>
    </edge>
    <edge id=":92_38" function="internal">
        <lane id=":92_38_0" index="0" allow="aircraft" speed="5.14" length="0.13" width="15.00" shape="-418.93,-1378.47 -418.95,-1378.49 -418.95,-1378.53 -418.93,-1378.56 -418.90,-1378.57"/>
    </edge>
    <edge id=":92_39" function="internal">
        <lane id=":92_39_0" index="0" allow="aircraft" speed="5.14" length="11.91" width="15.00" shape="-418.32,-1380.78 -422.74,-1381.07 -424.31,-1380.80 -423.03,-1379.97 -418.90,-1378.57"/>
    </edge>
    <edge id=":92_40" function="internal">
        <lane id=":92_40_0" index="0" allow="aircraft" speed="5.14" length="11.93" width="15.00" shape="-418.32,-1380.78 -422.74,-1381.06 -424.32,-1380.78 -423.05,-1379.91 -418.93,-1378.47"/>
    </edge>
    <edge id=":92_41" function="internal">
        <lane id=":92_41_0" index="0" allow="aircraft" speed="5.14" length="12.88" width="15.00" shape="-418.32,-1380.78 -422.78,-1380.91 -424.48,-1380.15 -423.42,-1378.51 -419.60,-1375.97"/>
    </edge>
    <edge id=":92_42" function="internal">
        <lane id=":92_42_0" index="0" allow="aircraft" speed="5.14" length="13.25" width="15.00" shape="-418.32,-1380.78 -422.84,-1380.85 -424.73,-1379.90 -423.97,-1377.94 -420.57,-1374.97"/>
    </edge>
    <edge id=":92_43" function="internal">
        <lane id=":92_43_0" index="0" allow="aircraft" speed="8.42" length="16.27" width="45.00" shape="-418.32,-1380.78 -423.17,-1380.60 -426.02,-1378.93 -426.88,-1375.75 -425.75,-1371.07"/>
    </edge>
    <edge id=":92_44" function="internal">
        <lane id=":92_44_0" index="0" allow="aircraft" speed="12.62" length="21.09" width="45.00" shape="-418.32,-1380.78 -423.70,-1381.96 -428.15,-1384.36 -431.68,-1387.96 -434.27,-1392.79"/>
    </edge>
    <edge id=":92_45" function="internal">
        <lane id=":92_45_0" index="0" allow="aircraft" speed="4.86" length="1.49" width="15.00" shape="-418.32,-1380.78 -418.51,-1380.99 -418.49,-1381.41 -418.31,-1381.82 -418.03,-1382.01"/>
    </edge>
    <edge id=":92_46" function="internal">
        <lane id=":92_46_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-418.32,-1380.78 -418.32,-1380.78"/>
    </edge>
    <edge id=":92_47" function="internal">
        <lane id=":92_47_0" index="0" allow="aircraft" speed="5.14" length="11.93" width="15.00" shape="-418.03,-1382.01 -422.54,-1381.90 -424.09,-1381.66 -422.68,-1381.29 -418.32,-1380.78"/>
    </edge>
    <edge id=":92_48" function="internal">
        <lane id=":92_48_0" index="0" allow="aircraft" speed="5.14" length="12.33" width="15.00" shape="-418.03,-1382.01 -422.58,-1381.76 -424.24,-1381.11 -423.01,-1380.05 -418.90,-1378.57"/>
    </edge>
    <edge id=":92_49" function="internal">
        <lane id=":92_49_0" index="0" allow="aircraft" speed="5.14" length="12.36" width="15.00" shape="-418.03,-1382.01 -422.58,-1381.76 -424.25,-1381.08 -423.03,-1379.99 -418.93,-1378.47"/>
    </edge>
    <edge id=":92_50" function="internal">
        <lane id=":92_50_0" index="0" allow="aircraft" speed="5.14" length="13.48" width="15.00" shape="-418.03,-1382.01 -422.62,-1381.60 -424.41,-1380.46 -423.41,-1378.58 -419.60,-1375.97"/>
    </edge>
    <edge id=":92_51" function="internal">
        <lane id=":92_51_0" index="0" allow="aircraft" speed="5.14" length="13.91" width="15.00" shape="-418.03,-1382.01 -422.68,-1381.54 -424.65,-1380.21 -423.95,-1378.02 -420.57,-1374.97"/>
    </edge>
    <edge id=":92_52" function="internal">
        <lane id=":92_52_0" index="0" allow="aircraft" speed="8.75" length="17.04" width="45.00" shape="-418.03,-1382.01 -423.01,-1381.30 -425.95,-1379.23 -426.86,-1375.82 -425.75,-1371.07"/>
    </edge>
    <edge id=":92_53" function="internal">
        <lane id=":92_53_0" index="0" allow="aircraft" speed="11.81" length="20.33" width="45.00" shape="-418.03,-1382.01 -422.80,-1382.91 -427.60,-1385.35 -431.68,-1388.81 -434.27,-1392.79"/>
    </edge>
    <edge id=":92_54" function="internal">
        <lane id=":92_54_0" index="0" allow="aircraft" speed="5.14" length="0.10" width="15.00" shape="-418.03,-1382.01 -418.03,-1382.01"/>
    </edge>
    <edge id=":92_55" function="internal">
        <lane id=":92_55_0" index="0" allow="aircraft" speed="13.55" length="20.85" width="15.00" shape="-434.27,-1392.79 -431.66,-1388.04 -428.08,-1384.66 -423.54,-1382.65 -418.03,-1382.01"/>
    </edge>
    <edge id=":92_56" function="internal">
        <lane id=":92_56_0" index="0" allow="aircraft" speed="14.16" length="21.09" width="15.00" shape="-434.27,-1392.79 -431.68,-1387.96 -428.15,-1384.36 -423.70,-1381.96 -418.32,-1380.78"/>
    </edge>
    <edge id=":92_57" function="internal">
        <lane id=":92_57_0" index="0" allow="aircraft" speed="15.74" length="21.68" width="15.00" shape="-434.27,-1392.79 -431.71,-1387.83 -428.30,-1383.81 -424.03,-1380.72 -418.90,-1378.57"/>
    </edge>
    <edge id=":92_58" function="internal">
        <lane id=":92_58_0" index="0" allow="aircraft" speed="15.84" length="21.71" width="15.00" shape="-434.27,-1392.79 -431.71,-1387.82 -428.31,-1383.78 -424.05,-1380.66 -418.93,-1378.47"/>
    </edge>
    <edge id=":92_59" function="internal">
        <lane id=":92_59_0" index="0" allow="aircraft" speed="18.98" length="22.51" width="15.00" shape="-434.27,-1392.79 -431.82,-1388.54 -427.88,-1383.56 -423.47,-1378.99 -419.60,-1375.97"/>
    </edge>
    <edge id=":92_60" function="internal">
        <lane id=":92_60_0" index="0" allow="aircraft" speed="21.82" length="22.61" width="15.00" shape="-434.27,-1392.79 -431.92,-1388.46 -428.24,-1383.25 -424.15,-1378.35 -420.57,-1374.97"/>
    </edge>
    <edge id=":92_61" function="internal">
        <lane id=":92_61_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-434.27,-1392.79 -425.75,-1371.07"/>
    </edge>
    <edge id=":96_0" function="internal">
        <lane id=":96_0_0" index="0" allow="aircraft" speed="10.61" length="16.27" width="15.00" shape="655.90,1385.23 653.55,1381.01 650.74,1379.22 647.49,1379.85 643.79,1382.91"/>
    </edge>
    <edge id=":96_1" function="internal">
        <lane id=":96_1_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="655.90,1385.23 647.38,1363.51"/>
    </edge>
    <edge id=":96_2" function="internal">
        <lane id=":96_2_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="647.38,1363.51 655.90,1385.23"/>
    </edge>
    <edge id=":96_3" function="internal">
        <lane id=":96_3_0" index="0" allow="aircraft" speed="14.00" length="20.88" width="15.00" shape="647.38,1363.51 648.75,1368.80 648.61,1373.79 646.96,1378.50 643.79,1382.91"/>
    </edge>
    <edge id=":96_4" function="internal">
        <lane id=":96_4_0" index="0" allow="aircraft" speed="12.44" length="20.88" width="45.00" shape="643.79,1382.91 646.96,1378.50 648.61,1373.79 648.75,1368.80 647.38,1363.51"/>
    </edge>
    <edge id=":96_5" function="internal">
        <lane id=":96_5_0" index="0" allow="aircraft" speed="8.45" length="16.27" width="45.00" shape="643.79,1382.91 647.49,1379.85 650.74,1379.22 653.55,1381.01 655.90,1385.23"/>
    </edge>
    <edge id=":hp1_0" function="internal">
        <lane id=":hp1_0_0" index="0" allow="aircraft" speed="12.86" length="23.11" width="15.00" shape="587.37,1425.35 565.81,1433.65"/>
    </edge>
    <edge id=":hp1_1" function="internal">
        <lane id=":hp1_1_0" index="0" allow="aircraft" speed="12.86" length="23.11" width="15.00" shape="565.81,1433.65 587.37,1425.35"/>
    </edge>
    <edge id=":hp10_0" function="internal">
        <lane id=":hp10_0_0" index="0" allow="aircraft" speed="5.14" length="23.81" width="15.00" shape="-342.93,-1437.11 -366.73,-1436.35"/>
    </edge>
    <edge id=":hp10_1" function="internal">
        <lane id=":hp10_1_0" index="0" allow="aircraft" speed="5.14" length="23.81" width="15.00" shape="-366.73,-1436.35 -342.93,-1437.11"/>
    </edge>
    <edge id=":hp11_0" function="internal">
        <lane id=":hp11_0_0" index="0" allow="aircraft" speed="5.14" length="23.37" width="15.00" shape="-356.13,-1472.03 -377.78,-1463.23"/>
    </edge>
    <edge id=":hp11_1" function="internal">
        <lane id=":hp11_1_0" index="0" allow="aircraft" speed="5.14" length="23.37" width="15.00" shape="-377.78,-1463.23 -356.13,-1472.03"/>
    </edge>
    <edge id=":hp12_0" function="internal">
        <lane id=":hp12_0_0" index="0" allow="aircraft" speed="5.14" length="23.25" width="15.00" shape="-369.19,-1503.37 -386.83,-1488.23"/>
    </edge>
    <edge id=":hp12_1" function="internal">
        <lane id=":hp12_1_0" index="0" allow="aircraft" speed="5.14" length="23.25" width="15.00" shape="-386.83,-1488.23 -369.19,-1503.37"/>
    </edge>
    <edge id=":hp13_0" function="internal">
        <lane id=":hp13_0_0" index="0" allow="aircraft" speed="5.14" length="23.27" width="15.00" shape="-368.69,-1502.23 -386.51,-1487.27"/>
    </edge>
    <edge id=":hp13_1" function="internal">
        <lane id=":hp13_1_0" index="0" allow="aircraft" speed="5.14" length="23.27" width="15.00" shape="-386.51,-1487.27 -368.69,-1502.23"/>
    </edge>
    <edge id=":hp14_0" function="internal">
        <lane id=":hp14_0_0" index="0" allow="aircraft" speed="5.14" length="23.19" width="15.00" shape="-309.22,-1345.43 -331.42,-1352.13"/>
    </edge>
    <edge id=":hp14_1" function="internal">
        <lane id=":hp14_1_0" index="0" allow="aircraft" speed="5.14" length="23.19" width="15.00" shape="-331.42,-1352.13 -309.22,-1345.43"/>
    </edge>
    <edge id=":hp15_0" function="internal">
        <lane id=":hp15_0_0" index="0" allow="aircraft" speed="5.14" length="23.97" width="15.00" shape="-294.91,-1304.60 -315.71,-1316.50"/>
    </edge>
    <edge id=":hp15_1" function="internal">
        <lane id=":hp15_1_0" index="0" allow="aircraft" speed="5.14" length="23.97" width="15.00" shape="-315.71,-1316.50 -294.91,-1304.60"/>
    </edge>
    <edge id=":hp16_0" function="internal">
        <lane id=":hp16_0_0" index="0" allow="aircraft" speed="5.14" length="23.45" width="15.00" shape="-284.57,-1274.80 -303.45,-1288.71"/>
    </edge>
    <edge id=":hp16_1" function="internal">
        <lane id=":hp16_1_0" index="0" allow="aircraft" speed="5.14" length="23.45" width="15.00" shape="-303.45,-1288.71 -284.57,-1274.80"/>
    </edge>
    <edge id=":hp17_0" function="internal">
        <lane id=":hp17_0_0" index="0" allow="aircraft" speed="5.14" length="23.30" width="15.00" shape="-314.53,-790.16 -337.52,-786.38"/>
    </edge>
    <edge id=":hp17_1" function="internal">
        <lane id=":hp17_1_0" index="0" allow="aircraft" speed="5.14" length="23.30" width="15.00" shape="-337.52,-786.38 -314.53,-790.16"/>
    </edge>
    <edge id=":hp18_0" function="internal">
        <lane id=":hp18_0_0" index="0" allow="aircraft" speed="5.14" length="23.30" width="15.00" shape="-496.21,-760.36 -519.19,-756.59"/>
    </edge>
    <edge id=":hp18_1" function="internal">
        <lane id=":hp18_1_0" index="0" allow="aircraft" speed="5.14" length="23.30" width="15.00" shape="-519.19,-756.59 -496.21,-760.36"/>
    </edge>
    <edge id=":hp19_0" function="internal">
        <lane id=":hp19_0_0" index="0" allow="aircraft" speed="5.14" length="23.52" width="15.00" shape="660.12,1135.13 657.94,1158.55"/>
    </edge>
    <edge id=":hp19_1" function="internal">
        <lane id=":hp19_1_0" index="0" allow="aircraft" speed="5.14" length="23.52" width="15.00" shape="657.94,1158.55 660.12,1135.13"/>
    </edge>
    <edge id=":hp2_0" function="internal">
        <lane id=":hp2_0_0" index="0" allow="aircraft" speed="12.86" length="23.26" width="15.00" shape="-535.70,-1436.71 -557.61,-1428.89"/>
    </edge>
    <edge id=":hp2_1" function="internal">
        <lane id=":hp2_1_0" index="0" allow="aircraft" speed="12.86" length="23.26" width="15.00" shape="-557.61,-1428.89 -535.70,-1436.71"/>
    </edge>
    <edge id=":hp20_0" function="internal">
        <lane id=":hp20_0_0" index="0" allow="aircraft" speed="5.14" length="23.72" width="15.00" shape="651.74,1114.96 650.60,1138.66"/>
    </edge>
    <edge id=":hp20_1" function="internal">
        <lane id=":hp20_1_0" index="0" allow="aircraft" speed="5.14" length="23.72" width="15.00" shape="650.60,1138.66 651.74,1114.96"/>
    </edge>
    <edge id=":hp21_0" function="internal">
        <lane id=":hp21_0_0" index="0" allow="aircraft" speed="5.14" length="23.98" width="15.00" shape="641.51,1090.08 641.41,1114.06"/>
    </edge>
    <edge id=":hp21_1" function="internal">
        <lane id=":hp21_1_0" index="0" allow="aircraft" speed="5.14" length="23.98" width="15.00" shape="641.41,1114.06 641.51,1090.08"/>
    </edge>
    <edge id=":hp22_0" function="internal">
        <lane id=":hp22_0_0" index="0" allow="aircraft" speed="5.14" length="23.90" width="15.00" shape="215.44,560.30 191.54,560.70"/>
    </edge>
    <edge id=":hp22_1" function="internal">
        <lane id=":hp22_1_0" index="0" allow="aircraft" speed="5.14" length="23.90" width="15.00" shape="191.54,560.70 215.44,560.30"/>
    </edge>
    <edge id=":hp23_0" function="internal">
        <lane id=":hp23_0_0" index="0" allow="aircraft" speed="5.14" length="23.90" width="15.00" shape="23.33,563.53 -0.57,563.93"/>
    </edge>
    <edge id=":hp23_1" function="internal">
        <lane id=":hp23_1_0" index="0" allow="aircraft" speed="5.14" length="23.90" width="15.00" shape="-0.57,563.93 23.33,563.53"/>
    </edge>
    <edge id=":hp24_0" function="internal">
        <lane id=":hp24_0_0" index="0" allow="aircraft" speed="5.14" length="23.89" width="15.00" shape="645.00,1098.57 644.56,1122.45"/>
    </edge>
    <edge id=":hp24_1" function="internal">
        <lane id=":hp24_1_0" index="0" allow="aircraft" speed="5.14" length="23.89" width="15.00" shape="644.56,1122.45 645.00,1098.57"/>
    </edge>
    <edge id=":hp25_0" function="internal">
        <lane id=":hp25_0_0" index="0" allow="aircraft" speed="5.14" length="23.67" width="15.00" shape="653.78,1119.88 652.40,1143.51"/>
    </edge>
    <edge id=":hp25_1" function="internal">
        <lane id=":hp25_1_0" index="0" allow="aircraft" speed="5.14" length="23.67" width="15.00" shape="652.40,1143.51 653.78,1119.88"/>
    </edge>
    <edge id=":hp26_0" function="internal">
        <lane id=":hp26_0_0" index="0" allow="aircraft" speed="12.86" length="3.93" width="15.00" shape="392.43,1524.69 390.23,1527.95"/>
    </edge>
    <edge id=":hp26_1" function="internal">
        <lane id=":hp26_1_0" index="0" allow="aircraft" speed="12.86" length="3.93" width="15.00" shape="390.23,1527.95 392.43,1524.69"/>
    </edge>
    <edge id=":hp27_0" function="internal">
        <lane id=":hp27_0_0" index="0" allow="aircraft" speed="12.86" length="23.05" width="15.00" shape="-743.64,-1389.78 -748.53,-1389.98 -754.97,-1389.06 -761.42,-1387.74 -766.37,-1386.71"/>
    </edge>
    <edge id=":hp27_1" function="internal">
        <lane id=":hp27_1_0" index="0" allow="aircraft" speed="12.86" length="23.05" width="15.00" shape="-766.37,-1386.71 -761.42,-1387.74 -754.97,-1389.06 -748.53,-1389.98 -743.64,-1389.78"/>
    </edge>
    <edge id=":hp3_0" function="internal">
        <lane id=":hp3_0_0" index="0" allow="aircraft" speed="12.86" length="23.11" width="15.00" shape="559.63,1436.04 538.07,1444.34"/>
    </edge>
    <edge id=":hp3_1" function="internal">
        <lane id=":hp3_1_0" index="0" allow="aircraft" speed="12.86" length="23.11" width="15.00" shape="538.07,1444.34 559.63,1436.04"/>
    </edge>
    <edge id=":hp4_0" function="internal">
        <lane id=":hp4_0_0" index="0" allow="aircraft" speed="12.86" length="23.35" width="15.00" shape="-568.94,-1430.32 -590.63,-1438.95"/>
    </edge>
    <edge id=":hp4_1" function="internal">
        <lane id=":hp4_1_0" index="0" allow="aircraft" speed="12.86" length="23.35" width="15.00" shape="-590.63,-1438.95 -568.94,-1430.32"/>
    </edge>
    <edge id=":hp5_0" function="internal">
        <lane id=":hp5_0_0" index="0" allow="aircraft" speed="12.86" length="3.91" width="15.00" shape="392.65,1524.86 390.34,1528.02"/>
    </edge>
    <edge id=":hp5_1" function="internal">
        <lane id=":hp5_1_0" index="0" allow="aircraft" speed="12.86" length="3.91" width="15.00" shape="390.34,1528.02 392.65,1524.86"/>
    </edge>
    <edge id=":hp6_0" function="internal">
        <lane id=":hp6_0_0" index="0" allow="aircraft" speed="12.86" length="23.19" width="15.00" shape="-754.02,-1414.73 -770.12,-1398.05"/>
    </edge>
    <edge id=":hp6_1" function="internal">
        <lane id=":hp6_1_0" index="0" allow="aircraft" speed="12.86" length="23.19" width="15.00" shape="-770.12,-1398.05 -754.02,-1414.73"/>
    </edge>
    <edge id=":hp7_0" function="internal">
        <lane id=":hp7_0_0" index="0" allow="aircraft" speed="5.14" length="23.20" width="15.00" shape="-308.74,-1344.03 -330.88,-1350.95"/>
    </edge>
    <edge id=":hp7_1" function="internal">
        <lane id=":hp7_1_0" index="0" allow="aircraft" speed="5.14" length="23.20" width="15.00" shape="-330.88,-1350.95 -308.74,-1344.03"/>
    </edge>
    <edge id=":hp8_0" function="internal">
        <lane id=":hp8_0_0" index="0" allow="aircraft" speed="5.14" length="23.50" width="15.00" shape="-317.74,-1370.86 -341.12,-1373.16"/>
    </edge>
    <edge id=":hp8_1" function="internal">
        <lane id=":hp8_1_0" index="0" allow="aircraft" speed="5.14" length="23.50" width="15.00" shape="-341.12,-1373.16 -317.74,-1370.86"/>
    </edge>
    <edge id=":hp9_0" function="internal">
        <lane id=":hp9_0_0" index="0" allow="aircraft" speed="5.14" length="23.96" width="15.00" shape="-321.59,-1382.64 -345.55,-1382.48"/>
    </edge>
    <edge id=":hp9_1" function="internal">
        <lane id=":hp9_1_0" index="0" allow="aircraft" speed="5.14" length="23.96" width="15.00" shape="-345.55,-1382.48 -321.59,-1382.64"/>
    </edge>
    <edge id=":thr03L_0" function="internal">
        <lane id=":thr03L_0_0" index="0" allow="aircraft" speed="16.70" length="22.01" width="15.00" shape="-660.38,-1393.63 -662.92,-1398.65 -666.29,-1402.85 -670.48,-1406.23 -675.49,-1408.78"/>
    </edge>
    <edge id=":thr03L_1" function="internal">
        <lane id=":thr03L_1_0" index="0" allow="aircraft" speed="14.04" length="20.91" width="15.00" shape="-660.38,-1393.63 -661.75,-1398.92 -661.62,-1403.92 -659.99,-1408.65 -656.84,-1413.08"/>
    </edge>
    <edge id=":thr03L_2" function="internal">
        <lane id=":thr03L_2_0" index="0" allow="aircraft" speed="12.49" length="20.91" width="45.00" shape="-656.84,-1413.08 -659.99,-1408.65 -661.62,-1403.92 -661.75,-1398.92 -660.38,-1393.63"/>
    </edge>
    <edge id=":thr03L_3" function="internal">
        <lane id=":thr03L_3_0" index="0" allow="aircraft" speed="11.81" length="20.49" width="15.00" shape="-656.84,-1413.08 -660.93,-1409.59 -665.40,-1407.71 -670.25,-1407.44 -675.49,-1408.78"/>
    </edge>
    <edge id=":thr03L_4" function="internal">
        <lane id=":thr03L_4_0" index="0" allow="aircraft" speed="11.81" length="20.49" width="15.00" shape="-675.49,-1408.78 -670.25,-1407.44 -665.40,-1407.71 -660.93,-1409.59 -656.84,-1413.08"/>
    </edge>
    <edge id=":thr03L_5" function="internal">
        <lane id=":thr03L_5_0" index="0" allow="aircraft" speed="15.42" length="22.01" width="45.00" shape="-675.49,-1408.78 -670.48,-1406.23 -666.29,-1402.85 -662.92,-1398.65 -660.38,-1393.63"/>
    </edge>
    <edge id=":x1_0" function="internal">
        <lane id=":x1_0_0" index="0" allow="aircraft" speed="13.49" length="20.78" width="15.00" shape="111.70,572.97 109.09,568.23 105.52,564.88 100.99,562.90 95.49,562.31"/>
    </edge>
    <edge id=":x1_1" function="internal">
        <lane id=":x1_1_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="111.70,572.97 103.18,551.25"/>
    </edge>
    <edge id=":x1_2" function="internal">
        <lane id=":x1_2_0" index="0" allow="aircraft" speed="10.87" length="17.07" width="15.00" shape="111.70,572.97 110.59,568.21 111.49,564.78 114.43,562.68 119.39,561.91"/>
    </edge>
    <edge id=":x1_3" function="internal">
        <lane id=":x1_3_0" index="0" allow="aircraft" speed="8.77" length="17.07" width="45.00" shape="119.39,561.91 114.43,562.68 111.49,564.78 110.59,568.21 111.70,572.97"/>
    </edge>
    <edge id=":x1_4" function="internal">
        <lane id=":x1_4_0" index="0" allow="aircraft" speed="5.14" length="23.90" width="15.00" shape="119.39,561.91 95.49,562.31"/>
    </edge>
    <edge id=":x1_5" function="internal">
        <lane id=":x1_5_0" index="0" allow="aircraft" speed="11.86" length="20.78" width="45.00" shape="119.39,561.91 113.89,561.32 109.36,559.35 105.79,555.99 103.18,551.25"/>
    </edge>
    <edge id=":x1_6" function="internal">
        <lane id=":x1_6_0" index="0" allow="aircraft" speed="13.49" length="20.78" width="15.00" shape="103.18,551.25 105.79,555.99 109.36,559.35 113.89,561.32 119.39,561.91"/>
    </edge>
    <edge id=":x1_7" function="internal">
        <lane id=":x1_7_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="103.18,551.25 111.70,572.97"/>
    </edge>
    <edge id=":x1_8" function="internal">
        <lane id=":x1_8_0" index="0" allow="aircraft" speed="10.87" length="17.07" width="15.00" shape="103.18,551.25 104.30,556.02 103.39,559.45 100.45,561.54 95.49,562.31"/>
    </edge>
    <edge id=":x1_9" function="internal">
        <lane id=":x1_9_0" index="0" allow="aircraft" speed="8.77" length="17.07" width="45.00" shape="95.49,562.31 100.45,561.54 103.39,559.45 104.30,556.02 103.18,551.25"/>
    </edge>
    <edge id=":x1_10" function="internal">
        <lane id=":x1_10_0" index="0" allow="aircraft" speed="5.14" length="23.90" width="15.00" shape="95.49,562.31 119.39,561.91"/>
    </edge>
    <edge id=":x1_11" function="internal">
        <lane id=":x1_11_0" index="0" allow="aircraft" speed="11.86" length="20.78" width="45.00" shape="95.49,562.31 100.99,562.90 105.52,564.88 109.09,568.23 111.70,572.97"/>
    </edge>
    <edge id=":x2_0" function="internal">
        <lane id=":x2_0_0" index="0" allow="aircraft" speed="12.70" length="19.85" width="15.00" shape="-412.60,-762.51 -415.18,-767.15 -418.67,-770.18 -423.06,-771.63 -428.36,-771.48"/>
    </edge>
    <edge id=":x2_1" function="internal">
        <lane id=":x2_1_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-412.60,-762.51 -421.12,-784.23"/>
    </edge>
    <edge id=":x2_2" function="internal">
        <lane id=":x2_2_0" index="0" allow="aircraft" speed="11.21" length="17.66" width="15.00" shape="-412.60,-762.51 -413.74,-767.38 -412.92,-771.13 -410.13,-773.75 -405.37,-775.26"/>
    </edge>
    <edge id=":x2_3" function="internal">
        <lane id=":x2_3_0" index="0" allow="aircraft" speed="9.19" length="17.66" width="45.00" shape="-405.37,-775.26 -410.13,-773.75 -412.92,-771.13 -413.74,-767.38 -412.60,-762.51"/>
    </edge>
    <edge id=":x2_4" function="internal">
        <lane id=":x2_4_0" index="0" allow="aircraft" speed="5.14" length="23.30" width="15.00" shape="-405.37,-775.26 -428.36,-771.48"/>
    </edge>
    <edge id=":x2_5" function="internal">
        <lane id=":x2_5_0" index="0" allow="aircraft" speed="10.96" length="19.85" width="45.00" shape="-405.37,-775.26 -410.66,-775.11 -415.05,-776.56 -418.54,-779.59 -421.12,-784.23"/>
    </edge>
    <edge id=":x2_6" function="internal">
        <lane id=":x2_6_0" index="0" allow="aircraft" speed="12.70" length="19.85" width="15.00" shape="-421.12,-784.23 -418.54,-779.59 -415.05,-776.56 -410.66,-775.11 -405.37,-775.26"/>
    </edge>
    <edge id=":x2_7" function="internal">
        <lane id=":x2_7_0" index="0" allow="aircraft" speed="80.00" length="23.33" width="45.00" shape="-421.12,-784.23 -412.60,-762.51"/>
    </edge>
    <edge id=":x2_8" function="internal">
        <lane id=":x2_8_0" index="0" allow="aircraft" speed="11.21" length="17.66" width="15.00" shape="-421.12,-784.23 -419.98,-779.36 -420.80,-775.61 -423.59,-772.99 -428.36,-771.48"/>
    </edge>
    <edge id=":x2_9" function="internal">
        <lane id=":x2_9_0" index="0" allow="aircraft" speed="9.19" length="17.66" width="45.00" shape="-428.36,-771.48 -423.59,-772.99 -420.80,-775.61 -419.98,-779.36 -421.12,-784.23"/>
    </edge>
    <edge id=":x2_10" function="internal">
        <lane id=":x2_10_0" index="0" allow="aircraft" speed="5.14" length="23.30" width="15.00" shape="-428.36,-771.48 -405.37,-775.26"/>
    </edge>
    <edge id=":x2_11" function="internal">
        <lane id=":x2_11_0" index="0" allow="aircraft" speed="10.96" length="19.85" width="45.00" shape="-428.36,-771.48 -423.06,-771.63 -418.67,-770.18 -415.18,-767.15 -412.60,-762.51"/>
    </edge>
    <edge id=":x3_0" function="internal">
        <lane id=":x3_0_0" index="0" allow="aircraft" speed="9.37" length="6.14" width="15.00" shape="466.26,1476.08 465.43,1474.62 464.33,1473.77 462.96,1473.54 461.32,1473.92"/>
    </edge>
    <edge id=":x3_1" function="internal">
        <lane id=":x3_1_0" index="0" allow="aircraft" speed="80.00" length="7.60" width="45.00" shape="466.26,1476.08 463.48,1469.01"/>
    </edge>
    <edge id=":x3_2" function="internal">
        <lane id=":x3_2_0" index="0" allow="aircraft" speed="9.35" length="6.11" width="15.00" shape="466.26,1476.08 465.87,1474.45 466.10,1473.09 466.95,1472.00 468.41,1471.19"/>
    </edge>
    <edge id=":x3_3" function="internal">
        <lane id=":x3_3_0" index="0" allow="aircraft" speed="6.80" length="6.11" width="45.00" shape="468.41,1471.19 466.95,1472.00 466.10,1473.09 465.87,1474.45 466.26,1476.08"/>
    </edge>
    <edge id=":x3_4" function="internal">
        <lane id=":x3_4_0" index="0" allow="aircraft" speed="12.86" length="7.60" width="15.00" shape="468.41,1471.19 461.32,1473.92"/>
    </edge>
    <edge id=":x3_5" function="internal">
        <lane id=":x3_5_0" index="0" allow="aircraft" speed="6.82" length="6.14" width="45.00" shape="468.41,1471.19 466.77,1471.56 465.41,1471.32 464.31,1470.47 463.48,1469.01"/>
    </edge>
    <edge id=":x3_6" function="internal">
        <lane id=":x3_6_0" index="0" allow="aircraft" speed="9.37" length="6.14" width="15.00" shape="463.48,1469.01 464.31,1470.47 465.41,1471.32 466.77,1471.56 468.41,1471.19"/>
    </edge>
    <edge id=":x3_7" function="internal">
        <lane id=":x3_7_0" index="0" allow="aircraft" speed="80.00" length="7.60" width="45.00" shape="463.48,1469.01 466.26,1476.08"/>
    </edge>
    <edge id=":x3_8" function="internal">
        <lane id=":x3_8_0" index="0" allow="aircraft" speed="9.35" length="6.12" width="15.00" shape="463.48,1469.01 463.87,1470.64 463.63,1472.01 462.79,1473.10 461.32,1473.92"/>
    </edge>
    <edge id=":x3_9" function="internal">
        <lane id=":x3_9_0" index="0" allow="aircraft" speed="6.80" length="6.12" width="45.00" shape="461.32,1473.92 462.79,1473.10 463.63,1472.01 463.87,1470.64 463.48,1469.01"/>
    </edge>
    <edge id=":x3_10" function="internal">
        <lane id=":x3_10_0" index="0" allow="aircraft" speed="12.86" length="7.60" width="15.00" shape="461.32,1473.92 468.41,1471.19"/>
    </edge>
    <edge id=":x3_11" function="internal">
        <lane id=":x3_11_0" index="0" allow="aircraft" speed="6.82" length="6.14" width="45.00" shape="461.32,1473.92 462.96,1473.54 464.33,1473.77 465.43,1474.62 466.26,1476.08"/>
    </edge>

    <edge id="-RA.1" from="148" to="116" name="RA" priority="2" spreadType="center">
        <lane id="-RA.1_0" index="0" allow="aircraft" speed="12.86" length="5.45" width="15.00" shape="-292.86,66.78 -287.96,64.39"/>
    </edge>
    <edge id="-RA.10" from="138" to="127" name="RA" priority="2" spreadType="center">
        <lane id="-RA.10_0" index="0" allow="aircraft" speed="12.86" length="4.05" width="15.00" shape="-612.78,-738.08 -609.12,-739.80"/>
    </edge>
    <edge id="-RA.11" from="139" to="128" name="RA" priority="2" spreadType="center">
        <lane id="-RA.11_0" index="0" allow="aircraft" speed="12.86" length="4.39" width="15.00" shape="-585.26,-665.28 -581.20,-666.94"/>
    </edge>
    <edge id="-RA.12" from="140" to="129" name="RA" priority="2" spreadType="center">
        <lane id="-RA.12_0" index="0" allow="aircraft" speed="12.86" length="4.63" width="15.00" shape="-559.49,-596.68 -555.31,-598.67"/>
    </edge>
    <edge id="-RA.13" from="141" to="130" name="RA" priority="2" spreadType="center">
        <lane id="-RA.13_0" index="0" allow="aircraft" speed="12.86" length="5.22" width="15.00" shape="-533.73,-527.65 -528.75,-529.20"/>
    </edge>
    <edge id="-RA.14" from="142" to="131" name="RA" priority="2" spreadType="center">
        <lane id="-RA.14_0" index="0" allow="aircraft" speed="12.86" length="6.25" width="15.00" shape="-507.24,-451.56 -501.36,-453.70"/>
    </edge>
    <edge id="-RA.15" from="143" to="132" name="RA" priority="2" spreadType="center">
        <lane id="-RA.15_0" index="0" allow="aircraft" speed="12.86" length="8.42" width="15.00" shape="-481.32,-376.98 -473.36,-379.76"/>
    </edge>
    <edge id="-RA.16" from="144" to="133" name="RA" priority="2" spreadType="center">
        <lane id="-RA.16_0" index="0" allow="aircraft" speed="12.86" length="11.06" width="15.00" shape="-454.65,-301.06 -444.15,-304.56"/>
    </edge>
    <edge id="-RA.17" from="145" to="134" name="RA" priority="2" spreadType="center">
        <lane id="-RA.17_0" index="0" allow="aircraft" speed="12.86" length="11.61" width="15.00" shape="-425.42,-226.24 -414.44,-230.00"/>
    </edge>
    <edge id="-RA.18" from="146" to="135" name="RA" priority="2" spreadType="center">
        <lane id="-RA.18_0" index="0" allow="aircraft" speed="12.86" length="11.73" width="15.00" shape="-397.30,-152.99 -386.24,-156.91"/>
    </edge>
    <edge id="-RA.19" from="147" to="136" name="RA" priority="2" spreadType="center">
        <lane id="-RA.19_0" index="0" allow="aircraft" speed="12.86" length="8.78" width="15.00" shape="-363.73,-76.43 -355.47,-79.38"/>
    </edge>
    <edge id="-RA.2" from="149" to="117" name="RA" priority="2" spreadType="center">
        <lane id="-RA.2_0" index="0" allow="aircraft" speed="12.86" length="6.20" width="15.00" shape="-253.21,172.49 -247.41,170.30"/>
    </edge>
    <edge id="-RA.3" from="150" to="118" name="RA" priority="2" spreadType="center">
        <lane id="-RA.3_0" index="0" allow="aircraft" speed="12.86" length="6.15" width="15.00" shape="-163.09,400.61 -157.25,398.67"/>
    </edge>
    <edge id="-RA.4" from="151" to="119" name="RA" priority="2" spreadType="center">
        <lane id="-RA.4_0" index="0" allow="aircraft" speed="12.86" length="6.46" width="15.00" shape="-131.00,485.46 -124.94,483.21"/>
    </edge>
    <edge id="-RA.5" from="152" to="120" name="RA" priority="2" spreadType="center">
        <lane id="-RA.5_0" index="0" allow="aircraft" speed="12.86" length="8.36" width="15.00" shape="-99.28,571.62 -91.36,568.97"/>
    </edge>
    <edge id="-RA.6" from="153" to="121" name="RA" priority="2" spreadType="center">
        <lane id="-RA.6_0" index="0" allow="aircraft" speed="12.86" length="6.55" width="15.00" shape="-62.57,659.06 -56.43,656.77"/>
    </edge>
    <edge id="-RA.7" from="154" to="122" name="RA" priority="2" spreadType="center">
        <lane id="-RA.7_0" index="0" allow="aircraft" speed="12.86" length="7.80" width="15.00" shape="-31.11,742.29 -23.77,739.64"/>
    </edge>
    <edge id="-RA.8" from="155" to="123" name="RA" priority="2" spreadType="center">
        <lane id="-RA.8_0" index="0" allow="aircraft" speed="12.86" length="11.42" width="15.00" shape="0.09,830.20 11.07,827.02"/>
    </edge>
    <edge id="-RA.9" from="156" to="124" name="RA" priority="2" spreadType="center">
        <lane id="-RA.9_0" index="0" allow="aircraft" speed="12.86" length="11.91" width="15.00" shape="32.54,916.61 43.92,913.09"/>
    </edge>
    <edge id="-RW_03R_21L.1" from="x3" to="hp3" name="RW 03R 21L" priority="2" spreadType="center">
        <lane id="-RW_03R_21L.1_0" index="0" allow="aircraft" speed="12.86" length="74.65" width="15.00" shape="468.41,1471.19 538.07,1444.34"/>
    </edge>
    <edge id="-RW_03R_21L.1h" from="hp1" to="96" name="RW 03R 21L" priority="2" spreadType="center" shape="576.59,1429.50 601.47,1419.92 621.15,1407.55 651.64,1374.37">
        <lane id="-RW_03R_21L.1h_0" index="0" allow="aircraft" speed="12.86" length="71.81" width="15.00" shape="587.37,1425.35 601.47,1419.92 621.15,1407.55 643.79,1382.91"/>
    </edge>
    <edge id="-RW_03R_21L.1h2" from="hp3" to="hp1" name="RW 03R 21L" priority="2" spreadType="center">
        <lane id="-RW_03R_21L.1h2_0" index="0" allow="aircraft" speed="12.86" length="6.62" width="15.00" shape="559.63,1436.04 565.81,1433.65"/>
    </edge>
    <edge id="-RW_03R_21L.2" from="thr03L" to="hp4" name="RW 03R 21L" priority="2" spreadType="center" shape="-664.64,-1404.49 -622.02,-1451.44 -579.79,-1434.64">
        <lane id="-RW_03R_21L.2_0" index="0" allow="aircraft" speed="12.86" length="85.58" width="15.00" shape="-656.84,-1413.08 -622.02,-1451.44 -590.63,-1438.95"/>
    </edge>
    <edge id="-RW_03R_21L.2h" from="hp2" to="102" name="RW 03R 21L" priority="2" spreadType="center" shape="-546.65,-1432.80 -502.06,-1448.71 -450.33,-1433.71">
        <lane id="-RW_03R_21L.2h_0" index="0" allow="aircraft" speed="12.86" length="77.98" width="15.00" shape="-535.70,-1436.71 -502.06,-1448.71 -461.46,-1436.94"/>
    </edge>
    <edge id="-RW_03R_21L.2h2" from="hp4" to="hp2" name="RW 03R 21L" priority="2" spreadType="center" shape="-579.79,-1434.64 -561.69,-1427.44 -546.65,-1432.80">
        <lane id="-RW_03R_21L.2h2_0" index="0" allow="aircraft" speed="12.86" length="12.14" width="15.00" shape="-568.94,-1430.32 -561.69,-1427.44 -557.61,-1428.89"/>
    </edge>
    <edge id="-RW_03R_21L.3" from="x3" to="hp5" name="RW 03R 21L" priority="2" spreadType="center" shape="464.87,1472.55 417.58,1490.76 391.49,1526.44">
        <lane id="-RW_03R_21L.3_0" index="0" allow="aircraft" speed="12.86" length="89.11" width="15.00" shape="461.32,1473.92 417.58,1490.76 392.65,1524.86"/>
    </edge>
    <edge id="-RW_03R_21L.3h" from="hp5" to="105" name="RW 03R 21L" priority="2" spreadType="center">
        <lane id="-RW_03R_21L.3h_0" index="0" allow="aircraft" speed="12.86" length="1.09" width="15.00" shape="390.34,1528.02 389.69,1528.89"/>
    </edge>
    <edge id="-RW_03R_21L.4" from="thr03L" to="hp6" name="RW 03R 21L" priority="2" spreadType="center" shape="-664.64,-1404.49 -736.46,-1432.92 -762.07,-1406.39">
        <lane id="-RW_03R_21L.4_0" index="0" allow="aircraft" speed="12.86" length="90.85" width="15.00" shape="-675.49,-1408.78 -736.46,-1432.92 -754.02,-1414.73"/>
    </edge>
    <edge id="-RW_03R_21L.4h" from="hp6" to="108" name="RW 03R 21L" priority="2" spreadType="center">
        <lane id="-RW_03R_21L.4h_0" index="0" allow="aircraft" speed="12.86" length="8.78" width="15.00" shape="-770.12,-1398.05 -776.22,-1391.74"/>
    </edge>
    <edge id="-S_AG_L-10.1" from="140" to="72" name="AG_L-10" priority="1" spreadType="center" shape="-567.16,-593.02 -803.81,-589.62 -778.70,-548.26">
        <lane id="-S_AG_L-10.1_0" index="0" allow="aircraft" speed="5.14" length="276.44" width="15.00" shape="-575.78,-592.90 -803.81,-589.62 -778.70,-548.26"/>
    </edge>
    <edge id="-S_AG_L-11.1" from="139" to="73" name="AG_L-11" priority="1" spreadType="center" shape="-592.42,-662.35 -827.66,-633.89 -797.99,-596.54">
        <lane id="-S_AG_L-11.1_0" index="0" allow="aircraft" speed="5.14" length="276.92" width="15.00" shape="-600.10,-661.42 -827.66,-633.89 -797.99,-596.54"/>
    </edge>
    <edge id="-S_AG_L-9.1" from="141" to="71" name="AG_L-9" priority="1" spreadType="center" shape="-542.23,-525.00 -796.36,-537.03 -762.12,-505.04">
        <lane id="-S_AG_L-9.1_0" index="0" allow="aircraft" speed="5.14" length="292.17" width="15.00" shape="-551.32,-525.43 -796.36,-537.03 -762.12,-505.04"/>
    </edge>
    <edge id="-S_HELI.1" from="142" to="70" name="HELI" priority="1" spreadType="center" shape="-517.40,-447.85 -727.71,-435.31 -711.97,-388.45">
        <lane id="-S_HELI.1_0" index="0" allow="aircraft" speed="5.14" length="249.12" width="15.00" shape="-528.37,-447.20 -727.71,-435.31 -711.97,-388.45"/>
    </edge>
    <edge id="-S_L-1.1" from="141" to="0" name="L-1" priority="1" spreadType="center" shape="-542.23,-525.00 -628.80,-543.63 -612.64,-496.96">
        <lane id="-S_L-1.1_0" index="0" allow="aircraft" speed="5.14" length="129.04" width="15.00" shape="-550.94,-526.87 -628.80,-543.63 -612.64,-496.96"/>
    </edge>
    <edge id="-S_L-2.1" from="140" to="1" name="L-2" priority="1" spreadType="center" shape="-567.16,-593.02 -594.44,-554.99 -578.28,-508.32">
        <lane id="-S_L-2.1_0" index="0" allow="aircraft" speed="5.14" length="87.73" width="15.00" shape="-572.09,-586.15 -594.44,-554.99 -578.28,-508.32"/>
    </edge>
    <edge id="-S_L-3.1" from="140" to="2" name="L-3" priority="1" spreadType="center" shape="-567.16,-593.02 -654.04,-608.56 -637.88,-561.89">
        <lane id="-S_L-3.1_0" index="0" allow="aircraft" speed="5.14" length="129.26" width="15.00" shape="-575.41,-594.50 -654.04,-608.56 -637.88,-561.89"/>
    </edge>
    <edge id="-S_L-4.1" from="139" to="3" name="L-4" priority="1" spreadType="center" shape="-592.42,-662.35 -621.74,-623.26 -605.57,-576.58">
        <lane id="-S_L-4.1_0" index="0" allow="aircraft" speed="5.14" length="90.53" width="15.00" shape="-597.06,-656.16 -621.74,-623.26 -605.57,-576.58"/>
    </edge>
    <edge id="-S_L-5.1" from="139" to="4" name="L-5" priority="1" spreadType="center" shape="-592.42,-662.35 -681.61,-678.03 -665.45,-631.35">
        <lane id="-S_L-5.1_0" index="0" allow="aircraft" speed="5.14" length="132.27" width="15.00" shape="-599.99,-663.68 -681.61,-678.03 -665.45,-631.35"/>
    </edge>
    <edge id="-S_L-6.1" from="138" to="5" name="L-6" priority="1" spreadType="center" shape="-619.48,-734.94 -648.25,-688.61 -632.08,-641.94">
        <lane id="-S_L-6.1_0" index="0" allow="aircraft" speed="5.14" length="96.46" width="15.00" shape="-623.42,-728.59 -648.25,-688.61 -632.08,-641.94"/>
    </edge>
    <edge id="-S_L-7.1" from="138" to="6" name="L-7" priority="1" spreadType="center" shape="-619.48,-734.94 -707.01,-745.39 -690.85,-698.71">
        <lane id="-S_L-7.1_0" index="0" allow="aircraft" speed="5.14" length="130.20" width="15.00" shape="-626.78,-735.81 -707.01,-745.39 -690.85,-698.71"/>
    </edge>
    <edge id="-S_L-8.1" from="138" to="7" name="L-8" priority="1" spreadType="center" shape="-619.48,-734.94 -674.23,-759.44 -658.06,-712.77">
        <lane id="-S_L-8.1_0" index="0" allow="aircraft" speed="5.14" length="102.01" width="15.00" shape="-626.20,-737.95 -674.23,-759.44 -658.06,-712.77"/>
    </edge>
    <edge id="-S_L12.1" from="138" to="8" name="L12" priority="1" spreadType="center" shape="-619.48,-734.94 -837.17,-694.67 -813.96,-651.92">
        <lane id="-S_L12.1_0" index="0" allow="aircraft" speed="5.14" length="262.73" width="15.00" shape="-626.65,-733.61 -837.17,-694.67 -813.96,-651.92"/>
    </edge>
    <edge id="-S_New_Ramp_Start_10.1" from="102" to="hp11" name="New_Ramp_Start_10" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_10.1_0" index="0" allow="aircraft" speed="5.14" length="66.65" width="15.00" shape="-439.51,-1438.11 -377.78,-1463.23"/>
    </edge>
    <edge id="-S_New_Ramp_Start_10.1h" from="hp11" to="76" name="New_Ramp_Start_10" priority="1" spreadType="center" shape="-366.96,-1467.63 -113.85,-1570.59 -154.68,-1550.67">
        <lane id="-S_New_Ramp_Start_10.1h_0" index="0" allow="aircraft" speed="5.14" length="216.28" width="15.00" shape="-356.13,-1472.03 -155.80,-1553.53"/>
    </edge>
    <edge id="-S_New_Ramp_Start_11.1" from="102" to="hp12" name="New_Ramp_Start_11" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_11.1_0" index="0" allow="aircraft" speed="5.14" length="72.07" width="15.00" shape="-441.51,-1441.28 -386.83,-1488.23"/>
    </edge>
    <edge id="-S_New_Ramp_Start_11.1h" from="hp12" to="75" name="New_Ramp_Start_11" priority="1" spreadType="center" shape="-378.01,-1495.80 -224.42,-1627.66 -263.55,-1651.54">
        <lane id="-S_New_Ramp_Start_11.1h_0" index="0" allow="aircraft" speed="5.14" length="236.65" width="15.00" shape="-369.19,-1503.37 -224.42,-1627.66 -263.55,-1651.54"/>
    </edge>
    <edge id="-S_New_Ramp_Start_12.1" from="102" to="hp13" name="New_Ramp_Start_12" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_12.1_0" index="0" allow="aircraft" speed="5.14" length="71.68" width="15.00" shape="-441.42,-1441.19 -386.51,-1487.27"/>
    </edge>
    <edge id="-S_New_Ramp_Start_12.1h" from="hp13" to="74" name="New_Ramp_Start_12" priority="1" spreadType="center" shape="-377.60,-1494.75 -108.69,-1720.41 -153.16,-1718.62">
        <lane id="-S_New_Ramp_Start_12.1h_0" index="0" allow="aircraft" speed="5.14" length="383.92" width="15.00" shape="-368.69,-1502.23 -108.69,-1720.41 -153.16,-1718.62"/>
    </edge>
    <edge id="-S_New_Ramp_Start_13.1" from="92" to="hp14" name="New_Ramp_Start_13" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_13.1_0" index="0" allow="aircraft" speed="5.14" length="91.39" width="15.00" shape="-418.90,-1378.57 -331.42,-1352.13"/>
    </edge>
    <edge id="-S_New_Ramp_Start_13.1h" from="hp14" to="89" name="New_Ramp_Start_13" priority="1" spreadType="center" shape="-320.32,-1348.78 57.37,-1234.66 15.89,-1216.50">
        <lane id="-S_New_Ramp_Start_13.1h_0" index="0" allow="aircraft" speed="5.14" length="428.24" width="15.00" shape="-309.22,-1345.43 57.37,-1234.66 15.89,-1216.50"/>
    </edge>
    <edge id="-S_New_Ramp_Start_14.1" from="92" to="hp15" name="New_Ramp_Start_14" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_14.1_0" index="0" allow="aircraft" speed="5.14" length="119.70" width="15.00" shape="-419.60,-1375.97 -315.71,-1316.50"/>
    </edge>
    <edge id="-S_New_Ramp_Start_14.1h" from="hp15" to="88" name="New_Ramp_Start_14" priority="1" spreadType="center" shape="-305.31,-1310.55 41.33,-1112.11 -0.49,-1129.22">
        <lane id="-S_New_Ramp_Start_14.1h_0" index="0" allow="aircraft" speed="5.14" length="342.74" width="15.00" shape="-294.91,-1304.60 2.54,-1134.32"/>
    </edge>
    <edge id="-S_New_Ramp_Start_15.1" from="92" to="hp16" name="New_Ramp_Start_15" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_15.1_0" index="0" allow="aircraft" speed="5.14" length="145.46" width="15.00" shape="-420.57,-1374.97 -303.45,-1288.71"/>
    </edge>
    <edge id="-S_New_Ramp_Start_15.1h" from="hp16" to="80" name="New_Ramp_Start_15" priority="1" spreadType="center" shape="-294.01,-1281.75 -19.73,-1079.71 -61.76,-1063.25">
        <lane id="-S_New_Ramp_Start_15.1h_0" index="0" allow="aircraft" speed="5.14" length="374.08" width="15.00" shape="-284.57,-1274.80 -19.73,-1079.71 -61.76,-1063.25"/>
    </edge>
    <edge id="-S_New_Ramp_Start_16.1" from="x2" to="hp17" name="New_Ramp_Start_16" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_16.1_0" index="0" allow="aircraft" speed="5.14" length="68.76" width="15.00" shape="-405.37,-775.26 -337.52,-786.38"/>
    </edge>
    <edge id="-S_New_Ramp_Start_16.1h" from="hp17" to="87" name="New_Ramp_Start_16" priority="1" spreadType="center" shape="-326.02,-788.27 0.69,-841.85 13.96,-794.03">
        <lane id="-S_New_Ramp_Start_16.1h_0" index="0" allow="aircraft" speed="5.14" length="369.05" width="15.00" shape="-314.53,-790.16 0.69,-841.85 13.96,-794.03"/>
    </edge>
    <edge id="-S_New_Ramp_Start_16.2" from="x2" to="hp18" name="New_Ramp_Start_16" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_16.2_0" index="0" allow="aircraft" speed="5.14" length="68.76" width="15.00" shape="-428.36,-771.48 -496.21,-760.36"/>
    </edge>
    <edge id="-S_New_Ramp_Start_16.2h" from="hp18" to="127" name="New_Ramp_Start_16" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_16.2h_0" index="0" allow="aircraft" speed="5.14" length="77.03" width="15.00" shape="-519.19,-756.59 -595.21,-744.12"/>
    </edge>
    <edge id="-S_New_Ramp_Start_17.1" from="91" to="hp19" name="New_Ramp_Start_17" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_17.1_0" index="0" allow="aircraft" speed="5.14" length="176.57" width="15.00" shape="641.62,1334.36 657.94,1158.55"/>
    </edge>
    <edge id="-S_New_Ramp_Start_17.1h" from="hp19" to="86" name="New_Ramp_Start_17" priority="1" spreadType="center" shape="659.03,1146.84 711.03,586.79 711.03,636.89">
        <lane id="-S_New_Ramp_Start_17.1h_0" index="0" allow="aircraft" speed="5.14" length="500.85" width="15.00" shape="660.12,1135.13 706.42,636.42"/>
    </edge>
    <edge id="-S_New_Ramp_Start_18.1" from="91" to="hp20" name="New_Ramp_Start_18" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_18.1_0" index="0" allow="aircraft" speed="5.14" length="195.80" width="15.00" shape="641.10,1334.22 650.60,1138.66"/>
    </edge>
    <edge id="-S_New_Ramp_Start_18.1h" from="hp20" to="85" name="New_Ramp_Start_18" priority="1" spreadType="center" shape="651.17,1126.81 676.75,599.73 676.74,649.83">
        <lane id="-S_New_Ramp_Start_18.1h_0" index="0" allow="aircraft" speed="5.14" length="465.81" width="15.00" shape="651.74,1114.96 674.32,649.70"/>
    </edge>
    <edge id="-S_New_Ramp_Start_19.1" from="91" to="hp21" name="New_Ramp_Start_19" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_19.1_0" index="0" allow="aircraft" speed="5.14" length="220.03" width="15.00" shape="640.58,1334.08 641.41,1114.06"/>
    </edge>
    <edge id="-S_New_Ramp_Start_19.1h" from="hp21" to="84" name="New_Ramp_Start_19" priority="1" spreadType="center" shape="641.46,1102.07 643.33,613.98 643.33,664.08">
        <lane id="-S_New_Ramp_Start_19.1h_0" index="0" allow="aircraft" speed="5.14" length="426.01" width="15.00" shape="641.51,1090.08 643.14,664.08"/>
    </edge>
    <edge id="-S_New_Ramp_Start_20.1" from="x1" to="hp22" name="New_Ramp_Start_20" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_20.1_0" index="0" allow="aircraft" speed="5.14" length="72.17" width="15.00" shape="119.39,561.91 191.54,560.70"/>
    </edge>
    <edge id="-S_New_Ramp_Start_20.1h" from="hp22" to="83" name="New_Ramp_Start_20" priority="1" spreadType="center" shape="203.49,560.50 618.16,553.54 618.16,603.64">
        <lane id="-S_New_Ramp_Start_20.1h_0" index="0" allow="aircraft" speed="5.14" length="452.88" width="15.00" shape="215.44,560.30 618.16,553.54 618.16,603.64"/>
    </edge>
    <edge id="-S_New_Ramp_Start_20.2" from="x1" to="hp23" name="New_Ramp_Start_20" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_20.2_0" index="0" allow="aircraft" speed="5.14" length="72.18" width="15.00" shape="95.49,562.31 23.33,563.53"/>
    </edge>
    <edge id="-S_New_Ramp_Start_20.2h" from="hp23" to="120" name="New_Ramp_Start_20" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_20.2h_0" index="0" allow="aircraft" speed="5.14" length="67.85" width="15.00" shape="-0.57,563.93 -68.40,565.07"/>
    </edge>
    <edge id="-S_New_Ramp_Start_21.1" from="91" to="hp24" name="New_Ramp_Start_21" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_21.1_0" index="0" allow="aircraft" speed="5.14" length="211.71" width="15.00" shape="640.75,1334.13 644.56,1122.45"/>
    </edge>
    <edge id="-S_New_Ramp_Start_21.1h" from="hp24" to="82" name="New_Ramp_Start_21" priority="1" spreadType="center" shape="644.78,1110.51 655.05,540.16 655.05,590.26">
        <lane id="-S_New_Ramp_Start_21.1h_0" index="0" allow="aircraft" speed="5.14" length="508.41" width="15.00" shape="645.00,1098.57 654.15,590.24"/>
    </edge>
    <edge id="-S_New_Ramp_Start_22.1" from="91" to="hp25" name="New_Ramp_Start_22" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_22.1_0" index="0" allow="aircraft" speed="5.14" length="191.08" width="15.00" shape="641.22,1334.25 652.40,1143.51"/>
    </edge>
    <edge id="-S_New_Ramp_Start_22.1h" from="hp25" to="81" name="New_Ramp_Start_22" priority="1" spreadType="center" shape="653.09,1131.69 688.47,527.64 688.47,577.74">
        <lane id="-S_New_Ramp_Start_22.1h_0" index="0" allow="aircraft" speed="5.14" length="543.25" width="15.00" shape="653.78,1119.88 685.55,577.55"/>
    </edge>
    <edge id="-S_New_Ramp_Start_6.1" from="92" to="hp7" name="New_Ramp_Start_6" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_6.1_0" index="0" allow="aircraft" speed="5.14" length="92.25" width="15.00" shape="-418.93,-1378.47 -330.88,-1350.95"/>
    </edge>
    <edge id="-S_New_Ramp_Start_6.1h" from="hp7" to="90" name="New_Ramp_Start_6" priority="1" spreadType="center" shape="-319.81,-1347.49 -55.55,-1264.90 -99.79,-1259.51">
        <lane id="-S_New_Ramp_Start_6.1h_0" index="0" allow="aircraft" speed="5.14" length="309.83" width="15.00" shape="-308.74,-1344.03 -55.55,-1264.90 -99.79,-1259.51"/>
    </edge>
    <edge id="-S_New_Ramp_Start_7.1" from="92" to="hp8" name="New_Ramp_Start_7" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_7.1_0" index="0" allow="aircraft" speed="5.14" length="77.57" width="15.00" shape="-418.32,-1380.78 -341.12,-1373.16"/>
    </edge>
    <edge id="-S_New_Ramp_Start_7.1h" from="hp8" to="79" name="New_Ramp_Start_7" priority="1" spreadType="center" shape="-329.43,-1372.01 -123.33,-1351.70 -164.32,-1332.18">
        <lane id="-S_New_Ramp_Start_7.1h_0" index="0" allow="aircraft" speed="5.14" length="240.75" width="15.00" shape="-317.74,-1370.86 -123.33,-1351.70 -164.32,-1332.18"/>
    </edge>
    <edge id="-S_New_Ramp_Start_8.1" from="92" to="hp9" name="New_Ramp_Start_8" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_8.1_0" index="0" allow="aircraft" speed="5.14" length="72.48" width="15.00" shape="-418.03,-1382.01 -345.55,-1382.48"/>
    </edge>
    <edge id="-S_New_Ramp_Start_8.1h" from="hp9" to="78" name="New_Ramp_Start_8" priority="1" spreadType="center" shape="-333.57,-1382.56 -179.22,-1383.57 -195.53,-1430.19">
        <lane id="-S_New_Ramp_Start_8.1h_0" index="0" allow="aircraft" speed="5.14" length="191.76" width="15.00" shape="-321.59,-1382.64 -179.22,-1383.57 -195.53,-1430.19"/>
    </edge>
    <edge id="-S_New_Ramp_Start_9.1" from="102" to="hp10" name="New_Ramp_Start_9" priority="1" spreadType="center">
        <lane id="-S_New_Ramp_Start_9.1_0" index="0" allow="aircraft" speed="5.14" length="71.74" width="15.00" shape="-438.43,-1434.09 -366.73,-1436.35"/>
    </edge>
    <edge id="-S_New_Ramp_Start_9.1h" from="hp10" to="77" name="New_Ramp_Start_9" priority="1" spreadType="center" shape="-354.83,-1436.73 -50.69,-1446.32 -92.91,-1462.16">
        <lane id="-S_New_Ramp_Start_9.1h_0" index="0" allow="aircraft" speed="5.14" length="337.48" width="15.00" shape="-342.93,-1437.11 -50.69,-1446.32 -92.91,-1462.16"/>
    </edge>
    <edge id="-S_P-00.1" from="156" to="9" name="P-00" priority="1" spreadType="center" shape="21.46,920.04 12.91,921.67 -28.54,939.87">
        <lane id="-S_P-00.1_0" index="0" allow="aircraft" speed="5.14" length="42.32" width="15.00" shape="10.21,922.86 -28.54,939.87"/>
    </edge>
    <edge id="-S_P-02.1" from="155" to="10" name="P-02" priority="1" spreadType="center" shape="-11.04,833.43 -3.83,879.24 -45.28,897.43">
        <lane id="-S_P-02.1_0" index="0" allow="aircraft" speed="5.14" length="79.98" width="15.00" shape="-9.23,844.94 -3.83,879.24 -45.28,897.43"/>
    </edge>
    <edge id="-S_P-04.1" from="155" to="11" name="P-04" priority="1" spreadType="center" shape="-11.04,833.43 -18.87,834.91 -60.33,853.11">
        <lane id="-S_P-04.1_0" index="0" allow="aircraft" speed="5.14" length="41.59" width="15.00" shape="-22.25,836.39 -60.33,853.11"/>
    </edge>
    <edge id="-S_P-06.1" from="154" to="12" name="P-06" priority="1" spreadType="center" shape="-42.05,746.23 -34.70,798.34 -77.72,811.09">
        <lane id="-S_P-06.1_0" index="0" allow="aircraft" speed="5.14" length="85.82" width="15.00" shape="-40.42,757.79 -34.70,798.34 -77.72,811.09"/>
    </edge>
    <edge id="-S_P-08.1" from="154" to="13" name="P-08" priority="1" spreadType="center" shape="-42.05,746.23 -52.14,749.61 -93.59,767.81">
        <lane id="-S_P-08.1_0" index="0" allow="aircraft" speed="5.14" length="44.29" width="15.00" shape="-53.04,750.00 -93.59,767.81"/>
    </edge>
    <edge id="-S_P-10.1" from="153" to="14" name="P-10" priority="1" spreadType="center" shape="-73.21,663.03 -70.77,707.51 -112.22,725.71">
        <lane id="-S_P-10.1_0" index="0" allow="aircraft" speed="5.14" length="78.25" width="15.00" shape="-72.58,674.58 -70.77,707.51 -112.22,725.71"/>
    </edge>
    <edge id="-S_P-12.1" from="153" to="15" name="P-12" priority="1" spreadType="center" shape="-73.21,663.03 -86.46,664.38 -127.92,682.58">
        <lane id="-S_P-12.1_0" index="0" allow="aircraft" speed="5.14" length="47.14" width="15.00" shape="-84.61,664.19 -86.46,664.38 -127.92,682.58"/>
    </edge>
    <edge id="-S_P-14.1" from="152" to="16" name="P-14" priority="1" spreadType="center" shape="-110.29,575.32 -102.65,621.47 -144.10,639.67">
        <lane id="-S_P-14.1_0" index="0" allow="aircraft" speed="5.14" length="80.40" width="15.00" shape="-108.39,586.81 -102.65,621.47 -144.10,639.67"/>
    </edge>
    <edge id="-S_P-16.1" from="152" to="17" name="P-16" priority="1" spreadType="center" shape="-110.29,575.32 -121.00,579.80 -162.45,598.00">
        <lane id="-S_P-16.1_0" index="0" allow="aircraft" speed="5.14" length="45.18" width="15.00" shape="-121.08,579.83 -162.45,598.00"/>
    </edge>
    <edge id="-S_P-18.1" from="151" to="18" name="P-18" priority="1" spreadType="center" shape="-141.50,489.36 -137.47,536.88 -178.92,555.08">
        <lane id="-S_P-18.1_0" index="0" allow="aircraft" speed="5.14" length="81.63" width="15.00" shape="-140.54,500.65 -137.47,536.88 -178.92,555.08"/>
    </edge>
    <edge id="-S_P-20.1" from="151" to="19" name="P-20" priority="1" spreadType="center" shape="-141.50,489.36 -152.36,493.37 -193.81,511.57">
        <lane id="-S_P-20.1_0" index="0" allow="aircraft" speed="5.14" length="45.65" width="15.00" shape="-152.00,493.24 -152.36,493.37 -193.81,511.57"/>
    </edge>
    <edge id="-S_P-22.1" from="150" to="20" name="P-22" priority="1" spreadType="center" shape="-173.07,403.95 -171.17,451.37 -212.63,469.57">
        <lane id="-S_P-22.1_0" index="0" allow="aircraft" speed="5.14" length="81.97" width="15.00" shape="-172.64,414.71 -171.17,451.37 -212.63,469.57"/>
    </edge>
    <edge id="-S_P-24.1" from="150" to="21" name="P-24" priority="1" spreadType="center" shape="-173.07,403.95 -187.24,407.97 -228.70,426.17">
        <lane id="-S_P-24.1_0" index="0" allow="aircraft" speed="5.14" length="49.50" width="15.00" shape="-183.17,406.82 -187.24,407.97 -228.70,426.17"/>
    </edge>
    <edge id="-S_P-26.1" from="150" to="22" name="P-26" priority="1" spreadType="center" shape="-173.07,403.95 -204.05,366.38 -245.51,384.58">
        <lane id="-S_P-26.1_0" index="0" allow="aircraft" speed="5.14" length="83.41" width="15.00" shape="-179.79,395.80 -204.05,366.38 -245.51,384.58"/>
    </edge>
    <edge id="-S_P-28.1" from="149" to="23" name="P-28" priority="1" spreadType="center" shape="-263.28,176.29 -261.74,228.23 -303.19,246.43">
        <lane id="-S_P-28.1_0" index="0" allow="aircraft" speed="5.14" length="86.23" width="15.00" shape="-262.95,187.29 -261.74,228.23 -303.19,246.43"/>
    </edge>
    <edge id="-S_P-30.1" from="149" to="24" name="P-30" priority="1" spreadType="center" shape="-263.28,176.29 -279.27,176.76 -320.73,194.96">
        <lane id="-S_P-30.1_0" index="0" allow="aircraft" speed="5.14" length="50.28" width="15.00" shape="-274.27,176.61 -279.27,176.76 -320.73,194.96"/>
    </edge>
    <edge id="-S_P-32.1" from="148" to="25" name="P-32" priority="1" spreadType="center" shape="-301.94,71.20 -298.06,125.65 -339.51,143.85">
        <lane id="-S_P-32.1_0" index="0" allow="aircraft" speed="5.14" length="89.77" width="15.00" shape="-301.22,81.27 -298.06,125.65 -339.51,143.85"/>
    </edge>
    <edge id="-S_P-34.1" from="148" to="26" name="P-34" priority="1" spreadType="center" shape="-301.94,71.20 -320.16,74.96 -361.62,93.16">
        <lane id="-S_P-34.1_0" index="0" allow="aircraft" speed="5.14" length="53.96" width="15.00" shape="-311.65,73.20 -320.16,74.96 -361.62,93.16"/>
    </edge>
    <edge id="-S_P-36.1" from="136" to="27" name="P-36" priority="1" spreadType="center" shape="-344.51,-83.30 -361.41,-90.66 -400.86,-67.48">
        <lane id="-S_P-36.1_0" index="0" allow="aircraft" speed="5.14" length="52.46" width="15.00" shape="-355.26,-87.98 -361.41,-90.66 -400.86,-67.48"/>
    </edge>
    <edge id="-S_P-38.1" from="135" to="28" name="P-38" priority="1" spreadType="center" shape="-375.29,-160.81 -376.01,-127.29 -415.46,-104.12">
        <lane id="-S_P-38.1_0" index="0" allow="aircraft" speed="5.14" length="67.34" width="15.00" shape="-375.55,-148.88 -376.01,-127.29 -415.46,-104.12"/>
    </edge>
    <edge id="-S_P-40.1" from="135" to="29" name="P-40" priority="1" spreadType="center" shape="-375.29,-160.81 -388.90,-165.81 -428.35,-142.64">
        <lane id="-S_P-40.1_0" index="0" allow="aircraft" speed="5.14" length="48.61" width="15.00" shape="-386.21,-164.82 -388.90,-165.81 -428.35,-142.64"/>
    </edge>
    <edge id="-S_P-42.1" from="134" to="30" name="P-42" priority="1" spreadType="center" shape="-403.45,-233.77 -403.27,-202.59 -442.72,-179.41">
        <lane id="-S_P-42.1_0" index="0" allow="aircraft" speed="5.14" length="64.95" width="15.00" shape="-403.38,-221.79 -403.27,-202.59 -442.72,-179.41"/>
    </edge>
    <edge id="-S_P-44.1" from="134" to="31" name="P-44" priority="1" spreadType="center" shape="-403.45,-233.77 -418.01,-240.49 -457.46,-217.31">
        <lane id="-S_P-44.1_0" index="0" allow="aircraft" speed="5.14" length="50.03" width="15.00" shape="-414.13,-238.70 -418.01,-240.49 -457.46,-217.31"/>
    </edge>
    <edge id="-S_P-46.1" from="133" to="32" name="P-46" priority="1" spreadType="center" shape="-433.14,-308.24 -432.07,-278.58 -471.52,-255.40">
        <lane id="-S_P-46.1_0" index="0" allow="aircraft" speed="5.14" length="63.54" width="15.00" shape="-432.71,-296.36 -432.07,-278.58 -471.52,-255.40"/>
    </edge>
    <edge id="-S_P-48.1" from="133" to="33" name="P-48" priority="1" spreadType="center" shape="-433.14,-308.24 -446.94,-314.29 -486.40,-291.12">
        <lane id="-S_P-48.1_0" index="0" allow="aircraft" speed="5.14" length="49.10" width="15.00" shape="-443.88,-312.95 -446.94,-314.29 -486.40,-291.12"/>
    </edge>
    <edge id="-S_P-50.1" from="132" to="34" name="P-50" priority="1" spreadType="center" shape="-462.39,-383.58 -457.76,-351.92 -497.21,-328.74">
        <lane id="-S_P-50.1_0" index="0" allow="aircraft" speed="5.14" length="66.08" width="15.00" shape="-460.70,-372.03 -457.76,-351.92 -497.21,-328.74"/>
    </edge>
    <edge id="-S_P-52.1" from="132" to="35" name="P-52" priority="1" spreadType="center" shape="-462.39,-383.58 -474.84,-389.18 -514.29,-366.00">
        <lane id="-S_P-52.1_0" index="0" allow="aircraft" speed="5.14" length="47.67" width="15.00" shape="-473.10,-388.40 -474.84,-389.18 -514.29,-366.00"/>
    </edge>
    <edge id="-S_P-54.1" from="131" to="38" name="P-54" priority="1" spreadType="center" shape="-491.20,-457.41 -492.50,-425.76 -531.95,-402.59">
        <lane id="-S_P-54.1_0" index="0" allow="aircraft" speed="5.14" length="66.38" width="15.00" shape="-491.65,-446.37 -492.50,-425.76 -531.95,-402.59"/>
    </edge>
    <edge id="-S_P-56.1" from="131" to="37" name="P-56" priority="1" spreadType="center" shape="-491.20,-457.41 -504.14,-456.80 -545.96,-439.68">
        <lane id="-S_P-56.1_0" index="0" allow="aircraft" speed="5.14" length="47.11" width="15.00" shape="-502.22,-456.89 -504.14,-456.80 -545.96,-439.68"/>
    </edge>
    <edge id="-S_P-58.1" from="130" to="36" name="P-58" priority="1" spreadType="center" shape="-520.26,-531.85 -521.07,-495.48 -562.89,-478.36">
        <lane id="-S_P-58.1_0" index="0" allow="aircraft" speed="5.14" length="72.41" width="15.00" shape="-520.46,-522.69 -521.07,-495.48 -562.89,-478.36"/>
    </edge>
    <edge id="-S_T-01.1" from="155" to="39" name="T-01" priority="1" spreadType="center" shape="-11.04,833.43 -145.06,889.15 -186.51,907.35">
        <lane id="-S_T-01.1_0" index="0" allow="aircraft" speed="5.14" length="178.71" width="15.00" shape="-21.84,837.92 -145.06,889.15 -186.51,907.35"/>
    </edge>
    <edge id="-S_T-02.1" from="155" to="40" name="T-02" priority="1" spreadType="center" shape="-11.04,833.43 -163.79,849.86 -205.24,868.06">
        <lane id="-S_T-02.1_0" index="0" allow="aircraft" speed="5.14" length="187.17" width="15.00" shape="-22.71,834.68 -163.79,849.86 -205.24,868.06"/>
    </edge>
    <edge id="-S_T-03.1" from="155" to="41" name="T-03" priority="1" spreadType="center" shape="-11.04,833.43 -197.95,809.63 -239.40,827.83">
        <lane id="-S_T-03.1_0" index="0" allow="aircraft" speed="5.14" length="221.99" width="15.00" shape="-22.65,831.95 -197.95,809.63 -239.40,827.83"/>
    </edge>
    <edge id="-S_T-04.1" from="154" to="42" name="T-04" priority="1" spreadType="center" shape="-42.05,746.23 -215.84,763.68 -257.29,781.87">
        <lane id="-S_T-04.1_0" index="0" allow="aircraft" speed="5.14" length="208.19" width="15.00" shape="-53.74,747.40 -215.84,763.68 -257.29,781.87"/>
    </edge>
    <edge id="-S_T-05.1" from="153" to="43" name="T-05" priority="1" spreadType="center" shape="-73.21,663.03 -233.59,716.43 -275.05,734.63">
        <lane id="-S_T-05.1_0" index="0" allow="aircraft" speed="5.14" length="202.98" width="15.00" shape="-83.96,666.61 -233.59,716.43 -275.05,734.63"/>
    </edge>
    <edge id="-S_T-06.1" from="153" to="44" name="T-06" priority="1" spreadType="center" shape="-73.21,663.03 -250.35,668.88 -291.80,687.08">
        <lane id="-S_T-06.1_0" index="0" allow="aircraft" speed="5.14" length="210.89" width="15.00" shape="-84.82,663.41 -250.35,668.88 -291.80,687.08"/>
    </edge>
    <edge id="-S_T-07.1" from="152" to="45" name="T-07" priority="1" spreadType="center" shape="-110.29,575.32 -271.31,624.83 -312.76,643.03">
        <lane id="-S_T-07.1_0" index="0" allow="aircraft" speed="5.14" length="202.13" width="15.00" shape="-121.38,578.73 -271.31,624.83 -312.76,643.03"/>
    </edge>
    <edge id="-S_T-08.1" from="152" to="46" name="T-08" priority="1" spreadType="center" shape="-110.29,575.32 -287.65,576.23 -329.10,594.43">
        <lane id="-S_T-08.1_0" index="0" allow="aircraft" speed="5.14" length="210.65" width="15.00" shape="-122.27,575.38 -287.65,576.23 -329.10,594.43"/>
    </edge>
    <edge id="-S_T-09.1" from="151" to="47" name="T-09" priority="1" spreadType="center" shape="-141.50,489.36 -305.67,529.09 -347.12,547.29">
        <lane id="-S_T-09.1_0" index="0" allow="aircraft" speed="5.14" length="203.03" width="15.00" shape="-152.34,491.98 -305.67,529.09 -347.12,547.29"/>
    </edge>
    <edge id="-S_T-10.1" from="151" to="48" name="T-10" priority="1" spreadType="center" shape="-141.50,489.36 -322.65,489.14 -364.11,507.35">
        <lane id="-S_T-10.1_0" index="0" allow="aircraft" speed="5.14" length="214.90" width="15.00" shape="-153.04,489.35 -322.65,489.14 -364.11,507.35"/>
    </edge>
    <edge id="-S_T-11.1" from="150" to="51" name="T-11" priority="1" spreadType="center" shape="-173.07,403.95 -337.06,453.39 -378.51,471.59">
        <lane id="-S_T-11.1_0" index="0" allow="aircraft" speed="5.14" length="206.04" width="15.00" shape="-183.13,406.98 -337.06,453.39 -378.51,471.59"/>
    </edge>
    <edge id="-S_T-12.1" from="150" to="50" name="T-12" priority="1" spreadType="center" shape="-173.07,403.95 -362.38,387.63 -403.83,405.83">
        <lane id="-S_T-12.1_0" index="0" allow="aircraft" speed="5.14" length="224.62" width="15.00" shape="-183.70,403.03 -362.38,387.63 -403.83,405.83"/>
    </edge>
    <edge id="-S_T-12A.1" from="150" to="49" name="T-12A" priority="1" spreadType="center" shape="-173.07,403.95 -341.63,343.01 -373.39,378.10">
        <lane id="-S_T-12A.1_0" index="0" allow="aircraft" speed="5.14" length="216.02" width="15.00" shape="-182.98,400.37 -341.63,343.01 -373.39,378.10"/>
    </edge>
    <edge id="-S_T-13.1" from="149" to="52" name="T-13" priority="1" spreadType="center" shape="-263.28,176.29 -391.65,312.83 -433.10,331.03">
        <lane id="-S_T-13.1_0" index="0" allow="aircraft" speed="5.14" length="221.97" width="15.00" shape="-270.62,184.09 -391.65,312.83 -433.10,331.03"/>
    </edge>
    <edge id="-S_T-14.1" from="149" to="53" name="T-14" priority="1" spreadType="center" shape="-263.28,176.29 -422.82,236.58 -464.28,254.78">
        <lane id="-S_T-14.1_0" index="0" allow="aircraft" speed="5.14" length="205.07" width="15.00" shape="-273.34,180.09 -422.82,236.58 -464.28,254.78"/>
    </edge>
    <edge id="-S_T-15.1" from="149" to="54" name="T-15" priority="1" spreadType="center" shape="-263.28,176.29 -435.89,163.13 -478.67,176.90">
        <lane id="-S_T-15.1_0" index="0" allow="aircraft" speed="5.14" length="207.16" width="15.00" shape="-274.14,175.46 -435.89,163.13 -478.67,176.90"/>
    </edge>
    <edge id="-S_T-16.1" from="148" to="55" name="T-16" priority="1" spreadType="center" shape="-301.94,71.20 -499.46,48.70 -540.91,66.90">
        <lane id="-S_T-16.1_0" index="0" allow="aircraft" speed="5.14" length="234.06" width="15.00" shape="-311.89,70.07 -499.46,48.70 -540.91,66.90"/>
    </edge>
    <edge id="-S_T-17.1" from="147" to="56" name="T-17" priority="1" spreadType="center" shape="-374.69,-72.51 -521.30,-22.09 -562.75,-3.89">
        <lane id="-S_T-17.1_0" index="0" allow="aircraft" speed="5.14" length="188.69" width="15.00" shape="-385.68,-68.73 -521.30,-22.09 -562.75,-3.89"/>
    </edge>
    <edge id="-S_T-18.1" from="147" to="57" name="T-18" priority="1" spreadType="center" shape="-374.69,-72.51 -546.23,-84.76 -587.69,-66.56">
        <lane id="-S_T-18.1_0" index="0" allow="aircraft" speed="5.14" length="205.45" width="15.00" shape="-386.46,-73.35 -546.23,-84.76 -587.69,-66.56"/>
    </edge>
    <edge id="-S_T-19.1" from="146" to="60" name="T-19" priority="1" spreadType="center" shape="-408.25,-149.09 -574.75,-146.24 -616.20,-128.04">
        <lane id="-S_T-19.1_0" index="0" allow="aircraft" speed="5.14" length="199.85" width="15.00" shape="-420.20,-148.89 -574.75,-146.24 -616.20,-128.04"/>
    </edge>
    <edge id="-S_T-20.1" from="145" to="62" name="T-20" priority="1" spreadType="center" shape="-436.41,-222.47 -603.96,-205.25 -645.93,-188.59">
        <lane id="-S_T-20.1_0" index="0" allow="aircraft" speed="5.14" length="201.85" width="15.00" shape="-448.09,-221.27 -603.96,-205.25 -645.93,-188.59"/>
    </edge>
    <edge id="-S_T-21.1" from="144" to="67" name="T-21" priority="1" spreadType="center" shape="-465.66,-297.38 -628.47,-267.46 -670.59,-251.30">
        <lane id="-S_T-21.1_0" index="0" allow="aircraft" speed="5.14" length="199.02" width="15.00" shape="-477.10,-295.28 -628.47,-267.46 -670.59,-251.30"/>
    </edge>
    <edge id="-S_T-21B.1" from="144" to="66" name="T-21B" priority="1" spreadType="center" shape="-465.66,-297.38 -640.20,-302.39 -681.18,-282.85">
        <lane id="-S_T-21B.1_0" index="0" allow="aircraft" speed="5.14" length="208.10" width="15.00" shape="-477.57,-297.72 -640.20,-302.39 -681.18,-282.85"/>
    </edge>
    <edge id="-S_T-22.1" from="143" to="69" name="T-22" priority="1" spreadType="center" shape="-492.29,-373.16 -638.95,-340.91 -679.73,-320.87">
        <lane id="-S_T-22.1_0" index="0" allow="aircraft" speed="5.14" length="184.00" width="15.00" shape="-503.62,-370.67 -638.95,-340.91 -679.73,-320.87"/>
    </edge>
    <edge id="-S_T-23.1" from="146" to="59" name="T-23" priority="1" spreadType="center" shape="-408.25,-149.09 -534.30,-161.53 -574.81,-140.80">
        <lane id="-S_T-23.1_0" index="0" allow="aircraft" speed="5.14" length="160.42" width="15.00" shape="-419.94,-150.24 -534.30,-161.53 -574.81,-140.80"/>
    </edge>
    <edge id="-S_T-24.1" from="145" to="58" name="T-24" priority="1" spreadType="center" shape="-436.41,-222.47 -546.23,-189.36 -588.44,-173.52">
        <lane id="-S_T-24.1_0" index="0" allow="aircraft" speed="5.14" length="148.19" width="15.00" shape="-447.51,-219.12 -546.23,-189.36 -588.44,-173.52"/>
    </edge>
    <edge id="-S_T-25.1" from="145" to="61" name="T-25" priority="1" spreadType="center" shape="-436.41,-222.47 -557.61,-226.17 -599.01,-207.81">
        <lane id="-S_T-25.1_0" index="0" allow="aircraft" speed="5.14" length="154.64" width="15.00" shape="-448.31,-222.83 -557.61,-226.17 -599.01,-207.81"/>
    </edge>
    <edge id="-S_T-26.1" from="144" to="63" name="T-26" priority="1" spreadType="center" shape="-465.66,-297.38 -573.51,-262.70 -614.82,-244.09">
        <lane id="-S_T-26.1_0" index="0" allow="aircraft" speed="5.14" length="146.99" width="15.00" shape="-476.71,-293.83 -573.51,-262.70 -614.82,-244.09"/>
    </edge>
    <edge id="-S_T-27.1" from="144" to="64" name="T-27" priority="1" spreadType="center" shape="-465.66,-297.38 -588.08,-297.12 -629.09,-277.68">
        <lane id="-S_T-27.1_0" index="0" allow="aircraft" speed="5.14" length="155.81" width="15.00" shape="-477.65,-297.35 -588.08,-297.12 -629.09,-277.68"/>
    </edge>
    <edge id="-S_T-28.1" from="143" to="65" name="T-28" priority="1" spreadType="center" shape="-492.29,-373.16 -601.94,-332.11 -642.52,-311.55">
        <lane id="-S_T-28.1_0" index="0" allow="aircraft" speed="5.14" length="150.93" width="15.00" shape="-503.19,-369.08 -601.94,-332.11 -642.52,-311.55"/>
    </edge>
    <edge id="-S_T-29.1" from="143" to="68" name="T-29" priority="1" spreadType="center" shape="-492.29,-373.16 -613.93,-360.42 -656.14,-344.58">
        <lane id="-S_T-29.1_0" index="0" allow="aircraft" speed="5.14" length="155.65" width="15.00" shape="-503.96,-371.94 -613.93,-360.42 -656.14,-344.58"/>
    </edge>
    <edge id="-TS.1" from="105" to="104" name="TS" priority="2" spreadType="center">
        <lane id="-TS.1_0" index="0" allow="aircraft" speed="12.86" length="16.45" width="15.00" shape="386.94,1531.60 373.53,1541.13"/>
    </edge>
    <edge id="-TS.2" from="106" to="hp26" name="TS" priority="2" spreadType="center">
        <lane id="-TS.2_0" index="0" allow="aircraft" speed="12.86" length="93.35" width="15.00" shape="444.47,1447.19 392.43,1524.69"/>
    </edge>
    <edge id="-TS.2h" from="hp26" to="105" name="TS" priority="2" spreadType="center">
        <lane id="-TS.2h_0" index="0" allow="aircraft" speed="12.86" length="1.07" width="15.00" shape="390.23,1527.95 389.64,1528.84"/>
    </edge>
    <edge id="-TS.3" from="110" to="hp27" name="TS" priority="2" spreadType="center" shape="-648.78,-1364.11 -745.81,-1390.37 -755.13,-1388.71">
        <lane id="-TS.3_0" index="0" allow="aircraft" speed="12.86" length="86.67" width="15.00" shape="-659.97,-1367.14 -743.64,-1389.78"/>
    </edge>
    <edge id="-TS.3h" from="hp27" to="108" name="TS" priority="2" spreadType="center">
        <lane id="-TS.3h_0" index="0" allow="aircraft" speed="12.86" length="6.61" width="15.00" shape="-766.37,-1386.71 -772.88,-1385.55"/>
    </edge>
    <edge id="-TW.1" from="124" to="104" name="TW" priority="2" spreadType="center" shape="55.00,909.66 63.20,932.15 95.95,1011.50 296.92,1524.08 335.48,1552.19 363.94,1547.93">
        <lane id="-TW.1_0" index="0" allow="aircraft" speed="12.86" length="713.55" width="15.00" shape="58.99,920.59 63.20,932.15 95.95,1011.50 296.92,1524.08 335.48,1552.19 352.40,1549.66"/>
    </edge>
    <edge id="-TW.10" from="123" to="122" name="TW" priority="2" spreadType="center">
        <lane id="-TW.10_0" index="0" allow="aircraft" speed="12.86" length="71.46" width="15.00" shape="17.89,812.95 -8.52,746.54"/>
    </edge>
    <edge id="-TW.11" from="124" to="123" name="TW" priority="2" spreadType="center">
        <lane id="-TW.11_0" index="0" allow="aircraft" speed="12.86" length="68.62" width="15.00" shape="50.84,898.78 26.36,834.67"/>
    </edge>
    <edge id="-TW.12" from="128" to="127" name="TW" priority="2" spreadType="center">
        <lane id="-TW.12_0" index="0" allow="aircraft" speed="12.86" length="63.37" width="15.00" shape="-576.84,-677.05 -599.77,-736.12"/>
    </edge>
    <edge id="-TW.13" from="129" to="128" name="TW" priority="2" spreadType="center">
        <lane id="-TW.13_0" index="0" allow="aircraft" speed="12.86" length="56.39" width="15.00" shape="-550.71,-610.15 -571.24,-662.67"/>
    </edge>
    <edge id="-TW.14" from="130" to="129" name="TW" priority="2" spreadType="center">
        <lane id="-TW.14_0" index="0" allow="aircraft" speed="12.86" length="58.26" width="15.00" shape="-523.50,-540.19 -544.61,-594.49"/>
    </edge>
    <edge id="-TW.15" from="131" to="130" name="TW" priority="2" spreadType="center">
        <lane id="-TW.15_0" index="0" allow="aircraft" speed="12.86" length="60.13" width="15.00" shape="-495.14,-467.50 -517.01,-523.52"/>
    </edge>
    <edge id="-TW.16" from="132" to="131" name="TW" priority="2" spreadType="center">
        <lane id="-TW.16_0" index="0" allow="aircraft" speed="12.86" length="56.74" width="15.00" shape="-466.63,-394.45 -487.26,-447.31"/>
    </edge>
    <edge id="-TW.17" from="133" to="132" name="TW" priority="2" spreadType="center">
        <lane id="-TW.17_0" index="0" allow="aircraft" speed="12.86" length="57.50" width="15.00" shape="-437.36,-319.11 -458.17,-372.71"/>
    </edge>
    <edge id="-TW.18" from="134" to="133" name="TW" priority="2" spreadType="center">
        <lane id="-TW.18_0" index="0" allow="aircraft" speed="12.86" length="56.83" width="15.00" shape="-407.77,-244.61 -428.82,-297.40"/>
    </edge>
    <edge id="-TW.19" from="135" to="134" name="TW" priority="2" spreadType="center">
        <lane id="-TW.19_0" index="0" allow="aircraft" speed="12.86" length="54.89" width="15.00" shape="-379.49,-171.68 -399.25,-222.89"/>
    </edge>
    <edge id="-TW.2" from="127" to="108" name="TW" priority="2" spreadType="center" shape="-602.42,-742.94 -826.97,-1320.80 -823.20,-1354.73 -784.13,-1383.55">
        <lane id="-TW.2_0" index="0" allow="aircraft" speed="12.86" length="683.81" width="15.00" shape="-605.07,-749.77 -826.97,-1320.80 -823.20,-1354.73 -793.39,-1376.72"/>
    </edge>
    <edge id="-TW.20" from="136" to="135" name="TW" priority="2" spreadType="center">
        <lane id="-TW.20_0" index="0" allow="aircraft" speed="12.86" length="60.06" width="15.00" shape="-348.82,-94.14 -370.98,-149.97"/>
    </edge>
    <edge id="-TW.3" from="136" to="116" name="TW" priority="2" spreadType="center" shape="-344.51,-83.30 -331.11,-50.43 -287.27,37.84 -278.89,59.97">
        <lane id="-TW.3_0" index="0" allow="aircraft" speed="12.86" length="136.08" width="15.00" shape="-340.10,-72.48 -331.11,-50.43 -287.27,37.84 -282.41,50.66"/>
    </edge>
    <edge id="-TW.4" from="117" to="116" name="TW" priority="2" spreadType="center">
        <lane id="-TW.4_0" index="0" allow="aircraft" speed="12.86" length="93.60" width="15.00" shape="-241.26,156.46 -275.27,69.26"/>
    </edge>
    <edge id="-TW.5" from="118" to="117" name="TW" priority="2" spreadType="center">
        <lane id="-TW.5_0" index="0" allow="aircraft" speed="12.86" length="224.57" width="15.00" shape="-151.14,385.49 -233.40,176.53"/>
    </edge>
    <edge id="-TW.6" from="119" to="118" name="TW" priority="2" spreadType="center">
        <lane id="-TW.6_0" index="0" allow="aircraft" speed="12.86" length="68.38" width="15.00" shape="-118.53,468.86 -143.42,405.18"/>
    </edge>
    <edge id="-TW.7" from="120" to="119" name="TW" priority="2" spreadType="center">
        <lane id="-TW.7_0" index="0" allow="aircraft" speed="12.86" length="69.57" width="15.00" shape="-84.65,554.42 -110.30,489.75"/>
    </edge>
    <edge id="-TW.8" from="121" to="120" name="TW" priority="2" spreadType="center">
        <lane id="-TW.8_0" index="0" allow="aircraft" speed="12.86" length="71.06" width="15.00" shape="-49.96,642.21 -76.06,576.12"/>
    </edge>
    <edge id="-TW.9" from="122" to="121" name="TW" priority="2" spreadType="center">
        <lane id="-TW.9_0" index="0" allow="aircraft" speed="12.86" length="66.15" width="15.00" shape="-17.14,724.86 -41.57,663.38"/>
    </edge>
    <edge id="RA.1" from="116" to="148" name="RA" priority="2" spreadType="center">
        <lane id="RA.1_0" index="0" allow="aircraft" speed="12.86" length="5.45" width="15.00" shape="-287.96,64.39 -292.86,66.78"/>
    </edge>
    <edge id="RA.10" from="127" to="138" name="RA" priority="2" spreadType="center">
        <lane id="RA.10_0" index="0" allow="aircraft" speed="12.86" length="4.05" width="15.00" shape="-609.12,-739.80 -612.78,-738.08"/>
    </edge>
    <edge id="RA.11" from="128" to="139" name="RA" priority="2" spreadType="center">
        <lane id="RA.11_0" index="0" allow="aircraft" speed="12.86" length="4.39" width="15.00" shape="-581.20,-666.94 -585.26,-665.28"/>
    </edge>
    <edge id="RA.12" from="129" to="140" name="RA" priority="2" spreadType="center">
        <lane id="RA.12_0" index="0" allow="aircraft" speed="12.86" length="4.63" width="15.00" shape="-555.31,-598.67 -559.49,-596.68"/>
    </edge>
    <edge id="RA.13" from="130" to="141" name="RA" priority="2" spreadType="center">
        <lane id="RA.13_0" index="0" allow="aircraft" speed="12.86" length="5.22" width="15.00" shape="-528.75,-529.20 -533.73,-527.65"/>
    </edge>
    <edge id="RA.14" from="131" to="142" name="RA" priority="2" spreadType="center">
        <lane id="RA.14_0" index="0" allow="aircraft" speed="12.86" length="6.25" width="15.00" shape="-501.36,-453.70 -507.24,-451.56"/>
    </edge>
    <edge id="RA.15" from="132" to="143" name="RA" priority="2" spreadType="center">
        <lane id="RA.15_0" index="0" allow="aircraft" speed="12.86" length="8.42" width="15.00" shape="-473.36,-379.76 -481.32,-376.98"/>
    </edge>
    <edge id="RA.16" from="133" to="144" name="RA" priority="2" spreadType="center">
        <lane id="RA.16_0" index="0" allow="aircraft" speed="12.86" length="11.06" width="15.00" shape="-444.15,-304.56 -454.65,-301.06"/>
    </edge>
    <edge id="RA.17" from="134" to="145" name="RA" priority="2" spreadType="center">
        <lane id="RA.17_0" index="0" allow="aircraft" speed="12.86" length="11.61" width="15.00" shape="-414.44,-230.00 -425.42,-226.24"/>
    </edge>
    <edge id="RA.18" from="135" to="146" name="RA" priority="2" spreadType="center">
        <lane id="RA.18_0" index="0" allow="aircraft" speed="12.86" length="11.73" width="15.00" shape="-386.24,-156.91 -397.30,-152.99"/>
    </edge>
    <edge id="RA.19" from="136" to="147" name="RA" priority="2" spreadType="center">
        <lane id="RA.19_0" index="0" allow="aircraft" speed="12.86" length="8.78" width="15.00" shape="-355.47,-79.38 -363.73,-76.43"/>
    </edge>
    <edge id="RA.2" from="117" to="149" name="RA" priority="2" spreadType="center">
        <lane id="RA.2_0" index="0" allow="aircraft" speed="12.86" length="6.20" width="15.00" shape="-247.41,170.30 -253.21,172.49"/>
    </edge>
    <edge id="RA.3" from="118" to="150" name="RA" priority="2" spreadType="center">
        <lane id="RA.3_0" index="0" allow="aircraft" speed="12.86" length="6.15" width="15.00" shape="-157.25,398.67 -163.09,400.61"/>
    </edge>
    <edge id="RA.4" from="119" to="151" name="RA" priority="2" spreadType="center">
        <lane id="RA.4_0" index="0" allow="aircraft" speed="12.86" length="6.46" width="15.00" shape="-124.94,483.21 -131.00,485.46"/>
    </edge>
    <edge id="RA.5" from="120" to="152" name="RA" priority="2" spreadType="center">
        <lane id="RA.5_0" index="0" allow="aircraft" speed="12.86" length="8.36" width="15.00" shape="-91.36,568.97 -99.28,571.62"/>
    </edge>
    <edge id="RA.6" from="121" to="153" name="RA" priority="2" spreadType="center">
        <lane id="RA.6_0" index="0" allow="aircraft" speed="12.86" length="6.55" width="15.00" shape="-56.43,656.77 -62.57,659.06"/>
    </edge>
    <edge id="RA.7" from="122" to="154" name="RA" priority="2" spreadType="center">
        <lane id="RA.7_0" index="0" allow="aircraft" speed="12.86" length="7.80" width="15.00" shape="-23.77,739.64 -31.11,742.29"/>
    </edge>
    <edge id="RA.8" from="123" to="155" name="RA" priority="2" spreadType="center">
        <lane id="RA.8_0" index="0" allow="aircraft" speed="12.86" length="11.42" width="15.00" shape="11.07,827.02 0.09,830.20"/>
    </edge>
    <edge id="RA.9" from="124" to="156" name="RA" priority="2" spreadType="center">
        <lane id="RA.9_0" index="0" allow="aircraft" speed="12.86" length="11.91" width="15.00" shape="43.92,913.09 32.54,916.61"/>
    </edge>
    <edge id="RWY03L.1" from="thr03L" to="110" name="03L" priority="3" spreadType="center">
        <lane id="RWY03L.1_0" index="0" allow="aircraft" speed="80.00" length="20.06" width="45.00" shape="-660.38,-1393.63 -653.04,-1374.97"/>
    </edge>
    <edge id="RWY03L.2" from="110" to="107" name="03L" priority="3" spreadType="center">
        <lane id="RWY03L.2_0" index="0" allow="aircraft" speed="80.00" length="14.87" width="45.00" shape="-644.52,-1353.25 -639.08,-1339.41"/>
    </edge>
    <edge id="RWY03L.3" from="107" to="x2" name="03L" priority="3" spreadType="center">
        <lane id="RWY03L.3_0" index="0" allow="aircraft" speed="80.00" length="573.11" width="45.00" shape="-630.56,-1317.69 -421.12,-784.23"/>
    </edge>
    <edge id="RWY03L.4" from="x2" to="x1" name="03L" priority="3" spreadType="center">
        <lane id="RWY03L.4_0" index="0" allow="aircraft" speed="80.00" length="1411.39" width="45.00" shape="-412.60,-762.51 103.18,551.25"/>
    </edge>
    <edge id="RWY03L.5" from="x1" to="103" name="03L" priority="3" spreadType="center">
        <lane id="RWY03L.5_0" index="0" allow="aircraft" speed="80.00" length="870.31" width="45.00" shape="111.70,572.97 429.75,1383.08"/>
    </edge>
    <edge id="RWY03L.6" from="103" to="106" name="03L" priority="3" spreadType="center">
        <lane id="RWY03L.6_0" index="0" allow="aircraft" speed="80.00" length="23.35" width="45.00" shape="438.27,1404.80 446.80,1426.53"/>
    </edge>
    <edge id="RWY03L.7" from="106" to="x3" name="03L" priority="3" spreadType="center">
        <lane id="RWY03L.7_0" index="0" allow="aircraft" speed="80.00" length="22.30" width="45.00" shape="455.32,1448.25 463.48,1469.01"/>
    </edge>
    <edge id="RWY03L.8" from="x3" to="thr21R" name="03L" priority="3" spreadType="center">
        <lane id="RWY03L.8_0" index="0" allow="aircraft" speed="80.00" length="5.98" width="45.00" shape="466.26,1476.08 468.44,1481.65"/>
    </edge>
    <edge id="RWY03R.1" from="thr03R" to="102" name="03R" priority="3" spreadType="center">
        <lane id="RWY03R.1_0" index="0" allow="aircraft" speed="80.00" length="38.50" width="45.00" shape="-468.65,-1480.41 -454.59,-1444.57"/>
    </edge>
    <edge id="RWY03R.2" from="102" to="92" name="03R" priority="3" spreadType="center">
        <lane id="RWY03R.2_0" index="0" allow="aircraft" speed="80.00" length="32.30" width="45.00" shape="-446.07,-1422.85 -434.27,-1392.79"/>
    </edge>
    <edge id="RWY03R.3" from="92" to="91" name="03R" priority="3" spreadType="center">
        <lane id="RWY03R.3_0" index="0" allow="aircraft" speed="80.00" length="2907.20" width="45.00" shape="-425.75,-1371.07 636.27,1335.21"/>
    </edge>
    <edge id="RWY03R.4" from="91" to="96" name="03R" priority="3" spreadType="center">
        <lane id="RWY03R.4_0" index="0" allow="aircraft" speed="80.00" length="7.08" width="45.00" shape="644.79,1356.93 647.38,1363.51"/>
    </edge>
    <edge id="RWY03R.5" from="96" to="thr21L" name="03R" priority="3" spreadType="center">
        <lane id="RWY03R.5_0" index="0" allow="aircraft" speed="80.00" length="21.34" width="45.00" shape="655.90,1385.23 663.69,1405.09"/>
    </edge>
    <edge id="RWY21L.1" from="102" to="thr03R" name="21L" priority="3" spreadType="center">
        <lane id="RWY21L.1_0" index="0" allow="aircraft" speed="80.00" length="38.50" width="45.00" shape="-454.59,-1444.57 -468.65,-1480.41"/>
    </edge>
    <edge id="RWY21L.2" from="92" to="102" name="21L" priority="3" spreadType="center">
        <lane id="RWY21L.2_0" index="0" allow="aircraft" speed="80.00" length="32.30" width="45.00" shape="-434.27,-1392.79 -446.07,-1422.85"/>
    </edge>
    <edge id="RWY21L.3" from="91" to="92" name="21L" priority="3" spreadType="center">
        <lane id="RWY21L.3_0" index="0" allow="aircraft" speed="80.00" length="2907.20" width="45.00" shape="636.27,1335.21 -425.75,-1371.07"/>
    </edge>
    <edge id="RWY21L.4" from="96" to="91" name="21L" priority="3" spreadType="center">
        <lane id="RWY21L.4_0" index="0" allow="aircraft" speed="80.00" length="7.08" width="45.00" shape="647.38,1363.51 644.79,1356.93"/>
    </edge>
    <edge id="RWY21L.5" from="thr21L" to="96" name="21L" priority="3" spreadType="center">
        <lane id="RWY21L.5_0" index="0" allow="aircraft" speed="80.00" length="21.34" width="45.00" shape="663.69,1405.09 655.90,1385.23"/>
    </edge>
    <edge id="RWY21R.1" from="110" to="thr03L" name="21R" priority="3" spreadType="center">
        <lane id="RWY21R.1_0" index="0" allow="aircraft" speed="80.00" length="20.06" width="45.00" shape="-653.04,-1374.97 -660.38,-1393.63"/>
    </edge>
    <edge id="RWY21R.2" from="107" to="110" name="21R" priority="3" spreadType="center">
        <lane id="RWY21R.2_0" index="0" allow="aircraft" speed="80.00" length="14.87" width="45.00" shape="-639.08,-1339.41 -644.52,-1353.25"/>
    </edge>
    <edge id="RWY21R.3" from="x2" to="107" name="21R" priority="3" spreadType="center">
        <lane id="RWY21R.3_0" index="0" allow="aircraft" speed="80.00" length="573.11" width="45.00" shape="-421.12,-784.23 -630.56,-1317.69"/>
    </edge>
    <edge id="RWY21R.4" from="x1" to="x2" name="21R" priority="3" spreadType="center">
        <lane id="RWY21R.4_0" index="0" allow="aircraft" speed="80.00" length="1411.39" width="45.00" shape="103.18,551.25 -412.60,-762.51"/>
    </edge>
    <edge id="RWY21R.5" from="103" to="x1" name="21R" priority="3" spreadType="center">
        <lane id="RWY21R.5_0" index="0" allow="aircraft" speed="80.00" length="870.31" width="45.00" shape="429.75,1383.08 111.70,572.97"/>
    </edge>
    <edge id="RWY21R.6" from="106" to="103" name="21R" priority="3" spreadType="center">
        <lane id="RWY21R.6_0" index="0" allow="aircraft" speed="80.00" length="23.35" width="45.00" shape="446.80,1426.53 438.27,1404.80"/>
    </edge>
    <edge id="RWY21R.7" from="x3" to="106" name="21R" priority="3" spreadType="center">
        <lane id="RWY21R.7_0" index="0" allow="aircraft" speed="80.00" length="22.30" width="45.00" shape="463.48,1469.01 455.32,1448.25"/>
    </edge>
    <edge id="RWY21R.8" from="thr21R" to="x3" name="21R" priority="3" spreadType="center">
        <lane id="RWY21R.8_0" index="0" allow="aircraft" speed="80.00" length="5.98" width="45.00" shape="468.44,1481.65 466.26,1476.08"/>
    </edge>
    <edge id="RW_03R_21L.1" from="96" to="hp1" name="RW 03R 21L" priority="2" spreadType="center" shape="651.64,1374.37 621.15,1407.55 601.47,1419.92 576.59,1429.50">
        <lane id="RW_03R_21L.1_0" index="0" allow="aircraft" speed="12.86" length="71.81" width="15.00" shape="643.79,1382.91 621.15,1407.55 601.47,1419.92 587.37,1425.35"/>
    </edge>
    <edge id="RW_03R_21L.1h" from="hp1" to="hp3" name="RW 03R 21L" priority="2" spreadType="center">
        <lane id="RW_03R_21L.1h_0" index="0" allow="aircraft" speed="12.86" length="6.62" width="15.00" shape="565.81,1433.65 559.63,1436.04"/>
    </edge>
    <edge id="RW_03R_21L.1hh" from="hp3" to="x3" name="RW 03R 21L" priority="2" spreadType="center">
        <lane id="RW_03R_21L.1hh_0" index="0" allow="aircraft" speed="12.86" length="74.65" width="15.00" shape="538.07,1444.34 468.41,1471.19"/>
    </edge>
    <edge id="RW_03R_21L.2" from="102" to="hp2" name="RW 03R 21L" priority="2" spreadType="center" shape="-450.33,-1433.71 -502.06,-1448.71 -546.65,-1432.80">
        <lane id="RW_03R_21L.2_0" index="0" allow="aircraft" speed="12.86" length="77.98" width="15.00" shape="-461.46,-1436.94 -502.06,-1448.71 -535.70,-1436.71"/>
    </edge>
    <edge id="RW_03R_21L.2h" from="hp2" to="hp4" name="RW 03R 21L" priority="2" spreadType="center" shape="-546.65,-1432.80 -561.69,-1427.44 -579.79,-1434.64">
        <lane id="RW_03R_21L.2h_0" index="0" allow="aircraft" speed="12.86" length="12.14" width="15.00" shape="-557.61,-1428.89 -561.69,-1427.44 -568.94,-1430.32"/>
    </edge>
    <edge id="RW_03R_21L.2hh" from="hp4" to="thr03L" name="RW 03R 21L" priority="2" spreadType="center" shape="-579.79,-1434.64 -622.02,-1451.44 -664.64,-1404.49">
        <lane id="RW_03R_21L.2hh_0" index="0" allow="aircraft" speed="12.86" length="85.58" width="15.00" shape="-590.63,-1438.95 -622.02,-1451.44 -656.84,-1413.08"/>
    </edge>
    <edge id="RW_03R_21L.3" from="105" to="hp5" name="RW 03R 21L" priority="2" spreadType="center">
        <lane id="RW_03R_21L.3_0" index="0" allow="aircraft" speed="12.86" length="1.09" width="15.00" shape="389.69,1528.89 390.34,1528.02"/>
    </edge>
    <edge id="RW_03R_21L.3h" from="hp5" to="x3" name="RW 03R 21L" priority="2" spreadType="center" shape="391.49,1526.44 417.58,1490.76 464.87,1472.55">
        <lane id="RW_03R_21L.3h_0" index="0" allow="aircraft" speed="12.86" length="89.11" width="15.00" shape="392.65,1524.86 417.58,1490.76 461.32,1473.92"/>
    </edge>
    <edge id="RW_03R_21L.4" from="108" to="hp6" name="RW 03R 21L" priority="2" spreadType="center">
        <lane id="RW_03R_21L.4_0" index="0" allow="aircraft" speed="12.86" length="8.78" width="15.00" shape="-776.22,-1391.74 -770.12,-1398.05"/>
    </edge>
    <edge id="RW_03R_21L.4h" from="hp6" to="thr03L" name="RW 03R 21L" priority="2" spreadType="center" shape="-762.07,-1406.39 -736.46,-1432.92 -664.64,-1404.49">
        <lane id="RW_03R_21L.4h_0" index="0" allow="aircraft" speed="12.86" length="90.85" width="15.00" shape="-754.02,-1414.73 -736.46,-1432.92 -675.49,-1408.78"/>
    </edge>
    <edge id="S_AG_L-10.1" from="72" to="140" name="AG_L-10" priority="1" spreadType="center" shape="-778.70,-548.26 -803.81,-589.62 -567.16,-593.02">
        <lane id="S_AG_L-10.1_0" index="0" allow="aircraft" speed="5.14" length="276.44" width="15.00" shape="-778.70,-548.26 -803.81,-589.62 -575.78,-592.90"/>
    </edge>
    <edge id="S_AG_L-11.1" from="73" to="139" name="AG_L-11" priority="1" spreadType="center" shape="-797.99,-596.54 -827.66,-633.89 -592.42,-662.35">
        <lane id="S_AG_L-11.1_0" index="0" allow="aircraft" speed="5.14" length="276.92" width="15.00" shape="-797.99,-596.54 -827.66,-633.89 -600.10,-661.42"/>
    </edge>
    <edge id="S_AG_L-9.1" from="71" to="141" name="AG_L-9" priority="1" spreadType="center" shape="-762.12,-505.04 -796.36,-537.03 -542.23,-525.00">
        <lane id="S_AG_L-9.1_0" index="0" allow="aircraft" speed="5.14" length="292.17" width="15.00" shape="-762.12,-505.04 -796.36,-537.03 -551.32,-525.43"/>
    </edge>
    <edge id="S_HELI.1" from="70" to="142" name="HELI" priority="1" spreadType="center" shape="-711.97,-388.45 -727.71,-435.31 -517.40,-447.85">
        <lane id="S_HELI.1_0" index="0" allow="aircraft" speed="5.14" length="249.12" width="15.00" shape="-711.97,-388.45 -727.71,-435.31 -528.37,-447.20"/>
    </edge>
    <edge id="S_L-1.1" from="0" to="141" name="L-1" priority="1" spreadType="center" shape="-612.64,-496.96 -628.80,-543.63 -542.23,-525.00">
        <lane id="S_L-1.1_0" index="0" allow="aircraft" speed="5.14" length="129.04" width="15.00" shape="-612.64,-496.96 -628.80,-543.63 -550.94,-526.87"/>
    </edge>
    <edge id="S_L-2.1" from="1" to="140" name="L-2" priority="1" spreadType="center" shape="-578.28,-508.32 -594.44,-554.99 -567.16,-593.02">
        <lane id="S_L-2.1_0" index="0" allow="aircraft" speed="5.14" length="87.73" width="15.00" shape="-578.28,-508.32 -594.44,-554.99 -572.09,-586.15"/>
    </edge>
    <edge id="S_L-3.1" from="2" to="140" name="L-3" priority="1" spreadType="center" shape="-637.88,-561.89 -654.04,-608.56 -567.16,-593.02">
        <lane id="S_L-3.1_0" index="0" allow="aircraft" speed="5.14" length="129.26" width="15.00" shape="-637.88,-561.89 -654.04,-608.56 -575.41,-594.50"/>
    </edge>
    <edge id="S_L-4.1" from="3" to="139" name="L-4" priority="1" spreadType="center" shape="-605.57,-576.58 -621.74,-623.26 -592.42,-662.35">
        <lane id="S_L-4.1_0" index="0" allow="aircraft" speed="5.14" length="90.53" width="15.00" shape="-605.57,-576.58 -621.74,-623.26 -597.06,-656.16"/>
    </edge>
    <edge id="S_L-5.1" from="4" to="139" name="L-5" priority="1" spreadType="center" shape="-665.45,-631.35 -681.61,-678.03 -592.42,-662.35">
        <lane id="S_L-5.1_0" index="0" allow="aircraft" speed="5.14" length="132.27" width="15.00" shape="-665.45,-631.35 -681.61,-678.03 -599.99,-663.68"/>
    </edge>
    <edge id="S_L-6.1" from="5" to="138" name="L-6" priority="1" spreadType="center" shape="-632.08,-641.94 -648.25,-688.61 -619.48,-734.94">
        <lane id="S_L-6.1_0" index="0" allow="aircraft" speed="5.14" length="96.46" width="15.00" shape="-632.08,-641.94 -648.25,-688.61 -623.42,-728.59"/>
    </edge>
    <edge id="S_L-7.1" from="6" to="138" name="L-7" priority="1" spreadType="center" shape="-690.85,-698.71 -707.01,-745.39 -619.48,-734.94">
        <lane id="S_L-7.1_0" index="0" allow="aircraft" speed="5.14" length="130.20" width="15.00" shape="-690.85,-698.71 -707.01,-745.39 -626.78,-735.81"/>
    </edge>
    <edge id="S_L-8.1" from="7" to="138" name="L-8" priority="1" spreadType="center" shape="-658.06,-712.77 -674.23,-759.44 -619.48,-734.94">
        <lane id="S_L-8.1_0" index="0" allow="aircraft" speed="5.14" length="102.01" width="15.00" shape="-658.06,-712.77 -674.23,-759.44 -626.20,-737.95"/>
    </edge>
    <edge id="S_L12.1" from="8" to="138" name="L12" priority="1" spreadType="center" shape="-813.96,-651.92 -837.17,-694.67 -619.48,-734.94">
        <lane id="S_L12.1_0" index="0" allow="aircraft" speed="5.14" length="262.73" width="15.00" shape="-813.96,-651.92 -837.17,-694.67 -626.65,-733.61"/>
    </edge>
    <edge id="S_New_Ramp_Start_10.1" from="76" to="hp11" name="New_Ramp_Start_10" priority="1" spreadType="center" shape="-154.68,-1550.67 -113.85,-1570.59 -366.96,-1467.63">
        <lane id="S_New_Ramp_Start_10.1_0" index="0" allow="aircraft" speed="5.14" length="216.28" width="15.00" shape="-155.80,-1553.53 -356.13,-1472.03"/>
    </edge>
    <edge id="S_New_Ramp_Start_10.1h" from="hp11" to="102" name="New_Ramp_Start_10" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_10.1h_0" index="0" allow="aircraft" speed="5.14" length="66.65" width="15.00" shape="-377.78,-1463.23 -439.51,-1438.11"/>
    </edge>
    <edge id="S_New_Ramp_Start_11.1" from="75" to="hp12" name="New_Ramp_Start_11" priority="1" spreadType="center" shape="-263.55,-1651.54 -224.42,-1627.66 -378.01,-1495.80">
        <lane id="S_New_Ramp_Start_11.1_0" index="0" allow="aircraft" speed="5.14" length="236.65" width="15.00" shape="-263.55,-1651.54 -224.42,-1627.66 -369.19,-1503.37"/>
    </edge>
    <edge id="S_New_Ramp_Start_11.1h" from="hp12" to="102" name="New_Ramp_Start_11" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_11.1h_0" index="0" allow="aircraft" speed="5.14" length="72.07" width="15.00" shape="-386.83,-1488.23 -441.51,-1441.28"/>
    </edge>
    <edge id="S_New_Ramp_Start_12.1" from="74" to="hp13" name="New_Ramp_Start_12" priority="1" spreadType="center" shape="-153.16,-1718.62 -108.69,-1720.41 -377.60,-1494.75">
        <lane id="S_New_Ramp_Start_12.1_0" index="0" allow="aircraft" speed="5.14" length="383.92" width="15.00" shape="-153.16,-1718.62 -108.69,-1720.41 -368.69,-1502.23"/>
    </edge>
    <edge id="S_New_Ramp_Start_12.1h" from="hp13" to="102" name="New_Ramp_Start_12" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_12.1h_0" index="0" allow="aircraft" speed="5.14" length="71.68" width="15.00" shape="-386.51,-1487.27 -441.42,-1441.19"/>
    </edge>
    <edge id="S_New_Ramp_Start_13.1" from="89" to="hp14" name="New_Ramp_Start_13" priority="1" spreadType="center" shape="15.89,-1216.50 57.37,-1234.66 -320.32,-1348.78">
        <lane id="S_New_Ramp_Start_13.1_0" index="0" allow="aircraft" speed="5.14" length="428.24" width="15.00" shape="15.89,-1216.50 57.37,-1234.66 -309.22,-1345.43"/>
    </edge>
    <edge id="S_New_Ramp_Start_13.1h" from="hp14" to="92" name="New_Ramp_Start_13" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_13.1h_0" index="0" allow="aircraft" speed="5.14" length="91.39" width="15.00" shape="-331.42,-1352.13 -418.90,-1378.57"/>
    </edge>
    <edge id="S_New_Ramp_Start_14.1" from="88" to="hp15" name="New_Ramp_Start_14" priority="1" spreadType="center" shape="-0.49,-1129.22 41.33,-1112.11 -305.31,-1310.55">
        <lane id="S_New_Ramp_Start_14.1_0" index="0" allow="aircraft" speed="5.14" length="342.74" width="15.00" shape="2.54,-1134.32 -294.91,-1304.60"/>
    </edge>
    <edge id="S_New_Ramp_Start_14.1h" from="hp15" to="92" name="New_Ramp_Start_14" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_14.1h_0" index="0" allow="aircraft" speed="5.14" length="119.70" width="15.00" shape="-315.71,-1316.50 -419.60,-1375.97"/>
    </edge>
    <edge id="S_New_Ramp_Start_15.1" from="80" to="hp16" name="New_Ramp_Start_15" priority="1" spreadType="center" shape="-61.76,-1063.25 -19.73,-1079.71 -294.01,-1281.75">
        <lane id="S_New_Ramp_Start_15.1_0" index="0" allow="aircraft" speed="5.14" length="374.08" width="15.00" shape="-61.76,-1063.25 -19.73,-1079.71 -284.57,-1274.80"/>
    </edge>
    <edge id="S_New_Ramp_Start_15.1h" from="hp16" to="92" name="New_Ramp_Start_15" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_15.1h_0" index="0" allow="aircraft" speed="5.14" length="145.46" width="15.00" shape="-303.45,-1288.71 -420.57,-1374.97"/>
    </edge>
    <edge id="S_New_Ramp_Start_16.1" from="87" to="hp17" name="New_Ramp_Start_16" priority="1" spreadType="center" shape="13.96,-794.03 0.69,-841.85 -326.02,-788.27">
        <lane id="S_New_Ramp_Start_16.1_0" index="0" allow="aircraft" speed="5.14" length="369.05" width="15.00" shape="13.96,-794.03 0.69,-841.85 -314.53,-790.16"/>
    </edge>
    <edge id="S_New_Ramp_Start_16.1h" from="hp17" to="x2" name="New_Ramp_Start_16" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_16.1h_0" index="0" allow="aircraft" speed="5.14" length="68.76" width="15.00" shape="-337.52,-786.38 -405.37,-775.26"/>
    </edge>
    <edge id="S_New_Ramp_Start_16.2" from="127" to="hp18" name="New_Ramp_Start_16" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_16.2_0" index="0" allow="aircraft" speed="5.14" length="77.03" width="15.00" shape="-595.21,-744.12 -519.19,-756.59"/>
    </edge>
    <edge id="S_New_Ramp_Start_16.2h" from="hp18" to="x2" name="New_Ramp_Start_16" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_16.2h_0" index="0" allow="aircraft" speed="5.14" length="68.76" width="15.00" shape="-496.21,-760.36 -428.36,-771.48"/>
    </edge>
    <edge id="S_New_Ramp_Start_17.1" from="86" to="hp19" name="New_Ramp_Start_17" priority="1" spreadType="center" shape="711.03,636.89 711.03,586.79 659.03,1146.84">
        <lane id="S_New_Ramp_Start_17.1_0" index="0" allow="aircraft" speed="5.14" length="500.85" width="15.00" shape="706.42,636.42 660.12,1135.13"/>
    </edge>
    <edge id="S_New_Ramp_Start_17.1h" from="hp19" to="91" name="New_Ramp_Start_17" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_17.1h_0" index="0" allow="aircraft" speed="5.14" length="176.57" width="15.00" shape="657.94,1158.55 641.62,1334.36"/>
    </edge>
    <edge id="S_New_Ramp_Start_18.1" from="85" to="hp20" name="New_Ramp_Start_18" priority="1" spreadType="center" shape="676.74,649.83 676.75,599.73 651.17,1126.81">
        <lane id="S_New_Ramp_Start_18.1_0" index="0" allow="aircraft" speed="5.14" length="465.81" width="15.00" shape="674.32,649.70 651.74,1114.96"/>
    </edge>
    <edge id="S_New_Ramp_Start_18.1h" from="hp20" to="91" name="New_Ramp_Start_18" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_18.1h_0" index="0" allow="aircraft" speed="5.14" length="195.80" width="15.00" shape="650.60,1138.66 641.10,1334.22"/>
    </edge>
    <edge id="S_New_Ramp_Start_19.1" from="84" to="hp21" name="New_Ramp_Start_19" priority="1" spreadType="center" shape="643.33,664.08 643.33,613.98 641.46,1102.07">
        <lane id="S_New_Ramp_Start_19.1_0" index="0" allow="aircraft" speed="5.14" length="426.01" width="15.00" shape="643.14,664.08 641.51,1090.08"/>
    </edge>
    <edge id="S_New_Ramp_Start_19.1h" from="hp21" to="91" name="New_Ramp_Start_19" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_19.1h_0" index="0" allow="aircraft" speed="5.14" length="220.03" width="15.00" shape="641.41,1114.06 640.58,1334.08"/>
    </edge>
    <edge id="S_New_Ramp_Start_20.1" from="83" to="hp22" name="New_Ramp_Start_20" priority="1" spreadType="center" shape="618.16,603.64 618.16,553.54 203.49,560.50">
        <lane id="S_New_Ramp_Start_20.1_0" index="0" allow="aircraft" speed="5.14" length="452.88" width="15.00" shape="618.16,603.64 618.16,553.54 215.44,560.30"/>
    </edge>
    <edge id="S_New_Ramp_Start_20.1h" from="hp22" to="x1" name="New_Ramp_Start_20" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_20.1h_0" index="0" allow="aircraft" speed="5.14" length="72.17" width="15.00" shape="191.54,560.70 119.39,561.91"/>
    </edge>
    <edge id="S_New_Ramp_Start_20.2" from="120" to="hp23" name="New_Ramp_Start_20" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_20.2_0" index="0" allow="aircraft" speed="5.14" length="67.85" width="15.00" shape="-68.40,565.07 -0.57,563.93"/>
    </edge>
    <edge id="S_New_Ramp_Start_20.2h" from="hp23" to="x1" name="New_Ramp_Start_20" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_20.2h_0" index="0" allow="aircraft" speed="5.14" length="72.18" width="15.00" shape="23.33,563.53 95.49,562.31"/>
    </edge>
    <edge id="S_New_Ramp_Start_21.1" from="82" to="hp24" name="New_Ramp_Start_21" priority="1" spreadType="center" shape="655.05,590.26 655.05,540.16 644.78,1110.51">
        <lane id="S_New_Ramp_Start_21.1_0" index="0" allow="aircraft" speed="5.14" length="508.41" width="15.00" shape="654.15,590.24 645.00,1098.57"/>
    </edge>
    <edge id="S_New_Ramp_Start_21.1h" from="hp24" to="91" name="New_Ramp_Start_21" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_21.1h_0" index="0" allow="aircraft" speed="5.14" length="211.71" width="15.00" shape="644.56,1122.45 640.75,1334.13"/>
    </edge>
    <edge id="S_New_Ramp_Start_22.1" from="81" to="hp25" name="New_Ramp_Start_22" priority="1" spreadType="center" shape="688.47,577.74 688.47,527.64 653.09,1131.69">
        <lane id="S_New_Ramp_Start_22.1_0" index="0" allow="aircraft" speed="5.14" length="543.25" width="15.00" shape="685.55,577.55 653.78,1119.88"/>
    </edge>
    <edge id="S_New_Ramp_Start_22.1h" from="hp25" to="91" name="New_Ramp_Start_22" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_22.1h_0" index="0" allow="aircraft" speed="5.14" length="191.08" width="15.00" shape="652.40,1143.51 641.22,1334.25"/>
    </edge>
    <edge id="S_New_Ramp_Start_6.1" from="90" to="hp7" name="New_Ramp_Start_6" priority="1" spreadType="center" shape="-99.79,-1259.51 -55.55,-1264.90 -319.81,-1347.49">
        <lane id="S_New_Ramp_Start_6.1_0" index="0" allow="aircraft" speed="5.14" length="309.83" width="15.00" shape="-99.79,-1259.51 -55.55,-1264.90 -308.74,-1344.03"/>
    </edge>
    <edge id="S_New_Ramp_Start_6.1h" from="hp7" to="92" name="New_Ramp_Start_6" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_6.1h_0" index="0" allow="aircraft" speed="5.14" length="92.25" width="15.00" shape="-330.88,-1350.95 -418.93,-1378.47"/>
    </edge>
    <edge id="S_New_Ramp_Start_7.1" from="79" to="hp8" name="New_Ramp_Start_7" priority="1" spreadType="center" shape="-164.32,-1332.18 -123.33,-1351.70 -329.43,-1372.01">
        <lane id="S_New_Ramp_Start_7.1_0" index="0" allow="aircraft" speed="5.14" length="240.75" width="15.00" shape="-164.32,-1332.18 -123.33,-1351.70 -317.74,-1370.86"/>
    </edge>
    <edge id="S_New_Ramp_Start_7.1h" from="hp8" to="92" name="New_Ramp_Start_7" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_7.1h_0" index="0" allow="aircraft" speed="5.14" length="77.57" width="15.00" shape="-341.12,-1373.16 -418.32,-1380.78"/>
    </edge>
    <edge id="S_New_Ramp_Start_8.1" from="78" to="hp9" name="New_Ramp_Start_8" priority="1" spreadType="center" shape="-195.53,-1430.19 -179.22,-1383.57 -333.57,-1382.56">
        <lane id="S_New_Ramp_Start_8.1_0" index="0" allow="aircraft" speed="5.14" length="191.76" width="15.00" shape="-195.53,-1430.19 -179.22,-1383.57 -321.59,-1382.64"/>
    </edge>
    <edge id="S_New_Ramp_Start_8.1h" from="hp9" to="92" name="New_Ramp_Start_8" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_8.1h_0" index="0" allow="aircraft" speed="5.14" length="72.48" width="15.00" shape="-345.55,-1382.48 -418.03,-1382.01"/>
    </edge>
    <edge id="S_New_Ramp_Start_9.1" from="77" to="hp10" name="New_Ramp_Start_9" priority="1" spreadType="center" shape="-92.91,-1462.16 -50.69,-1446.32 -354.83,-1436.73">
        <lane id="S_New_Ramp_Start_9.1_0" index="0" allow="aircraft" speed="5.14" length="337.48" width="15.00" shape="-92.91,-1462.16 -50.69,-1446.32 -342.93,-1437.11"/>
    </edge>
    <edge id="S_New_Ramp_Start_9.1h" from="hp10" to="102" name="New_Ramp_Start_9" priority="1" spreadType="center">
        <lane id="S_New_Ramp_Start_9.1h_0" index="0" allow="aircraft" speed="5.14" length="71.74" width="15.00" shape="-366.73,-1436.35 -438.43,-1434.09"/>
    </edge>
    <edge id="S_P-00.1" from="9" to="156" name="P-00" priority="1" spreadType="center" shape="-28.54,939.87 12.91,921.67 21.46,920.04">
        <lane id="S_P-00.1_0" index="0" allow="aircraft" speed="5.14" length="42.32" width="15.00" shape="-28.54,939.87 10.21,922.86"/>
    </edge>
    <edge id="S_P-02.1" from="10" to="155" name="P-02" priority="1" spreadType="center" shape="-45.28,897.43 -3.83,879.24 -11.04,833.43">
        <lane id="S_P-02.1_0" index="0" allow="aircraft" speed="5.14" length="79.98" width="15.00" shape="-45.28,897.43 -3.83,879.24 -9.23,844.94"/>
    </edge>
    <edge id="S_P-04.1" from="11" to="155" name="P-04" priority="1" spreadType="center" shape="-60.33,853.11 -18.87,834.91 -11.04,833.43">
        <lane id="S_P-04.1_0" index="0" allow="aircraft" speed="5.14" length="41.59" width="15.00" shape="-60.33,853.11 -22.25,836.39"/>
    </edge>
    <edge id="S_P-06.1" from="12" to="154" name="P-06" priority="1" spreadType="center" shape="-77.72,811.09 -34.70,798.34 -42.05,746.23">
        <lane id="S_P-06.1_0" index="0" allow="aircraft" speed="5.14" length="85.82" width="15.00" shape="-77.72,811.09 -34.70,798.34 -40.42,757.79"/>
    </edge>
    <edge id="S_P-08.1" from="13" to="154" name="P-08" priority="1" spreadType="center" shape="-93.59,767.81 -52.14,749.61 -42.05,746.23">
        <lane id="S_P-08.1_0" index="0" allow="aircraft" speed="5.14" length="44.29" width="15.00" shape="-93.59,767.81 -53.04,750.00"/>
    </edge>
    <edge id="S_P-10.1" from="14" to="153" name="P-10" priority="1" spreadType="center" shape="-112.22,725.71 -70.77,707.51 -73.21,663.03">
        <lane id="S_P-10.1_0" index="0" allow="aircraft" speed="5.14" length="78.25" width="15.00" shape="-112.22,725.71 -70.77,707.51 -72.58,674.58"/>
    </edge>
    <edge id="S_P-12.1" from="15" to="153" name="P-12" priority="1" spreadType="center" shape="-127.92,682.58 -86.46,664.38 -73.21,663.03">
        <lane id="S_P-12.1_0" index="0" allow="aircraft" speed="5.14" length="47.14" width="15.00" shape="-127.92,682.58 -86.46,664.38 -84.61,664.19"/>
    </edge>
    <edge id="S_P-14.1" from="16" to="152" name="P-14" priority="1" spreadType="center" shape="-144.10,639.67 -102.65,621.47 -110.29,575.32">
        <lane id="S_P-14.1_0" index="0" allow="aircraft" speed="5.14" length="80.40" width="15.00" shape="-144.10,639.67 -102.65,621.47 -108.39,586.81"/>
    </edge>
    <edge id="S_P-16.1" from="17" to="152" name="P-16" priority="1" spreadType="center" shape="-162.45,598.00 -121.00,579.80 -110.29,575.32">
        <lane id="S_P-16.1_0" index="0" allow="aircraft" speed="5.14" length="45.18" width="15.00" shape="-162.45,598.00 -121.08,579.83"/>
    </edge>
    <edge id="S_P-18.1" from="18" to="151" name="P-18" priority="1" spreadType="center" shape="-178.92,555.08 -137.47,536.88 -141.50,489.36">
        <lane id="S_P-18.1_0" index="0" allow="aircraft" speed="5.14" length="81.63" width="15.00" shape="-178.92,555.08 -137.47,536.88 -140.54,500.65"/>
    </edge>
    <edge id="S_P-20.1" from="19" to="151" name="P-20" priority="1" spreadType="center" shape="-193.81,511.57 -152.36,493.37 -141.50,489.36">
        <lane id="S_P-20.1_0" index="0" allow="aircraft" speed="5.14" length="45.65" width="15.00" shape="-193.81,511.57 -152.36,493.37 -152.00,493.24"/>
    </edge>
    <edge id="S_P-22.1" from="20" to="150" name="P-22" priority="1" spreadType="center" shape="-212.63,469.57 -171.17,451.37 -173.07,403.95">
        <lane id="S_P-22.1_0" index="0" allow="aircraft" speed="5.14" length="81.97" width="15.00" shape="-212.63,469.57 -171.17,451.37 -172.64,414.71"/>
    </edge>
    <edge id="S_P-24.1" from="21" to="150" name="P-24" priority="1" spreadType="center" shape="-228.70,426.17 -187.24,407.97 -173.07,403.95">
        <lane id="S_P-24.1_0" index="0" allow="aircraft" speed="5.14" length="49.50" width="15.00" shape="-228.70,426.17 -187.24,407.97 -183.17,406.82"/>
    </edge>
    <edge id="S_P-26.1" from="22" to="150" name="P-26" priority="1" spreadType="center" shape="-245.51,384.58 -204.05,366.38 -173.07,403.95">
        <lane id="S_P-26.1_0" index="0" allow="aircraft" speed="5.14" length="83.41" width="15.00" shape="-245.51,384.58 -204.05,366.38 -179.79,395.80"/>
    </edge>
    <edge id="S_P-28.1" from="23" to="149" name="P-28" priority="1" spreadType="center" shape="-303.19,246.43 -261.74,228.23 -263.28,176.29">
        <lane id="S_P-28.1_0" index="0" allow="aircraft" speed="5.14" length="86.23" width="15.00" shape="-303.19,246.43 -261.74,228.23 -262.95,187.29"/>
    </edge>
    <edge id="S_P-30.1" from="24" to="149" name="P-30" priority="1" spreadType="center" shape="-320.73,194.96 -279.27,176.76 -263.28,176.29">
        <lane id="S_P-30.1_0" index="0" allow="aircraft" speed="5.14" length="50.28" width="15.00" shape="-320.73,194.96 -279.27,176.76 -274.27,176.61"/>
    </edge>
    <edge id="S_P-32.1" from="25" to="148" name="P-32" priority="1" spreadType="center" shape="-339.51,143.85 -298.06,125.65 -301.94,71.20">
        <lane id="S_P-32.1_0" index="0" allow="aircraft" speed="5.14" length="89.77" width="15.00" shape="-339.51,143.85 -298.06,125.65 -301.22,81.27"/>
    </edge>
    <edge id="S_P-34.1" from="26" to="148" name="P-34" priority="1" spreadType="center" shape="-361.62,93.16 -320.16,74.96 -301.94,71.20">
        <lane id="S_P-34.1_0" index="0" allow="aircraft" speed="5.14" length="53.96" width="15.00" shape="-361.62,93.16 -320.16,74.96 -311.65,73.20"/>
    </edge>
    <edge id="S_P-36.1" from="27" to="136" name="P-36" priority="1" spreadType="center" shape="-400.86,-67.48 -361.41,-90.66 -344.51,-83.30">
        <lane id="S_P-36.1_0" index="0" allow="aircraft" speed="5.14" length="52.46" width="15.00" shape="-400.86,-67.48 -361.41,-90.66 -355.26,-87.98"/>
    </edge>
    <edge id="S_P-38.1" from="28" to="135" name="P-38" priority="1" spreadType="center" shape="-415.46,-104.12 -376.01,-127.29 -375.29,-160.81">
        <lane id="S_P-38.1_0" index="0" allow="aircraft" speed="5.14" length="67.34" width="15.00" shape="-415.46,-104.12 -376.01,-127.29 -375.55,-148.88"/>
    </edge>
    <edge id="S_P-40.1" from="29" to="135" name="P-40" priority="1" spreadType="center" shape="-428.35,-142.64 -388.90,-165.81 -375.29,-160.81">
        <lane id="S_P-40.1_0" index="0" allow="aircraft" speed="5.14" length="48.61" width="15.00" shape="-428.35,-142.64 -388.90,-165.81 -386.21,-164.82"/>
    </edge>
    <edge id="S_P-42.1" from="30" to="134" name="P-42" priority="1" spreadType="center" shape="-442.72,-179.41 -403.27,-202.59 -403.45,-233.77">
        <lane id="S_P-42.1_0" index="0" allow="aircraft" speed="5.14" length="64.95" width="15.00" shape="-442.72,-179.41 -403.27,-202.59 -403.38,-221.79"/>
    </edge>
    <edge id="S_P-44.1" from="31" to="134" name="P-44" priority="1" spreadType="center" shape="-457.46,-217.31 -418.01,-240.49 -403.45,-233.77">
        <lane id="S_P-44.1_0" index="0" allow="aircraft" speed="5.14" length="50.03" width="15.00" shape="-457.46,-217.31 -418.01,-240.49 -414.13,-238.70"/>
    </edge>
    <edge id="S_P-46.1" from="32" to="133" name="P-46" priority="1" spreadType="center" shape="-471.52,-255.40 -432.07,-278.58 -433.14,-308.24">
        <lane id="S_P-46.1_0" index="0" allow="aircraft" speed="5.14" length="63.54" width="15.00" shape="-471.52,-255.40 -432.07,-278.58 -432.71,-296.36"/>
    </edge>
    <edge id="S_P-48.1" from="33" to="133" name="P-48" priority="1" spreadType="center" shape="-486.40,-291.12 -446.94,-314.29 -433.14,-308.24">
        <lane id="S_P-48.1_0" index="0" allow="aircraft" speed="5.14" length="49.10" width="15.00" shape="-486.40,-291.12 -446.94,-314.29 -443.88,-312.95"/>
    </edge>
    <edge id="S_P-50.1" from="34" to="132" name="P-50" priority="1" spreadType="center" shape="-497.21,-328.74 -457.76,-351.92 -462.39,-383.58">
        <lane id="S_P-50.1_0" index="0" allow="aircraft" speed="5.14" length="66.08" width="15.00" shape="-497.21,-328.74 -457.76,-351.92 -460.70,-372.03"/>
    </edge>
    <edge id="S_P-52.1" from="35" to="132" name="P-52" priority="1" spreadType="center" shape="-514.29,-366.00 -474.84,-389.18 -462.39,-383.58">
        <lane id="S_P-52.1_0" index="0" allow="aircraft" speed="5.14" length="47.67" width="15.00" shape="-514.29,-366.00 -474.84,-389.18 -473.10,-388.40"/>
    </edge>
    <edge id="S_P-54.1" from="38" to="131" name="P-54" priority="1" spreadType="center" shape="-531.95,-402.59 -492.50,-425.76 -491.20,-457.41">
        <lane id="S_P-54.1_0" index="0" allow="aircraft" speed="5.14" length="66.38" width="15.00" shape="-531.95,-402.59 -492.50,-425.76 -491.65,-446.37"/>
    </edge>
    <edge id="S_P-56.1" from="37" to="131" name="P-56" priority="1" spreadType="center" shape="-545.96,-439.68 -504.14,-456.80 -491.20,-457.41">
        <lane id="S_P-56.1_0" index="0" allow="aircraft" speed="5.14" length="47.11" width="15.00" shape="-545.96,-439.68 -504.14,-456.80 -502.22,-456.89"/>
    </edge>
    <edge id="S_P-58.1" from="36" to="130" name="P-58" priority="1" spreadType="center" shape="-562.89,-478.36 -521.07,-495.48 -520.26,-531.85">
        <lane id="S_P-58.1_0" index="0" allow="aircraft" speed="5.14" length="72.41" width="15.00" shape="-562.89,-478.36 -521.07,-495.48 -520.46,-522.69"/>
    </edge>
    <edge id="S_T-01.1" from="39" to="155" name="T-01" priority="1" spreadType="center" shape="-186.51,907.35 -145.06,889.15 -11.04,833.43">
        <lane id="S_T-01.1_0" index="0" allow="aircraft" speed="5.14" length="178.71" width="15.00" shape="-186.51,907.35 -145.06,889.15 -21.84,837.92"/>
    </edge>
    <edge id="S_T-02.1" from="40" to="155" name="T-02" priority="1" spreadType="center" shape="-205.24,868.06 -163.79,849.86 -11.04,833.43">
        <lane id="S_T-02.1_0" index="0" allow="aircraft" speed="5.14" length="187.17" width="15.00" shape="-205.24,868.06 -163.79,849.86 -22.71,834.68"/>
    </edge>
    <edge id="S_T-03.1" from="41" to="155" name="T-03" priority="1" spreadType="center" shape="-239.40,827.83 -197.95,809.63 -11.04,833.43">
        <lane id="S_T-03.1_0" index="0" allow="aircraft" speed="5.14" length="221.99" width="15.00" shape="-239.40,827.83 -197.95,809.63 -22.65,831.95"/>
    </edge>
    <edge id="S_T-04.1" from="42" to="154" name="T-04" priority="1" spreadType="center" shape="-257.29,781.87 -215.84,763.68 -42.05,746.23">
        <lane id="S_T-04.1_0" index="0" allow="aircraft" speed="5.14" length="208.19" width="15.00" shape="-257.29,781.87 -215.84,763.68 -53.74,747.40"/>
    </edge>
    <edge id="S_T-05.1" from="43" to="153" name="T-05" priority="1" spreadType="center" shape="-275.05,734.63 -233.59,716.43 -73.21,663.03">
        <lane id="S_T-05.1_0" index="0" allow="aircraft" speed="5.14" length="202.98" width="15.00" shape="-275.05,734.63 -233.59,716.43 -83.96,666.61"/>
    </edge>
    <edge id="S_T-06.1" from="44" to="153" name="T-06" priority="1" spreadType="center" shape="-291.80,687.08 -250.35,668.88 -73.21,663.03">
        <lane id="S_T-06.1_0" index="0" allow="aircraft" speed="5.14" length="210.89" width="15.00" shape="-291.80,687.08 -250.35,668.88 -84.82,663.41"/>
    </edge>
    <edge id="S_T-07.1" from="45" to="152" name="T-07" priority="1" spreadType="center" shape="-312.76,643.03 -271.31,624.83 -110.29,575.32">
        <lane id="S_T-07.1_0" index="0" allow="aircraft" speed="5.14" length="202.13" width="15.00" shape="-312.76,643.03 -271.31,624.83 -121.38,578.73"/>
    </edge>
    <edge id="S_T-08.1" from="46" to="152" name="T-08" priority="1" spreadType="center" shape="-329.10,594.43 -287.65,576.23 -110.29,575.32">
        <lane id="S_T-08.1_0" index="0" allow="aircraft" speed="5.14" length="210.65" width="15.00" shape="-329.10,594.43 -287.65,576.23 -122.27,575.38"/>
    </edge>
    <edge id="S_T-09.1" from="47" to="151" name="T-09" priority="1" spreadType="center" shape="-347.12,547.29 -305.67,529.09 -141.50,489.36">
        <lane id="S_T-09.1_0" index="0" allow="aircraft" speed="5.14" length="203.03" width="15.00" shape="-347.12,547.29 -305.67,529.09 -152.34,491.98"/>
    </edge>
    <edge id="S_T-10.1" from="48" to="151" name="T-10" priority="1" spreadType="center" shape="-364.11,507.35 -322.65,489.14 -141.50,489.36">
        <lane id="S_T-10.1_0" index="0" allow="aircraft" speed="5.14" length="214.90" width="15.00" shape="-364.11,507.35 -322.65,489.14 -153.04,489.35"/>
    </edge>
    <edge id="S_T-11.1" from="51" to="150" name="T-11" priority="1" spreadType="center" shape="-378.51,471.59 -337.06,453.39 -173.07,403.95">
        <lane id="S_T-11.1_0" index="0" allow="aircraft" speed="5.14" length="206.04" width="15.00" shape="-378.51,471.59 -337.06,453.39 -183.13,406.98"/>
    </edge>
    <edge id="S_T-12.1" from="50" to="150" name="T-12" priority="1" spreadType="center" shape="-403.83,405.83 -362.38,387.63 -173.07,403.95">
        <lane id="S_T-12.1_0" index="0" allow="aircraft" speed="5.14" length="224.62" width="15.00" shape="-403.83,405.83 -362.38,387.63 -183.70,403.03"/>
    </edge>
    <edge id="S_T-12A.1" from="49" to="150" name="T-12A" priority="1" spreadType="center" shape="-373.39,378.10 -341.63,343.01 -173.07,403.95">
        <lane id="S_T-12A.1_0" index="0" allow="aircraft" speed="5.14" length="216.02" width="15.00" shape="-373.39,378.10 -341.63,343.01 -182.98,400.37"/>
    </edge>
    <edge id="S_T-13.1" from="52" to="149" name="T-13" priority="1" spreadType="center" shape="-433.10,331.03 -391.65,312.83 -263.28,176.29">
        <lane id="S_T-13.1_0" index="0" allow="aircraft" speed="5.14" length="221.97" width="15.00" shape="-433.10,331.03 -391.65,312.83 -270.62,184.09"/>
    </edge>
    <edge id="S_T-14.1" from="53" to="149" name="T-14" priority="1" spreadType="center" shape="-464.28,254.78 -422.82,236.58 -263.28,176.29">
        <lane id="S_T-14.1_0" index="0" allow="aircraft" speed="5.14" length="205.07" width="15.00" shape="-464.28,254.78 -422.82,236.58 -273.34,180.09"/>
    </edge>
    <edge id="S_T-15.1" from="54" to="149" name="T-15" priority="1" spreadType="center" shape="-478.67,176.90 -435.89,163.13 -263.28,176.29">
        <lane id="S_T-15.1_0" index="0" allow="aircraft" speed="5.14" length="207.16" width="15.00" shape="-478.67,176.90 -435.89,163.13 -274.14,175.46"/>
    </edge>
    <edge id="S_T-16.1" from="55" to="148" name="T-16" priority="1" spreadType="center" shape="-540.91,66.90 -499.46,48.70 -301.94,71.20">
        <lane id="S_T-16.1_0" index="0" allow="aircraft" speed="5.14" length="234.06" width="15.00" shape="-540.91,66.90 -499.46,48.70 -311.89,70.07"/>
    </edge>
    <edge id="S_T-17.1" from="56" to="147" name="T-17" priority="1" spreadType="center" shape="-562.75,-3.89 -521.30,-22.09 -374.69,-72.51">
        <lane id="S_T-17.1_0" index="0" allow="aircraft" speed="5.14" length="188.69" width="15.00" shape="-562.75,-3.89 -521.30,-22.09 -385.68,-68.73"/>
    </edge>
    <edge id="S_T-18.1" from="57" to="147" name="T-18" priority="1" spreadType="center" shape="-587.69,-66.56 -546.23,-84.76 -374.69,-72.51">
        <lane id="S_T-18.1_0" index="0" allow="aircraft" speed="5.14" length="205.45" width="15.00" shape="-587.69,-66.56 -546.23,-84.76 -386.46,-73.35"/>
    </edge>
    <edge id="S_T-19.1" from="60" to="146" name="T-19" priority="1" spreadType="center" shape="-616.20,-128.04 -574.75,-146.24 -408.25,-149.09">
        <lane id="S_T-19.1_0" index="0" allow="aircraft" speed="5.14" length="199.85" width="15.00" shape="-616.20,-128.04 -574.75,-146.24 -420.20,-148.89"/>
    </edge>
    <edge id="S_T-20.1" from="62" to="145" name="T-20" priority="1" spreadType="center" shape="-645.93,-188.59 -603.96,-205.25 -436.41,-222.47">
        <lane id="S_T-20.1_0" index="0" allow="aircraft" speed="5.14" length="201.85" width="15.00" shape="-645.93,-188.59 -603.96,-205.25 -448.09,-221.27"/>
    </edge>
    <edge id="S_T-21.1" from="67" to="144" name="T-21" priority="1" spreadType="center" shape="-670.59,-251.30 -628.47,-267.46 -465.66,-297.38">
        <lane id="S_T-21.1_0" index="0" allow="aircraft" speed="5.14" length="199.02" width="15.00" shape="-670.59,-251.30 -628.47,-267.46 -477.10,-295.28"/>
    </edge>
    <edge id="S_T-21B.1" from="66" to="144" name="T-21B" priority="1" spreadType="center" shape="-681.18,-282.85 -640.20,-302.39 -465.66,-297.38">
        <lane id="S_T-21B.1_0" index="0" allow="aircraft" speed="5.14" length="208.10" width="15.00" shape="-681.18,-282.85 -640.20,-302.39 -477.57,-297.72"/>
    </edge>
    <edge id="S_T-22.1" from="69" to="143" name="T-22" priority="1" spreadType="center" shape="-679.73,-320.87 -638.95,-340.91 -492.29,-373.16">
        <lane id="S_T-22.1_0" index="0" allow="aircraft" speed="5.14" length="184.00" width="15.00" shape="-679.73,-320.87 -638.95,-340.91 -503.62,-370.67"/>
    </edge>
    <edge id="S_T-23.1" from="59" to="146" name="T-23" priority="1" spreadType="center" shape="-574.81,-140.80 -534.30,-161.53 -408.25,-149.09">
        <lane id="S_T-23.1_0" index="0" allow="aircraft" speed="5.14" length="160.42" width="15.00" shape="-574.81,-140.80 -534.30,-161.53 -419.94,-150.24"/>
    </edge>
    <edge id="S_T-24.1" from="58" to="145" name="T-24" priority="1" spreadType="center" shape="-588.44,-173.52 -546.23,-189.36 -436.41,-222.47">
        <lane id="S_T-24.1_0" index="0" allow="aircraft" speed="5.14" length="148.19" width="15.00" shape="-588.44,-173.52 -546.23,-189.36 -447.51,-219.12"/>
    </edge>
    <edge id="S_T-25.1" from="61" to="145" name="T-25" priority="1" spreadType="center" shape="-599.01,-207.81 -557.61,-226.17 -436.41,-222.47">
        <lane id="S_T-25.1_0" index="0" allow="aircraft" speed="5.14" length="154.64" width="15.00" shape="-599.01,-207.81 -557.61,-226.17 -448.31,-222.83"/>
    </edge>
    <edge id="S_T-26.1" from="63" to="144" name="T-26" priority="1" spreadType="center" shape="-614.82,-244.09 -573.51,-262.70 -465.66,-297.38">
        <lane id="S_T-26.1_0" index="0" allow="aircraft" speed="5.14" length="146.99" width="15.00" shape="-614.82,-244.09 -573.51,-262.70 -476.71,-293.83"/>
    </edge>
    <edge id="S_T-27.1" from="64" to="144" name="T-27" priority="1" spreadType="center" shape="-629.09,-277.68 -588.08,-297.12 -465.66,-297.38">
        <lane id="S_T-27.1_0" index="0" allow="aircraft" speed="5.14" length="155.81" width="15.00" shape="-629.09,-277.68 -588.08,-297.12 -477.65,-297.35"/>
    </edge>
    <edge id="S_T-28.1" from="65" to="143" name="T-28" priority="1" spreadType="center" shape="-642.52,-311.55 -601.94,-332.11 -492.29,-373.16">
        <lane id="S_T-28.1_0" index="0" allow="aircraft" speed="5.14" length="150.93" width="15.00" shape="-642.52,-311.55 -601.94,-332.11 -503.19,-369.08"/>
    </edge>
    <edge id="S_T-29.1" from="68" to="143" name="T-29" priority="1" spreadType="center" shape="-656.14,-344.58 -613.93,-360.42 -492.29,-373.16">
        <lane id="S_T-29.1_0" index="0" allow="aircraft" speed="5.14" length="155.65" width="15.00" shape="-656.14,-344.58 -613.93,-360.42 -503.96,-371.94"/>
    </edge>
    <edge id="TS.1" from="104" to="105" name="TS" priority="2" spreadType="center">
        <lane id="TS.1_0" index="0" allow="aircraft" speed="12.86" length="16.45" width="15.00" shape="373.53,1541.13 386.94,1531.60"/>
    </edge>
    <edge id="TS.2" from="105" to="hp26" name="TS" priority="2" spreadType="center">
        <lane id="TS.2_0" index="0" allow="aircraft" speed="12.86" length="1.07" width="15.00" shape="389.64,1528.84 390.23,1527.95"/>
    </edge>
    <edge id="TS.2h" from="hp26" to="106" name="TS" priority="2" spreadType="center">
        <lane id="TS.2h_0" index="0" allow="aircraft" speed="12.86" length="93.35" width="15.00" shape="392.43,1524.69 444.47,1447.19"/>
    </edge>
    <edge id="TS.3" from="108" to="hp27" name="TS" priority="2" spreadType="center">
        <lane id="TS.3_0" index="0" allow="aircraft" speed="12.86" length="6.61" width="15.00" shape="-772.88,-1385.55 -766.37,-1386.71"/>
    </edge>
    <edge id="TS.3h" from="hp27" to="110" name="TS" priority="2" spreadType="center" shape="-755.13,-1388.71 -745.81,-1390.37 -648.78,-1364.11">
        <lane id="TS.3h_0" index="0" allow="aircraft" speed="12.86" length="86.67" width="15.00" shape="-743.64,-1389.78 -659.97,-1367.14"/>
    </edge>
    <edge id="TW.1" from="104" to="124" name="TW" priority="2" spreadType="center" shape="363.94,1547.93 335.48,1552.19 296.92,1524.08 95.95,1011.50 63.20,932.15 55.00,909.66">
        <lane id="TW.1_0" index="0" allow="aircraft" speed="12.86" length="713.55" width="15.00" shape="352.40,1549.66 335.48,1552.19 296.92,1524.08 95.95,1011.50 63.20,932.15 58.99,920.59"/>
    </edge>
    <edge id="TW.10" from="122" to="123" name="TW" priority="2" spreadType="center">
        <lane id="TW.10_0" index="0" allow="aircraft" speed="12.86" length="71.46" width="15.00" shape="-8.52,746.54 17.89,812.95"/>
    </edge>
    <edge id="TW.11" from="123" to="124" name="TW" priority="2" spreadType="center">
        <lane id="TW.11_0" index="0" allow="aircraft" speed="12.86" length="68.62" width="15.00" shape="26.36,834.67 50.84,898.78"/>
    </edge>
    <edge id="TW.12" from="127" to="128" name="TW" priority="2" spreadType="center">
        <lane id="TW.12_0" index="0" allow="aircraft" speed="12.86" length="63.37" width="15.00" shape="-599.77,-736.12 -576.84,-677.05"/>
    </edge>
    <edge id="TW.13" from="128" to="129" name="TW" priority="2" spreadType="center">
        <lane id="TW.13_0" index="0" allow="aircraft" speed="12.86" length="56.39" width="15.00" shape="-571.24,-662.67 -550.71,-610.15"/>
    </edge>
    <edge id="TW.14" from="129" to="130" name="TW" priority="2" spreadType="center">
        <lane id="TW.14_0" index="0" allow="aircraft" speed="12.86" length="58.26" width="15.00" shape="-544.61,-594.49 -523.50,-540.19"/>
    </edge>
    <edge id="TW.15" from="130" to="131" name="TW" priority="2" spreadType="center">
        <lane id="TW.15_0" index="0" allow="aircraft" speed="12.86" length="60.13" width="15.00" shape="-517.01,-523.52 -495.14,-467.50"/>
    </edge>
    <edge id="TW.16" from="131" to="132" name="TW" priority="2" spreadType="center">
        <lane id="TW.16_0" index="0" allow="aircraft" speed="12.86" length="56.74" width="15.00" shape="-487.26,-447.31 -466.63,-394.45"/>
    </edge>
    <edge id="TW.17" from="132" to="133" name="TW" priority="2" spreadType="center">
        <lane id="TW.17_0" index="0" allow="aircraft" speed="12.86" length="57.50" width="15.00" shape="-458.17,-372.71 -437.36,-319.11"/>
    </edge>
    <edge id="TW.18" from="133" to="134" name="TW" priority="2" spreadType="center">
        <lane id="TW.18_0" index="0" allow="aircraft" speed="12.86" length="56.83" width="15.00" shape="-428.82,-297.40 -407.77,-244.61"/>
    </edge>
    <edge id="TW.19" from="134" to="135" name="TW" priority="2" spreadType="center">
        <lane id="TW.19_0" index="0" allow="aircraft" speed="12.86" length="54.89" width="15.00" shape="-399.25,-222.89 -379.49,-171.68"/>
    </edge>
    <edge id="TW.2" from="108" to="127" name="TW" priority="2" spreadType="center" shape="-784.13,-1383.55 -823.20,-1354.73 -826.97,-1320.80 -602.42,-742.94">
        <lane id="TW.2_0" index="0" allow="aircraft" speed="12.86" length="683.81" width="15.00" shape="-793.39,-1376.72 -823.20,-1354.73 -826.97,-1320.80 -605.07,-749.77"/>
    </edge>
    <edge id="TW.20" from="135" to="136" name="TW" priority="2" spreadType="center">
        <lane id="TW.20_0" index="0" allow="aircraft" speed="12.86" length="60.06" width="15.00" shape="-370.98,-149.97 -348.82,-94.14"/>
    </edge>
    <edge id="TW.3" from="116" to="136" name="TW" priority="2" spreadType="center" shape="-278.89,59.97 -287.27,37.84 -331.11,-50.43 -344.51,-83.30">
        <lane id="TW.3_0" index="0" allow="aircraft" speed="12.86" length="136.08" width="15.00" shape="-282.41,50.66 -287.27,37.84 -331.11,-50.43 -340.10,-72.48"/>
    </edge>
    <edge id="TW.4" from="116" to="117" name="TW" priority="2" spreadType="center">
        <lane id="TW.4_0" index="0" allow="aircraft" speed="12.86" length="93.60" width="15.00" shape="-275.27,69.26 -241.26,156.46"/>
    </edge>
    <edge id="TW.5" from="117" to="118" name="TW" priority="2" spreadType="center">
        <lane id="TW.5_0" index="0" allow="aircraft" speed="12.86" length="224.57" width="15.00" shape="-233.40,176.53 -151.14,385.49"/>
    </edge>
    <edge id="TW.6" from="118" to="119" name="TW" priority="2" spreadType="center">
        <lane id="TW.6_0" index="0" allow="aircraft" speed="12.86" length="68.38" width="15.00" shape="-143.42,405.18 -118.53,468.86"/>
    </edge>
    <edge id="TW.7" from="119" to="120" name="TW" priority="2" spreadType="center">
        <lane id="TW.7_0" index="0" allow="aircraft" speed="12.86" length="69.57" width="15.00" shape="-110.30,489.75 -84.65,554.42"/>
    </edge>
    <edge id="TW.8" from="120" to="121" name="TW" priority="2" spreadType="center">
        <lane id="TW.8_0" index="0" allow="aircraft" speed="12.86" length="71.06" width="15.00" shape="-76.06,576.12 -49.96,642.21"/>
    </edge>
    <edge id="TW.9" from="121" to="122" name="TW" priority="2" spreadType="center">
        <lane id="TW.9_0" index="0" allow="aircraft" speed="12.86" length="66.15" width="15.00" shape="-41.57,663.38 -17.14,724.86"/>
    </edge>

    <junction id="0" type="dead_end" x="-612.64" y="-496.96" incLanes="-S_L-1.1_0" intLanes="" shape="-605.55,-499.41 -619.73,-494.51 -605.55,-499.41 -619.73,-494.51"/>
    <junction id="1" type="dead_end" x="-578.28" y="-508.32" incLanes="-S_L-2.1_0" intLanes="" shape="-571.19,-510.77 -585.37,-505.87 -571.19,-510.77 -585.37,-505.87"/>
    <junction id="10" type="dead_end" x="-45.28" y="897.43" incLanes="-S_P-02.1_0" intLanes="" shape="-42.27,904.30 -48.29,890.56 -42.27,904.30 -48.29,890.56"/>
    <junction id="102" type="priority" x="-450.33" y="-1433.71" incLanes="RWY21L.2_0 S_New_Ramp_Start_9.1h_0 S_New_Ramp_Start_10.1h_0 S_New_Ramp_Start_11.1h_0 S_New_Ramp_Start_12.1h_0 RWY03R.1_0 -RW_03R_21L.2h_0" intLanes=":102_0_0 :102_1_0 :102_2_0 :102_3_0 :102_4_0 :102_5_0 :102_6_0 :102_7_0 :102_8_0 :102_9_0 :102_10_0 :102_11_0 :102_12_0 :102_13_0 :102_14_0 :102_15_0 :102_16_0 :102_17_0 :102_18_0 :102_19_0 :102_20_0 :102_21_0 :102_22_0 :102_23_0 :102_24_0 :102_25_0 :102_26_0 :102_27_0 :102_28_0 :102_29_0 :102_30_0 :102_31_0 :102_32_0 :102_33_0 :102_34_0 :102_35_0 :102_36_0 :102_37_0 :102_38_0 :102_39_0 :102_40_0 :102_41_0 :102_42_0 :102_43_0 :102_44_0 :102_45_0" shape="-438.33,-1433.71 -439.94,-1427.71 -444.33,-1423.32 -450.33,-1421.71 -456.33,-1423.32 -460.72,-1427.71 -462.33,-1433.71 -460.72,-1439.71 -456.33,-1444.11 -450.33,-1445.71 -444.33,-1444.11 -439.94,-1439.71" customShape="1">
        <request index="0"  response="0000000000000000000000000000000000000000000000" foes="0000001000000001000001000000001000000010000000" cont="0"/>
        <request index="1"  response="0000000000000000000000000000000000000000000000" foes="1111111000000011000011000000011000000110000000" cont="0"/>
        <request index="2"  response="0000000111010010000000000000000000000000000000" foes="1110100111010110111111000101111000011110000000" cont="0"/>
        <request index="3"  response="0000000111110000000000000000000000000000000000" foes="1111100111111011000011000101011000010110000000" cont="0"/>
        <request index="4"  response="0000000111000010000010000000000000000000000000" foes="1110000111000010111010111011111000111110000000" cont="0"/>
        <request index="5"  response="0000000110000010000010000000000000000000000000" foes="1100000110000010110010110000000111111110000000" cont="0"/>
        <request index="6"  response="0000000100000000000000000000000000000000000000" foes="1000000100000000100000100000000100000000000000" cont="0"/>
        <request index="7"  response="0000001100000000000000000000000000000000111111" foes="1000001100000001100001100000001100000000111111" cont="0"/>
        <request index="8"  response="0111111100000000000000000000001000000000111110" foes="0111111100000011100011100001011100000000111110" cont="0"/>
        <request index="9"  response="0110100011010100011000000000001000000000110100" foes="0110101011010101011111100101111100000000110100" cont="0"/>
        <request index="10" response="0111100011110000000000000000001000000000111100" foes="0111101011111011100011100101011100000000111100" cont="0"/>
        <request index="11" response="0110000011000000011000011000001000000000110000" foes="0110000011000001011001011011111100000000110000" cont="0"/>
        <request index="12" response="0100000010000000010000010000000010000000100000" foes="0100000010000000010000010000000010000000100000" cont="0"/>
        <request index="13" response="0100000010000000000000000000000000000000100000" foes="0100000010000000010000010000000001000000100000" cont="0"/>
        <request index="14" response="0100000110000000000000000000000000111111100000" foes="1100000110000000110000110000000000111111100000" cont="0"/>
        <request index="15" response="0000001110000000000000000000000000000010011111" foes="1100001110000001110001110000000000111110011111" cont="0"/>
        <request index="16" response="0011111110000000000000000000000000111100011110" foes="0011111110000011110011110000000000111100111110" cont="0"/>
        <request index="17" response="0010100001010101001000000000000000101000010100" foes="0010100001010101001111110100000000101000010100" cont="0"/>
        <request index="18" response="0011100001110000000000000000000000111000011100" foes="0011100001111011110011110100000000111000011100" cont="0"/>
        <request index="19" response="0010000001000000001000001000000000100000010000" foes="0010000001000000001000001000000000100000010000" cont="0"/>
        <request index="20" response="0001100000110000000000000001100000011000001100" foes="0001100000111011111000000001100000011000001100" cont="0"/>
        <request index="21" response="0000000001000000000000000000000000000000010000" foes="0010000001000000001000000010000000100000010000" cont="0"/>
        <request index="22" response="0100000011000000000000000001111110000000110000" foes="0110000011000000011000000001111111100000110000" cont="0"/>
        <request index="23" response="0100000111000000000000000001111100011111110000" foes="1110000111000000111000000001111100011111110000" cont="0"/>
        <request index="24" response="0100001111000000000000000001111000111110001111" foes="1110001111000001111000000001111000111110111111" cont="0"/>
        <request index="25" response="0001111111000000000000000001110000111100001110" foes="0001111111000011111000000001110000111100101110" cont="0"/>
        <request index="26" response="0000100000010100000000000000100000001000000100" foes="0000100000010100000000000000100000001000000100" cont="0"/>
        <request index="27" response="0000000001010000000011111100000000000000010100" foes="0010100001010000000011111110100000101000010100" cont="0"/>
        <request index="28" response="0100000011010000000011110101011110000000110100" foes="0110100011010000000011110101011111101000110100" cont="0"/>
        <request index="29" response="0100000111010000000011100101011100010111110100" foes="1110100111010000000011100101011100010111110100" cont="0"/>
        <request index="30" response="0100001111010000000011000101011000111110001011" foes="1110101111010000000011000101111000111110111111" cont="0"/>
        <request index="31" response="0001011111010000000010000101010000111100001010" foes="0001011111010000000010000101110000111100101010" cont="0"/>
        <request index="32" response="0000000000010000000000000000000000000000000100" foes="0000100000010000000100000000100000001000000100" cont="0"/>
        <request index="33" response="0001000000100000000000000101000000010000001000" foes="0001000000100000000000000101000000010000001000" cont="0"/>
        <request index="34" response="0000000000000000000000000000000000000000000000" foes="0001100000000111111100000101100000011000001100" cont="0"/>
        <request index="35" response="0000000000000000000000000000000000000000000000" foes="0001000000001000000000000101000000010000001000" cont="0"/>
        <request index="36" response="0000000000000000000000000000000000000000000000" foes="0011100000000011111011111011100000111000011100" cont="0"/>
        <request index="37" response="0000000000000000000000000000000000000000000000" foes="0111100000000011110011110000011111111000111100" cont="0"/>
        <request index="38" response="0000000000000000000000000000000000000000000000" foes="1111100000000011100011100000011100000111111100" cont="0"/>
        <request index="39" response="0000000000000000000000000001100000001000000011" foes="1111100000000011000011000001111000001110000011" cont="0"/>
        <request index="40" response="0000000000000000000000000000000000000000000010" foes="0000000000000010000010000000010000000100000010" cont="0"/>
        <request index="41" response="0000001111010101111000000000000000000000001110" foes="0000001111010101111110000101110000011100001110" cont="0"/>
        <request index="42" response="0000001111110000000000000000000000000000001010" foes="0000001111111010000010000101010000010100001010" cont="0"/>
        <request index="43" response="0000001111000001111001111000000000000000011110" foes="0000001111000001111001111011110000111100011110" cont="0"/>
        <request index="44" response="0000001110000000000000000000001000000000111110" foes="0000001110000001110001110000001111111100111110" cont="0"/>
        <request index="45" response="0000001100000001100001100001101100111011111110" foes="0000001100000001100001100001101100111011111110" cont="0"/>
    </junction>
    <junction id="103" type="priority" x="434.01" y="1393.94" incLanes="RWY21R.6_0 RWY03L.5_0" intLanes=":103_0_0 :103_1_0" shape="446.01,1393.94 444.40,1399.94 440.01,1404.33 434.01,1405.94 428.01,1404.33 423.61,1399.94 422.01,1393.94 423.61,1387.94 428.01,1383.55 434.01,1381.94 440.01,1383.55 444.40,1387.94" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="104" type="priority" x="363.94" y="1547.93" incLanes="-TS.1_0 -TW.1_0" intLanes=":104_0_0 :104_1_0" shape="375.94,1547.93 374.33,1553.93 369.94,1558.32 363.94,1559.93 357.94,1558.32 353.55,1553.93 351.94,1547.93 353.55,1541.93 357.94,1537.53 363.94,1535.93 369.94,1537.53 374.33,1541.93" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="105" type="priority" x="388.54" y="1530.47" incLanes="-RW_03R_21L.3h_0 -TS.2h_0 TS.1_0" intLanes=":105_0_0 :105_1_0 :105_2_0 :105_3_0" shape="390.54,1530.47 390.27,1531.47 389.54,1532.20 388.54,1532.47 387.54,1532.20 386.81,1531.47 386.54,1530.47 386.81,1529.47 387.54,1528.74 388.54,1528.47 389.54,1528.74 390.27,1529.47" customShape="1">
        <request index="0" response="0000" foes="0010" cont="0"/>
        <request index="1" response="1001" foes="1001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="106" type="priority" x="451.06" y="1437.39" incLanes="RWY21R.7_0 RWY03L.6_0 TS.2h_0" intLanes=":106_0_0 :106_1_0 :106_2_0 :106_3_0 :106_4_0 :106_5_0" shape="463.06,1437.39 461.46,1443.39 457.06,1447.78 451.06,1449.39 445.06,1447.78 440.67,1443.39 439.06,1437.39 440.67,1431.39 445.06,1427.00 451.06,1425.39 457.06,1427.00 461.46,1431.39" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="107" type="priority" x="-634.82" y="-1328.55" incLanes="RWY21R.3_0 RWY03L.2_0" intLanes=":107_0_0 :107_1_0" shape="-622.82,-1328.55 -624.43,-1322.55 -628.82,-1318.16 -634.82,-1316.55 -640.82,-1318.16 -645.22,-1322.55 -646.82,-1328.55 -645.22,-1334.55 -640.82,-1338.95 -634.82,-1340.55 -628.82,-1338.95 -624.43,-1334.55" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="108" type="priority" x="-784.13" y="-1383.55" incLanes="-TS.3h_0 -RW_03R_21L.4h_0 -TW.2_0" intLanes=":108_0_0 :108_1_0 :108_2_0 :108_3_0 :108_4_0 :108_6_0" shape="-772.35,-1383.55 -773.92,-1377.66 -778.24,-1373.34 -784.13,-1371.77 -790.02,-1373.34 -794.33,-1377.66 -795.91,-1383.55 -794.33,-1389.44 -790.02,-1393.75 -784.13,-1395.33 -778.24,-1393.75 -773.92,-1389.44" customShape="1">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="11" type="dead_end" x="-60.33" y="853.11" incLanes="-S_P-04.1_0" intLanes="" shape="-57.32,859.98 -63.34,846.24 -57.32,859.98 -63.34,846.24"/>
    <junction id="110" type="priority" x="-648.78" y="-1364.11" incLanes="RWY21R.2_0 RWY03L.1_0 TS.3h_0" intLanes=":110_0_0 :110_1_0 :110_2_0 :110_3_0 :110_4_0 :110_5_0" shape="-636.78,-1364.11 -638.39,-1358.11 -642.78,-1353.72 -648.78,-1352.11 -654.78,-1353.72 -659.18,-1358.11 -660.78,-1364.11 -659.18,-1370.11 -654.78,-1374.50 -648.78,-1376.11 -642.78,-1374.50 -638.39,-1370.11" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="116" type="priority" x="-278.89" y="59.97" incLanes="-TW.4_0 -TW.3_0 -RA.1_0" intLanes=":116_0_0 :116_1_0 :116_2_0 :116_6_0 :116_4_0 :116_5_0" shape="-268.63,59.97 -270.01,65.10 -273.76,68.86 -278.89,70.23 -284.01,68.86 -287.77,65.10 -289.14,59.97 -287.77,54.85 -284.01,51.09 -278.89,49.72 -273.76,51.09 -270.01,54.85" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="117" type="priority" x="-237.35" y="166.50" incLanes="-TW.5_0 TW.4_0 -RA.2_0" intLanes=":117_0_0 :117_1_0 :117_2_0 :117_6_0 :117_4_0 :117_5_0" shape="-226.26,166.50 -227.75,172.04 -231.80,176.10 -237.35,177.58 -242.89,176.10 -246.95,172.04 -248.43,166.50 -246.95,160.95 -242.89,156.90 -237.35,155.41 -231.80,156.90 -227.75,160.95" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="118" type="priority" x="-147.27" y="395.33" incLanes="-TW.6_0 TW.5_0 -RA.3_0" intLanes=":118_0_0 :118_1_0 :118_2_0 :118_6_0 :118_4_0 :118_5_0" shape="-136.39,395.33 -137.85,400.77 -141.83,404.75 -147.27,406.21 -152.71,404.75 -156.69,400.77 -158.15,395.33 -156.69,389.89 -152.71,385.91 -147.27,384.45 -141.83,385.91 -137.85,389.89" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="119" type="priority" x="-114.44" y="479.31" incLanes="-TW.7_0 TW.6_0 -RA.4_0" intLanes=":119_0_0 :119_1_0 :119_2_0 :119_6_0 :119_4_0 :119_5_0" shape="-102.89,479.31 -104.44,485.08 -108.67,489.31 -114.44,490.86 -120.21,489.31 -124.44,485.08 -125.98,479.31 -124.44,473.54 -120.21,469.31 -114.44,467.77 -108.67,469.31 -104.44,473.54" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="12" type="dead_end" x="-77.72" y="811.09" incLanes="-S_P-06.1_0" intLanes="" shape="-75.59,818.28 -79.85,803.90 -75.59,818.28 -79.85,803.90"/>
    <junction id="120" type="priority" x="-80.35" y="565.27" incLanes="-TW.8_0 -S_New_Ramp_Start_20.2h_0 TW.7_0 -RA.5_0" intLanes=":120_0_0 :120_1_0 :120_13_0 :120_3_0 :120_4_0 :120_5_0 :120_6_0 :120_7_0 :120_8_0 :120_14_0 :120_10_0 :120_11_0 :120_12_0" shape="-68.35,565.27 -69.95,571.27 -74.35,575.66 -80.35,577.27 -86.35,575.66 -90.74,571.27 -92.35,565.27 -90.74,559.27 -86.35,554.87 -80.35,553.27 -74.35,554.87 -69.95,559.27" customShape="1">
        <request index="0"  response="0000000000000" foes="0001000010000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111000110000" cont="0"/>
        <request index="2"  response="0001110000000" foes="1101111110000" cont="1"/>
        <request index="3"  response="0000100000000" foes="1000100000000" cont="0"/>
        <request index="4"  response="0001100000111" foes="1001100000111" cont="0"/>
        <request index="5"  response="0111100000110" foes="0111100000110" cont="0"/>
        <request index="6"  response="0100010000100" foes="0100010000100" cont="0"/>
        <request index="7"  response="0000000000000" foes="0100001000100" cont="0"/>
        <request index="8"  response="0000000000000" foes="1100000111100" cont="0"/>
        <request index="9"  response="0000000000011" foes="1100000110111" cont="1"/>
        <request index="10" response="0000000000010" foes="0000000100010" cont="0"/>
        <request index="11" response="0001110000110" foes="0001111100110" cont="0"/>
        <request index="12" response="0001100111110" foes="0001100111110" cont="0"/>
    </junction>
    <junction id="121" type="priority" x="-45.78" y="652.80" incLanes="-TW.9_0 TW.8_0 -RA.6_0" intLanes=":121_0_0 :121_1_0 :121_2_0 :121_6_0 :121_4_0 :121_5_0" shape="-34.07,652.80 -35.64,658.66 -39.92,662.94 -45.78,664.51 -51.63,662.94 -55.92,658.66 -57.49,652.80 -55.92,646.94 -51.63,642.66 -45.78,641.09 -39.92,642.66 -35.64,646.94" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="122" type="priority" x="-12.83" y="735.70" incLanes="-TW.10_0 TW.9_0 -RA.7_0" intLanes=":122_0_0 :122_1_0 :122_2_0 :122_6_0 :122_4_0 :122_5_0" shape="-0.83,735.70 -2.44,741.70 -6.83,746.09 -12.83,747.70 -18.83,746.09 -23.22,741.70 -24.83,735.70 -23.22,729.70 -18.83,725.31 -12.83,723.70 -6.83,725.31 -2.44,729.70" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="123" type="priority" x="22.20" y="823.79" incLanes="-TW.11_0 TW.10_0 -RA.8_0" intLanes=":123_0_0 :123_1_0 :123_2_0 :123_6_0 :123_4_0 :123_5_0" shape="34.20,823.79 32.59,829.79 28.20,834.18 22.20,835.79 16.20,834.18 11.81,829.79 10.20,823.79 11.81,817.79 16.20,813.40 22.20,811.79 28.20,813.40 32.59,817.79" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="124" type="priority" x="55.00" y="909.66" incLanes="TW.1_0 TW.11_0 -RA.9_0" intLanes=":124_0_0 :124_1_0 :124_2_0 :124_6_0 :124_4_0 :124_5_0" shape="67.00,909.66 65.39,915.66 61.00,920.05 55.00,921.66 49.00,920.05 44.61,915.66 43.00,909.66 44.61,903.66 49.00,899.27 55.00,897.66 61.00,899.27 65.39,903.66" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="127" type="priority" x="-602.42" y="-742.94" incLanes="-TW.12_0 -S_New_Ramp_Start_16.2h_0 TW.2_0 -RA.10_0" intLanes=":127_0_0 :127_1_0 :127_13_0 :127_3_0 :127_4_0 :127_5_0 :127_6_0 :127_7_0 :127_8_0 :127_14_0 :127_10_0 :127_11_0 :127_12_0" shape="-594.89,-742.94 -595.90,-739.17 -598.66,-736.42 -602.42,-735.41 -606.19,-736.42 -608.95,-739.17 -609.96,-742.94 -608.95,-746.71 -606.19,-749.47 -602.42,-750.47 -598.66,-749.47 -595.90,-746.71" customShape="1">
        <request index="0"  response="0000000000000" foes="0001000010000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1111000110000" cont="0"/>
        <request index="2"  response="0000110000000" foes="1100111110000" cont="1"/>
        <request index="3"  response="0000100000000" foes="1000100000000" cont="0"/>
        <request index="4"  response="0001100000111" foes="1001100000111" cont="0"/>
        <request index="5"  response="0111100000110" foes="0111100000110" cont="0"/>
        <request index="6"  response="0100010000100" foes="0100010000100" cont="0"/>
        <request index="7"  response="0000000000000" foes="0100001000100" cont="0"/>
        <request index="8"  response="0000000000000" foes="1100000111100" cont="0"/>
        <request index="9"  response="0000000000011" foes="1100000110011" cont="1"/>
        <request index="10" response="0000000000010" foes="0000000100010" cont="0"/>
        <request index="11" response="0001110000110" foes="0001111100110" cont="0"/>
        <request index="12" response="0001100011110" foes="0001100011110" cont="0"/>
    </junction>
    <junction id="128" type="priority" x="-574.05" y="-669.86" incLanes="-TW.13_0 TW.12_0 -RA.11_0" intLanes=":128_0_0 :128_1_0 :128_2_0 :128_6_0 :128_4_0 :128_5_0" shape="-566.11,-669.86 -567.18,-665.89 -570.08,-662.98 -574.05,-661.92 -578.02,-662.98 -580.92,-665.89 -581.99,-669.86 -580.92,-673.83 -578.02,-676.73 -574.05,-677.79 -570.08,-676.73 -567.18,-673.83" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="129" type="priority" x="-547.65" y="-602.32" incLanes="-TW.14_0 TW.13_0 -RA.12_0" intLanes=":129_0_0 :129_1_0 :129_2_0 :129_6_0 :129_4_0 :129_5_0" shape="-539.00,-602.32 -540.16,-598.00 -543.32,-594.83 -547.65,-593.68 -551.97,-594.83 -555.13,-598.00 -556.29,-602.32 -555.13,-606.65 -551.97,-609.81 -547.65,-610.97 -543.32,-609.81 -540.16,-606.65" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="13" type="dead_end" x="-93.59" y="767.81" incLanes="-S_P-08.1_0" intLanes="" shape="-90.57,774.68 -96.61,760.94 -90.57,774.68 -96.61,760.94"/>
    <junction id="130" type="priority" x="-520.26" y="-531.85" incLanes="-TW.15_0 TW.14_0 -RA.13_0 S_P-58.1_0" intLanes=":130_0_0 :130_1_0 :130_2_0 :130_3_0 :130_12_0 :130_13_0 :130_6_0 :130_7_0 :130_8_0 :130_9_0 :130_10_0 :130_11_0" shape="-511.05,-531.85 -512.28,-527.25 -515.65,-523.88 -520.26,-522.64 -524.86,-523.88 -528.23,-527.25 -529.46,-531.85 -528.23,-536.45 -524.86,-539.82 -520.26,-541.06 -515.65,-539.82 -512.28,-536.45" customShape="1">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="1"/>
        <request index="5"  response="000000000110" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="010000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="010000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000000100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="131" type="priority" x="-491.20" y="-457.41" incLanes="-TW.16_0 TW.15_0 S_P-56.1_0 -RA.14_0 S_P-54.1_0" intLanes=":131_0_0 :131_1_0 :131_2_0 :131_3_0 :131_4_0 :131_18_0 :131_19_0 :131_20_0 :131_8_0 :131_9_0 :131_10_0 :131_11_0 :131_12_0 :131_13_0 :131_14_0 :131_15_0 :131_16_0 :131_17_0" shape="-480.05,-457.41 -481.55,-451.83 -485.63,-447.75 -491.20,-446.25 -496.78,-447.75 -500.86,-451.83 -502.36,-457.41 -500.86,-462.98 -496.78,-467.06 -491.20,-468.56 -485.63,-467.06 -481.55,-462.98" customShape="1">
        <request index="0"  response="000000000000000000" foes="000100000000100000" cont="0"/>
        <request index="1"  response="000000000000000000" foes="111100010001100000" cont="0"/>
        <request index="2"  response="000000000000000000" foes="110011110011100000" cont="0"/>
        <request index="3"  response="000000000000000000" foes="110011001111100000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="100010001000000000" cont="0"/>
        <request index="5"  response="000000000000001111" foes="100110001000001111" cont="1"/>
        <request index="6"  response="000000000000001110" foes="111110011000001110" cont="1"/>
        <request index="7"  response="000000000000001100" foes="110111111000001100" cont="1"/>
        <request index="8"  response="010000000000001000" foes="010001000000001000" cont="0"/>
        <request index="9"  response="010000000011111000" foes="110011000011111000" cont="0"/>
        <request index="10" response="001000000011000110" foes="001111000011000110" cont="0"/>
        <request index="11" response="000000000010000100" foes="000000000010000100" cont="0"/>
        <request index="12" response="010000011110001100" foes="010000011110001100" cont="0"/>
        <request index="13" response="010000011011111100" foes="110000011011111100" cont="0"/>
        <request index="14" response="010000010011100011" foes="110000010011100011" cont="0"/>
        <request index="15" response="000000000001000010" foes="000000010001000010" cont="0"/>
        <request index="16" response="000000000011001110" foes="000111001111001110" cont="0"/>
        <request index="17" response="000110001000111110" foes="000110001000111110" cont="0"/>
    </junction>
    <junction id="132" type="priority" x="-462.39" y="-383.58" incLanes="S_P-50.1_0 -TW.17_0 TW.16_0 S_P-52.1_0 -RA.15_0" intLanes=":132_0_0 :132_1_0 :132_2_0 :132_3_0 :132_4_0 :132_5_0 :132_6_0 :132_7_0 :132_18_0 :132_19_0 :132_20_0 :132_11_0 :132_12_0 :132_13_0 :132_14_0 :132_15_0 :132_16_0 :132_17_0" shape="-450.39,-383.58 -452.00,-377.58 -456.39,-373.19 -462.39,-371.58 -468.39,-373.19 -472.78,-377.58 -474.39,-383.58 -472.78,-389.58 -468.39,-393.98 -462.39,-395.58 -456.39,-393.98 -452.00,-389.58" customShape="1">
        <request index="0"  response="000000001000010000" foes="000010001000010000" cont="0"/>
        <request index="1"  response="000000011001110000" foes="111001111001110000" cont="0"/>
        <request index="2"  response="110001011111110000" foes="110001011111110000" cont="0"/>
        <request index="3"  response="000000000000000000" foes="100000000100000000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="100010001100000111" cont="0"/>
        <request index="5"  response="000000000000000000" foes="011110011100000110" cont="0"/>
        <request index="6"  response="000000000000000000" foes="011001111100000110" cont="0"/>
        <request index="7"  response="000000000000000000" foes="010001000000000100" cont="0"/>
        <request index="8"  response="000000000001111000" foes="110001000001111100" cont="1"/>
        <request index="9"  response="000000000001110000" foes="110011000001110111" cont="1"/>
        <request index="10" response="000000000001100000" foes="111111000001100110" cont="1"/>
        <request index="11" response="000000000001000010" foes="001000000001000010" cont="0"/>
        <request index="12" response="000000011111000010" foes="011000011111000110" cont="0"/>
        <request index="13" response="000000011000110001" foes="111000011000110101" cont="0"/>
        <request index="14" response="000000010000100000" foes="000000010000100000" cont="0"/>
        <request index="15" response="000011110001100010" foes="000011110001100010" cont="0"/>
        <request index="16" response="000011011111100010" foes="000011011111100110" cont="0"/>
        <request index="17" response="000010011100011010" foes="000010011100011110" cont="0"/>
    </junction>
    <junction id="133" type="priority" x="-433.14" y="-308.24" incLanes="S_P-46.1_0 -TW.18_0 TW.17_0 S_P-48.1_0 -RA.16_0" intLanes=":133_0_0 :133_1_0 :133_2_0 :133_3_0 :133_4_0 :133_5_0 :133_6_0 :133_7_0 :133_18_0 :133_19_0 :133_20_0 :133_11_0 :133_12_0 :133_13_0 :133_14_0 :133_15_0 :133_16_0 :133_17_0" shape="-421.14,-308.24 -422.75,-302.24 -427.14,-297.85 -433.14,-296.24 -439.14,-297.85 -443.53,-302.24 -445.14,-308.24 -443.53,-314.24 -439.14,-318.63 -433.14,-320.24 -427.14,-318.63 -422.75,-314.24" customShape="1">
        <request index="0"  response="000000001000010000" foes="000010001000010000" cont="0"/>
        <request index="1"  response="000000011001110000" foes="111001111001110000" cont="0"/>
        <request index="2"  response="110001010111110000" foes="110001010111110000" cont="0"/>
        <request index="3"  response="000000000000000000" foes="100000000100000000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="100010001100000111" cont="0"/>
        <request index="5"  response="000000000000000000" foes="011110011100000110" cont="0"/>
        <request index="6"  response="000000000000000000" foes="011001111100000110" cont="0"/>
        <request index="7"  response="000000000000000000" foes="010001000000000100" cont="0"/>
        <request index="8"  response="000000000001111000" foes="110001000001111100" cont="1"/>
        <request index="9"  response="000000000001110000" foes="110011000001110111" cont="1"/>
        <request index="10" response="000000000001100000" foes="111111000001100110" cont="1"/>
        <request index="11" response="000000000001000010" foes="001000000001000010" cont="0"/>
        <request index="12" response="000000011111000010" foes="011000011111000110" cont="0"/>
        <request index="13" response="000000011000110001" foes="111000011000110101" cont="0"/>
        <request index="14" response="000000010000100000" foes="000000010000100000" cont="0"/>
        <request index="15" response="000011110001100010" foes="000011110001100010" cont="0"/>
        <request index="16" response="000011011111100010" foes="000011011111100110" cont="0"/>
        <request index="17" response="000010011100011010" foes="000010011100011110" cont="0"/>
    </junction>
    <junction id="134" type="priority" x="-403.45" y="-233.77" incLanes="S_P-42.1_0 -TW.19_0 TW.18_0 S_P-44.1_0 -RA.17_0" intLanes=":134_0_0 :134_1_0 :134_2_0 :134_3_0 :134_4_0 :134_5_0 :134_6_0 :134_7_0 :134_18_0 :134_19_0 :134_20_0 :134_11_0 :134_12_0 :134_13_0 :134_14_0 :134_15_0 :134_16_0 :134_17_0" shape="-391.45,-233.77 -393.06,-227.77 -397.45,-223.37 -403.45,-221.77 -409.45,-223.37 -413.84,-227.77 -415.45,-233.77 -413.84,-239.77 -409.45,-244.16 -403.45,-245.77 -397.45,-244.16 -393.06,-239.77" customShape="1">
        <request index="0"  response="000000001000010000" foes="000010001000010000" cont="0"/>
        <request index="1"  response="000000011001110000" foes="111001111001110000" cont="0"/>
        <request index="2"  response="110001011111110000" foes="110001011111110000" cont="0"/>
        <request index="3"  response="000000000000000000" foes="100000000100000000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="100010001100000111" cont="0"/>
        <request index="5"  response="000000000000000000" foes="011110011100000110" cont="0"/>
        <request index="6"  response="000000000000000000" foes="011001111100000110" cont="0"/>
        <request index="7"  response="000000000000000000" foes="010001000000000100" cont="0"/>
        <request index="8"  response="000000000001111000" foes="110001000001111100" cont="1"/>
        <request index="9"  response="000000000001110000" foes="110011000001110111" cont="1"/>
        <request index="10" response="000000000001100000" foes="011111000001100110" cont="1"/>
        <request index="11" response="000000000001000010" foes="001000000001000010" cont="0"/>
        <request index="12" response="000000011111000010" foes="011000011111000110" cont="0"/>
        <request index="13" response="000000011000110001" foes="111000011000110101" cont="0"/>
        <request index="14" response="000000010000100000" foes="000000010000100000" cont="0"/>
        <request index="15" response="000011110001100010" foes="000011110001100010" cont="0"/>
        <request index="16" response="000011011111100010" foes="000011011111100110" cont="0"/>
        <request index="17" response="000010011100011010" foes="000010011100011110" cont="0"/>
    </junction>
    <junction id="135" type="priority" x="-375.29" y="-160.81" incLanes="-TW.20_0 TW.19_0 S_P-40.1_0 -RA.18_0 S_P-38.1_0" intLanes=":135_0_0 :135_1_0 :135_2_0 :135_3_0 :135_4_0 :135_18_0 :135_19_0 :135_20_0 :135_8_0 :135_9_0 :135_10_0 :135_11_0 :135_12_0 :135_13_0 :135_14_0 :135_15_0 :135_16_0 :135_17_0" shape="-363.29,-160.81 -364.90,-154.81 -369.29,-150.42 -375.29,-148.81 -381.29,-150.42 -385.68,-154.81 -387.29,-160.81 -385.68,-166.81 -381.29,-171.20 -375.29,-172.81 -369.29,-171.20 -364.90,-166.81" customShape="1">
        <request index="0"  response="000000000000000000" foes="000100000000100000" cont="0"/>
        <request index="1"  response="000000000000000000" foes="111100010001100000" cont="0"/>
        <request index="2"  response="000000000000000000" foes="110011110011100000" cont="0"/>
        <request index="3"  response="000000000000000000" foes="110011001111100000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="100010001000000000" cont="0"/>
        <request index="5"  response="000000000000001111" foes="100110001000001111" cont="1"/>
        <request index="6"  response="000000000000001110" foes="111110011000001110" cont="1"/>
        <request index="7"  response="000000000000001100" foes="110111111000001100" cont="1"/>
        <request index="8"  response="010000000000001000" foes="010001000000001000" cont="0"/>
        <request index="9"  response="010000000011111000" foes="110011000011111000" cont="0"/>
        <request index="10" response="001000000011000110" foes="101111000011000110" cont="0"/>
        <request index="11" response="000000000010000100" foes="000000000010000100" cont="0"/>
        <request index="12" response="010000011110001100" foes="010000011110001100" cont="0"/>
        <request index="13" response="010000011011111100" foes="110000011011111100" cont="0"/>
        <request index="14" response="010000010011100011" foes="110000010011100011" cont="0"/>
        <request index="15" response="000000000001000010" foes="000000010001000010" cont="0"/>
        <request index="16" response="000000000011001110" foes="000111001111001110" cont="0"/>
        <request index="17" response="000110001010111110" foes="000110001010111110" cont="0"/>
    </junction>
    <junction id="136" type="priority" x="-344.51" y="-83.30" incLanes="TW.3_0 TW.20_0 S_P-36.1_0 -RA.19_0" intLanes=":136_0_0 :136_1_0 :136_2_0 :136_3_0 :136_12_0 :136_13_0 :136_6_0 :136_7_0 :136_8_0 :136_9_0 :136_10_0 :136_11_0" shape="-332.51,-83.30 -334.12,-77.30 -338.51,-72.91 -344.51,-71.30 -350.51,-72.91 -354.91,-77.30 -356.51,-83.30 -354.91,-89.30 -350.51,-93.69 -344.51,-95.30 -338.51,-93.69 -334.12,-89.30" customShape="1">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000000000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="1"/>
        <request index="5"  response="000000000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="138" type="priority" x="-619.48" y="-734.94" incLanes="RA.10_0 S_L-8.1_0 S_L-7.1_0 S_L12.1_0 S_L-6.1_0" intLanes=":138_0_0 :138_1_0 :138_2_0 :138_3_0 :138_4_0 :138_5_0 :138_6_0 :138_7_0" shape="-611.94,-734.94 -612.95,-731.18 -615.71,-728.42 -619.48,-727.41 -623.25,-728.42 -626.00,-731.18 -627.01,-734.94 -626.00,-738.71 -623.25,-741.47 -619.48,-742.48 -615.71,-741.47 -612.95,-738.71" customShape="1">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="10000000" cont="0"/>
        <request index="2" response="01000000" foes="11000000" cont="0"/>
        <request index="3" response="01000000" foes="11100000" cont="0"/>
        <request index="4" response="01000000" foes="11100000" cont="0"/>
        <request index="5" response="01011000" foes="11011000" cont="0"/>
        <request index="6" response="00000000" foes="10111100" cont="0"/>
        <request index="7" response="01111110" foes="01111110" cont="0"/>
    </junction>
    <junction id="139" type="priority" x="-592.42" y="-662.35" incLanes="RA.11_0 S_L-5.1_0 S_AG_L-11.1_0 S_L-4.1_0" intLanes=":139_0_0 :139_1_0 :139_2_0 :139_3_0 :139_4_0 :139_5_0" shape="-584.48,-662.35 -585.54,-658.39 -588.45,-655.48 -592.42,-654.42 -596.38,-655.48 -599.29,-658.39 -600.35,-662.35 -599.29,-666.32 -596.38,-669.23 -592.42,-670.29 -588.45,-669.23 -585.54,-666.32" customShape="1">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="010000" foes="110000" cont="0"/>
        <request index="3" response="010000" foes="110000" cont="0"/>
        <request index="4" response="000000" foes="101100" cont="0"/>
        <request index="5" response="011110" foes="011110" cont="0"/>
    </junction>
    <junction id="14" type="dead_end" x="-112.22" y="725.71" incLanes="-S_P-10.1_0" intLanes="" shape="-109.20,732.58 -115.24,718.84 -109.20,732.58 -115.24,718.84"/>
    <junction id="140" type="priority" x="-567.16" y="-593.02" incLanes="RA.12_0 S_L-3.1_0 S_AG_L-10.1_0 S_L-2.1_0" intLanes=":140_0_0 :140_1_0 :140_2_0 :140_3_0 :140_4_0 :140_5_0" shape="-558.51,-593.02 -559.67,-588.70 -562.84,-585.54 -567.16,-584.38 -571.48,-585.54 -574.65,-588.70 -575.81,-593.02 -574.65,-597.35 -571.48,-600.51 -567.16,-601.67 -562.84,-600.51 -559.67,-597.35" customShape="1">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="010000" foes="110000" cont="0"/>
        <request index="3" response="010000" foes="110000" cont="0"/>
        <request index="4" response="000000" foes="101100" cont="0"/>
        <request index="5" response="011110" foes="011110" cont="0"/>
    </junction>
    <junction id="141" type="priority" x="-542.23" y="-525.00" incLanes="RA.13_0 S_L-1.1_0 S_AG_L-9.1_0" intLanes=":141_0_0 :141_1_0 :141_2_0 :141_3_0" shape="-533.02,-525.00 -534.26,-520.39 -537.63,-517.02 -542.23,-515.79 -546.83,-517.02 -550.20,-520.39 -551.44,-525.00 -550.20,-529.60 -546.83,-532.97 -542.23,-534.20 -537.63,-532.97 -534.26,-529.60" customShape="1">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="142" type="priority" x="-517.40" y="-447.85" incLanes="RA.14_0 S_HELI.1_0" intLanes=":142_0_0 :142_1_0" shape="-506.24,-447.85 -507.74,-442.28 -511.82,-438.19 -517.40,-436.70 -522.97,-438.19 -527.05,-442.28 -528.55,-447.85 -527.05,-453.43 -522.97,-457.51 -517.40,-459.00 -511.82,-457.51 -507.74,-453.43" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="143" type="priority" x="-492.29" y="-373.16" incLanes="RA.15_0 S_T-29.1_0 S_T-22.1_0 S_T-28.1_0" intLanes=":143_0_0 :143_1_0 :143_2_0 :143_3_0 :143_4_0 :143_5_0" shape="-480.29,-373.16 -481.90,-367.16 -486.29,-362.77 -492.29,-361.16 -498.29,-362.77 -502.68,-367.16 -504.29,-373.16 -502.68,-379.16 -498.29,-383.55 -492.29,-385.16 -486.29,-383.55 -481.90,-379.16" customShape="1">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="100000" foes="100000" cont="0"/>
        <request index="2" response="100000" foes="110000" cont="0"/>
        <request index="3" response="100000" foes="110000" cont="0"/>
        <request index="4" response="101100" foes="101100" cont="0"/>
        <request index="5" response="000000" foes="011110" cont="0"/>
    </junction>
    <junction id="144" type="priority" x="-465.66" y="-297.38" incLanes="RA.16_0 S_T-21B.1_0 S_T-27.1_0 S_T-21.1_0 S_T-26.1_0" intLanes=":144_0_0 :144_1_0 :144_2_0 :144_3_0 :144_4_0 :144_5_0 :144_6_0 :144_7_0" shape="-453.66,-297.38 -455.27,-291.38 -459.66,-286.99 -465.66,-285.38 -471.66,-286.99 -476.05,-291.38 -477.66,-297.38 -476.05,-303.38 -471.66,-307.78 -465.66,-309.38 -459.66,-307.78 -455.27,-303.38" customShape="1">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="10000000" foes="10000000" cont="0"/>
        <request index="2" response="10000000" foes="11000000" cont="0"/>
        <request index="3" response="10000000" foes="11100000" cont="0"/>
        <request index="4" response="10000000" foes="11100000" cont="0"/>
        <request index="5" response="10011000" foes="11011000" cont="0"/>
        <request index="6" response="10111100" foes="10111100" cont="0"/>
        <request index="7" response="00000000" foes="01111110" cont="0"/>
    </junction>
    <junction id="145" type="priority" x="-436.41" y="-222.47" incLanes="RA.17_0 S_T-25.1_0 S_T-20.1_0 S_T-24.1_0" intLanes=":145_0_0 :145_1_0 :145_2_0 :145_3_0 :145_4_0 :145_5_0" shape="-424.41,-222.47 -426.02,-216.47 -430.41,-212.08 -436.41,-210.47 -442.41,-212.08 -446.80,-216.47 -448.41,-222.47 -446.80,-228.47 -442.41,-232.87 -436.41,-234.47 -430.41,-232.87 -426.02,-228.47" customShape="1">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="100000" foes="100000" cont="0"/>
        <request index="2" response="100000" foes="110000" cont="0"/>
        <request index="3" response="100000" foes="110000" cont="0"/>
        <request index="4" response="101100" foes="101100" cont="0"/>
        <request index="5" response="000000" foes="011110" cont="0"/>
    </junction>
    <junction id="146" type="priority" x="-408.25" y="-149.09" incLanes="RA.18_0 S_T-23.1_0 S_T-19.1_0" intLanes=":146_0_0 :146_1_0 :146_2_0 :146_3_0" shape="-396.25,-149.09 -397.86,-143.09 -402.25,-138.69 -408.25,-137.09 -414.25,-138.69 -418.64,-143.09 -420.25,-149.09 -418.64,-155.09 -414.25,-159.48 -408.25,-161.09 -402.25,-159.48 -397.86,-155.09" customShape="1">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="147" type="priority" x="-374.69" y="-72.51" incLanes="RA.19_0 S_T-18.1_0 S_T-17.1_0" intLanes=":147_0_0 :147_1_0 :147_2_0 :147_3_0" shape="-362.69,-72.51 -364.29,-66.51 -368.69,-62.12 -374.69,-60.51 -380.69,-62.12 -385.08,-66.51 -386.69,-72.51 -385.08,-78.51 -380.69,-82.90 -374.69,-84.51 -368.69,-82.90 -364.29,-78.51" customShape="1">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="148" type="priority" x="-301.94" y="71.20" incLanes="S_P-32.1_0 RA.1_0 S_T-16.1_0 S_P-34.1_0" intLanes=":148_0_0 :148_1_0 :148_2_0 :148_3_0 :148_4_0 :148_5_0" shape="-291.68,71.20 -293.05,76.33 -296.81,80.08 -301.94,81.46 -307.06,80.08 -310.82,76.33 -312.19,71.20 -310.82,66.07 -307.06,62.32 -301.94,60.95 -296.81,62.32 -293.05,66.07" customShape="1">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000001" cont="0"/>
        <request index="3" response="100000" foes="100001" cont="0"/>
        <request index="4" response="100000" foes="100001" cont="0"/>
        <request index="5" response="000000" foes="011001" cont="0"/>
    </junction>
    <junction id="149" type="priority" x="-263.28" y="176.29" incLanes="S_P-28.1_0 RA.2_0 S_T-15.1_0 S_P-30.1_0 S_T-14.1_0 S_T-13.1_0" intLanes=":149_0_0 :149_1_0 :149_2_0 :149_3_0 :149_4_0 :149_5_0 :149_6_0 :149_7_0 :149_8_0 :149_9_0" shape="-252.19,176.29 -253.68,181.83 -257.73,185.89 -263.28,187.38 -268.82,185.89 -272.88,181.83 -274.36,176.29 -272.88,170.75 -268.82,166.69 -263.28,165.20 -257.73,166.69 -253.68,170.75" customShape="1">
        <request index="0" response="1111111100" foes="1111111100" cont="0"/>
        <request index="1" response="0000000000" foes="0000000000" cont="0"/>
        <request index="2" response="0000000000" foes="0000000001" cont="0"/>
        <request index="3" response="0000000000" foes="1000000001" cont="0"/>
        <request index="4" response="0100000000" foes="1100000001" cont="0"/>
        <request index="5" response="0100000000" foes="1110000001" cont="0"/>
        <request index="6" response="0100000000" foes="1110000001" cont="0"/>
        <request index="7" response="0101100000" foes="1101100001" cont="0"/>
        <request index="8" response="0000000000" foes="1011110001" cont="0"/>
        <request index="9" response="0111111000" foes="0111111001" cont="0"/>
    </junction>
    <junction id="15" type="dead_end" x="-127.92" y="682.58" incLanes="-S_P-12.1_0" intLanes="" shape="-124.91,689.45 -130.93,675.71 -124.91,689.45 -130.93,675.71"/>
    <junction id="150" type="priority" x="-173.07" y="403.95" incLanes="S_P-22.1_0 RA.3_0 S_P-26.1_0 S_T-12A.1_0 S_T-12.1_0 S_P-24.1_0 S_T-11.1_0" intLanes=":150_0_0 :150_1_0 :150_2_0 :150_3_0 :150_4_0 :150_5_0 :150_6_0 :150_7_0 :150_8_0 :150_9_0 :150_10_0 :150_11_0" shape="-162.19,403.95 -163.65,409.38 -167.63,413.37 -173.07,414.82 -178.51,413.37 -182.49,409.38 -183.94,403.95 -182.49,398.51 -178.51,394.52 -173.07,393.07 -167.63,394.52 -163.65,398.51" customShape="1">
        <request index="0"  response="111111111100" foes="111111111100" cont="0"/>
        <request index="1"  response="000000000000" foes="000000000000" cont="0"/>
        <request index="2"  response="100000000000" foes="100000000001" cont="0"/>
        <request index="3"  response="000000000000" foes="000000000001" cont="0"/>
        <request index="4"  response="100000000000" foes="110000000001" cont="0"/>
        <request index="5"  response="100000000000" foes="111000000001" cont="0"/>
        <request index="6"  response="100000000000" foes="111100000001" cont="0"/>
        <request index="7"  response="100000000000" foes="111100000001" cont="0"/>
        <request index="8"  response="100011000000" foes="111011000001" cont="0"/>
        <request index="9"  response="100111100000" foes="110111100001" cont="0"/>
        <request index="10" response="101111110000" foes="101111110001" cont="0"/>
        <request index="11" response="000000000000" foes="011111110101" cont="0"/>
    </junction>
    <junction id="151" type="priority" x="-141.50" y="489.36" incLanes="S_P-18.1_0 RA.4_0 S_T-10.1_0 S_T-09.1_0 S_P-20.1_0" intLanes=":151_0_0 :151_1_0 :151_2_0 :151_3_0 :151_4_0 :151_5_0 :151_6_0 :151_7_0" shape="-129.95,489.36 -131.50,495.13 -135.72,499.36 -141.50,500.91 -147.27,499.36 -151.50,495.13 -153.04,489.36 -151.50,483.59 -147.27,479.36 -141.50,477.81 -135.72,479.36 -131.50,483.59" customShape="1">
        <request index="0" response="11111100" foes="11111100" cont="0"/>
        <request index="1" response="00000000" foes="00000000" cont="0"/>
        <request index="2" response="00000000" foes="00000001" cont="0"/>
        <request index="3" response="10000000" foes="10000001" cont="0"/>
        <request index="4" response="10000000" foes="11000001" cont="0"/>
        <request index="5" response="10000000" foes="11000001" cont="0"/>
        <request index="6" response="10110000" foes="10110001" cont="0"/>
        <request index="7" response="00000000" foes="01111001" cont="0"/>
    </junction>
    <junction id="152" type="priority" x="-110.29" y="575.32" incLanes="S_P-14.1_0 RA.5_0 S_T-08.1_0 S_T-07.1_0 S_P-16.1_0" intLanes=":152_0_0 :152_1_0 :152_2_0 :152_3_0 :152_4_0 :152_5_0 :152_6_0 :152_7_0" shape="-98.29,575.32 -99.90,581.32 -104.29,585.71 -110.29,587.32 -116.29,585.71 -120.68,581.32 -122.29,575.32 -120.68,569.32 -116.29,564.92 -110.29,563.32 -104.29,564.92 -99.90,569.32" customShape="1">
        <request index="0" response="11111100" foes="11111100" cont="0"/>
        <request index="1" response="00000000" foes="00000000" cont="0"/>
        <request index="2" response="00000000" foes="00000001" cont="0"/>
        <request index="3" response="00000000" foes="10000001" cont="0"/>
        <request index="4" response="01000000" foes="11000001" cont="0"/>
        <request index="5" response="01000000" foes="11000001" cont="0"/>
        <request index="6" response="00000000" foes="10110001" cont="0"/>
        <request index="7" response="01111000" foes="01111001" cont="0"/>
    </junction>
    <junction id="153" type="priority" x="-73.21" y="663.03" incLanes="S_P-10.1_0 RA.6_0 S_T-06.1_0 S_P-12.1_0 S_T-05.1_0" intLanes=":153_0_0 :153_1_0 :153_2_0 :153_3_0 :153_4_0 :153_5_0 :153_6_0 :153_7_0" shape="-61.50,663.03 -63.07,668.89 -67.35,673.18 -73.21,674.75 -79.07,673.18 -83.35,668.89 -84.92,663.03 -83.35,657.18 -79.07,652.89 -73.21,651.32 -67.35,652.89 -63.07,657.18" customShape="1">
        <request index="0" response="11111100" foes="11111100" cont="0"/>
        <request index="1" response="00000000" foes="00000000" cont="0"/>
        <request index="2" response="00000000" foes="00000001" cont="0"/>
        <request index="3" response="10000000" foes="10000001" cont="0"/>
        <request index="4" response="10000000" foes="11000001" cont="0"/>
        <request index="5" response="10000000" foes="11000001" cont="0"/>
        <request index="6" response="10110000" foes="10110001" cont="0"/>
        <request index="7" response="00000000" foes="01111001" cont="0"/>
    </junction>
    <junction id="154" type="priority" x="-42.05" y="746.23" incLanes="S_P-06.1_0 RA.7_0 S_T-04.1_0 S_P-08.1_0" intLanes=":154_0_0 :154_1_0 :154_2_0 :154_3_0 :154_4_0 :154_5_0" shape="-30.05,746.23 -31.66,752.23 -36.05,756.62 -42.05,758.23 -48.05,756.62 -52.44,752.23 -54.05,746.23 -52.44,740.23 -48.05,735.84 -42.05,734.23 -36.05,735.84 -31.66,740.23" customShape="1">
        <request index="0" response="111100" foes="111100" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000001" cont="0"/>
        <request index="3" response="100000" foes="100001" cont="0"/>
        <request index="4" response="100000" foes="100001" cont="0"/>
        <request index="5" response="000000" foes="011001" cont="0"/>
    </junction>
    <junction id="155" type="priority" x="-11.04" y="833.43" incLanes="S_P-02.1_0 RA.8_0 S_T-03.1_0 S_T-02.1_0 S_P-04.1_0 S_T-01.1_0" intLanes=":155_0_0 :155_1_0 :155_2_0 :155_3_0 :155_4_0 :155_5_0 :155_6_0 :155_7_0 :155_8_0 :155_9_0" shape="0.96,833.43 -0.65,839.43 -5.04,843.82 -11.04,845.43 -17.04,843.82 -21.44,839.43 -23.04,833.43 -21.44,827.43 -17.04,823.04 -11.04,821.43 -5.04,823.04 -0.65,827.43" customShape="1">
        <request index="0" response="1111111100" foes="1111111100" cont="0"/>
        <request index="1" response="0000000000" foes="0000000000" cont="0"/>
        <request index="2" response="0000000000" foes="0000000001" cont="0"/>
        <request index="3" response="0000000000" foes="1000000001" cont="0"/>
        <request index="4" response="0100000000" foes="1100000001" cont="0"/>
        <request index="5" response="0100000000" foes="1110000001" cont="0"/>
        <request index="6" response="0100000000" foes="1110000001" cont="0"/>
        <request index="7" response="0101100000" foes="1101100001" cont="0"/>
        <request index="8" response="0000000000" foes="1011110001" cont="0"/>
        <request index="9" response="0111111000" foes="0111111001" cont="0"/>
    </junction>
    <junction id="156" type="priority" x="21.46" y="920.04" incLanes="RA.9_0 S_P-00.1_0" intLanes=":156_0_0 :156_1_0" shape="33.46,920.04 31.85,926.04 27.46,930.43 21.46,932.04 15.46,930.43 11.06,926.04 9.46,920.04 11.06,914.04 15.46,909.65 21.46,908.04 27.46,909.65 31.85,914.04" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="16" type="dead_end" x="-144.10" y="639.67" incLanes="-S_P-14.1_0" intLanes="" shape="-141.08,646.54 -147.12,632.80 -141.08,646.54 -147.12,632.80"/>
    <junction id="17" type="dead_end" x="-162.45" y="598.00" incLanes="-S_P-16.1_0" intLanes="" shape="-159.43,604.87 -165.47,591.13 -159.43,604.87 -165.47,591.13"/>
    <junction id="18" type="dead_end" x="-178.92" y="555.08" incLanes="-S_P-18.1_0" intLanes="" shape="-175.90,561.95 -181.94,548.21 -175.90,561.95 -181.94,548.21"/>
    <junction id="19" type="dead_end" x="-193.81" y="511.57" incLanes="-S_P-20.1_0" intLanes="" shape="-190.79,518.44 -196.83,504.70 -190.79,518.44 -196.83,504.70"/>
    <junction id="2" type="dead_end" x="-637.88" y="-561.89" incLanes="-S_L-3.1_0" intLanes="" shape="-630.79,-564.34 -644.97,-559.44 -630.79,-564.34 -644.97,-559.44"/>
    <junction id="20" type="dead_end" x="-212.63" y="469.57" incLanes="-S_P-22.1_0" intLanes="" shape="-209.62,476.44 -215.64,462.70 -209.62,476.44 -215.64,462.70"/>
    <junction id="21" type="dead_end" x="-228.70" y="426.17" incLanes="-S_P-24.1_0" intLanes="" shape="-225.69,433.04 -231.71,419.30 -225.69,433.04 -231.71,419.30"/>
    <junction id="22" type="dead_end" x="-245.51" y="384.58" incLanes="-S_P-26.1_0" intLanes="" shape="-242.50,391.45 -248.52,377.71 -242.50,391.45 -248.52,377.71"/>
    <junction id="23" type="dead_end" x="-303.19" y="246.43" incLanes="-S_P-28.1_0" intLanes="" shape="-300.17,253.30 -306.21,239.56 -300.17,253.30 -306.21,239.56"/>
    <junction id="24" type="dead_end" x="-320.73" y="194.96" incLanes="-S_P-30.1_0" intLanes="" shape="-317.72,201.83 -323.74,188.09 -317.72,201.83 -323.74,188.09"/>
    <junction id="25" type="dead_end" x="-339.51" y="143.85" incLanes="-S_P-32.1_0" intLanes="" shape="-336.49,150.72 -342.53,136.98 -336.49,150.72 -342.53,136.98"/>
    <junction id="26" type="dead_end" x="-361.62" y="93.16" incLanes="-S_P-34.1_0" intLanes="" shape="-358.61,100.03 -364.63,86.29 -358.61,100.03 -364.63,86.29"/>
    <junction id="27" type="dead_end" x="-400.86" y="-67.48" incLanes="-S_P-36.1_0" intLanes="" shape="-397.06,-61.01 -404.66,-73.95 -397.06,-61.01 -404.66,-73.95"/>
    <junction id="28" type="dead_end" x="-415.46" y="-104.12" incLanes="-S_P-38.1_0" intLanes="" shape="-411.66,-97.65 -419.26,-110.59 -411.66,-97.65 -419.26,-110.59"/>
    <junction id="29" type="dead_end" x="-428.35" y="-142.64" incLanes="-S_P-40.1_0" intLanes="" shape="-424.55,-136.17 -432.15,-149.11 -424.55,-136.17 -432.15,-149.11"/>
    <junction id="3" type="dead_end" x="-605.57" y="-576.58" incLanes="-S_L-4.1_0" intLanes="" shape="-598.48,-579.03 -612.66,-574.13 -598.48,-579.03 -612.66,-574.13"/>
    <junction id="30" type="dead_end" x="-442.72" y="-179.41" incLanes="-S_P-42.1_0" intLanes="" shape="-438.92,-172.94 -446.52,-185.88 -438.92,-172.94 -446.52,-185.88"/>
    <junction id="31" type="dead_end" x="-457.46" y="-217.31" incLanes="-S_P-44.1_0" intLanes="" shape="-453.66,-210.84 -461.26,-223.78 -453.66,-210.84 -461.26,-223.78"/>
    <junction id="32" type="dead_end" x="-471.52" y="-255.40" incLanes="-S_P-46.1_0" intLanes="" shape="-467.72,-248.93 -475.32,-261.87 -467.72,-248.93 -475.32,-261.87"/>
    <junction id="33" type="dead_end" x="-486.40" y="-291.12" incLanes="-S_P-48.1_0" intLanes="" shape="-482.60,-284.65 -490.20,-297.59 -482.60,-284.65 -490.20,-297.59"/>
    <junction id="34" type="dead_end" x="-497.21" y="-328.74" incLanes="-S_P-50.1_0" intLanes="" shape="-493.41,-322.27 -501.01,-335.21 -493.41,-322.27 -501.01,-335.21"/>
    <junction id="35" type="dead_end" x="-514.29" y="-366.00" incLanes="-S_P-52.1_0" intLanes="" shape="-510.49,-359.53 -518.09,-372.47 -510.49,-359.53 -518.09,-372.47"/>
    <junction id="36" type="dead_end" x="-562.89" y="-478.36" incLanes="-S_P-58.1_0" intLanes="" shape="-560.05,-471.42 -565.73,-485.30 -560.05,-471.42 -565.73,-485.30"/>
    <junction id="37" type="dead_end" x="-545.96" y="-439.68" incLanes="-S_P-56.1_0" intLanes="" shape="-543.12,-432.74 -548.80,-446.62 -543.12,-432.74 -548.80,-446.62"/>
    <junction id="38" type="dead_end" x="-531.95" y="-402.59" incLanes="-S_P-54.1_0" intLanes="" shape="-528.15,-396.12 -535.75,-409.06 -528.15,-396.12 -535.75,-409.06"/>
    <junction id="39" type="dead_end" x="-186.51" y="907.35" incLanes="-S_T-01.1_0" intLanes="" shape="-183.49,914.22 -189.53,900.48 -183.49,914.22 -189.53,900.48"/>
    <junction id="4" type="dead_end" x="-665.45" y="-631.35" incLanes="-S_L-5.1_0" intLanes="" shape="-658.36,-633.80 -672.54,-628.90 -658.36,-633.80 -672.54,-628.90"/>
    <junction id="40" type="dead_end" x="-205.24" y="868.06" incLanes="-S_T-02.1_0" intLanes="" shape="-202.22,874.93 -208.26,861.19 -202.22,874.93 -208.26,861.19"/>
    <junction id="41" type="dead_end" x="-239.40" y="827.83" incLanes="-S_T-03.1_0" intLanes="" shape="-236.38,834.70 -242.42,820.96 -236.38,834.70 -242.42,820.96"/>
    <junction id="42" type="dead_end" x="-257.29" y="781.87" incLanes="-S_T-04.1_0" intLanes="" shape="-254.28,788.74 -260.30,775.00 -254.28,788.74 -260.30,775.00"/>
    <junction id="43" type="dead_end" x="-275.05" y="734.63" incLanes="-S_T-05.1_0" intLanes="" shape="-272.04,741.50 -278.06,727.76 -272.04,741.50 -278.06,727.76"/>
    <junction id="44" type="dead_end" x="-291.80" y="687.08" incLanes="-S_T-06.1_0" intLanes="" shape="-288.78,693.95 -294.82,680.21 -288.78,693.95 -294.82,680.21"/>
    <junction id="45" type="dead_end" x="-312.76" y="643.03" incLanes="-S_T-07.1_0" intLanes="" shape="-309.74,649.90 -315.78,636.16 -309.74,649.90 -315.78,636.16"/>
    <junction id="46" type="dead_end" x="-329.10" y="594.43" incLanes="-S_T-08.1_0" intLanes="" shape="-326.08,601.30 -332.12,587.56 -326.08,601.30 -332.12,587.56"/>
    <junction id="47" type="dead_end" x="-347.12" y="547.29" incLanes="-S_T-09.1_0" intLanes="" shape="-344.10,554.16 -350.14,540.42 -344.10,554.16 -350.14,540.42"/>
    <junction id="48" type="dead_end" x="-364.11" y="507.35" incLanes="-S_T-10.1_0" intLanes="" shape="-361.09,514.22 -367.13,500.48 -361.09,514.22 -367.13,500.48"/>
    <junction id="49" type="dead_end" x="-373.39" y="378.10" incLanes="-S_T-12A.1_0" intLanes="" shape="-367.83,383.13 -378.95,373.07 -367.83,383.13 -378.95,373.07"/>
    <junction id="5" type="dead_end" x="-632.08" y="-641.94" incLanes="-S_L-6.1_0" intLanes="" shape="-624.99,-644.40 -639.17,-639.48 -624.99,-644.40 -639.17,-639.48"/>
    <junction id="50" type="dead_end" x="-403.83" y="405.83" incLanes="-S_T-12.1_0" intLanes="" shape="-400.81,412.70 -406.85,398.96 -400.81,412.70 -406.85,398.96"/>
    <junction id="51" type="dead_end" x="-378.51" y="471.59" incLanes="-S_T-11.1_0" intLanes="" shape="-375.49,478.46 -381.53,464.72 -375.49,478.46 -381.53,464.72"/>
    <junction id="52" type="dead_end" x="-433.10" y="331.03" incLanes="-S_T-13.1_0" intLanes="" shape="-430.08,337.90 -436.12,324.16 -430.08,337.90 -436.12,324.16"/>
    <junction id="53" type="dead_end" x="-464.28" y="254.78" incLanes="-S_T-14.1_0" intLanes="" shape="-461.27,261.65 -467.29,247.91 -461.27,261.65 -467.29,247.91"/>
    <junction id="54" type="dead_end" x="-478.67" y="176.90" incLanes="-S_T-15.1_0" intLanes="" shape="-476.37,184.04 -480.97,169.76 -476.37,184.04 -480.97,169.76"/>
    <junction id="55" type="dead_end" x="-540.91" y="66.90" incLanes="-S_T-16.1_0" intLanes="" shape="-537.89,73.77 -543.93,60.03 -537.89,73.77 -543.93,60.03"/>
    <junction id="56" type="dead_end" x="-562.75" y="-3.89" incLanes="-S_T-17.1_0" intLanes="" shape="-559.73,2.98 -565.77,-10.76 -559.73,2.98 -565.77,-10.76"/>
    <junction id="57" type="dead_end" x="-587.69" y="-66.56" incLanes="-S_T-18.1_0" intLanes="" shape="-584.68,-59.69 -590.70,-73.43 -584.68,-59.69 -590.70,-73.43"/>
    <junction id="58" type="dead_end" x="-588.44" y="-173.52" incLanes="-S_T-24.1_0" intLanes="" shape="-585.80,-166.50 -591.08,-180.54 -585.80,-166.50 -591.08,-180.54"/>
    <junction id="59" type="dead_end" x="-574.81" y="-140.80" incLanes="-S_T-23.1_0" intLanes="" shape="-571.39,-134.12 -578.23,-147.48 -571.39,-134.12 -578.23,-147.48"/>
    <junction id="6" type="dead_end" x="-690.85" y="-698.71" incLanes="-S_L-7.1_0" intLanes="" shape="-683.76,-701.16 -697.94,-696.26 -683.76,-701.16 -697.94,-696.26"/>
    <junction id="60" type="dead_end" x="-616.20" y="-128.04" incLanes="-S_T-19.1_0" intLanes="" shape="-613.18,-121.17 -619.22,-134.91 -613.18,-121.17 -619.22,-134.91"/>
    <junction id="61" type="dead_end" x="-599.01" y="-207.81" incLanes="-S_T-25.1_0" intLanes="" shape="-595.97,-200.95 -602.05,-214.67 -595.97,-200.95 -602.05,-214.67"/>
    <junction id="62" type="dead_end" x="-645.93" y="-188.59" incLanes="-S_T-20.1_0" intLanes="" shape="-643.16,-181.62 -648.70,-195.56 -643.16,-181.62 -648.70,-195.56"/>
    <junction id="63" type="dead_end" x="-614.82" y="-244.09" incLanes="-S_T-26.1_0" intLanes="" shape="-611.74,-237.25 -617.90,-250.93 -611.74,-237.25 -617.90,-250.93"/>
    <junction id="64" type="dead_end" x="-629.09" y="-277.68" incLanes="-S_T-27.1_0" intLanes="" shape="-625.88,-270.90 -632.30,-284.46 -625.88,-270.90 -632.30,-284.46"/>
    <junction id="65" type="dead_end" x="-642.52" y="-311.55" incLanes="-S_T-28.1_0" intLanes="" shape="-639.13,-304.86 -645.91,-318.24 -639.13,-304.86 -645.91,-318.24"/>
    <junction id="66" type="dead_end" x="-681.18" y="-282.85" incLanes="-S_T-21B.1_0" intLanes="" shape="-677.95,-276.08 -684.41,-289.62 -677.95,-276.08 -684.41,-289.62"/>
    <junction id="67" type="dead_end" x="-670.59" y="-251.30" incLanes="-S_T-21.1_0" intLanes="" shape="-667.90,-244.30 -673.28,-258.30 -667.90,-244.30 -673.28,-258.30"/>
    <junction id="68" type="dead_end" x="-656.14" y="-344.58" incLanes="-S_T-29.1_0" intLanes="" shape="-653.50,-337.56 -658.78,-351.60 -653.50,-337.56 -658.78,-351.60"/>
    <junction id="69" type="dead_end" x="-679.73" y="-320.87" incLanes="-S_T-22.1_0" intLanes="" shape="-676.42,-314.14 -683.04,-327.60 -676.42,-314.14 -683.04,-327.60"/>
    <junction id="7" type="dead_end" x="-658.06" y="-712.77" incLanes="-S_L-8.1_0" intLanes="" shape="-650.97,-715.23 -665.15,-710.31 -650.97,-715.23 -665.15,-710.31"/>
    <junction id="70" type="dead_end" x="-711.97" y="-388.45" incLanes="-S_HELI.1_0" intLanes="" shape="-704.86,-390.84 -719.08,-386.06 -704.86,-390.84 -719.08,-386.06"/>
    <junction id="71" type="dead_end" x="-762.12" y="-505.04" incLanes="-S_AG_L-9.1_0" intLanes="" shape="-757.00,-510.52 -767.24,-499.56 -757.00,-510.52 -767.24,-499.56"/>
    <junction id="72" type="dead_end" x="-778.70" y="-548.26" incLanes="-S_AG_L-10.1_0" intLanes="" shape="-772.29,-552.15 -785.11,-544.37 -772.29,-552.15 -785.11,-544.37"/>
    <junction id="73" type="dead_end" x="-797.99" y="-596.54" incLanes="-S_AG_L-11.1_0" intLanes="" shape="-792.12,-601.21 -803.86,-591.87 -792.12,-601.21 -803.86,-591.87"/>
    <junction id="74" type="dead_end" x="-153.16" y="-1718.62" incLanes="-S_New_Ramp_Start_12.1h_0" intLanes="" shape="-152.86,-1711.13 -153.46,-1726.11 -152.86,-1711.13 -153.46,-1726.11"/>
    <junction id="75" type="dead_end" x="-263.55" y="-1651.54" incLanes="-S_New_Ramp_Start_11.1h_0" intLanes="" shape="-267.46,-1645.14 -259.64,-1657.94 -267.46,-1645.14 -259.64,-1657.94"/>
    <junction id="76" type="dead_end" x="-154.68" y="-1550.67" incLanes="-S_New_Ramp_Start_10.1h_0" intLanes="" shape="-157.41,-1557.65 -151.95,-1543.69 -157.41,-1557.65 -151.95,-1543.69"/>
    <junction id="77" type="dead_end" x="-92.91" y="-1462.16" incLanes="-S_New_Ramp_Start_9.1h_0" intLanes="" shape="-95.54,-1455.14 -90.28,-1469.18 -95.54,-1455.14 -90.28,-1469.18"/>
    <junction id="78" type="dead_end" x="-195.53" y="-1430.19" incLanes="-S_New_Ramp_Start_8.1h_0" intLanes="" shape="-202.61,-1427.71 -188.45,-1432.67 -202.61,-1427.71 -188.45,-1432.67"/>
    <junction id="79" type="dead_end" x="-164.32" y="-1332.18" incLanes="-S_New_Ramp_Start_7.1h_0" intLanes="" shape="-161.10,-1325.41 -167.54,-1338.95 -161.10,-1325.41 -167.54,-1338.95"/>
    <junction id="8" type="dead_end" x="-813.96" y="-651.92" incLanes="-S_L12.1_0" intLanes="" shape="-807.37,-655.50 -820.55,-648.34 -807.37,-655.50 -820.55,-648.34"/>
    <junction id="80" type="dead_end" x="-61.76" y="-1063.25" incLanes="-S_New_Ramp_Start_15.1h_0" intLanes="" shape="-59.03,-1056.27 -64.49,-1070.23 -59.03,-1056.27 -64.49,-1070.23"/>
    <junction id="81" type="dead_end" x="688.47" y="577.74" incLanes="-S_New_Ramp_Start_22.1h_0" intLanes="" shape="680.99,577.26 695.95,578.22 680.99,577.26 695.95,578.22"/>
    <junction id="82" type="dead_end" x="655.05" y="590.26" incLanes="-S_New_Ramp_Start_21.1h_0" intLanes="" shape="647.55,590.11 662.55,590.41 647.55,590.11 662.55,590.41"/>
    <junction id="83" type="dead_end" x="618.16" y="603.64" incLanes="-S_New_Ramp_Start_20.1h_0" intLanes="" shape="625.66,603.64 610.66,603.64 625.66,603.64 610.66,603.64"/>
    <junction id="84" type="dead_end" x="643.33" y="664.08" incLanes="-S_New_Ramp_Start_19.1h_0" intLanes="" shape="635.83,664.05 650.83,664.11 635.83,664.05 650.83,664.11"/>
    <junction id="85" type="dead_end" x="676.74" y="649.83" incLanes="-S_New_Ramp_Start_18.1h_0" intLanes="" shape="669.25,649.43 684.23,650.23 669.25,649.43 684.23,650.23"/>
    <junction id="86" type="dead_end" x="711.03" y="636.89" incLanes="-S_New_Ramp_Start_17.1h_0" intLanes="" shape="703.57,636.13 718.49,637.65 703.57,636.13 718.49,637.65"/>
    <junction id="87" type="dead_end" x="13.96" y="-794.03" incLanes="-S_New_Ramp_Start_16.1h_0" intLanes="" shape="21.19,-796.04 6.73,-792.02 21.19,-796.04 6.73,-792.02"/>
    <junction id="88" type="dead_end" x="-0.49" y="-1129.22" incLanes="-S_New_Ramp_Start_14.1h_0" intLanes="" shape="3.34,-1135.67 -4.32,-1122.77 3.34,-1135.67 -4.32,-1122.77"/>
    <junction id="89" type="dead_end" x="15.89" y="-1216.50" incLanes="-S_New_Ramp_Start_13.1h_0" intLanes="" shape="18.90,-1209.63 12.88,-1223.37 18.90,-1209.63 12.88,-1223.37"/>
    <junction id="9" type="dead_end" x="-28.54" y="939.87" incLanes="-S_P-00.1_0" intLanes="" shape="-25.52,946.74 -31.56,933.00 -25.52,946.74 -31.56,933.00"/>
    <junction id="90" type="dead_end" x="-99.79" y="-1259.51" incLanes="-S_New_Ramp_Start_6.1h_0" intLanes="" shape="-98.88,-1252.07 -100.70,-1266.95 -98.88,-1252.07 -100.70,-1266.95"/>
    <junction id="91" type="priority" x="640.53" y="1346.07" incLanes="RWY21L.4_0 S_New_Ramp_Start_17.1h_0 S_New_Ramp_Start_18.1h_0 S_New_Ramp_Start_22.1h_0 S_New_Ramp_Start_19.1h_0 S_New_Ramp_Start_21.1h_0 RWY03R.3_0" intLanes=":91_0_0 :91_1_0 :91_2_0 :91_3_0 :91_4_0 :91_5_0 :91_6_0 :91_7_0 :91_8_0 :91_9_0 :91_10_0 :91_11_0 :91_12_0 :91_13_0 :91_14_0 :91_15_0 :91_16_0 :91_17_0 :91_18_0 :91_19_0 :91_20_0 :91_21_0 :91_22_0 :91_23_0 :91_24_0 :91_25_0 :91_26_0 :91_27_0 :91_28_0 :91_29_0 :91_30_0 :91_31_0 :91_32_0 :91_33_0 :91_34_0 :91_35_0 :91_36_0 :91_37_0 :91_38_0 :91_39_0 :91_40_0 :91_41_0 :91_42_0 :91_43_0 :91_44_0 :91_45_0 :91_46_0" shape="652.53,1346.07 650.93,1352.07 646.53,1356.46 640.53,1358.07 634.53,1356.46 630.14,1352.07 628.53,1346.07 630.14,1340.07 634.53,1335.67 640.53,1334.07 646.53,1335.67 650.93,1340.07" customShape="1">
        <request index="0"  response="00000000000000000000000000000000000000000000000" foes="00000000100000100000000010000010000000010000000" cont="0"/>
        <request index="1"  response="10000000000000000000000000000000000000000000000" foes="11110110011111100001010110011010000001110000000" cont="0"/>
        <request index="2"  response="11111100000000000000000000000000000000000000000" foes="11111101100000100001010010010010000001010000000" cont="0"/>
        <request index="3"  response="10000000000000000000000000000000000000000000000" foes="11010000011010011010100001111110011101110000000" cont="0"/>
        <request index="4"  response="10000000000000000000000000000000000000000000000" foes="11110000011110011110011110011010011001110000000" cont="0"/>
        <request index="5"  response="10000000000000000000000000000000000000000000000" foes="11000000011000011000000001100001101111110000000" cont="0"/>
        <request index="6"  response="10000000000000000000000000000000000000000000000" foes="10000000010000010000000001000001000000000000000" cont="0"/>
        <request index="7"  response="10000000010000010000010001000001000000000111111" foes="10000000110000110000010011000011000000000111111" cont="0"/>
        <request index="8"  response="01110110001110010000000001000001000000000111010" foes="01110110001111110001010111011011000000000111110" cont="0"/>
        <request index="9"  response="01111100010000010000000101001001000000000111110" foes="01111101110000110001010111011011000000000111110" cont="0"/>
        <request index="10" response="01000000001000001000000000100000100000000100000" foes="01000000001000001000000000100000100000000100000" cont="0"/>
        <request index="11" response="01010000001010001010110100100001000000000101000" foes="01010000001010001010110100111111010000000101100" cont="0"/>
        <request index="12" response="01110000001110001110000001000001000000000111000" foes="01110000001110001110011111011011010000000111100" cont="0"/>
        <request index="13" response="00110000000110000110000001000000001100000011000" foes="00110000000110000110011111100000001100000011000" cont="0"/>
        <request index="14" response="01000000000000000000000000000000000000000100000" foes="01000000001000001000000000100000000010000100000" cont="0"/>
        <request index="15" response="11000000000000000000000000000000000000001100000" foes="11000000011000011000000001100000001101111100000" cont="0"/>
        <request index="16" response="11000000010000010000010001000000001101110011111" foes="11000000111000111000010011100000001101110011111" cont="0"/>
        <request index="17" response="00010000000010000010100000000000000100000001000" foes="00010000000010000010100000000000000100000001000" cont="0"/>
        <request index="18" response="00110110000110010000000001000000001100100011010" foes="00110110000111111001010111100000001101100011110" cont="0"/>
        <request index="19" response="00111100010000010000000101000000001101100011110" foes="00111101111000111001010111100000001101100011110" cont="0"/>
        <request index="20" response="01010000000000000000000000011011110000000101000" foes="01010000001010001010000000011011110110000101000" cont="0"/>
        <request index="21" response="11010000000000000000000000000001000000001101000" foes="11010000011010011010000000011011011001111101000" cont="0"/>
        <request index="22" response="11010000010000010000000000011010011001110010111" foes="11010000111010111010000000011010011001110010111" cont="0"/>
        <request index="23" response="00100110000100010000000000001000011000100010010" foes="00100110000101111011000000001000011101100010110" cont="0"/>
        <request index="24" response="00100000000100000100000000000000011000000010000" foes="00100000000100000100000000000000011000000010000" cont="0"/>
        <request index="25" response="00101100010000010000000000011000011001100010110" foes="00101101111010111011000000011000011101100010110" cont="0"/>
        <request index="26" response="00010000000000000000000000000000000000000001000" foes="00010000000010000010000000000100000100000001000" cont="0"/>
        <request index="27" response="00001100010000000000010100011000000001100000110" foes="00001101111110000000010100011000000001100000110" cont="0"/>
        <request index="28" response="00110000000000000000110111100000000000000011000" foes="00110000000110000000110111100100011100000011000" cont="0"/>
        <request index="29" response="00100000000000000000000000000000000000000010000" foes="00100000000100000000001000000000011000000010000" cont="0"/>
        <request index="30" response="01110000000000000000010111111011100000000111000" foes="01110000001110000000010111111011101110000111000" cont="0"/>
        <request index="31" response="11110000000000000000000001000001000000001111000" foes="11110000011110000000010111011011000001111111000" cont="0"/>
        <request index="32" response="11110000010000000000010110011010000001110000111" foes="11110000111110000000010110011010001001110000111" cont="0"/>
        <request index="33" response="00000110000000000000000100001000000000100000010" foes="00000110000000000000000100001000000000100000010" cont="0"/>
        <request index="34" response="00110100000000111011110011100000000000000011010" foes="00110100000000111011110011101100011100100011010" cont="0"/>
        <request index="35" response="00100100000000111111000000000000000000000010010" foes="00100100000000111111001100001000011000100010010" cont="0"/>
        <request index="36" response="01110100000000111001010011110011100000000111010" foes="01110100000000111001010011110011101110100111010" cont="0"/>
        <request index="37" response="11110100000000010000000001000001000000001111010" foes="11110100000000110001010011010011000001011111010" cont="0"/>
        <request index="38" response="11110100000000100001010010010010000001010000101" foes="11110100000000100001010010010010001001010000101" cont="0"/>
        <request index="39" response="00001000000000000001010000010000000001000000100" foes="00001000000000000001010000010000000001000000100" cont="0"/>
        <request index="40" response="00000100000000000000000000000000000000000000010" foes="00000100000001000000000100001000000000100000010" cont="0"/>
        <request index="41" response="00000000000000000000000000000000000000000000010" foes="00000010111111000001010100011000000001100000110" cont="0"/>
        <request index="42" response="00000000000000000000000000000000000000000000000" foes="00000001000000000001010000010000000001000000100" cont="0"/>
        <request index="43" response="00000000000000000000000000000000000000000011010" foes="00000000111010111010100011111100011101100011110" cont="0"/>
        <request index="44" response="00000000000000000000000000000000000000000010010" foes="00000000111110111110011100011000011001100010110" cont="0"/>
        <request index="45" response="00000000000000000000000000000000000000000111010" foes="00000000111000111000000011100011101111100111110" cont="0"/>
        <request index="46" response="00000000000000000000000000000000000000000000000" foes="00000000110000110000000011000011000000011111110" cont="0"/>
    </junction>
    <junction id="92" type="priority" x="-430.01" y="-1381.93" incLanes="RWY21L.3_0 S_New_Ramp_Start_15.1h_0 S_New_Ramp_Start_14.1h_0 S_New_Ramp_Start_13.1h_0 S_New_Ramp_Start_6.1h_0 S_New_Ramp_Start_7.1h_0 S_New_Ramp_Start_8.1h_0 RWY03R.2_0" intLanes=":92_0_0 :92_1_0 :92_2_0 :92_3_0 :92_4_0 :92_5_0 :92_6_0 :92_7_0 :92_8_0 :92_9_0 :92_10_0 :92_11_0 :92_12_0 :92_13_0 :92_14_0 :92_15_0 :92_16_0 :92_17_0 :92_18_0 :92_19_0 :92_20_0 :92_21_0 :92_22_0 :92_23_0 :92_24_0 :92_25_0 :92_26_0 :92_27_0 :92_28_0 :92_29_0 :92_30_0 :92_31_0 :92_32_0 :92_33_0 :92_34_0 :92_35_0 :92_36_0 :92_37_0 :92_38_0 :92_39_0 :92_40_0 :92_41_0 :92_42_0 :92_43_0 :92_44_0 :92_45_0 :92_46_0 :92_47_0 :92_48_0 :92_49_0 :92_50_0 :92_51_0 :92_52_0 :92_53_0 :92_54_0 :92_55_0 :92_56_0 :92_57_0 :92_58_0 :92_59_0 :92_60_0 :92_61_0" shape="-418.01,-1381.93 -419.61,-1375.93 -424.01,-1371.53 -430.01,-1369.93 -436.01,-1371.53 -440.40,-1375.93 -442.01,-1381.93 -440.40,-1387.93 -436.01,-1392.32 -430.01,-1393.93 -424.01,-1392.32 -419.61,-1387.93" customShape="1">
        <request index="0"  response="00000000000000000000000000000000000000000000000000000000000000" foes="00000000100000000100000000010000001000000000100000000100000000" cont="0"/>
        <request index="1"  response="11111110000000000000000000000000000000000000000000000000000000" foes="11111111100000001100000000110000011000000001100000001100000000" cont="0"/>
        <request index="2"  response="11111100000000000000000000000000000000000000000000000000000000" foes="11111100011111111100000001110000111000000011100000011100000000" cont="0"/>
        <request index="3"  response="11101000000000000000000000000000000000000000000000000000000000" foes="11101000011101000011101100001111111000101111100001111100000000" cont="0"/>
        <request index="4"  response="11111000000000000000000000000000000000000000000000000000000000" foes="11111000011111000011111011110000111000101011100001011100000000" cont="0"/>
        <request index="5"  response="11100000000000000000000000000000000000000000000000000000000000" foes="11100000011100000011100000001110000111011111100011111100000000" cont="0"/>
        <request index="6"  response="11000000000000000000000000000000000000000000000000000000000000" foes="11000000011000000011000000001100000110000000011111111100000000" cont="0"/>
        <request index="7"  response="10000000000000000000000000000000000000000000000000000000000000" foes="10000000010000000010000000001000000100000000010000000000000000" cont="0"/>
        <request index="8"  response="10000000000000000000000000000000000000000000000000000001111111" foes="10000000110000000110000000011000001100000000110000000001111111" cont="0"/>
        <request index="9"  response="01111110000000000000000000000000000000000000100000000001111110" foes="01111111110000001110000000111000011100000011110000000001111110" cont="0"/>
        <request index="10" response="01111100001111100000000000000000000000000000100000000001111100" foes="01111100001111111110000001111000111100000011110000000001111110" cont="0"/>
        <request index="11" response="01101000001101001001101101100110000000000000100000000001101000" foes="01101000001101001001101101100111111100101111110000000001101000" cont="0"/>
        <request index="12" response="01111000001111001001111000000000000000000000100000000001111000" foes="01111000001111001001111011111000111100101011110000000001111000" cont="0"/>
        <request index="13" response="01100000001100001001100001100110000011000000100000000001100000" foes="01100000001100001001100001100110110011011111110000000001100000" cont="0"/>
        <request index="14" response="01000000001000000001000000000100000010000000001000000001000000" foes="01000000001000000001000000000100000010000000001000000001000000" cont="0"/>
        <request index="15" response="01000000000000000000000000000000000000000000000000000001000000" foes="01000000001000000001000000000100000010000000000100000001000000" cont="0"/>
        <request index="16" response="11000000000000000000000000000000000000000000000011111111000000" foes="11000000011000000011000000001100000110000000000011111111000000" cont="0"/>
        <request index="17" response="11000000000000000000000000000000000000000000000000000100111111" foes="11000000111000000111000000011100001110000000000011111100111111" cont="0"/>
        <request index="18" response="00111110000000000000000000000000000000000000000011111000111110" foes="00111111111000001111000000111100011110000000000011111001111110" cont="0"/>
        <request index="19" response="00111100000111100000000000000000000000000000000011111000111100" foes="00111100000111111111000001111100111110000000000011111001111110" cont="0"/>
        <request index="20" response="00101000000101001000101100100010000000000000000010100000101000" foes="00101000000101001000101100100011111110100000000010100000101000" cont="0"/>
        <request index="21" response="00111000000111000000111000000000000000000000000011100000111000" foes="00111000000111000000111011111100111110100000000011100000111000" cont="0"/>
        <request index="22" response="00100000000100000000100000000010000001000000000010000000100000" foes="00100000000100000000100000000010000001000000000010000000100000" cont="0"/>
        <request index="23" response="00011000000011000000011000000000000000001100000001100000011000" foes="00011000000011000000011011111110000000001100000001100000011000" cont="0"/>
        <request index="24" response="00100000000000000000000000000000000000000000000000000000100000" foes="00100000000100000000100000000010000000010000000010000000100000" cont="0"/>
        <request index="25" response="01100000000000000000000000000000000000001111111000000001100000" foes="01100000001100000001100000000110000000001111111110000001100000" cont="0"/>
        <request index="26" response="11100000000000000000000000000000000000001111110001111111100000" foes="11100000011100000011100000001110000000001111110001111111100000" cont="0"/>
        <request index="27" response="11100000000000000000000000000000000000001111100011111100011111" foes="11100000111100000111100000011110000000001111100011111101111111" cont="0"/>
        <request index="28" response="00011110000000000000000001000000000000001111000001111000011110" foes="00011111111100001111100001111110000000001111000001111000011110" cont="0"/>
        <request index="29" response="00011100000011100000000000000000000000001110000001110000011100" foes="00011100000011111111100001111110000000001110000001110000011100" cont="0"/>
        <request index="30" response="00001000000001000000001100000000000000000100000000100000001000" foes="00001000000001000000001100000000000000000100000000100000001000" cont="0"/>
        <request index="31" response="00101000000000000000000000000000111111100000000000000000101000" foes="00101000000101000000101000000000111111110100000010100000101000" cont="0"/>
        <request index="32" response="01101000000000000000000000000000111110101011111000000001101000" foes="01101000001101000001101000000000111110101011111110100001101000" cont="0"/>
        <request index="33" response="11101000000000000000000000000000111100101011110001011111101000" foes="11101000011101000011101000000000111100101011110001011111101000" cont="0"/>
        <request index="34" response="11101000000000000000000000000000111000101011100001011100010111" foes="11101000111101000111101000000000111000101111100011111101111111" cont="0"/>
        <request index="35" response="00010110000000000000000000000000110000101011000001011000010110" foes="00010111111101001111101000000000110000101011000001011000010110" cont="0"/>
        <request index="36" response="00010100000010100000000000000000100000101010000001010000010100" foes="00010100000010111111101000000000110000101010000001010000010100" cont="0"/>
        <request index="37" response="00010000000010000000010000000000000000101000000001000000010000" foes="00010000000010000000010000000000000000101000000001000000010000" cont="0"/>
        <request index="38" response="00001000000000000000000000000000000000000000000000000000001000" foes="00001000000001000000001000000001000000000100000000100000001000" cont="0"/>
        <request index="39" response="00011000000000000000000101111110000000000000000000000000011000" foes="00011000000011000000000101111111000000101100000001100000011000" cont="0"/>
        <request index="40" response="00010000000000000000000000000000000000000000000000000000010000" foes="00010000000010000000000010000000000000101000000001000000010000" cont="0"/>
        <request index="41" response="00111000000000000000000001111110111111000000000000000000111000" foes="00111000000111000000000001111110111111011100000011100000111000" cont="0"/>
        <request index="42" response="01111000000000000000000001111100111110000011111000000001111000" foes="01111000001111000000000001111100111110000011111111100001111000" cont="0"/>
        <request index="43" response="11111000000000000000000001111000111100000011110000011111111000" foes="11111000011111000000000001111000111100000011110000011111111000" cont="0"/>
        <request index="44" response="11111000000000000000000001110000111000000011100000011100000111" foes="11111000111111000000000001110000111000001111100011111101111111" cont="0"/>
        <request index="45" response="00000110000000000000000001100000110000000011000000011000000110" foes="00000111111111000000000001100000110000000011000000011000000110" cont="0"/>
        <request index="46" response="00000100000000100000000001000000100000000010000000010000000100" foes="00000100000000100000000001000000100000000010000000010000000100" cont="0"/>
        <request index="47" response="00000100000000000000000000000000000000000000000000000000000100" foes="00000100000000010000000001000000100000000010000000010000000100" cont="0"/>
        <request index="48" response="00011100000000001111101100111110000000000000000000000000011100" foes="00011100000000001111101100111111100000101110000001110000011100" cont="0"/>
        <request index="49" response="00010100000000001111111000000000000000000000000000000000010100" foes="00010100000000001111111011000000100000101010000001010000010100" cont="0"/>
        <request index="50" response="00111100000000001111100000111110011111000000000000000000111100" foes="00111100000000001111100000111110011111011110000011110000111100" cont="0"/>
        <request index="51" response="01111100000000001111000000111100011110000001111000000001111100" foes="01111100000000001111000000111100011110000001111111110001111100" cont="0"/>
        <request index="52" response="11111100000000001110000000111000011100000001110000001111111100" foes="11111100000000001110000000111000011100000001110000001111111100" cont="0"/>
        <request index="53" response="11111100000000001100000000110000011000000001100000001100000011" foes="11111100000000001100000001110000111000001111100011111101111111" cont="0"/>
        <request index="54" response="00000010000000001000000000100000010000000001000000001000000010" foes="00000010000000001000000000100000010000000001000000001000000010" cont="0"/>
        <request index="55" response="00000000000000000000000000000000000000000000000000000000000000" foes="00000001000000001000000000100000010000000001000000001000000010" cont="0"/>
        <request index="56" response="00000000000000000000000000000000000000000000000000000000000000" foes="00000000111111111000000001100000110000000011000000011000000110" cont="0"/>
        <request index="57" response="00000000000000000000000000000000000000000000000000000000000000" foes="00000000111101000111101100011111110000101111000001111000011110" cont="0"/>
        <request index="58" response="00000000000000000000000000000000000000000000000000000000000000" foes="00000000111111000111111011100000110000101011000001011000010110" cont="0"/>
        <request index="59" response="00000000000000000000000000000000000000000000000000000000000000" foes="00000000111100000111100000011110001111011111000011111000111110" cont="0"/>
        <request index="60" response="00000000000000000000000000000000000000000000000000000000000000" foes="00000000111000000111000000011100001110000000111111111001111110" cont="0"/>
        <request index="61" response="00000000000000000000000000000000000000000000000000000000000000" foes="00000000110000000110000000011000001100000000110000000111111110" cont="0"/>
    </junction>
    <junction id="96" type="priority" x="651.64" y="1374.37" incLanes="RWY21L.5_0 RWY03R.4_0 -RW_03R_21L.1h_0" intLanes=":96_0_0 :96_1_0 :96_2_0 :96_3_0 :96_4_0 :96_5_0" shape="663.64,1374.37 662.03,1380.37 657.64,1384.76 651.64,1386.37 645.64,1384.76 641.25,1380.37 639.64,1374.37 641.25,1368.37 645.64,1363.98 651.64,1362.37 657.64,1363.98 662.03,1368.37" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="hp1" type="priority" x="576.59" y="1429.50" incLanes="RW_03R_21L.1_0 -RW_03R_21L.1h2_0" intLanes=":hp1_0_0 :hp1_1_0" shape="588.49,1429.50 586.89,1435.45 582.54,1439.80 576.59,1441.39 570.65,1439.80 566.29,1435.45 564.70,1429.50 566.29,1423.55 570.65,1419.20 576.59,1417.61 582.54,1419.20 586.89,1423.55" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp10" type="priority" x="-354.83" y="-1436.73" incLanes="S_New_Ramp_Start_9.1_0 -S_New_Ramp_Start_9.1_0" intLanes=":hp10_0_0 :hp10_1_0" shape="-342.83,-1436.73 -344.44,-1430.73 -348.83,-1426.33 -354.83,-1424.73 -360.83,-1426.33 -365.22,-1430.73 -366.83,-1436.73 -365.22,-1442.73 -360.83,-1447.12 -354.83,-1448.73 -348.83,-1447.12 -344.44,-1442.73" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp11" type="priority" x="-366.96" y="-1467.63" incLanes="S_New_Ramp_Start_10.1_0 -S_New_Ramp_Start_10.1_0" intLanes=":hp11_0_0 :hp11_1_0" shape="-354.96,-1467.63 -356.56,-1461.63 -360.96,-1457.24 -366.96,-1455.63 -372.96,-1457.24 -377.35,-1461.63 -378.96,-1467.63 -377.35,-1473.63 -372.96,-1478.02 -366.96,-1479.63 -360.96,-1478.02 -356.56,-1473.63" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp12" type="priority" x="-378.01" y="-1495.80" incLanes="S_New_Ramp_Start_11.1_0 -S_New_Ramp_Start_11.1_0" intLanes=":hp12_0_0 :hp12_1_0" shape="-366.01,-1495.80 -367.62,-1489.80 -372.01,-1485.41 -378.01,-1483.80 -384.01,-1485.41 -388.40,-1489.80 -390.01,-1495.80 -388.40,-1501.80 -384.01,-1506.19 -378.01,-1507.80 -372.01,-1506.19 -367.62,-1501.80" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp13" type="priority" x="-377.60" y="-1494.75" incLanes="S_New_Ramp_Start_12.1_0 -S_New_Ramp_Start_12.1_0" intLanes=":hp13_0_0 :hp13_1_0" shape="-365.60,-1494.75 -367.21,-1488.75 -371.60,-1484.36 -377.60,-1482.75 -383.60,-1484.36 -387.99,-1488.75 -389.60,-1494.75 -387.99,-1500.75 -383.60,-1505.14 -377.60,-1506.75 -371.60,-1505.14 -367.21,-1500.75" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp14" type="priority" x="-320.32" y="-1348.78" incLanes="S_New_Ramp_Start_13.1_0 -S_New_Ramp_Start_13.1_0" intLanes=":hp14_0_0 :hp14_1_0" shape="-308.32,-1348.78 -309.93,-1342.78 -314.32,-1338.39 -320.32,-1336.78 -326.32,-1338.39 -330.71,-1342.78 -332.32,-1348.78 -330.71,-1354.78 -326.32,-1359.18 -320.32,-1360.78 -314.32,-1359.18 -309.93,-1354.78" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp15" type="priority" x="-305.31" y="-1310.55" incLanes="S_New_Ramp_Start_14.1_0 -S_New_Ramp_Start_14.1_0" intLanes=":hp15_0_0 :hp15_1_0" shape="-293.31,-1310.55 -294.92,-1304.55 -299.31,-1300.15 -305.31,-1298.55 -311.31,-1300.15 -315.70,-1304.55 -317.31,-1310.55 -315.70,-1316.55 -311.31,-1320.94 -305.31,-1322.55 -299.31,-1320.94 -294.92,-1316.55" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp16" type="priority" x="-294.01" y="-1281.75" incLanes="S_New_Ramp_Start_15.1_0 -S_New_Ramp_Start_15.1_0" intLanes=":hp16_0_0 :hp16_1_0" shape="-282.01,-1281.75 -283.62,-1275.75 -288.01,-1271.36 -294.01,-1269.75 -300.01,-1271.36 -304.41,-1275.75 -306.01,-1281.75 -304.41,-1287.75 -300.01,-1292.15 -294.01,-1293.75 -288.01,-1292.15 -283.62,-1287.75" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp17" type="priority" x="-326.02" y="-788.27" incLanes="S_New_Ramp_Start_16.1_0 -S_New_Ramp_Start_16.1_0" intLanes=":hp17_0_0 :hp17_1_0" shape="-314.02,-788.27 -315.63,-782.27 -320.02,-777.88 -326.02,-776.27 -332.02,-777.88 -336.42,-782.27 -338.02,-788.27 -336.42,-794.27 -332.02,-798.66 -326.02,-800.27 -320.02,-798.66 -315.63,-794.27" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp18" type="priority" x="-507.70" y="-758.47" incLanes="-S_New_Ramp_Start_16.2_0 S_New_Ramp_Start_16.2_0" intLanes=":hp18_0_0 :hp18_1_0" shape="-495.70,-758.47 -497.31,-752.47 -501.70,-748.08 -507.70,-746.47 -513.70,-748.08 -518.09,-752.47 -519.70,-758.47 -518.09,-764.47 -513.70,-768.87 -507.70,-770.47 -501.70,-768.87 -497.31,-764.47" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp19" type="priority" x="659.03" y="1146.84" incLanes="S_New_Ramp_Start_17.1_0 -S_New_Ramp_Start_17.1_0" intLanes=":hp19_0_0 :hp19_1_0" shape="671.03,1146.84 669.42,1152.84 665.03,1157.23 659.03,1158.84 653.03,1157.23 648.64,1152.84 647.03,1146.84 648.64,1140.84 653.03,1136.44 659.03,1134.84 665.03,1136.44 669.42,1140.84" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp2" type="priority" x="-546.65" y="-1432.80" incLanes="RW_03R_21L.2_0 -RW_03R_21L.2h2_0" intLanes=":hp2_0_0 :hp2_1_0" shape="-534.65,-1432.80 -536.26,-1426.80 -540.65,-1422.41 -546.65,-1420.80 -552.65,-1422.41 -557.05,-1426.80 -558.65,-1432.80 -557.05,-1438.80 -552.65,-1443.20 -546.65,-1444.80 -540.65,-1443.20 -536.26,-1438.80" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp20" type="priority" x="651.17" y="1126.81" incLanes="S_New_Ramp_Start_18.1_0 -S_New_Ramp_Start_18.1_0" intLanes=":hp20_0_0 :hp20_1_0" shape="663.17,1126.81 661.56,1132.81 657.17,1137.20 651.17,1138.81 645.17,1137.20 640.78,1132.81 639.17,1126.81 640.78,1120.81 645.17,1116.42 651.17,1114.81 657.17,1116.42 661.56,1120.81" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp21" type="priority" x="641.46" y="1102.07" incLanes="S_New_Ramp_Start_19.1_0 -S_New_Ramp_Start_19.1_0" intLanes=":hp21_0_0 :hp21_1_0" shape="653.46,1102.07 651.86,1108.07 647.46,1112.46 641.46,1114.07 635.46,1112.46 631.07,1108.07 629.46,1102.07 631.07,1096.07 635.46,1091.68 641.46,1090.07 647.46,1091.68 651.86,1096.07" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp22" type="priority" x="203.49" y="560.50" incLanes="S_New_Ramp_Start_20.1_0 -S_New_Ramp_Start_20.1_0" intLanes=":hp22_0_0 :hp22_1_0" shape="215.49,560.50 213.88,566.50 209.49,570.89 203.49,572.50 197.49,570.89 193.10,566.50 191.49,560.50 193.10,554.50 197.49,550.11 203.49,548.50 209.49,550.11 213.88,554.50" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp23" type="priority" x="11.38" y="563.73" incLanes="-S_New_Ramp_Start_20.2_0 S_New_Ramp_Start_20.2_0" intLanes=":hp23_0_0 :hp23_1_0" shape="23.38,563.73 21.78,569.73 17.38,574.12 11.38,575.73 5.38,574.12 0.99,569.73 -0.62,563.73 0.99,557.73 5.38,553.33 11.38,551.73 17.38,553.33 21.78,557.73" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp24" type="priority" x="644.78" y="1110.51" incLanes="S_New_Ramp_Start_21.1_0 -S_New_Ramp_Start_21.1_0" intLanes=":hp24_0_0 :hp24_1_0" shape="656.78,1110.51 655.17,1116.51 650.78,1120.90 644.78,1122.51 638.78,1120.90 634.38,1116.51 632.78,1110.51 634.38,1104.51 638.78,1100.12 644.78,1098.51 650.78,1100.12 655.17,1104.51" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp25" type="priority" x="653.09" y="1131.69" incLanes="S_New_Ramp_Start_22.1_0 -S_New_Ramp_Start_22.1_0" intLanes=":hp25_0_0 :hp25_1_0" shape="665.09,1131.69 663.48,1137.69 659.09,1142.09 653.09,1143.69 647.09,1142.09 642.70,1137.69 641.09,1131.69 642.70,1125.69 647.09,1121.30 653.09,1119.69 659.09,1121.30 663.48,1125.69" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp26" type="priority" x="391.33" y="1526.32" incLanes="-TS.2_0 TS.2_0" intLanes=":hp26_0_0 :hp26_1_0" shape="393.33,1526.32 393.06,1527.32 392.33,1528.05 391.33,1528.32 390.33,1528.05 389.60,1527.32 389.33,1526.32 389.60,1525.32 390.33,1524.59 391.33,1524.32 392.33,1524.59 393.06,1525.32" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp27" type="priority" x="-755.13" y="-1388.71" incLanes="-TS.3_0 TS.3_0" intLanes=":hp27_0_0 :hp27_1_0" shape="-743.35,-1388.71 -744.92,-1382.82 -749.24,-1378.51 -755.13,-1376.93 -761.02,-1378.51 -765.33,-1382.82 -766.91,-1388.71 -765.33,-1394.60 -761.02,-1398.92 -755.13,-1400.49 -749.24,-1398.92 -744.92,-1394.60" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp3" type="priority" x="548.85" y="1440.19" incLanes="RW_03R_21L.1h_0 -RW_03R_21L.1_0" intLanes=":hp3_0_0 :hp3_1_0" shape="560.74,1440.19 559.15,1446.14 554.80,1450.49 548.85,1452.08 542.90,1450.49 538.55,1446.14 536.96,1440.19 538.55,1434.24 542.90,1429.89 548.85,1428.30 554.80,1429.89 559.15,1434.24" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp4" type="priority" x="-579.79" y="-1434.64" incLanes="RW_03R_21L.2h_0 -RW_03R_21L.2_0" intLanes=":hp4_0_0 :hp4_1_0" shape="-567.79,-1434.64 -569.39,-1428.64 -573.79,-1424.25 -579.79,-1422.64 -585.79,-1424.25 -590.18,-1428.64 -591.79,-1434.64 -590.18,-1440.64 -585.79,-1445.03 -579.79,-1446.64 -573.79,-1445.03 -569.39,-1440.64" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp5" type="priority" x="391.49" y="1526.44" incLanes="-RW_03R_21L.3_0 RW_03R_21L.3_0" intLanes=":hp5_0_0 :hp5_1_0" shape="393.49,1526.44 393.22,1527.44 392.49,1528.17 391.49,1528.44 390.49,1528.17 389.76,1527.44 389.49,1526.44 389.76,1525.44 390.49,1524.70 391.49,1524.44 392.49,1524.70 393.22,1525.44" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp6" type="priority" x="-762.07" y="-1406.39" incLanes="-RW_03R_21L.4_0 RW_03R_21L.4_0" intLanes=":hp6_0_0 :hp6_1_0" shape="-750.07,-1406.39 -751.68,-1400.39 -756.07,-1396.00 -762.07,-1394.39 -768.07,-1396.00 -772.46,-1400.39 -774.07,-1406.39 -772.46,-1412.39 -768.07,-1416.79 -762.07,-1418.39 -756.07,-1416.79 -751.68,-1412.39" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp7" type="priority" x="-319.81" y="-1347.49" incLanes="S_New_Ramp_Start_6.1_0 -S_New_Ramp_Start_6.1_0" intLanes=":hp7_0_0 :hp7_1_0" shape="-307.81,-1347.49 -309.42,-1341.49 -313.81,-1337.09 -319.81,-1335.49 -325.81,-1337.09 -330.20,-1341.49 -331.81,-1347.49 -330.20,-1353.49 -325.81,-1357.88 -319.81,-1359.49 -313.81,-1357.88 -309.42,-1353.49" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp8" type="priority" x="-329.43" y="-1372.01" incLanes="S_New_Ramp_Start_7.1_0 -S_New_Ramp_Start_7.1_0" intLanes=":hp8_0_0 :hp8_1_0" shape="-317.43,-1372.01 -319.04,-1366.01 -323.43,-1361.62 -329.43,-1360.01 -335.43,-1361.62 -339.83,-1366.01 -341.43,-1372.01 -339.83,-1378.01 -335.43,-1382.41 -329.43,-1384.01 -323.43,-1382.41 -319.04,-1378.01" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="hp9" type="priority" x="-333.57" y="-1382.56" incLanes="S_New_Ramp_Start_8.1_0 -S_New_Ramp_Start_8.1_0" intLanes=":hp9_0_0 :hp9_1_0" shape="-321.57,-1382.56 -323.18,-1376.56 -327.57,-1372.17 -333.57,-1370.56 -339.57,-1372.17 -343.96,-1376.56 -345.57,-1382.56 -343.96,-1388.56 -339.57,-1392.95 -333.57,-1394.56 -327.57,-1392.95 -323.18,-1388.56" customShape="1">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="thr03L" type="priority" x="-664.64" y="-1404.49" incLanes="RWY21R.1_0 RW_03R_21L.2hh_0 RW_03R_21L.4h_0" intLanes=":thr03L_0_0 :thr03L_1_0 :thr03L_2_0 :thr03L_3_0 :thr03L_4_0 :thr03L_5_0" shape="-652.64,-1404.49 -654.24,-1398.49 -658.64,-1394.10 -664.64,-1392.49 -670.64,-1394.10 -675.03,-1398.49 -676.64,-1404.49 -675.03,-1410.49 -670.64,-1414.88 -664.64,-1416.49 -658.64,-1414.88 -654.24,-1410.49" customShape="1">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="thr03R" type="dead_end" x="-468.65" y="-1480.41" incLanes="RWY21L.1_0" intLanes="" shape="-489.60,-1472.19 -447.70,-1488.63 -489.60,-1472.19 -447.70,-1488.63"/>
    <junction id="thr21L" type="dead_end" x="663.69" y="1405.09" incLanes="RWY03R.5_0" intLanes="" shape="684.64,1396.87 642.74,1413.31 684.64,1396.87 642.74,1413.31"/>
    <junction id="thr21R" type="dead_end" x="468.44" y="1481.65" incLanes="RWY03L.8_0" intLanes="" shape="489.39,1473.43 447.49,1489.87 489.39,1473.43 447.49,1489.87"/>
    <junction id="x1" type="priority" x="107.44" y="562.11" incLanes="RWY21R.5_0 S_New_Ramp_Start_20.1h_0 RWY03L.4_0 S_New_Ramp_Start_20.2h_0" intLanes=":x1_0_0 :x1_1_0 :x1_2_0 :x1_3_0 :x1_4_0 :x1_5_0 :x1_6_0 :x1_7_0 :x1_8_0 :x1_9_0 :x1_10_0 :x1_11_0" shape="119.44,562.11 117.83,568.11 113.44,572.51 107.44,574.11 101.44,572.51 97.04,568.11 95.44,562.11 97.04,556.11 101.44,551.72 107.44,550.11 113.44,551.72 117.83,556.11" customShape="1">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="x2" type="priority" x="-416.86" y="-773.37" incLanes="RWY21R.4_0 S_New_Ramp_Start_16.1h_0 RWY03L.3_0 S_New_Ramp_Start_16.2h_0" intLanes=":x2_0_0 :x2_1_0 :x2_2_0 :x2_3_0 :x2_4_0 :x2_5_0 :x2_6_0 :x2_7_0 :x2_8_0 :x2_9_0 :x2_10_0 :x2_11_0" shape="-404.86,-773.37 -406.47,-767.37 -410.86,-762.98 -416.86,-761.37 -422.86,-762.98 -427.26,-767.37 -428.86,-773.37 -427.26,-779.37 -422.86,-783.76 -416.86,-785.37 -410.86,-783.76 -406.47,-779.37" customShape="1">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="x3" type="priority" x="464.87" y="1472.55" incLanes="RWY21R.8_0 RW_03R_21L.1hh_0 RWY03L.7_0 RW_03R_21L.3h_0" intLanes=":x3_0_0 :x3_1_0 :x3_2_0 :x3_3_0 :x3_4_0 :x3_5_0 :x3_6_0 :x3_7_0 :x3_8_0 :x3_9_0 :x3_10_0 :x3_11_0" shape="468.78,1472.55 468.25,1474.50 466.82,1475.93 464.87,1476.46 462.91,1475.93 461.48,1474.50 460.95,1472.55 461.48,1470.59 462.91,1469.16 464.87,1468.63 466.82,1469.16 468.25,1470.59" customShape="1">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="0"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>

    <junction id=":108_6_0" type="internal" x="-782.62" y="-1382.26" incLanes=":108_5_0 -RW_03R_21L.4h_0" intLanes=":108_1_0 :108_2_0 :108_3_0"/>
    <junction id=":116_6_0" type="internal" x="-282.79" y="59.83" incLanes=":116_3_0 -TW.4_0" intLanes=":116_0_0 :116_1_0 :116_5_0"/>
    <junction id=":117_6_0" type="internal" x="-241.87" y="166.25" incLanes=":117_3_0 -TW.5_0" intLanes=":117_0_0 :117_1_0 :117_5_0"/>
    <junction id=":118_6_0" type="internal" x="-151.79" y="394.98" incLanes=":118_3_0 -TW.6_0" intLanes=":118_0_0 :118_1_0 :118_5_0"/>
    <junction id=":119_6_0" type="internal" x="-119.20" y="479.08" incLanes=":119_3_0 -TW.7_0" intLanes=":119_0_0 :119_1_0 :119_5_0"/>
    <junction id=":120_13_0" type="internal" x="-76.51" y="574.26" incLanes=":120_2_0 TW.7_0" intLanes=":120_4_0 :120_5_0 :120_6_0 :120_7_0 :120_8_0 :120_11_0 :120_12_0"/>
    <junction id=":120_14_0" type="internal" x="-85.43" y="565.00" incLanes=":120_9_0 -TW.8_0" intLanes=":120_0_0 :120_1_0 :120_4_0 :120_5_0 :120_11_0 :120_12_0"/>
    <junction id=":121_6_0" type="internal" x="-50.63" y="652.60" incLanes=":121_3_0 -TW.9_0" intLanes=":121_0_0 :121_1_0 :121_5_0"/>
    <junction id=":122_6_0" type="internal" x="-17.86" y="735.50" incLanes=":122_3_0 -TW.10_0" intLanes=":122_0_0 :122_1_0 :122_5_0"/>
    <junction id=":123_6_0" type="internal" x="17.00" y="823.41" incLanes=":123_3_0 -TW.11_0" intLanes=":123_0_0 :123_1_0 :123_5_0"/>
    <junction id=":124_6_0" type="internal" x="49.88" y="909.32" incLanes=":124_3_0 TW.1_0" intLanes=":124_0_0 :124_1_0 :124_5_0"/>
    <junction id=":127_13_0" type="internal" x="-599.81" y="-736.55" incLanes=":127_2_0 :127_9_0 TW.2_0" intLanes=":127_14_0 :127_4_0 :127_5_0 :127_6_0 :127_7_0 :127_8_0 :127_9_0 :127_11_0 :127_12_0"/>
    <junction id=":127_14_0" type="internal" x="-604.86" y="-748.16" incLanes=":127_9_0 -TW.12_0" intLanes=":127_0_0 :127_1_0 :127_2_0 :127_4_0 :127_5_0 :127_11_0 :127_12_0"/>
    <junction id=":128_6_0" type="internal" x="-576.32" y="-674.81" incLanes=":128_3_0 -TW.13_0" intLanes=":128_0_0 :128_1_0 :128_5_0"/>
    <junction id=":129_6_0" type="internal" x="-550.85" y="-602.61" incLanes=":129_3_0 -TW.14_0" intLanes=":129_0_0 :129_1_0 :129_5_0"/>
    <junction id=":130_12_0" type="internal" x="-521.08" y="-530.23" incLanes=":130_4_0 -TW.15_0" intLanes=":130_0_0 :130_1_0 :130_2_0 :130_7_0 :130_8_0 :130_11_0"/>
    <junction id=":130_13_0" type="internal" x="-523.19" y="-537.40" incLanes=":130_5_0 -TW.15_0" intLanes=":130_1_0 :130_2_0 :130_7_0 :130_8_0 :130_9_0 :130_10_0"/>
    <junction id=":131_18_0" type="internal" x="-493.97" y="-463.52" incLanes=":131_5_0 -TW.16_0" intLanes=":131_0_0 :131_1_0 :131_2_0 :131_3_0 :131_9_0 :131_13_0 :131_14_0 :131_17_0"/>
    <junction id=":131_19_0" type="internal" x="-496.76" y="-458.01" incLanes=":131_6_0 -TW.16_0" intLanes=":131_1_0 :131_2_0 :131_3_0 :131_9_0 :131_10_0 :131_13_0 :131_14_0 :131_15_0 :131_16_0"/>
    <junction id=":131_20_0" type="internal" x="-495.00" y="-464.20" incLanes=":131_7_0 -TW.16_0" intLanes=":131_2_0 :131_3_0 :131_9_0 :131_10_0 :131_11_0 :131_12_0 :131_13_0 :131_14_0 :131_16_0"/>
    <junction id=":132_18_0" type="internal" x="-466.05" y="-392.72" incLanes=":132_8_0 -TW.17_0" intLanes=":132_2_0 :132_3_0 :132_4_0 :132_5_0 :132_6_0 :132_12_0 :132_13_0 :132_16_0 :132_17_0"/>
    <junction id=":132_19_0" type="internal" x="-467.32" y="-386.02" incLanes=":132_9_0 -TW.17_0" intLanes=":132_0_0 :132_1_0 :132_4_0 :132_5_0 :132_6_0 :132_12_0 :132_13_0 :132_16_0 :132_17_0"/>
    <junction id=":132_20_0" type="internal" x="-469.42" y="-389.32" incLanes=":132_10_0 -TW.17_0" intLanes=":132_1_0 :132_5_0 :132_6_0 :132_12_0 :132_13_0 :132_14_0 :132_15_0"/>
    <junction id=":133_18_0" type="internal" x="-436.81" y="-317.29" incLanes=":133_8_0 -TW.18_0" intLanes=":133_2_0 :133_3_0 :133_4_0 :133_5_0 :133_6_0 :133_12_0 :133_13_0 :133_16_0 :133_17_0"/>
    <junction id=":133_19_0" type="internal" x="-438.09" y="-310.72" incLanes=":133_9_0 -TW.18_0" intLanes=":133_0_0 :133_1_0 :133_4_0 :133_5_0 :133_6_0 :133_12_0 :133_13_0 :133_16_0 :133_17_0"/>
    <junction id=":133_20_0" type="internal" x="-437.94" y="-316.24" incLanes=":133_10_0 -TW.18_0" intLanes=":133_1_0 :133_5_0 :133_6_0 :133_12_0 :133_13_0 :133_14_0 :133_15_0"/>
    <junction id=":134_18_0" type="internal" x="-407.33" y="-243.15" incLanes=":134_8_0 -TW.19_0" intLanes=":134_2_0 :134_3_0 :134_4_0 :134_5_0 :134_6_0 :134_12_0 :134_13_0 :134_16_0 :134_17_0"/>
    <junction id=":134_19_0" type="internal" x="-408.03" y="-234.62" incLanes=":134_9_0 -TW.19_0" intLanes=":134_0_0 :134_1_0 :134_4_0 :134_5_0 :134_6_0 :134_12_0 :134_13_0 :134_16_0 :134_17_0"/>
    <junction id=":134_20_0" type="internal" x="-408.37" y="-241.80" incLanes=":134_10_0 -TW.19_0" intLanes=":134_1_0 :134_5_0 :134_6_0 :134_12_0 :134_13_0 :134_14_0 :134_15_0"/>
    <junction id=":135_18_0" type="internal" x="-378.89" y="-169.62" incLanes=":135_5_0 -TW.20_0" intLanes=":135_0_0 :135_1_0 :135_2_0 :135_3_0 :135_9_0 :135_10_0 :135_13_0 :135_14_0 :135_17_0"/>
    <junction id=":135_19_0" type="internal" x="-379.28" y="-162.30" incLanes=":135_6_0 -TW.20_0" intLanes=":135_1_0 :135_2_0 :135_3_0 :135_9_0 :135_10_0 :135_13_0 :135_14_0 :135_15_0 :135_16_0"/>
    <junction id=":135_20_0" type="internal" x="-379.96" y="-168.70" incLanes=":135_7_0 -TW.20_0" intLanes=":135_2_0 :135_3_0 :135_9_0 :135_10_0 :135_11_0 :135_12_0 :135_13_0 :135_16_0"/>
    <junction id=":136_12_0" type="internal" x="-349.04" y="-84.14" incLanes=":136_4_0 TW.3_0" intLanes=":136_0_0 :136_1_0 :136_2_0 :136_7_0 :136_8_0 :136_11_0"/>
    <junction id=":136_13_0" type="internal" x="-348.91" y="-92.81" incLanes=":136_5_0 TW.3_0" intLanes=":136_1_0 :136_2_0 :136_7_0 :136_8_0 :136_9_0 :136_10_0"/>

    <connection from="-RA.1" to="TW.3" fromLane="0" toLane="0" via=":116_4_0" dir="r" state="m"/>
    <connection from="-RA.1" to="TW.4" fromLane="0" toLane="0" via=":116_5_0" dir="l" state="m"/>
    <connection from="-RA.10" to="-TW.2" fromLane="0" toLane="0" via=":127_10_0" dir="r" state="m"/>
    <connection from="-RA.10" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" via=":127_11_0" dir="s" state="m"/>
    <connection from="-RA.10" to="TW.12" fromLane="0" toLane="0" via=":127_12_0" dir="l" state="m"/>
    <connection from="-RA.11" to="-TW.12" fromLane="0" toLane="0" via=":128_4_0" dir="r" state="m"/>
    <connection from="-RA.11" to="TW.13" fromLane="0" toLane="0" via=":128_5_0" dir="l" state="m"/>
    <connection from="-RA.12" to="-TW.13" fromLane="0" toLane="0" via=":129_4_0" dir="r" state="m"/>
    <connection from="-RA.12" to="TW.14" fromLane="0" toLane="0" via=":129_5_0" dir="l" state="m"/>
    <connection from="-RA.13" to="-TW.14" fromLane="0" toLane="0" via=":130_6_0" dir="r" state="m"/>
    <connection from="-RA.13" to="TW.15" fromLane="0" toLane="0" via=":130_7_0" dir="L" state="m"/>
    <connection from="-RA.13" to="-S_P-58.1" fromLane="0" toLane="0" via=":130_8_0" dir="l" state="m"/>
    <connection from="-RA.14" to="-S_P-56.1" fromLane="0" toLane="0" via=":131_11_0" dir="r" state="m"/>
    <connection from="-RA.14" to="-TW.15" fromLane="0" toLane="0" via=":131_12_0" dir="r" state="m"/>
    <connection from="-RA.14" to="TW.16" fromLane="0" toLane="0" via=":131_13_0" dir="L" state="m"/>
    <connection from="-RA.14" to="-S_P-54.1" fromLane="0" toLane="0" via=":131_14_0" dir="l" state="m"/>
    <connection from="-RA.15" to="-S_P-52.1" fromLane="0" toLane="0" via=":132_14_0" dir="r" state="m"/>
    <connection from="-RA.15" to="-TW.16" fromLane="0" toLane="0" via=":132_15_0" dir="r" state="m"/>
    <connection from="-RA.15" to="TW.17" fromLane="0" toLane="0" via=":132_16_0" dir="L" state="m"/>
    <connection from="-RA.15" to="-S_P-50.1" fromLane="0" toLane="0" via=":132_17_0" dir="l" state="m"/>
    <connection from="-RA.16" to="-S_P-48.1" fromLane="0" toLane="0" via=":133_14_0" dir="r" state="m"/>
    <connection from="-RA.16" to="-TW.17" fromLane="0" toLane="0" via=":133_15_0" dir="r" state="m"/>
    <connection from="-RA.16" to="TW.18" fromLane="0" toLane="0" via=":133_16_0" dir="L" state="m"/>
    <connection from="-RA.16" to="-S_P-46.1" fromLane="0" toLane="0" via=":133_17_0" dir="l" state="m"/>
    <connection from="-RA.17" to="-S_P-44.1" fromLane="0" toLane="0" via=":134_14_0" dir="r" state="m"/>
    <connection from="-RA.17" to="-TW.18" fromLane="0" toLane="0" via=":134_15_0" dir="r" state="m"/>
    <connection from="-RA.17" to="TW.19" fromLane="0" toLane="0" via=":134_16_0" dir="L" state="m"/>
    <connection from="-RA.17" to="-S_P-42.1" fromLane="0" toLane="0" via=":134_17_0" dir="l" state="m"/>
    <connection from="-RA.18" to="-S_P-40.1" fromLane="0" toLane="0" via=":135_11_0" dir="r" state="m"/>
    <connection from="-RA.18" to="-TW.19" fromLane="0" toLane="0" via=":135_12_0" dir="r" state="m"/>
    <connection from="-RA.18" to="TW.20" fromLane="0" toLane="0" via=":135_13_0" dir="L" state="m"/>
    <connection from="-RA.18" to="-S_P-38.1" fromLane="0" toLane="0" via=":135_14_0" dir="l" state="m"/>
    <connection from="-RA.19" to="-S_P-36.1" fromLane="0" toLane="0" via=":136_9_0" dir="r" state="m"/>
    <connection from="-RA.19" to="-TW.20" fromLane="0" toLane="0" via=":136_10_0" dir="r" state="m"/>
    <connection from="-RA.19" to="-TW.3" fromLane="0" toLane="0" via=":136_11_0" dir="l" state="m"/>
    <connection from="-RA.2" to="-TW.4" fromLane="0" toLane="0" via=":117_4_0" dir="r" state="m"/>
    <connection from="-RA.2" to="TW.5" fromLane="0" toLane="0" via=":117_5_0" dir="l" state="m"/>
    <connection from="-RA.3" to="-TW.5" fromLane="0" toLane="0" via=":118_4_0" dir="r" state="m"/>
    <connection from="-RA.3" to="TW.6" fromLane="0" toLane="0" via=":118_5_0" dir="l" state="m"/>
    <connection from="-RA.4" to="-TW.6" fromLane="0" toLane="0" via=":119_4_0" dir="r" state="m"/>
    <connection from="-RA.4" to="TW.7" fromLane="0" toLane="0" via=":119_5_0" dir="l" state="m"/>
    <connection from="-RA.5" to="-TW.7" fromLane="0" toLane="0" via=":120_10_0" dir="r" state="m"/>
    <connection from="-RA.5" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" via=":120_11_0" dir="s" state="m"/>
    <connection from="-RA.5" to="TW.8" fromLane="0" toLane="0" via=":120_12_0" dir="l" state="m"/>
    <connection from="-RA.6" to="-TW.8" fromLane="0" toLane="0" via=":121_4_0" dir="r" state="m"/>
    <connection from="-RA.6" to="TW.9" fromLane="0" toLane="0" via=":121_5_0" dir="l" state="m"/>
    <connection from="-RA.7" to="-TW.9" fromLane="0" toLane="0" via=":122_4_0" dir="r" state="m"/>
    <connection from="-RA.7" to="TW.10" fromLane="0" toLane="0" via=":122_5_0" dir="l" state="m"/>
    <connection from="-RA.8" to="-TW.10" fromLane="0" toLane="0" via=":123_4_0" dir="r" state="m"/>
    <connection from="-RA.8" to="TW.11" fromLane="0" toLane="0" via=":123_5_0" dir="l" state="m"/>
    <connection from="-RA.9" to="-TW.11" fromLane="0" toLane="0" via=":124_4_0" dir="r" state="m"/>
    <connection from="-RA.9" to="-TW.1" fromLane="0" toLane="0" via=":124_5_0" dir="l" state="m"/>
    <connection from="-RW_03R_21L.1" to="-RW_03R_21L.1h2" fromLane="0" toLane="0" via=":hp3_1_0" dir="s" state="M"/>
    <connection from="-RW_03R_21L.1h" to="RWY21L.4" fromLane="0" toLane="0" via=":96_4_0" dir="r" state="m"/>
    <connection from="-RW_03R_21L.1h" to="RWY03R.5" fromLane="0" toLane="0" via=":96_5_0" dir="l" state="m"/>
    <connection from="-RW_03R_21L.1h2" to="-RW_03R_21L.1h" fromLane="0" toLane="0" via=":hp1_1_0" dir="s" state="M"/>
    <connection from="-RW_03R_21L.2" to="-RW_03R_21L.2h2" fromLane="0" toLane="0" via=":hp4_1_0" dir="s" state="M"/>
    <connection from="-RW_03R_21L.2h" to="RWY21L.1" fromLane="0" toLane="0" via=":102_40_0" dir="r" state="m"/>
    <connection from="-RW_03R_21L.2h" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" via=":102_41_0" dir="R" state="m"/>
    <connection from="-RW_03R_21L.2h" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" via=":102_42_0" dir="R" state="m"/>
    <connection from="-RW_03R_21L.2h" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" via=":102_43_0" dir="R" state="m"/>
    <connection from="-RW_03R_21L.2h" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" via=":102_44_0" dir="s" state="m"/>
    <connection from="-RW_03R_21L.2h" to="RWY03R.2" fromLane="0" toLane="0" via=":102_45_0" dir="l" state="m"/>
    <connection from="-RW_03R_21L.2h2" to="-RW_03R_21L.2h" fromLane="0" toLane="0" via=":hp2_1_0" dir="s" state="M"/>
    <connection from="-RW_03R_21L.3" to="-RW_03R_21L.3h" fromLane="0" toLane="0" via=":hp5_0_0" dir="s" state="M"/>
    <connection from="-RW_03R_21L.3h" to="-TS.1" fromLane="0" toLane="0" via=":105_0_0" dir="s" state="M"/>
    <connection from="-RW_03R_21L.4" to="-RW_03R_21L.4h" fromLane="0" toLane="0" via=":hp6_0_0" dir="s" state="M"/>
    <connection from="-RW_03R_21L.4h" to="TS.3" fromLane="0" toLane="0" via=":108_2_0" dir="r" state="M"/>
    <connection from="-RW_03R_21L.4h" to="TW.2" fromLane="0" toLane="0" via=":108_3_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_10.1" to="-S_New_Ramp_Start_10.1h" fromLane="0" toLane="0" via=":hp11_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_11.1" to="-S_New_Ramp_Start_11.1h" fromLane="0" toLane="0" via=":hp12_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_12.1" to="-S_New_Ramp_Start_12.1h" fromLane="0" toLane="0" via=":hp13_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_13.1" to="-S_New_Ramp_Start_13.1h" fromLane="0" toLane="0" via=":hp14_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_14.1" to="-S_New_Ramp_Start_14.1h" fromLane="0" toLane="0" via=":hp15_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_15.1" to="-S_New_Ramp_Start_15.1h" fromLane="0" toLane="0" via=":hp16_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_16.1" to="-S_New_Ramp_Start_16.1h" fromLane="0" toLane="0" via=":hp17_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_16.2" to="-S_New_Ramp_Start_16.2h" fromLane="0" toLane="0" via=":hp18_0_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_16.2h" to="TW.12" fromLane="0" toLane="0" via=":127_3_0" dir="r" state="m"/>
    <connection from="-S_New_Ramp_Start_16.2h" to="RA.10" fromLane="0" toLane="0" via=":127_4_0" dir="s" state="m"/>
    <connection from="-S_New_Ramp_Start_16.2h" to="-TW.2" fromLane="0" toLane="0" via=":127_5_0" dir="l" state="m"/>
    <connection from="-S_New_Ramp_Start_16.2h" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" via=":127_6_0" dir="t" state="m"/>
    <connection from="-S_New_Ramp_Start_17.1" to="-S_New_Ramp_Start_17.1h" fromLane="0" toLane="0" via=":hp19_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_18.1" to="-S_New_Ramp_Start_18.1h" fromLane="0" toLane="0" via=":hp20_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_19.1" to="-S_New_Ramp_Start_19.1h" fromLane="0" toLane="0" via=":hp21_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_20.1" to="-S_New_Ramp_Start_20.1h" fromLane="0" toLane="0" via=":hp22_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_20.2" to="-S_New_Ramp_Start_20.2h" fromLane="0" toLane="0" via=":hp23_0_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_20.2h" to="TW.8" fromLane="0" toLane="0" via=":120_3_0" dir="r" state="m"/>
    <connection from="-S_New_Ramp_Start_20.2h" to="RA.5" fromLane="0" toLane="0" via=":120_4_0" dir="s" state="m"/>
    <connection from="-S_New_Ramp_Start_20.2h" to="-TW.7" fromLane="0" toLane="0" via=":120_5_0" dir="l" state="m"/>
    <connection from="-S_New_Ramp_Start_20.2h" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" via=":120_6_0" dir="t" state="m"/>
    <connection from="-S_New_Ramp_Start_21.1" to="-S_New_Ramp_Start_21.1h" fromLane="0" toLane="0" via=":hp24_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_22.1" to="-S_New_Ramp_Start_22.1h" fromLane="0" toLane="0" via=":hp25_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_6.1" to="-S_New_Ramp_Start_6.1h" fromLane="0" toLane="0" via=":hp7_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_7.1" to="-S_New_Ramp_Start_7.1h" fromLane="0" toLane="0" via=":hp8_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_8.1" to="-S_New_Ramp_Start_8.1h" fromLane="0" toLane="0" via=":hp9_1_0" dir="s" state="M"/>
    <connection from="-S_New_Ramp_Start_9.1" to="-S_New_Ramp_Start_9.1h" fromLane="0" toLane="0" via=":hp10_1_0" dir="s" state="M"/>
    <connection from="-TS.1" to="TW.1" fromLane="0" toLane="0" via=":104_0_0" dir="s" state="M"/>
    <connection from="-TS.2" to="-TS.2h" fromLane="0" toLane="0" via=":hp26_0_0" dir="s" state="M"/>
    <connection from="-TS.2h" to="-TS.1" fromLane="0" toLane="0" via=":105_1_0" dir="s" state="m"/>
    <connection from="-TS.3" to="-TS.3h" fromLane="0" toLane="0" via=":hp27_0_0" dir="s" state="M"/>
    <connection from="-TS.3h" to="TW.2" fromLane="0" toLane="0" via=":108_0_0" dir="s" state="m"/>
    <connection from="-TS.3h" to="RW_03R_21L.4" fromLane="0" toLane="0" via=":108_1_0" dir="l" state="m"/>
    <connection from="-TW.1" to="TS.1" fromLane="0" toLane="0" via=":104_1_0" dir="s" state="M"/>
    <connection from="-TW.10" to="RA.7" fromLane="0" toLane="0" via=":122_0_0" dir="r" state="M"/>
    <connection from="-TW.10" to="-TW.9" fromLane="0" toLane="0" via=":122_1_0" dir="s" state="M"/>
    <connection from="-TW.11" to="RA.8" fromLane="0" toLane="0" via=":123_0_0" dir="r" state="M"/>
    <connection from="-TW.11" to="-TW.10" fromLane="0" toLane="0" via=":123_1_0" dir="s" state="M"/>
    <connection from="-TW.12" to="RA.10" fromLane="0" toLane="0" via=":127_0_0" dir="r" state="M"/>
    <connection from="-TW.12" to="-TW.2" fromLane="0" toLane="0" via=":127_1_0" dir="s" state="M"/>
    <connection from="-TW.12" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" via=":127_2_0" dir="l" state="m"/>
    <connection from="-TW.13" to="RA.11" fromLane="0" toLane="0" via=":128_0_0" dir="r" state="M"/>
    <connection from="-TW.13" to="-TW.12" fromLane="0" toLane="0" via=":128_1_0" dir="s" state="M"/>
    <connection from="-TW.14" to="RA.12" fromLane="0" toLane="0" via=":129_0_0" dir="r" state="M"/>
    <connection from="-TW.14" to="-TW.13" fromLane="0" toLane="0" via=":129_1_0" dir="s" state="M"/>
    <connection from="-TW.15" to="-S_P-58.1" fromLane="0" toLane="0" via=":130_0_0" dir="r" state="M"/>
    <connection from="-TW.15" to="RA.13" fromLane="0" toLane="0" via=":130_1_0" dir="R" state="M"/>
    <connection from="-TW.15" to="-TW.14" fromLane="0" toLane="0" via=":130_2_0" dir="s" state="M"/>
    <connection from="-TW.16" to="-S_P-54.1" fromLane="0" toLane="0" via=":131_0_0" dir="r" state="M"/>
    <connection from="-TW.16" to="RA.14" fromLane="0" toLane="0" via=":131_1_0" dir="R" state="M"/>
    <connection from="-TW.16" to="-S_P-56.1" fromLane="0" toLane="0" via=":131_2_0" dir="R" state="M"/>
    <connection from="-TW.16" to="-TW.15" fromLane="0" toLane="0" via=":131_3_0" dir="s" state="M"/>
    <connection from="-TW.17" to="-S_P-50.1" fromLane="0" toLane="0" via=":132_3_0" dir="r" state="M"/>
    <connection from="-TW.17" to="RA.15" fromLane="0" toLane="0" via=":132_4_0" dir="R" state="M"/>
    <connection from="-TW.17" to="-S_P-52.1" fromLane="0" toLane="0" via=":132_5_0" dir="R" state="M"/>
    <connection from="-TW.17" to="-TW.16" fromLane="0" toLane="0" via=":132_6_0" dir="s" state="M"/>
    <connection from="-TW.18" to="-S_P-46.1" fromLane="0" toLane="0" via=":133_3_0" dir="r" state="M"/>
    <connection from="-TW.18" to="RA.16" fromLane="0" toLane="0" via=":133_4_0" dir="R" state="M"/>
    <connection from="-TW.18" to="-S_P-48.1" fromLane="0" toLane="0" via=":133_5_0" dir="R" state="M"/>
    <connection from="-TW.18" to="-TW.17" fromLane="0" toLane="0" via=":133_6_0" dir="s" state="M"/>
    <connection from="-TW.19" to="-S_P-42.1" fromLane="0" toLane="0" via=":134_3_0" dir="r" state="M"/>
    <connection from="-TW.19" to="RA.17" fromLane="0" toLane="0" via=":134_4_0" dir="R" state="M"/>
    <connection from="-TW.19" to="-S_P-44.1" fromLane="0" toLane="0" via=":134_5_0" dir="R" state="M"/>
    <connection from="-TW.19" to="-TW.18" fromLane="0" toLane="0" via=":134_6_0" dir="s" state="M"/>
    <connection from="-TW.2" to="RW_03R_21L.4" fromLane="0" toLane="0" via=":108_4_0" dir="s" state="M"/>
    <connection from="-TW.2" to="TS.3" fromLane="0" toLane="0" via=":108_5_0" dir="L" state="m"/>
    <connection from="-TW.20" to="-S_P-38.1" fromLane="0" toLane="0" via=":135_0_0" dir="r" state="M"/>
    <connection from="-TW.20" to="RA.18" fromLane="0" toLane="0" via=":135_1_0" dir="R" state="M"/>
    <connection from="-TW.20" to="-S_P-40.1" fromLane="0" toLane="0" via=":135_2_0" dir="R" state="M"/>
    <connection from="-TW.20" to="-TW.19" fromLane="0" toLane="0" via=":135_3_0" dir="s" state="M"/>
    <connection from="-TW.3" to="TW.4" fromLane="0" toLane="0" via=":116_2_0" dir="s" state="M"/>
    <connection from="-TW.3" to="RA.1" fromLane="0" toLane="0" via=":116_3_0" dir="l" state="m"/>
    <connection from="-TW.4" to="RA.1" fromLane="0" toLane="0" via=":116_0_0" dir="r" state="M"/>
    <connection from="-TW.4" to="TW.3" fromLane="0" toLane="0" via=":116_1_0" dir="s" state="M"/>
    <connection from="-TW.5" to="RA.2" fromLane="0" toLane="0" via=":117_0_0" dir="r" state="M"/>
    <connection from="-TW.5" to="-TW.4" fromLane="0" toLane="0" via=":117_1_0" dir="s" state="M"/>
    <connection from="-TW.6" to="RA.3" fromLane="0" toLane="0" via=":118_0_0" dir="r" state="M"/>
    <connection from="-TW.6" to="-TW.5" fromLane="0" toLane="0" via=":118_1_0" dir="s" state="M"/>
    <connection from="-TW.7" to="RA.4" fromLane="0" toLane="0" via=":119_0_0" dir="r" state="M"/>
    <connection from="-TW.7" to="-TW.6" fromLane="0" toLane="0" via=":119_1_0" dir="s" state="M"/>
    <connection from="-TW.8" to="RA.5" fromLane="0" toLane="0" via=":120_0_0" dir="r" state="M"/>
    <connection from="-TW.8" to="-TW.7" fromLane="0" toLane="0" via=":120_1_0" dir="s" state="M"/>
    <connection from="-TW.8" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" via=":120_2_0" dir="l" state="m"/>
    <connection from="-TW.9" to="RA.6" fromLane="0" toLane="0" via=":121_0_0" dir="r" state="M"/>
    <connection from="-TW.9" to="-TW.8" fromLane="0" toLane="0" via=":121_1_0" dir="s" state="M"/>
    <connection from="RA.1" to="-S_P-32.1" fromLane="0" toLane="0" via=":148_1_0" dir="r" state="M"/>
    <connection from="RA.1" to="-S_P-34.1" fromLane="0" toLane="0" via=":148_2_0" dir="s" state="M"/>
    <connection from="RA.1" to="-S_T-16.1" fromLane="0" toLane="0" via=":148_3_0" dir="L" state="m"/>
    <connection from="RA.10" to="-S_L-6.1" fromLane="0" toLane="0" via=":138_0_0" dir="R" state="M"/>
    <connection from="RA.10" to="-S_L12.1" fromLane="0" toLane="0" via=":138_1_0" dir="s" state="M"/>
    <connection from="RA.10" to="-S_L-7.1" fromLane="0" toLane="0" via=":138_2_0" dir="L" state="m"/>
    <connection from="RA.10" to="-S_L-8.1" fromLane="0" toLane="0" via=":138_3_0" dir="l" state="m"/>
    <connection from="RA.11" to="-S_L-4.1" fromLane="0" toLane="0" via=":139_0_0" dir="R" state="M"/>
    <connection from="RA.11" to="-S_AG_L-11.1" fromLane="0" toLane="0" via=":139_1_0" dir="s" state="M"/>
    <connection from="RA.11" to="-S_L-5.1" fromLane="0" toLane="0" via=":139_2_0" dir="L" state="m"/>
    <connection from="RA.12" to="-S_L-2.1" fromLane="0" toLane="0" via=":140_0_0" dir="R" state="M"/>
    <connection from="RA.12" to="-S_AG_L-10.1" fromLane="0" toLane="0" via=":140_1_0" dir="s" state="M"/>
    <connection from="RA.12" to="-S_L-3.1" fromLane="0" toLane="0" via=":140_2_0" dir="L" state="m"/>
    <connection from="RA.13" to="-S_AG_L-9.1" fromLane="0" toLane="0" via=":141_0_0" dir="s" state="M"/>
    <connection from="RA.13" to="-S_L-1.1" fromLane="0" toLane="0" via=":141_1_0" dir="L" state="m"/>
    <connection from="RA.14" to="-S_HELI.1" fromLane="0" toLane="0" via=":142_0_0" dir="s" state="M"/>
    <connection from="RA.15" to="-S_T-28.1" fromLane="0" toLane="0" via=":143_0_0" dir="s" state="M"/>
    <connection from="RA.15" to="-S_T-22.1" fromLane="0" toLane="0" via=":143_1_0" dir="L" state="m"/>
    <connection from="RA.15" to="-S_T-29.1" fromLane="0" toLane="0" via=":143_2_0" dir="L" state="m"/>
    <connection from="RA.16" to="-S_T-26.1" fromLane="0" toLane="0" via=":144_0_0" dir="s" state="M"/>
    <connection from="RA.16" to="-S_T-21.1" fromLane="0" toLane="0" via=":144_1_0" dir="L" state="m"/>
    <connection from="RA.16" to="-S_T-27.1" fromLane="0" toLane="0" via=":144_2_0" dir="L" state="m"/>
    <connection from="RA.16" to="-S_T-21B.1" fromLane="0" toLane="0" via=":144_3_0" dir="s" state="m"/>
    <connection from="RA.17" to="-S_T-24.1" fromLane="0" toLane="0" via=":145_0_0" dir="s" state="M"/>
    <connection from="RA.17" to="-S_T-20.1" fromLane="0" toLane="0" via=":145_1_0" dir="L" state="m"/>
    <connection from="RA.17" to="-S_T-25.1" fromLane="0" toLane="0" via=":145_2_0" dir="L" state="m"/>
    <connection from="RA.18" to="-S_T-19.1" fromLane="0" toLane="0" via=":146_0_0" dir="s" state="M"/>
    <connection from="RA.18" to="-S_T-23.1" fromLane="0" toLane="0" via=":146_1_0" dir="L" state="m"/>
    <connection from="RA.19" to="-S_T-17.1" fromLane="0" toLane="0" via=":147_0_0" dir="s" state="M"/>
    <connection from="RA.19" to="-S_T-18.1" fromLane="0" toLane="0" via=":147_1_0" dir="L" state="m"/>
    <connection from="RA.2" to="-S_P-28.1" fromLane="0" toLane="0" via=":149_1_0" dir="r" state="M"/>
    <connection from="RA.2" to="-S_T-13.1" fromLane="0" toLane="0" via=":149_2_0" dir="R" state="M"/>
    <connection from="RA.2" to="-S_T-14.1" fromLane="0" toLane="0" via=":149_3_0" dir="s" state="M"/>
    <connection from="RA.2" to="-S_P-30.1" fromLane="0" toLane="0" via=":149_4_0" dir="L" state="m"/>
    <connection from="RA.2" to="-S_T-15.1" fromLane="0" toLane="0" via=":149_5_0" dir="L" state="m"/>
    <connection from="RA.3" to="-S_P-22.1" fromLane="0" toLane="0" via=":150_1_0" dir="r" state="M"/>
    <connection from="RA.3" to="-S_P-24.1" fromLane="0" toLane="0" via=":150_2_0" dir="s" state="m"/>
    <connection from="RA.3" to="-S_T-11.1" fromLane="0" toLane="0" via=":150_3_0" dir="s" state="M"/>
    <connection from="RA.3" to="-S_T-12.1" fromLane="0" toLane="0" via=":150_4_0" dir="L" state="m"/>
    <connection from="RA.3" to="-S_T-12A.1" fromLane="0" toLane="0" via=":150_5_0" dir="L" state="m"/>
    <connection from="RA.3" to="-S_P-26.1" fromLane="0" toLane="0" via=":150_6_0" dir="l" state="m"/>
    <connection from="RA.4" to="-S_P-18.1" fromLane="0" toLane="0" via=":151_1_0" dir="r" state="M"/>
    <connection from="RA.4" to="-S_P-20.1" fromLane="0" toLane="0" via=":151_2_0" dir="s" state="M"/>
    <connection from="RA.4" to="-S_T-09.1" fromLane="0" toLane="0" via=":151_3_0" dir="L" state="m"/>
    <connection from="RA.4" to="-S_T-10.1" fromLane="0" toLane="0" via=":151_4_0" dir="L" state="m"/>
    <connection from="RA.5" to="-S_P-14.1" fromLane="0" toLane="0" via=":152_1_0" dir="r" state="M"/>
    <connection from="RA.5" to="-S_P-16.1" fromLane="0" toLane="0" via=":152_2_0" dir="s" state="M"/>
    <connection from="RA.5" to="-S_T-07.1" fromLane="0" toLane="0" via=":152_3_0" dir="s" state="M"/>
    <connection from="RA.5" to="-S_T-08.1" fromLane="0" toLane="0" via=":152_4_0" dir="L" state="m"/>
    <connection from="RA.6" to="-S_P-10.1" fromLane="0" toLane="0" via=":153_1_0" dir="r" state="M"/>
    <connection from="RA.6" to="-S_T-05.1" fromLane="0" toLane="0" via=":153_2_0" dir="s" state="M"/>
    <connection from="RA.6" to="-S_P-12.1" fromLane="0" toLane="0" via=":153_3_0" dir="L" state="m"/>
    <connection from="RA.6" to="-S_T-06.1" fromLane="0" toLane="0" via=":153_4_0" dir="s" state="m"/>
    <connection from="RA.7" to="-S_P-06.1" fromLane="0" toLane="0" via=":154_1_0" dir="r" state="M"/>
    <connection from="RA.7" to="-S_P-08.1" fromLane="0" toLane="0" via=":154_2_0" dir="s" state="M"/>
    <connection from="RA.7" to="-S_T-04.1" fromLane="0" toLane="0" via=":154_3_0" dir="L" state="m"/>
    <connection from="RA.8" to="-S_P-02.1" fromLane="0" toLane="0" via=":155_1_0" dir="r" state="M"/>
    <connection from="RA.8" to="-S_T-01.1" fromLane="0" toLane="0" via=":155_2_0" dir="R" state="M"/>
    <connection from="RA.8" to="-S_P-04.1" fromLane="0" toLane="0" via=":155_3_0" dir="s" state="M"/>
    <connection from="RA.8" to="-S_T-02.1" fromLane="0" toLane="0" via=":155_4_0" dir="s" state="m"/>
    <connection from="RA.8" to="-S_T-03.1" fromLane="0" toLane="0" via=":155_5_0" dir="L" state="m"/>
    <connection from="RA.9" to="-S_P-00.1" fromLane="0" toLane="0" via=":156_0_0" dir="s" state="M"/>
    <connection from="RWY03L.1" to="RWY03L.2" fromLane="0" toLane="0" via=":110_2_0" dir="s" state="M"/>
    <connection from="RWY03L.1" to="-TS.3" fromLane="0" toLane="0" via=":110_3_0" dir="l" state="m"/>
    <connection from="RWY03L.2" to="RWY03L.3" fromLane="0" toLane="0" via=":107_1_0" dir="s" state="M"/>
    <connection from="RWY03L.3" to="-S_New_Ramp_Start_16.1" fromLane="0" toLane="0" via=":x2_6_0" dir="r" state="M"/>
    <connection from="RWY03L.3" to="RWY03L.4" fromLane="0" toLane="0" via=":x2_7_0" dir="s" state="M"/>
    <connection from="RWY03L.3" to="-S_New_Ramp_Start_16.2" fromLane="0" toLane="0" via=":x2_8_0" dir="l" state="m"/>
    <connection from="RWY03L.4" to="-S_New_Ramp_Start_20.1" fromLane="0" toLane="0" via=":x1_6_0" dir="r" state="M"/>
    <connection from="RWY03L.4" to="RWY03L.5" fromLane="0" toLane="0" via=":x1_7_0" dir="s" state="M"/>
    <connection from="RWY03L.4" to="-S_New_Ramp_Start_20.2" fromLane="0" toLane="0" via=":x1_8_0" dir="l" state="m"/>
    <connection from="RWY03L.5" to="RWY03L.6" fromLane="0" toLane="0" via=":103_1_0" dir="s" state="M"/>
    <connection from="RWY03L.6" to="RWY03L.7" fromLane="0" toLane="0" via=":106_2_0" dir="s" state="M"/>
    <connection from="RWY03L.6" to="-TS.2" fromLane="0" toLane="0" via=":106_3_0" dir="l" state="m"/>
    <connection from="RWY03L.7" to="-RW_03R_21L.1" fromLane="0" toLane="0" via=":x3_6_0" dir="r" state="M"/>
    <connection from="RWY03L.7" to="RWY03L.8" fromLane="0" toLane="0" via=":x3_7_0" dir="s" state="M"/>
    <connection from="RWY03L.7" to="-RW_03R_21L.3" fromLane="0" toLane="0" via=":x3_8_0" dir="l" state="m"/>
    <connection from="RWY03R.1" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" via=":102_34_0" dir="r" state="M"/>
    <connection from="RWY03R.1" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" via=":102_35_0" dir="r" state="M"/>
    <connection from="RWY03R.1" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" via=":102_36_0" dir="r" state="M"/>
    <connection from="RWY03R.1" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" via=":102_37_0" dir="R" state="M"/>
    <connection from="RWY03R.1" to="RWY03R.2" fromLane="0" toLane="0" via=":102_38_0" dir="s" state="M"/>
    <connection from="RWY03R.1" to="RW_03R_21L.2" fromLane="0" toLane="0" via=":102_39_0" dir="l" state="m"/>
    <connection from="RWY03R.2" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" via=":92_55_0" dir="r" state="M"/>
    <connection from="RWY03R.2" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" via=":92_56_0" dir="R" state="M"/>
    <connection from="RWY03R.2" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" via=":92_57_0" dir="R" state="M"/>
    <connection from="RWY03R.2" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" via=":92_58_0" dir="R" state="M"/>
    <connection from="RWY03R.2" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" via=":92_59_0" dir="R" state="M"/>
    <connection from="RWY03R.2" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" via=":92_60_0" dir="R" state="M"/>
    <connection from="RWY03R.2" to="RWY03R.3" fromLane="0" toLane="0" via=":92_61_0" dir="s" state="M"/>
    <connection from="RWY03R.3" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" via=":91_41_0" dir="r" state="m"/>
    <connection from="RWY03R.3" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" via=":91_42_0" dir="r" state="M"/>
    <connection from="RWY03R.3" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" via=":91_43_0" dir="r" state="m"/>
    <connection from="RWY03R.3" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" via=":91_44_0" dir="r" state="m"/>
    <connection from="RWY03R.3" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" via=":91_45_0" dir="r" state="m"/>
    <connection from="RWY03R.3" to="RWY03R.4" fromLane="0" toLane="0" via=":91_46_0" dir="s" state="M"/>
    <connection from="RWY03R.4" to="RWY03R.5" fromLane="0" toLane="0" via=":96_2_0" dir="s" state="M"/>
    <connection from="RWY03R.4" to="RW_03R_21L.1" fromLane="0" toLane="0" via=":96_3_0" dir="l" state="m"/>
    <connection from="RWY21L.2" to="RW_03R_21L.2" fromLane="0" toLane="0" via=":102_0_0" dir="r" state="M"/>
    <connection from="RWY21L.2" to="RWY21L.1" fromLane="0" toLane="0" via=":102_1_0" dir="s" state="M"/>
    <connection from="RWY21L.2" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" via=":102_2_0" dir="L" state="m"/>
    <connection from="RWY21L.2" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" via=":102_3_0" dir="L" state="m"/>
    <connection from="RWY21L.2" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" via=":102_4_0" dir="L" state="m"/>
    <connection from="RWY21L.2" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" via=":102_5_0" dir="l" state="m"/>
    <connection from="RWY21L.3" to="RWY21L.2" fromLane="0" toLane="0" via=":92_0_0" dir="s" state="M"/>
    <connection from="RWY21L.3" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" via=":92_1_0" dir="l" state="m"/>
    <connection from="RWY21L.3" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" via=":92_2_0" dir="l" state="m"/>
    <connection from="RWY21L.3" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" via=":92_3_0" dir="l" state="m"/>
    <connection from="RWY21L.3" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" via=":92_4_0" dir="l" state="m"/>
    <connection from="RWY21L.3" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" via=":92_5_0" dir="l" state="m"/>
    <connection from="RWY21L.3" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" via=":92_6_0" dir="l" state="m"/>
    <connection from="RWY21L.4" to="RWY21L.3" fromLane="0" toLane="0" via=":91_0_0" dir="s" state="M"/>
    <connection from="RWY21L.4" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" via=":91_1_0" dir="s" state="m"/>
    <connection from="RWY21L.4" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" via=":91_2_0" dir="L" state="m"/>
    <connection from="RWY21L.4" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" via=":91_3_0" dir="s" state="m"/>
    <connection from="RWY21L.4" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" via=":91_4_0" dir="s" state="m"/>
    <connection from="RWY21L.4" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" via=":91_5_0" dir="s" state="m"/>
    <connection from="RWY21L.5" to="RW_03R_21L.1" fromLane="0" toLane="0" via=":96_0_0" dir="r" state="M"/>
    <connection from="RWY21L.5" to="RWY21L.4" fromLane="0" toLane="0" via=":96_1_0" dir="s" state="M"/>
    <connection from="RWY21R.1" to="-RW_03R_21L.4" fromLane="0" toLane="0" via=":thr03L_0_0" dir="r" state="M"/>
    <connection from="RWY21R.1" to="-RW_03R_21L.2" fromLane="0" toLane="0" via=":thr03L_1_0" dir="l" state="M"/>
    <connection from="RWY21R.2" to="-TS.3" fromLane="0" toLane="0" via=":110_0_0" dir="r" state="M"/>
    <connection from="RWY21R.2" to="RWY21R.1" fromLane="0" toLane="0" via=":110_1_0" dir="s" state="M"/>
    <connection from="RWY21R.3" to="RWY21R.2" fromLane="0" toLane="0" via=":107_0_0" dir="s" state="M"/>
    <connection from="RWY21R.4" to="-S_New_Ramp_Start_16.2" fromLane="0" toLane="0" via=":x2_0_0" dir="r" state="M"/>
    <connection from="RWY21R.4" to="RWY21R.3" fromLane="0" toLane="0" via=":x2_1_0" dir="s" state="M"/>
    <connection from="RWY21R.4" to="-S_New_Ramp_Start_16.1" fromLane="0" toLane="0" via=":x2_2_0" dir="l" state="m"/>
    <connection from="RWY21R.5" to="-S_New_Ramp_Start_20.2" fromLane="0" toLane="0" via=":x1_0_0" dir="r" state="M"/>
    <connection from="RWY21R.5" to="RWY21R.4" fromLane="0" toLane="0" via=":x1_1_0" dir="s" state="M"/>
    <connection from="RWY21R.5" to="-S_New_Ramp_Start_20.1" fromLane="0" toLane="0" via=":x1_2_0" dir="l" state="m"/>
    <connection from="RWY21R.6" to="RWY21R.5" fromLane="0" toLane="0" via=":103_0_0" dir="s" state="M"/>
    <connection from="RWY21R.7" to="-TS.2" fromLane="0" toLane="0" via=":106_0_0" dir="r" state="M"/>
    <connection from="RWY21R.7" to="RWY21R.6" fromLane="0" toLane="0" via=":106_1_0" dir="s" state="M"/>
    <connection from="RWY21R.8" to="-RW_03R_21L.3" fromLane="0" toLane="0" via=":x3_0_0" dir="r" state="M"/>
    <connection from="RWY21R.8" to="RWY21R.7" fromLane="0" toLane="0" via=":x3_1_0" dir="s" state="M"/>
    <connection from="RWY21R.8" to="-RW_03R_21L.1" fromLane="0" toLane="0" via=":x3_2_0" dir="l" state="m"/>
    <connection from="RW_03R_21L.1" to="RW_03R_21L.1h" fromLane="0" toLane="0" via=":hp1_0_0" dir="s" state="M"/>
    <connection from="RW_03R_21L.1h" to="RW_03R_21L.1hh" fromLane="0" toLane="0" via=":hp3_0_0" dir="s" state="M"/>
    <connection from="RW_03R_21L.1hh" to="RWY03L.8" fromLane="0" toLane="0" via=":x3_3_0" dir="r" state="m"/>
    <connection from="RW_03R_21L.1hh" to="-RW_03R_21L.3" fromLane="0" toLane="0" via=":x3_4_0" dir="s" state="m"/>
    <connection from="RW_03R_21L.1hh" to="RWY21R.7" fromLane="0" toLane="0" via=":x3_5_0" dir="l" state="m"/>
    <connection from="RW_03R_21L.2" to="RW_03R_21L.2h" fromLane="0" toLane="0" via=":hp2_0_0" dir="s" state="M"/>
    <connection from="RW_03R_21L.2h" to="RW_03R_21L.2hh" fromLane="0" toLane="0" via=":hp4_0_0" dir="s" state="M"/>
    <connection from="RW_03R_21L.2hh" to="RWY03L.1" fromLane="0" toLane="0" via=":thr03L_2_0" dir="r" state="M"/>
    <connection from="RW_03R_21L.2hh" to="-RW_03R_21L.4" fromLane="0" toLane="0" via=":thr03L_3_0" dir="l" state="m"/>
    <connection from="RW_03R_21L.3" to="RW_03R_21L.3h" fromLane="0" toLane="0" via=":hp5_1_0" dir="s" state="M"/>
    <connection from="RW_03R_21L.3h" to="RWY21R.7" fromLane="0" toLane="0" via=":x3_9_0" dir="r" state="m"/>
    <connection from="RW_03R_21L.3h" to="-RW_03R_21L.1" fromLane="0" toLane="0" via=":x3_10_0" dir="s" state="m"/>
    <connection from="RW_03R_21L.3h" to="RWY03L.8" fromLane="0" toLane="0" via=":x3_11_0" dir="l" state="m"/>
    <connection from="RW_03R_21L.4" to="RW_03R_21L.4h" fromLane="0" toLane="0" via=":hp6_1_0" dir="s" state="M"/>
    <connection from="RW_03R_21L.4h" to="-RW_03R_21L.2" fromLane="0" toLane="0" via=":thr03L_4_0" dir="r" state="m"/>
    <connection from="RW_03R_21L.4h" to="RWY03L.1" fromLane="0" toLane="0" via=":thr03L_5_0" dir="l" state="m"/>
    <connection from="S_AG_L-10.1" to="-RA.12" fromLane="0" toLane="0" via=":140_4_0" dir="s" state="M"/>
    <connection from="S_AG_L-11.1" to="-RA.11" fromLane="0" toLane="0" via=":139_4_0" dir="s" state="M"/>
    <connection from="S_AG_L-9.1" to="-RA.13" fromLane="0" toLane="0" via=":141_3_0" dir="s" state="M"/>
    <connection from="S_HELI.1" to="-RA.14" fromLane="0" toLane="0" via=":142_1_0" dir="s" state="M"/>
    <connection from="S_L-1.1" to="-RA.13" fromLane="0" toLane="0" via=":141_2_0" dir="s" state="m"/>
    <connection from="S_L-2.1" to="-RA.12" fromLane="0" toLane="0" via=":140_5_0" dir="s" state="m"/>
    <connection from="S_L-3.1" to="-RA.12" fromLane="0" toLane="0" via=":140_3_0" dir="s" state="m"/>
    <connection from="S_L-4.1" to="-RA.11" fromLane="0" toLane="0" via=":139_5_0" dir="s" state="m"/>
    <connection from="S_L-5.1" to="-RA.11" fromLane="0" toLane="0" via=":139_3_0" dir="s" state="m"/>
    <connection from="S_L-6.1" to="-RA.10" fromLane="0" toLane="0" via=":138_7_0" dir="s" state="m"/>
    <connection from="S_L-7.1" to="-RA.10" fromLane="0" toLane="0" via=":138_5_0" dir="s" state="m"/>
    <connection from="S_L-8.1" to="-RA.10" fromLane="0" toLane="0" via=":138_4_0" dir="r" state="m"/>
    <connection from="S_L12.1" to="-RA.10" fromLane="0" toLane="0" via=":138_6_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_10.1" to="S_New_Ramp_Start_10.1h" fromLane="0" toLane="0" via=":hp11_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_10.1h" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" via=":102_13_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_10.1h" to="RWY03R.2" fromLane="0" toLane="0" via=":102_14_0" dir="R" state="m"/>
    <connection from="S_New_Ramp_Start_10.1h" to="RW_03R_21L.2" fromLane="0" toLane="0" via=":102_15_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_10.1h" to="RWY21L.1" fromLane="0" toLane="0" via=":102_16_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_10.1h" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" via=":102_17_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_10.1h" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" via=":102_18_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_10.1h" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" via=":102_19_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_11.1" to="S_New_Ramp_Start_11.1h" fromLane="0" toLane="0" via=":hp12_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_11.1h" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" via=":102_20_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_11.1h" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" via=":102_21_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_11.1h" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" via=":102_22_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_11.1h" to="RWY03R.2" fromLane="0" toLane="0" via=":102_23_0" dir="R" state="m"/>
    <connection from="S_New_Ramp_Start_11.1h" to="RW_03R_21L.2" fromLane="0" toLane="0" via=":102_24_0" dir="L" state="m"/>
    <connection from="S_New_Ramp_Start_11.1h" to="RWY21L.1" fromLane="0" toLane="0" via=":102_25_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_11.1h" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" via=":102_26_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_12.1" to="S_New_Ramp_Start_12.1h" fromLane="0" toLane="0" via=":hp13_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_12.1h" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" via=":102_27_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_12.1h" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" via=":102_28_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_12.1h" to="RWY03R.2" fromLane="0" toLane="0" via=":102_29_0" dir="R" state="m"/>
    <connection from="S_New_Ramp_Start_12.1h" to="RW_03R_21L.2" fromLane="0" toLane="0" via=":102_30_0" dir="L" state="m"/>
    <connection from="S_New_Ramp_Start_12.1h" to="RWY21L.1" fromLane="0" toLane="0" via=":102_31_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_12.1h" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" via=":102_32_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_12.1h" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" via=":102_33_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_13.1" to="S_New_Ramp_Start_13.1h" fromLane="0" toLane="0" via=":hp14_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_13.1h" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" via=":92_23_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_13.1h" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" via=":92_24_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_13.1h" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" via=":92_25_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_13.1h" to="RWY03R.3" fromLane="0" toLane="0" via=":92_26_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_13.1h" to="RWY21L.2" fromLane="0" toLane="0" via=":92_27_0" dir="L" state="m"/>
    <connection from="S_New_Ramp_Start_13.1h" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" via=":92_28_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_13.1h" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" via=":92_29_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_13.1h" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" via=":92_30_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_14.1" to="S_New_Ramp_Start_14.1h" fromLane="0" toLane="0" via=":hp15_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_14.1h" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" via=":92_15_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_14.1h" to="RWY03R.3" fromLane="0" toLane="0" via=":92_16_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_14.1h" to="RWY21L.2" fromLane="0" toLane="0" via=":92_17_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_14.1h" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" via=":92_18_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_14.1h" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" via=":92_19_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_14.1h" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" via=":92_20_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_14.1h" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" via=":92_21_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_14.1h" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" via=":92_22_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_15.1" to="S_New_Ramp_Start_15.1h" fromLane="0" toLane="0" via=":hp16_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_15.1h" to="RWY03R.3" fromLane="0" toLane="0" via=":92_7_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_15.1h" to="RWY21L.2" fromLane="0" toLane="0" via=":92_8_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_15.1h" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" via=":92_9_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_15.1h" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" via=":92_10_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_15.1h" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" via=":92_11_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_15.1h" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" via=":92_12_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_15.1h" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" via=":92_13_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_15.1h" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" via=":92_14_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_16.1" to="S_New_Ramp_Start_16.1h" fromLane="0" toLane="0" via=":hp17_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_16.1h" to="RWY03L.4" fromLane="0" toLane="0" via=":x2_3_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_16.1h" to="-S_New_Ramp_Start_16.2" fromLane="0" toLane="0" via=":x2_4_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_16.1h" to="RWY21R.3" fromLane="0" toLane="0" via=":x2_5_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_16.2" to="S_New_Ramp_Start_16.2h" fromLane="0" toLane="0" via=":hp18_1_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_16.2h" to="RWY21R.3" fromLane="0" toLane="0" via=":x2_9_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_16.2h" to="-S_New_Ramp_Start_16.1" fromLane="0" toLane="0" via=":x2_10_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_16.2h" to="RWY03L.4" fromLane="0" toLane="0" via=":x2_11_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_17.1" to="S_New_Ramp_Start_17.1h" fromLane="0" toLane="0" via=":hp19_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_17.1h" to="RWY03R.4" fromLane="0" toLane="0" via=":91_6_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_17.1h" to="RWY21L.3" fromLane="0" toLane="0" via=":91_7_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_17.1h" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" via=":91_8_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_17.1h" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" via=":91_9_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_17.1h" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" via=":91_10_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_17.1h" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" via=":91_11_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_17.1h" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" via=":91_12_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_18.1" to="S_New_Ramp_Start_18.1h" fromLane="0" toLane="0" via=":hp20_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_18.1h" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" via=":91_13_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_18.1h" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" via=":91_14_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_18.1h" to="RWY03R.4" fromLane="0" toLane="0" via=":91_15_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_18.1h" to="RWY21L.3" fromLane="0" toLane="0" via=":91_16_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_18.1h" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" via=":91_17_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_18.1h" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" via=":91_18_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_18.1h" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" via=":91_19_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_19.1" to="S_New_Ramp_Start_19.1h" fromLane="0" toLane="0" via=":hp21_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_19.1h" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" via=":91_27_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_19.1h" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" via=":91_28_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_19.1h" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" via=":91_29_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_19.1h" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" via=":91_30_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_19.1h" to="RWY03R.4" fromLane="0" toLane="0" via=":91_31_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_19.1h" to="RWY21L.3" fromLane="0" toLane="0" via=":91_32_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_19.1h" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" via=":91_33_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_20.1" to="S_New_Ramp_Start_20.1h" fromLane="0" toLane="0" via=":hp22_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_20.1h" to="RWY03L.5" fromLane="0" toLane="0" via=":x1_3_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_20.1h" to="-S_New_Ramp_Start_20.2" fromLane="0" toLane="0" via=":x1_4_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_20.1h" to="RWY21R.4" fromLane="0" toLane="0" via=":x1_5_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_20.2" to="S_New_Ramp_Start_20.2h" fromLane="0" toLane="0" via=":hp23_1_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_20.2h" to="RWY21R.4" fromLane="0" toLane="0" via=":x1_9_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_20.2h" to="-S_New_Ramp_Start_20.1" fromLane="0" toLane="0" via=":x1_10_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_20.2h" to="RWY03L.5" fromLane="0" toLane="0" via=":x1_11_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_21.1" to="S_New_Ramp_Start_21.1h" fromLane="0" toLane="0" via=":hp24_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_21.1h" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" via=":91_34_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_21.1h" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" via=":91_35_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_21.1h" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" via=":91_36_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_21.1h" to="RWY03R.4" fromLane="0" toLane="0" via=":91_37_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_21.1h" to="RWY21L.3" fromLane="0" toLane="0" via=":91_38_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_21.1h" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" via=":91_39_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_21.1h" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" via=":91_40_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_22.1" to="S_New_Ramp_Start_22.1h" fromLane="0" toLane="0" via=":hp25_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_22.1h" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" via=":91_20_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_22.1h" to="RWY03R.4" fromLane="0" toLane="0" via=":91_21_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_22.1h" to="RWY21L.3" fromLane="0" toLane="0" via=":91_22_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_22.1h" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" via=":91_23_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_22.1h" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" via=":91_24_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_22.1h" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" via=":91_25_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_22.1h" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" via=":91_26_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_6.1" to="S_New_Ramp_Start_6.1h" fromLane="0" toLane="0" via=":hp7_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_6.1h" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" via=":92_31_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_6.1h" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" via=":92_32_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_6.1h" to="RWY03R.3" fromLane="0" toLane="0" via=":92_33_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_6.1h" to="RWY21L.2" fromLane="0" toLane="0" via=":92_34_0" dir="L" state="m"/>
    <connection from="S_New_Ramp_Start_6.1h" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" via=":92_35_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_6.1h" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" via=":92_36_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_6.1h" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" via=":92_37_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_6.1h" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" via=":92_38_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_7.1" to="S_New_Ramp_Start_7.1h" fromLane="0" toLane="0" via=":hp8_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_7.1h" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" via=":92_39_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_7.1h" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" via=":92_40_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_7.1h" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" via=":92_41_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_7.1h" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" via=":92_42_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_7.1h" to="RWY03R.3" fromLane="0" toLane="0" via=":92_43_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_7.1h" to="RWY21L.2" fromLane="0" toLane="0" via=":92_44_0" dir="L" state="m"/>
    <connection from="S_New_Ramp_Start_7.1h" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" via=":92_45_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_7.1h" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" via=":92_46_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_8.1" to="S_New_Ramp_Start_8.1h" fromLane="0" toLane="0" via=":hp9_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_8.1h" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" via=":92_47_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_8.1h" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" via=":92_48_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_8.1h" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" via=":92_49_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_8.1h" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" via=":92_50_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_8.1h" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" via=":92_51_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_8.1h" to="RWY03R.3" fromLane="0" toLane="0" via=":92_52_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_8.1h" to="RWY21L.2" fromLane="0" toLane="0" via=":92_53_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_8.1h" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" via=":92_54_0" dir="t" state="m"/>
    <connection from="S_New_Ramp_Start_9.1" to="S_New_Ramp_Start_9.1h" fromLane="0" toLane="0" via=":hp10_0_0" dir="s" state="M"/>
    <connection from="S_New_Ramp_Start_9.1h" to="RWY03R.2" fromLane="0" toLane="0" via=":102_6_0" dir="r" state="m"/>
    <connection from="S_New_Ramp_Start_9.1h" to="RW_03R_21L.2" fromLane="0" toLane="0" via=":102_7_0" dir="s" state="m"/>
    <connection from="S_New_Ramp_Start_9.1h" to="RWY21L.1" fromLane="0" toLane="0" via=":102_8_0" dir="L" state="m"/>
    <connection from="S_New_Ramp_Start_9.1h" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" via=":102_9_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_9.1h" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" via=":102_10_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_9.1h" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" via=":102_11_0" dir="l" state="m"/>
    <connection from="S_New_Ramp_Start_9.1h" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" via=":102_12_0" dir="t" state="m"/>
    <connection from="S_P-00.1" to="-RA.9" fromLane="0" toLane="0" via=":156_1_0" dir="s" state="M"/>
    <connection from="S_P-02.1" to="-RA.8" fromLane="0" toLane="0" via=":155_0_0" dir="l" state="m"/>
    <connection from="S_P-04.1" to="-RA.8" fromLane="0" toLane="0" via=":155_8_0" dir="s" state="M"/>
    <connection from="S_P-06.1" to="-RA.7" fromLane="0" toLane="0" via=":154_0_0" dir="l" state="m"/>
    <connection from="S_P-08.1" to="-RA.7" fromLane="0" toLane="0" via=":154_5_0" dir="s" state="M"/>
    <connection from="S_P-10.1" to="-RA.6" fromLane="0" toLane="0" via=":153_0_0" dir="l" state="m"/>
    <connection from="S_P-12.1" to="-RA.6" fromLane="0" toLane="0" via=":153_6_0" dir="s" state="m"/>
    <connection from="S_P-14.1" to="-RA.5" fromLane="0" toLane="0" via=":152_0_0" dir="l" state="m"/>
    <connection from="S_P-16.1" to="-RA.5" fromLane="0" toLane="0" via=":152_7_0" dir="s" state="m"/>
    <connection from="S_P-18.1" to="-RA.4" fromLane="0" toLane="0" via=":151_0_0" dir="l" state="m"/>
    <connection from="S_P-20.1" to="-RA.4" fromLane="0" toLane="0" via=":151_7_0" dir="s" state="M"/>
    <connection from="S_P-22.1" to="-RA.3" fromLane="0" toLane="0" via=":150_0_0" dir="l" state="m"/>
    <connection from="S_P-24.1" to="-RA.3" fromLane="0" toLane="0" via=":150_10_0" dir="s" state="m"/>
    <connection from="S_P-26.1" to="-RA.3" fromLane="0" toLane="0" via=":150_7_0" dir="r" state="m"/>
    <connection from="S_P-28.1" to="-RA.2" fromLane="0" toLane="0" via=":149_0_0" dir="l" state="m"/>
    <connection from="S_P-30.1" to="-RA.2" fromLane="0" toLane="0" via=":149_7_0" dir="s" state="m"/>
    <connection from="S_P-32.1" to="-RA.1" fromLane="0" toLane="0" via=":148_0_0" dir="l" state="m"/>
    <connection from="S_P-34.1" to="-RA.1" fromLane="0" toLane="0" via=":148_5_0" dir="s" state="M"/>
    <connection from="S_P-36.1" to="-TW.20" fromLane="0" toLane="0" via=":136_6_0" dir="r" state="m"/>
    <connection from="S_P-36.1" to="-TW.3" fromLane="0" toLane="0" via=":136_7_0" dir="L" state="m"/>
    <connection from="S_P-36.1" to="RA.19" fromLane="0" toLane="0" via=":136_8_0" dir="l" state="m"/>
    <connection from="S_P-38.1" to="RA.18" fromLane="0" toLane="0" via=":135_15_0" dir="r" state="m"/>
    <connection from="S_P-38.1" to="-TW.19" fromLane="0" toLane="0" via=":135_16_0" dir="s" state="m"/>
    <connection from="S_P-38.1" to="TW.20" fromLane="0" toLane="0" via=":135_17_0" dir="l" state="m"/>
    <connection from="S_P-40.1" to="-TW.19" fromLane="0" toLane="0" via=":135_8_0" dir="r" state="m"/>
    <connection from="S_P-40.1" to="TW.20" fromLane="0" toLane="0" via=":135_9_0" dir="L" state="m"/>
    <connection from="S_P-40.1" to="RA.18" fromLane="0" toLane="0" via=":135_10_0" dir="l" state="m"/>
    <connection from="S_P-42.1" to="RA.17" fromLane="0" toLane="0" via=":134_0_0" dir="r" state="m"/>
    <connection from="S_P-42.1" to="-TW.18" fromLane="0" toLane="0" via=":134_1_0" dir="s" state="m"/>
    <connection from="S_P-42.1" to="TW.19" fromLane="0" toLane="0" via=":134_2_0" dir="l" state="m"/>
    <connection from="S_P-44.1" to="-TW.18" fromLane="0" toLane="0" via=":134_11_0" dir="r" state="m"/>
    <connection from="S_P-44.1" to="TW.19" fromLane="0" toLane="0" via=":134_12_0" dir="L" state="m"/>
    <connection from="S_P-44.1" to="RA.17" fromLane="0" toLane="0" via=":134_13_0" dir="l" state="m"/>
    <connection from="S_P-46.1" to="RA.16" fromLane="0" toLane="0" via=":133_0_0" dir="r" state="m"/>
    <connection from="S_P-46.1" to="-TW.17" fromLane="0" toLane="0" via=":133_1_0" dir="s" state="m"/>
    <connection from="S_P-46.1" to="TW.18" fromLane="0" toLane="0" via=":133_2_0" dir="l" state="m"/>
    <connection from="S_P-48.1" to="-TW.17" fromLane="0" toLane="0" via=":133_11_0" dir="r" state="m"/>
    <connection from="S_P-48.1" to="TW.18" fromLane="0" toLane="0" via=":133_12_0" dir="L" state="m"/>
    <connection from="S_P-48.1" to="RA.16" fromLane="0" toLane="0" via=":133_13_0" dir="l" state="m"/>
    <connection from="S_P-50.1" to="RA.15" fromLane="0" toLane="0" via=":132_0_0" dir="r" state="m"/>
    <connection from="S_P-50.1" to="-TW.16" fromLane="0" toLane="0" via=":132_1_0" dir="s" state="m"/>
    <connection from="S_P-50.1" to="TW.17" fromLane="0" toLane="0" via=":132_2_0" dir="l" state="m"/>
    <connection from="S_P-52.1" to="-TW.16" fromLane="0" toLane="0" via=":132_11_0" dir="r" state="m"/>
    <connection from="S_P-52.1" to="TW.17" fromLane="0" toLane="0" via=":132_12_0" dir="L" state="m"/>
    <connection from="S_P-52.1" to="RA.15" fromLane="0" toLane="0" via=":132_13_0" dir="l" state="m"/>
    <connection from="S_P-54.1" to="RA.14" fromLane="0" toLane="0" via=":131_15_0" dir="r" state="m"/>
    <connection from="S_P-54.1" to="-TW.15" fromLane="0" toLane="0" via=":131_16_0" dir="s" state="m"/>
    <connection from="S_P-54.1" to="TW.16" fromLane="0" toLane="0" via=":131_17_0" dir="l" state="m"/>
    <connection from="S_P-56.1" to="-TW.15" fromLane="0" toLane="0" via=":131_8_0" dir="r" state="m"/>
    <connection from="S_P-56.1" to="TW.16" fromLane="0" toLane="0" via=":131_9_0" dir="L" state="m"/>
    <connection from="S_P-56.1" to="RA.14" fromLane="0" toLane="0" via=":131_10_0" dir="l" state="m"/>
    <connection from="S_P-58.1" to="RA.13" fromLane="0" toLane="0" via=":130_9_0" dir="r" state="m"/>
    <connection from="S_P-58.1" to="-TW.14" fromLane="0" toLane="0" via=":130_10_0" dir="s" state="m"/>
    <connection from="S_P-58.1" to="TW.15" fromLane="0" toLane="0" via=":130_11_0" dir="l" state="m"/>
    <connection from="S_T-01.1" to="-RA.8" fromLane="0" toLane="0" via=":155_9_0" dir="s" state="m"/>
    <connection from="S_T-02.1" to="-RA.8" fromLane="0" toLane="0" via=":155_7_0" dir="s" state="m"/>
    <connection from="S_T-03.1" to="-RA.8" fromLane="0" toLane="0" via=":155_6_0" dir="s" state="m"/>
    <connection from="S_T-04.1" to="-RA.7" fromLane="0" toLane="0" via=":154_4_0" dir="s" state="m"/>
    <connection from="S_T-05.1" to="-RA.6" fromLane="0" toLane="0" via=":153_7_0" dir="s" state="M"/>
    <connection from="S_T-06.1" to="-RA.6" fromLane="0" toLane="0" via=":153_5_0" dir="s" state="m"/>
    <connection from="S_T-07.1" to="-RA.5" fromLane="0" toLane="0" via=":152_6_0" dir="s" state="M"/>
    <connection from="S_T-08.1" to="-RA.5" fromLane="0" toLane="0" via=":152_5_0" dir="s" state="m"/>
    <connection from="S_T-09.1" to="-RA.4" fromLane="0" toLane="0" via=":151_6_0" dir="s" state="m"/>
    <connection from="S_T-10.1" to="-RA.4" fromLane="0" toLane="0" via=":151_5_0" dir="s" state="m"/>
    <connection from="S_T-11.1" to="-RA.3" fromLane="0" toLane="0" via=":150_11_0" dir="s" state="M"/>
    <connection from="S_T-12.1" to="-RA.3" fromLane="0" toLane="0" via=":150_9_0" dir="s" state="m"/>
    <connection from="S_T-12A.1" to="-RA.3" fromLane="0" toLane="0" via=":150_8_0" dir="s" state="m"/>
    <connection from="S_T-13.1" to="-RA.2" fromLane="0" toLane="0" via=":149_9_0" dir="s" state="m"/>
    <connection from="S_T-14.1" to="-RA.2" fromLane="0" toLane="0" via=":149_8_0" dir="s" state="M"/>
    <connection from="S_T-15.1" to="-RA.2" fromLane="0" toLane="0" via=":149_6_0" dir="s" state="m"/>
    <connection from="S_T-16.1" to="-RA.1" fromLane="0" toLane="0" via=":148_4_0" dir="s" state="m"/>
    <connection from="S_T-17.1" to="-RA.19" fromLane="0" toLane="0" via=":147_3_0" dir="s" state="M"/>
    <connection from="S_T-18.1" to="-RA.19" fromLane="0" toLane="0" via=":147_2_0" dir="s" state="m"/>
    <connection from="S_T-19.1" to="-RA.18" fromLane="0" toLane="0" via=":146_3_0" dir="s" state="M"/>
    <connection from="S_T-20.1" to="-RA.17" fromLane="0" toLane="0" via=":145_4_0" dir="s" state="m"/>
    <connection from="S_T-21.1" to="-RA.16" fromLane="0" toLane="0" via=":144_6_0" dir="s" state="m"/>
    <connection from="S_T-21B.1" to="-RA.16" fromLane="0" toLane="0" via=":144_4_0" dir="s" state="m"/>
    <connection from="S_T-22.1" to="-RA.15" fromLane="0" toLane="0" via=":143_4_0" dir="s" state="m"/>
    <connection from="S_T-23.1" to="-RA.18" fromLane="0" toLane="0" via=":146_2_0" dir="s" state="m"/>
    <connection from="S_T-24.1" to="-RA.17" fromLane="0" toLane="0" via=":145_5_0" dir="s" state="M"/>
    <connection from="S_T-25.1" to="-RA.17" fromLane="0" toLane="0" via=":145_3_0" dir="s" state="m"/>
    <connection from="S_T-26.1" to="-RA.16" fromLane="0" toLane="0" via=":144_7_0" dir="s" state="M"/>
    <connection from="S_T-27.1" to="-RA.16" fromLane="0" toLane="0" via=":144_5_0" dir="s" state="m"/>
    <connection from="S_T-28.1" to="-RA.15" fromLane="0" toLane="0" via=":143_5_0" dir="s" state="M"/>
    <connection from="S_T-29.1" to="-RA.15" fromLane="0" toLane="0" via=":143_3_0" dir="s" state="m"/>
    <connection from="TS.1" to="TS.2" fromLane="0" toLane="0" via=":105_2_0" dir="s" state="M"/>
    <connection from="TS.1" to="RW_03R_21L.3" fromLane="0" toLane="0" via=":105_3_0" dir="s" state="M"/>
    <connection from="TS.2" to="TS.2h" fromLane="0" toLane="0" via=":hp26_1_0" dir="s" state="M"/>
    <connection from="TS.2h" to="RWY21R.6" fromLane="0" toLane="0" via=":106_4_0" dir="r" state="m"/>
    <connection from="TS.2h" to="RWY03L.7" fromLane="0" toLane="0" via=":106_5_0" dir="l" state="m"/>
    <connection from="TS.3" to="TS.3h" fromLane="0" toLane="0" via=":hp27_1_0" dir="s" state="M"/>
    <connection from="TS.3h" to="RWY21R.1" fromLane="0" toLane="0" via=":110_4_0" dir="r" state="m"/>
    <connection from="TS.3h" to="RWY03L.2" fromLane="0" toLane="0" via=":110_5_0" dir="l" state="m"/>
    <connection from="TW.1" to="RA.9" fromLane="0" toLane="0" via=":124_0_0" dir="r" state="M"/>
    <connection from="TW.1" to="-TW.11" fromLane="0" toLane="0" via=":124_1_0" dir="s" state="M"/>
    <connection from="TW.10" to="TW.11" fromLane="0" toLane="0" via=":123_2_0" dir="s" state="M"/>
    <connection from="TW.10" to="RA.8" fromLane="0" toLane="0" via=":123_3_0" dir="l" state="m"/>
    <connection from="TW.11" to="-TW.1" fromLane="0" toLane="0" via=":124_2_0" dir="s" state="M"/>
    <connection from="TW.11" to="RA.9" fromLane="0" toLane="0" via=":124_3_0" dir="l" state="m"/>
    <connection from="TW.12" to="TW.13" fromLane="0" toLane="0" via=":128_2_0" dir="s" state="M"/>
    <connection from="TW.12" to="RA.11" fromLane="0" toLane="0" via=":128_3_0" dir="l" state="m"/>
    <connection from="TW.13" to="TW.14" fromLane="0" toLane="0" via=":129_2_0" dir="s" state="M"/>
    <connection from="TW.13" to="RA.12" fromLane="0" toLane="0" via=":129_3_0" dir="l" state="m"/>
    <connection from="TW.14" to="TW.15" fromLane="0" toLane="0" via=":130_3_0" dir="s" state="M"/>
    <connection from="TW.14" to="-S_P-58.1" fromLane="0" toLane="0" via=":130_4_0" dir="L" state="m"/>
    <connection from="TW.14" to="RA.13" fromLane="0" toLane="0" via=":130_5_0" dir="l" state="m"/>
    <connection from="TW.15" to="TW.16" fromLane="0" toLane="0" via=":131_4_0" dir="s" state="M"/>
    <connection from="TW.15" to="-S_P-54.1" fromLane="0" toLane="0" via=":131_5_0" dir="L" state="m"/>
    <connection from="TW.15" to="RA.14" fromLane="0" toLane="0" via=":131_6_0" dir="l" state="m"/>
    <connection from="TW.15" to="-S_P-56.1" fromLane="0" toLane="0" via=":131_7_0" dir="l" state="m"/>
    <connection from="TW.16" to="TW.17" fromLane="0" toLane="0" via=":132_7_0" dir="s" state="M"/>
    <connection from="TW.16" to="-S_P-50.1" fromLane="0" toLane="0" via=":132_8_0" dir="L" state="m"/>
    <connection from="TW.16" to="RA.15" fromLane="0" toLane="0" via=":132_9_0" dir="l" state="m"/>
    <connection from="TW.16" to="-S_P-52.1" fromLane="0" toLane="0" via=":132_10_0" dir="l" state="m"/>
    <connection from="TW.17" to="TW.18" fromLane="0" toLane="0" via=":133_7_0" dir="s" state="M"/>
    <connection from="TW.17" to="-S_P-46.1" fromLane="0" toLane="0" via=":133_8_0" dir="L" state="m"/>
    <connection from="TW.17" to="RA.16" fromLane="0" toLane="0" via=":133_9_0" dir="l" state="m"/>
    <connection from="TW.17" to="-S_P-48.1" fromLane="0" toLane="0" via=":133_10_0" dir="l" state="m"/>
    <connection from="TW.18" to="TW.19" fromLane="0" toLane="0" via=":134_7_0" dir="s" state="M"/>
    <connection from="TW.18" to="-S_P-42.1" fromLane="0" toLane="0" via=":134_8_0" dir="L" state="m"/>
    <connection from="TW.18" to="RA.17" fromLane="0" toLane="0" via=":134_9_0" dir="l" state="m"/>
    <connection from="TW.18" to="-S_P-44.1" fromLane="0" toLane="0" via=":134_10_0" dir="l" state="m"/>
    <connection from="TW.19" to="TW.20" fromLane="0" toLane="0" via=":135_4_0" dir="s" state="M"/>
    <connection from="TW.19" to="-S_P-38.1" fromLane="0" toLane="0" via=":135_5_0" dir="L" state="m"/>
    <connection from="TW.19" to="RA.18" fromLane="0" toLane="0" via=":135_6_0" dir="l" state="m"/>
    <connection from="TW.19" to="-S_P-40.1" fromLane="0" toLane="0" via=":135_7_0" dir="l" state="m"/>
    <connection from="TW.2" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" via=":127_7_0" dir="r" state="M"/>
    <connection from="TW.2" to="TW.12" fromLane="0" toLane="0" via=":127_8_0" dir="s" state="M"/>
    <connection from="TW.2" to="RA.10" fromLane="0" toLane="0" via=":127_9_0" dir="l" state="m"/>
    <connection from="TW.20" to="-TW.3" fromLane="0" toLane="0" via=":136_3_0" dir="s" state="M"/>
    <connection from="TW.20" to="RA.19" fromLane="0" toLane="0" via=":136_4_0" dir="l" state="m"/>
    <connection from="TW.20" to="-S_P-36.1" fromLane="0" toLane="0" via=":136_5_0" dir="l" state="m"/>
    <connection from="TW.3" to="RA.19" fromLane="0" toLane="0" via=":136_0_0" dir="r" state="M"/>
    <connection from="TW.3" to="-S_P-36.1" fromLane="0" toLane="0" via=":136_1_0" dir="R" state="M"/>
    <connection from="TW.3" to="-TW.20" fromLane="0" toLane="0" via=":136_2_0" dir="s" state="M"/>
    <connection from="TW.4" to="TW.5" fromLane="0" toLane="0" via=":117_2_0" dir="s" state="M"/>
    <connection from="TW.4" to="RA.2" fromLane="0" toLane="0" via=":117_3_0" dir="l" state="m"/>
    <connection from="TW.5" to="TW.6" fromLane="0" toLane="0" via=":118_2_0" dir="s" state="M"/>
    <connection from="TW.5" to="RA.3" fromLane="0" toLane="0" via=":118_3_0" dir="l" state="m"/>
    <connection from="TW.6" to="TW.7" fromLane="0" toLane="0" via=":119_2_0" dir="s" state="M"/>
    <connection from="TW.6" to="RA.4" fromLane="0" toLane="0" via=":119_3_0" dir="l" state="m"/>
    <connection from="TW.7" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" via=":120_7_0" dir="r" state="M"/>
    <connection from="TW.7" to="TW.8" fromLane="0" toLane="0" via=":120_8_0" dir="s" state="M"/>
    <connection from="TW.7" to="RA.5" fromLane="0" toLane="0" via=":120_9_0" dir="l" state="m"/>
    <connection from="TW.8" to="TW.9" fromLane="0" toLane="0" via=":121_2_0" dir="s" state="M"/>
    <connection from="TW.8" to="RA.6" fromLane="0" toLane="0" via=":121_3_0" dir="l" state="m"/>
    <connection from="TW.9" to="TW.10" fromLane="0" toLane="0" via=":122_2_0" dir="s" state="M"/>
    <connection from="TW.9" to="RA.7" fromLane="0" toLane="0" via=":122_3_0" dir="l" state="m"/>

    <connection from=":102_0" to="RW_03R_21L.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_1" to="RWY21L.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_2" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":102_3" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":102_4" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":102_5" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_6" to="RWY03R.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_7" to="RW_03R_21L.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_8" to="RWY21L.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":102_9" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_10" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_11" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_12" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":102_13" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_14" to="RWY03R.2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_15" to="RW_03R_21L.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_16" to="RWY21L.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_17" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_18" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_19" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":102_20" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_21" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_22" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_23" to="RWY03R.2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_24" to="RW_03R_21L.2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":102_25" to="RWY21L.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_26" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":102_27" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_28" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_29" to="RWY03R.2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_30" to="RW_03R_21L.2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":102_31" to="RWY21L.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_32" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_33" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":102_34" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_35" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_36" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_37" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_38" to="RWY03R.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_39" to="RW_03R_21L.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":102_40" to="RWY21L.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":102_41" to="-S_New_Ramp_Start_11.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_42" to="-S_New_Ramp_Start_12.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_43" to="-S_New_Ramp_Start_10.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":102_44" to="-S_New_Ramp_Start_9.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":102_45" to="RWY03R.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":103_0" to="RWY21R.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":103_1" to="RWY03L.6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":104_0" to="TW.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":104_1" to="TS.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":105_0" to="-TS.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":105_1" to="-TS.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":105_2" to="TS.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":105_3" to="RW_03R_21L.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_0" to="-TS.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_1" to="RWY21R.6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_2" to="RWY03L.7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":106_3" to="-TS.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":106_4" to="RWY21R.6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":106_5" to="RWY03L.7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":107_0" to="RWY21R.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":107_1" to="RWY03L.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":108_0" to="TW.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":108_1" to="RW_03R_21L.4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":108_2" to="TS.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":108_3" to="TW.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":108_4" to="RW_03R_21L.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":108_5" to="TS.3" fromLane="0" toLane="0" via=":108_6_0" dir="L" state="m"/>
    <connection from=":108_6" to="TS.3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":110_0" to="-TS.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":110_1" to="RWY21R.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_2" to="RWY03L.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":110_3" to="-TS.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":110_4" to="RWY21R.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":110_5" to="RWY03L.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":116_0" to="RA.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":116_1" to="TW.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_2" to="TW.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":116_3" to="RA.1" fromLane="0" toLane="0" via=":116_6_0" dir="l" state="m"/>
    <connection from=":116_6" to="RA.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":116_4" to="TW.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":116_5" to="TW.4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":117_0" to="RA.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":117_1" to="-TW.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":117_2" to="TW.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":117_3" to="RA.2" fromLane="0" toLane="0" via=":117_6_0" dir="l" state="m"/>
    <connection from=":117_6" to="RA.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":117_4" to="-TW.4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":117_5" to="TW.5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":118_0" to="RA.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":118_1" to="-TW.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":118_2" to="TW.6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":118_3" to="RA.3" fromLane="0" toLane="0" via=":118_6_0" dir="l" state="m"/>
    <connection from=":118_6" to="RA.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":118_4" to="-TW.5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":118_5" to="TW.6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_0" to="RA.4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_1" to="-TW.6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_2" to="TW.7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":119_3" to="RA.4" fromLane="0" toLane="0" via=":119_6_0" dir="l" state="m"/>
    <connection from=":119_6" to="RA.4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":119_4" to="-TW.6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":119_5" to="TW.7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":120_0" to="RA.5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":120_1" to="-TW.7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_2" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" via=":120_13_0" dir="l" state="m"/>
    <connection from=":120_13" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":120_3" to="TW.8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":120_4" to="RA.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_5" to="-TW.7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":120_6" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":120_7" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":120_8" to="TW.8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_9" to="RA.5" fromLane="0" toLane="0" via=":120_14_0" dir="l" state="m"/>
    <connection from=":120_14" to="RA.5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":120_10" to="-TW.7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":120_11" to="S_New_Ramp_Start_20.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":120_12" to="TW.8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":121_0" to="RA.6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":121_1" to="-TW.8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_2" to="TW.9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":121_3" to="RA.6" fromLane="0" toLane="0" via=":121_6_0" dir="l" state="m"/>
    <connection from=":121_6" to="RA.6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":121_4" to="-TW.8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":121_5" to="TW.9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122_0" to="RA.7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122_1" to="-TW.9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122_2" to="TW.10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":122_3" to="RA.7" fromLane="0" toLane="0" via=":122_6_0" dir="l" state="m"/>
    <connection from=":122_6" to="RA.7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":122_4" to="-TW.9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":122_5" to="TW.10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123_0" to="RA.8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123_1" to="-TW.10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_2" to="TW.11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":123_3" to="RA.8" fromLane="0" toLane="0" via=":123_6_0" dir="l" state="m"/>
    <connection from=":123_6" to="RA.8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":123_4" to="-TW.10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":123_5" to="TW.11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":124_0" to="RA.9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":124_1" to="-TW.11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":124_2" to="-TW.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":124_3" to="RA.9" fromLane="0" toLane="0" via=":124_6_0" dir="l" state="m"/>
    <connection from=":124_6" to="RA.9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":124_4" to="-TW.11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":124_5" to="-TW.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":127_0" to="RA.10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":127_1" to="-TW.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":127_2" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" via=":127_13_0" dir="l" state="m"/>
    <connection from=":127_13" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":127_3" to="TW.12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":127_4" to="RA.10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":127_5" to="-TW.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":127_6" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":127_7" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":127_8" to="TW.12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":127_9" to="RA.10" fromLane="0" toLane="0" via=":127_14_0" dir="l" state="m"/>
    <connection from=":127_14" to="RA.10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":127_10" to="-TW.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":127_11" to="S_New_Ramp_Start_16.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":127_12" to="TW.12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":128_0" to="RA.11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":128_1" to="-TW.12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":128_2" to="TW.13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":128_3" to="RA.11" fromLane="0" toLane="0" via=":128_6_0" dir="l" state="m"/>
    <connection from=":128_6" to="RA.11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":128_4" to="-TW.12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":128_5" to="TW.13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":129_0" to="RA.12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":129_1" to="-TW.13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":129_2" to="TW.14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":129_3" to="RA.12" fromLane="0" toLane="0" via=":129_6_0" dir="l" state="m"/>
    <connection from=":129_6" to="RA.12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":129_4" to="-TW.13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":129_5" to="TW.14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":130_0" to="-S_P-58.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":130_1" to="RA.13" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":130_2" to="-TW.14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_3" to="TW.15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_4" to="-S_P-58.1" fromLane="0" toLane="0" via=":130_12_0" dir="L" state="m"/>
    <connection from=":130_12" to="-S_P-58.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":130_5" to="RA.13" fromLane="0" toLane="0" via=":130_13_0" dir="l" state="m"/>
    <connection from=":130_13" to="RA.13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":130_6" to="-TW.14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":130_7" to="TW.15" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":130_8" to="-S_P-58.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":130_9" to="RA.13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":130_10" to="-TW.14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":130_11" to="TW.15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":131_0" to="-S_P-54.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_1" to="RA.14" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":131_2" to="-S_P-56.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":131_3" to="-TW.15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_4" to="TW.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_5" to="-S_P-54.1" fromLane="0" toLane="0" via=":131_18_0" dir="L" state="m"/>
    <connection from=":131_18" to="-S_P-54.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":131_6" to="RA.14" fromLane="0" toLane="0" via=":131_19_0" dir="l" state="m"/>
    <connection from=":131_19" to="RA.14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":131_7" to="-S_P-56.1" fromLane="0" toLane="0" via=":131_20_0" dir="l" state="m"/>
    <connection from=":131_20" to="-S_P-56.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":131_8" to="-TW.15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_9" to="TW.16" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":131_10" to="RA.14" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":131_11" to="-S_P-56.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_12" to="-TW.15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_13" to="TW.16" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":131_14" to="-S_P-54.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":131_15" to="RA.14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":131_16" to="-TW.15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":131_17" to="TW.16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":132_0" to="RA.15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":132_1" to="-TW.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":132_2" to="TW.17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":132_3" to="-S_P-50.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":132_4" to="RA.15" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":132_5" to="-S_P-52.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":132_6" to="-TW.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":132_7" to="TW.17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":132_8" to="-S_P-50.1" fromLane="0" toLane="0" via=":132_18_0" dir="L" state="m"/>
    <connection from=":132_18" to="-S_P-50.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":132_9" to="RA.15" fromLane="0" toLane="0" via=":132_19_0" dir="l" state="m"/>
    <connection from=":132_19" to="RA.15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":132_10" to="-S_P-52.1" fromLane="0" toLane="0" via=":132_20_0" dir="l" state="m"/>
    <connection from=":132_20" to="-S_P-52.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":132_11" to="-TW.16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":132_12" to="TW.17" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":132_13" to="RA.15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":132_14" to="-S_P-52.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":132_15" to="-TW.16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":132_16" to="TW.17" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":132_17" to="-S_P-50.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":133_0" to="RA.16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":133_1" to="-TW.17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_2" to="TW.18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":133_3" to="-S_P-46.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":133_4" to="RA.16" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":133_5" to="-S_P-48.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":133_6" to="-TW.17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_7" to="TW.18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":133_8" to="-S_P-46.1" fromLane="0" toLane="0" via=":133_18_0" dir="L" state="m"/>
    <connection from=":133_18" to="-S_P-46.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":133_9" to="RA.16" fromLane="0" toLane="0" via=":133_19_0" dir="l" state="m"/>
    <connection from=":133_19" to="RA.16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":133_10" to="-S_P-48.1" fromLane="0" toLane="0" via=":133_20_0" dir="l" state="m"/>
    <connection from=":133_20" to="-S_P-48.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":133_11" to="-TW.17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":133_12" to="TW.18" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":133_13" to="RA.16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":133_14" to="-S_P-48.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":133_15" to="-TW.17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":133_16" to="TW.18" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":133_17" to="-S_P-46.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":134_0" to="RA.17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":134_1" to="-TW.18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":134_2" to="TW.19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":134_3" to="-S_P-42.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":134_4" to="RA.17" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":134_5" to="-S_P-44.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":134_6" to="-TW.18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":134_7" to="TW.19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":134_8" to="-S_P-42.1" fromLane="0" toLane="0" via=":134_18_0" dir="L" state="m"/>
    <connection from=":134_18" to="-S_P-42.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":134_9" to="RA.17" fromLane="0" toLane="0" via=":134_19_0" dir="l" state="m"/>
    <connection from=":134_19" to="RA.17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":134_10" to="-S_P-44.1" fromLane="0" toLane="0" via=":134_20_0" dir="l" state="m"/>
    <connection from=":134_20" to="-S_P-44.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":134_11" to="-TW.18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":134_12" to="TW.19" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":134_13" to="RA.17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":134_14" to="-S_P-44.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":134_15" to="-TW.18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":134_16" to="TW.19" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":134_17" to="-S_P-42.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":135_0" to="-S_P-38.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_1" to="RA.18" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":135_2" to="-S_P-40.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":135_3" to="-TW.19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":135_4" to="TW.20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":135_5" to="-S_P-38.1" fromLane="0" toLane="0" via=":135_18_0" dir="L" state="m"/>
    <connection from=":135_18" to="-S_P-38.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":135_6" to="RA.18" fromLane="0" toLane="0" via=":135_19_0" dir="l" state="m"/>
    <connection from=":135_19" to="RA.18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":135_7" to="-S_P-40.1" fromLane="0" toLane="0" via=":135_20_0" dir="l" state="m"/>
    <connection from=":135_20" to="-S_P-40.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":135_8" to="-TW.19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_9" to="TW.20" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":135_10" to="RA.18" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":135_11" to="-S_P-40.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_12" to="-TW.19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_13" to="TW.20" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":135_14" to="-S_P-38.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":135_15" to="RA.18" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":135_16" to="-TW.19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":135_17" to="TW.20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":136_0" to="RA.19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":136_1" to="-S_P-36.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":136_2" to="-TW.20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":136_3" to="-TW.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":136_4" to="RA.19" fromLane="0" toLane="0" via=":136_12_0" dir="l" state="m"/>
    <connection from=":136_12" to="RA.19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":136_5" to="-S_P-36.1" fromLane="0" toLane="0" via=":136_13_0" dir="l" state="m"/>
    <connection from=":136_13" to="-S_P-36.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":136_6" to="-TW.20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":136_7" to="-TW.3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":136_8" to="RA.19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":136_9" to="-S_P-36.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":136_10" to="-TW.20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":136_11" to="-TW.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":138_0" to="-S_L-6.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":138_1" to="-S_L12.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_2" to="-S_L-7.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":138_3" to="-S_L-8.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":138_4" to="-RA.10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":138_5" to="-RA.10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_6" to="-RA.10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":138_7" to="-RA.10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":139_0" to="-S_L-4.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":139_1" to="-S_AG_L-11.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":139_2" to="-S_L-5.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":139_3" to="-RA.11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":139_4" to="-RA.11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":139_5" to="-RA.11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_0" to="-S_L-2.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":140_1" to="-S_AG_L-10.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_2" to="-S_L-3.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":140_3" to="-RA.12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_4" to="-RA.12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":140_5" to="-RA.12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":141_0" to="-S_AG_L-9.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":141_1" to="-S_L-1.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":141_2" to="-RA.13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":141_3" to="-RA.13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_0" to="-S_HELI.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":142_1" to="-RA.14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_0" to="-S_T-28.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_1" to="-S_T-22.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":143_2" to="-S_T-29.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":143_3" to="-RA.15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_4" to="-RA.15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":143_5" to="-RA.15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":144_0" to="-S_T-26.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":144_1" to="-S_T-21.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":144_2" to="-S_T-27.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":144_3" to="-S_T-21B.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":144_4" to="-RA.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":144_5" to="-RA.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":144_6" to="-RA.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":144_7" to="-RA.16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_0" to="-S_T-24.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_1" to="-S_T-20.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":145_2" to="-S_T-25.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":145_3" to="-RA.17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_4" to="-RA.17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":145_5" to="-RA.17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":146_0" to="-S_T-19.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":146_1" to="-S_T-23.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":146_2" to="-RA.18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":146_3" to="-RA.18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":147_0" to="-S_T-17.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":147_1" to="-S_T-18.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":147_2" to="-RA.19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":147_3" to="-RA.19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":148_0" to="-RA.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":148_1" to="-S_P-32.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":148_2" to="-S_P-34.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":148_3" to="-S_T-16.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":148_4" to="-RA.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":148_5" to="-RA.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_0" to="-RA.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":149_1" to="-S_P-28.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":149_2" to="-S_T-13.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":149_3" to="-S_T-14.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_4" to="-S_P-30.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":149_5" to="-S_T-15.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":149_6" to="-RA.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_7" to="-RA.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_8" to="-RA.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":149_9" to="-RA.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_0" to="-RA.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":150_1" to="-S_P-22.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":150_2" to="-S_P-24.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_3" to="-S_T-11.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_4" to="-S_T-12.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":150_5" to="-S_T-12A.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":150_6" to="-S_P-26.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":150_7" to="-RA.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":150_8" to="-RA.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_9" to="-RA.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_10" to="-RA.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":150_11" to="-RA.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_0" to="-RA.4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":151_1" to="-S_P-18.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":151_2" to="-S_P-20.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_3" to="-S_T-09.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":151_4" to="-S_T-10.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":151_5" to="-RA.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_6" to="-RA.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":151_7" to="-RA.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_0" to="-RA.5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":152_1" to="-S_P-14.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":152_2" to="-S_P-16.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_3" to="-S_T-07.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_4" to="-S_T-08.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":152_5" to="-RA.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_6" to="-RA.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":152_7" to="-RA.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_0" to="-RA.6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":153_1" to="-S_P-10.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":153_2" to="-S_T-05.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_3" to="-S_P-12.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":153_4" to="-S_T-06.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_5" to="-RA.6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_6" to="-RA.6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":153_7" to="-RA.6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_0" to="-RA.7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":154_1" to="-S_P-06.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":154_2" to="-S_P-08.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_3" to="-S_T-04.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":154_4" to="-RA.7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":154_5" to="-RA.7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_0" to="-RA.8" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":155_1" to="-S_P-02.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":155_2" to="-S_T-01.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":155_3" to="-S_P-04.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_4" to="-S_T-02.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_5" to="-S_T-03.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":155_6" to="-RA.8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_7" to="-RA.8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_8" to="-RA.8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":155_9" to="-RA.8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":156_0" to="-S_P-00.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":156_1" to="-RA.9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_0" to="RWY21L.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_1" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_2" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":91_3" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_4" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_5" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_6" to="RWY03R.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_7" to="RWY21L.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_8" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_9" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_10" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":91_11" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_12" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_13" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_14" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_15" to="RWY03R.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_16" to="RWY21L.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_17" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":91_18" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_19" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_20" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_21" to="RWY03R.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_22" to="RWY21L.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_23" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_24" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":91_25" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_26" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_27" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_28" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_29" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_30" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_31" to="RWY03R.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_32" to="RWY21L.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_33" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":91_34" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_35" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_36" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_37" to="RWY03R.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_38" to="RWY21L.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_39" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":91_40" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_41" to="-S_New_Ramp_Start_19.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_42" to="-S_New_Ramp_Start_21.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_43" to="-S_New_Ramp_Start_18.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_44" to="-S_New_Ramp_Start_22.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_45" to="-S_New_Ramp_Start_17.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_46" to="RWY03R.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_0" to="RWY21L.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_1" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_2" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_3" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_4" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_5" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_6" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_7" to="RWY03R.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_8" to="RWY21L.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_9" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_10" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_11" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_12" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_13" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_14" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":92_15" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_16" to="RWY03R.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_17" to="RWY21L.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":92_18" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_19" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_20" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_21" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_22" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":92_23" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_24" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_25" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_26" to="RWY03R.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_27" to="RWY21L.2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":92_28" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_29" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_30" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":92_31" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_32" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_33" to="RWY03R.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_34" to="RWY21L.2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":92_35" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_36" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_37" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":92_38" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_39" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_40" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_41" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_42" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_43" to="RWY03R.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_44" to="RWY21L.2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":92_45" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_46" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":92_47" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_48" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_49" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_50" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_51" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_52" to="RWY03R.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_53" to="RWY21L.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":92_54" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":92_55" to="-S_New_Ramp_Start_8.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":92_56" to="-S_New_Ramp_Start_7.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":92_57" to="-S_New_Ramp_Start_13.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":92_58" to="-S_New_Ramp_Start_6.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":92_59" to="-S_New_Ramp_Start_14.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":92_60" to="-S_New_Ramp_Start_15.1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":92_61" to="RWY03R.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":96_0" to="RW_03R_21L.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":96_1" to="RWY21L.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":96_2" to="RWY03R.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":96_3" to="RW_03R_21L.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":96_4" to="RWY21L.4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":96_5" to="RWY03R.5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":hp1_0" to="RW_03R_21L.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp1_1" to="-RW_03R_21L.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp10_0" to="S_New_Ramp_Start_9.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp10_1" to="-S_New_Ramp_Start_9.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp11_0" to="S_New_Ramp_Start_10.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp11_1" to="-S_New_Ramp_Start_10.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp12_0" to="S_New_Ramp_Start_11.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp12_1" to="-S_New_Ramp_Start_11.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp13_0" to="S_New_Ramp_Start_12.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp13_1" to="-S_New_Ramp_Start_12.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp14_0" to="S_New_Ramp_Start_13.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp14_1" to="-S_New_Ramp_Start_13.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp15_0" to="S_New_Ramp_Start_14.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp15_1" to="-S_New_Ramp_Start_14.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp16_0" to="S_New_Ramp_Start_15.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp16_1" to="-S_New_Ramp_Start_15.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp17_0" to="S_New_Ramp_Start_16.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp17_1" to="-S_New_Ramp_Start_16.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp18_0" to="-S_New_Ramp_Start_16.2h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp18_1" to="S_New_Ramp_Start_16.2h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp19_0" to="S_New_Ramp_Start_17.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp19_1" to="-S_New_Ramp_Start_17.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp2_0" to="RW_03R_21L.2h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp2_1" to="-RW_03R_21L.2h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp20_0" to="S_New_Ramp_Start_18.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp20_1" to="-S_New_Ramp_Start_18.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp21_0" to="S_New_Ramp_Start_19.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp21_1" to="-S_New_Ramp_Start_19.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp22_0" to="S_New_Ramp_Start_20.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp22_1" to="-S_New_Ramp_Start_20.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp23_0" to="-S_New_Ramp_Start_20.2h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp23_1" to="S_New_Ramp_Start_20.2h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp24_0" to="S_New_Ramp_Start_21.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp24_1" to="-S_New_Ramp_Start_21.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp25_0" to="S_New_Ramp_Start_22.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp25_1" to="-S_New_Ramp_Start_22.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp26_0" to="-TS.2h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp26_1" to="TS.2h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp27_0" to="-TS.3h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp27_1" to="TS.3h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp3_0" to="RW_03R_21L.1hh" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp3_1" to="-RW_03R_21L.1h2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp4_0" to="RW_03R_21L.2hh" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp4_1" to="-RW_03R_21L.2h2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp5_0" to="-RW_03R_21L.3h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp5_1" to="RW_03R_21L.3h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp6_0" to="-RW_03R_21L.4h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp6_1" to="RW_03R_21L.4h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp7_0" to="S_New_Ramp_Start_6.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp7_1" to="-S_New_Ramp_Start_6.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp8_0" to="S_New_Ramp_Start_7.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp8_1" to="-S_New_Ramp_Start_7.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp9_0" to="S_New_Ramp_Start_8.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":hp9_1" to="-S_New_Ramp_Start_8.1h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":thr03L_0" to="-RW_03R_21L.4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":thr03L_1" to="-RW_03R_21L.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":thr03L_2" to="RWY03L.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":thr03L_3" to="-RW_03R_21L.4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":thr03L_4" to="-RW_03R_21L.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":thr03L_5" to="RWY03L.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x1_0" to="-S_New_Ramp_Start_20.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x1_1" to="RWY21R.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_2" to="-S_New_Ramp_Start_20.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x1_3" to="RWY03L.5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x1_4" to="-S_New_Ramp_Start_20.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_5" to="RWY21R.4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x1_6" to="-S_New_Ramp_Start_20.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x1_7" to="RWY03L.5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_8" to="-S_New_Ramp_Start_20.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x1_9" to="RWY21R.4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x1_10" to="-S_New_Ramp_Start_20.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x1_11" to="RWY03L.5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x2_0" to="-S_New_Ramp_Start_16.2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x2_1" to="RWY21R.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x2_2" to="-S_New_Ramp_Start_16.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x2_3" to="RWY03L.4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x2_4" to="-S_New_Ramp_Start_16.2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x2_5" to="RWY21R.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x2_6" to="-S_New_Ramp_Start_16.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x2_7" to="RWY03L.4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x2_8" to="-S_New_Ramp_Start_16.2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x2_9" to="RWY21R.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x2_10" to="-S_New_Ramp_Start_16.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x2_11" to="RWY03L.4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x3_0" to="-RW_03R_21L.3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x3_1" to="RWY21R.7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x3_2" to="-RW_03R_21L.1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x3_3" to="RWY03L.8" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x3_4" to="-RW_03R_21L.3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x3_5" to="RWY21R.7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x3_6" to="-RW_03R_21L.1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x3_7" to="RWY03L.8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x3_8" to="-RW_03R_21L.3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":x3_9" to="RWY21R.7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":x3_10" to="-RW_03R_21L.1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":x3_11" to="RWY03L.8" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
