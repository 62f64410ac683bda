<?xml version='1.0' encoding='UTF-8'?>
<edges version="1.20">
    <edge id="S_Route.1" from="0" to="315" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1131.66,-2292.10 -1095.28,-2366.29" />
    <edge id="-S_Route.1" from="315" to="0" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1095.28,-2366.29 -1131.66,-2292.10" />
    <edge id="S_Route.2" from="1" to="316" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1067.97,-2251.31 -1024.78,-2332.92" />
    <edge id="-S_Route.2" from="316" to="1" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1024.78,-2332.92 -1067.97,-2251.31" />
    <edge id="S_Route.3" from="2" to="317" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1006.56,-2216.09 -961.09,-2290.28" />
    <edge id="-S_Route.3" from="317" to="2" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-961.09,-2290.28 -1006.56,-2216.09" />
    <edge id="S_Route.4" from="3" to="319" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-875.78,-2134.51 -835.99,-2219.83" />
    <edge id="-S_Route.4" from="319" to="3" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-835.99,-2219.83 -875.78,-2134.51" />
    <edge id="S_Route.5" from="4" to="320" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-816.64,-2097.43 -767.76,-2177.18" />
    <edge id="-S_Route.5" from="320" to="4" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-767.76,-2177.18 -816.64,-2097.43" />
    <edge id="S_Route.6" from="5" to="321" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-751.82,-2054.79 -706.35,-2140.10" />
    <edge id="-S_Route.6" from="321" to="5" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-706.35,-2140.10 -751.82,-2054.79" />
    <edge id="S_Route.7" from="6" to="322" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-684.73,-2014.00 -638.12,-2101.17" />
    <edge id="-S_Route.7" from="322" to="6" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-638.12,-2101.17 -684.73,-2014.00" />
    <edge id="S_Route.8" from="7" to="323" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-625.60,-1975.06 -567.62,-2062.23" />
    <edge id="-S_Route.8" from="323" to="7" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-567.62,-2062.23 -625.60,-1975.06" />
    <edge id="S_Route.9" from="8" to="324" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-567.61,-1945.39 -519.86,-2023.29" />
    <edge id="-S_Route.9" from="324" to="8" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-519.86,-2023.29 -567.61,-1945.39" />
    <edge id="S_Route.10" from="9" to="449" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="85.06,-2338.59 15.69,-2216.19" />
    <edge id="-S_Route.10" from="449" to="9" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="15.69,-2216.19 85.06,-2338.59" />
    <edge id="S_Route.11" from="10" to="448" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="154.42,-2297.79 93.01,-2180.95" />
    <edge id="-S_Route.11" from="448" to="10" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="93.01,-2180.95 154.42,-2297.79" />
    <edge id="S_Route.12" from="11" to="447" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="221.51,-2256.99 154.42,-2145.71" />
    <edge id="-S_Route.12" from="447" to="11" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="154.42,-2145.71 221.51,-2256.99" />
    <edge id="S_Route.13" from="12" to="446" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="290.87,-2219.89 226.05,-2104.91" />
    <edge id="-S_Route.13" from="446" to="12" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="226.05,-2104.91 290.87,-2219.89" />
    <edge id="S_Route.14" from="13" to="445" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="336.35,-2138.29 293.13,-2064.11" />
    <edge id="-S_Route.14" from="445" to="13" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="293.13,-2064.11 336.35,-2138.29" />
    <edge id="S_Route.15" from="14" to="444" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="401.16,-2099.34 359.08,-2025.16" />
    <edge id="-S_Route.15" from="444" to="14" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="359.08,-2025.16 401.16,-2099.34" />
    <edge id="S_Route.16" from="15" to="443" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="468.24,-2058.53 421.62,-1982.50" />
    <edge id="-S_Route.16" from="443" to="15" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="421.62,-1982.50 468.24,-2058.53" />
    <edge id="S_Route.17" from="16" to="440" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2051.99,-1635.29 2020.14,-1603.78 1998.53,-1581.53" />
    <edge id="-S_Route.17" from="440" to="16" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1998.53,-1581.53 2020.14,-1603.78 2051.99,-1635.29" />
    <edge id="S_Route.18" from="17" to="439" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2107.68,-1577.78 2075.83,-1542.55 2054.21,-1516.60" />
    <edge id="-S_Route.18" from="439" to="17" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2054.21,-1516.60 2075.83,-1542.55 2107.68,-1577.78" />
    <edge id="S_Route.19" from="18" to="438" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2162.22,-1518.41 2126.96,-1483.18 2104.22,-1459.09" />
    <edge id="-S_Route.19" from="438" to="18" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2104.22,-1459.09 2126.96,-1483.18 2162.22,-1518.41" />
    <edge id="S_Route.20" from="19" to="437" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2212.23,-1464.60 2174.69,-1425.67 2153.08,-1403.43" />
    <edge id="-S_Route.20" from="437" to="19" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2153.08,-1403.43 2174.69,-1425.67 2212.23,-1464.60" />
    <edge id="S_Route.21" from="20" to="436" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2266.77,-1399.67 2229.24,-1368.16 2204.21,-1345.91" />
    <edge id="-S_Route.21" from="436" to="20" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2204.21,-1345.91 2229.24,-1368.16 2266.77,-1399.67" />
    <edge id="S_Route.22" from="21" to="328" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-399.30,-1567.08 -321.98,-1522.58" />
    <edge id="-S_Route.22" from="328" to="21" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-321.98,-1522.58 -399.30,-1567.08" />
    <edge id="S_Route.23" from="22" to="327" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-359.51,-1635.70 -284.47,-1583.78" />
    <edge id="-S_Route.23" from="327" to="22" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-284.47,-1583.78 -359.51,-1635.70" />
    <edge id="S_Route.24" from="23" to="326" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-318.58,-1704.32 -244.67,-1646.84" />
    <edge id="-S_Route.24" from="326" to="23" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-244.67,-1646.84 -318.58,-1704.32" />
    <edge id="Route.1" from="24" to="330" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-213.98,-1628.29 -234.44,-1639.42" />
    <edge id="-Route.1" from="330" to="24" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-234.44,-1639.42 -213.98,-1628.29" />
    <edge id="-TW.1" from="510" to="24" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-184.41,-1611.60 -213.98,-1628.29" />
    <edge id="-TW.2" from="334" to="25" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-216.25,-1561.53 -240.12,-1587.49" />
    <edge id="TW.3" from="25" to="509" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-240.12,-1587.49 -262.86,-1604.18" />
    <edge id="Route.2" from="26" to="329" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-264.00,-1546.69 -292.42,-1561.53" />
    <edge id="-Route.2" from="329" to="26" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-292.42,-1561.53 -264.00,-1546.69" />
    <edge id="-TW.4" from="511" to="26" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-236.71,-1528.15 -264.00,-1546.69" />
    <edge id="Route.3" from="27" to="336" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-125.29,-1596.77 -175.32,-1626.44" />
    <edge id="-TW.5" from="342" to="27" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-78.68,-1568.95 -125.29,-1596.77" />
    <edge id="Route.4" from="28" to="335" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-148.03,-1563.39 -193.51,-1596.77" />
    <edge id="-TW.6" from="341" to="28" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-99.14,-1531.86 -148.03,-1563.39" />
    <edge id="Route.5" from="29" to="334" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-168.49,-1531.86 -216.25,-1561.53" />
    <edge id="-TW.7" from="340" to="29" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-123.02,-1498.48 -168.49,-1531.86" />
    <edge id="Route.6" from="30" to="333" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-186.68,-1500.33 -231.03,-1535.56" />
    <edge id="-TW.8" from="339" to="30" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-141.21,-1468.80 -186.68,-1500.33" />
    <edge id="Route.7" from="31" to="332" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-208.28,-1459.53 -258.31,-1489.20" />
    <edge id="-TW.9" from="338" to="31" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-169.63,-1431.71 -208.28,-1459.53" />
    <edge id="Route.8" from="32" to="342" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-37.75,-1544.84 -78.68,-1568.95" />
    <edge id="-TW.10" from="347" to="32" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="0.91,-1524.44 -37.75,-1544.84" />
    <edge id="Route.9" from="33" to="341" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-62.76,-1507.75 -99.14,-1531.86" />
    <edge id="-TW.11" from="346" to="33" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-24.10,-1487.35 -62.76,-1507.75" />
    <edge id="Route.10" from="34" to="340" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-83.22,-1474.37 -123.02,-1498.48" />
    <edge id="-TW.12" from="345" to="34" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-47.98,-1455.82 -83.22,-1474.37" />
    <edge id="Route.11" from="35" to="339" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-104.82,-1444.70 -141.21,-1468.80" />
    <edge id="-TW.13" from="344" to="35" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-71.85,-1424.30 -104.82,-1444.70" />
    <edge id="Route.12" from="36" to="338" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-129.84,-1409.46 -169.63,-1431.71" />
    <edge id="-TW.14" from="343" to="36" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-91.18,-1389.06 -129.84,-1409.46" />
    <edge id="Route.13" from="37" to="347" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="37.29,-1504.04 0.91,-1524.44" />
    <edge id="-TW.15" from="352" to="37" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.22,-1491.06 37.29,-1504.04" />
    <edge id="Route.14" from="38" to="346" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="15.69,-1463.24 -24.10,-1487.35" />
    <edge id="-TW.16" from="351" to="38" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="54.34,-1452.12 15.69,-1463.24" />
    <edge id="Route.15" from="39" to="345" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-10.46,-1428.01 -47.98,-1455.82" />
    <edge id="-TW.17" from="350" to="39" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="36.15,-1420.59 -10.46,-1428.01" />
    <edge id="Route.16" from="40" to="344" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-30.92,-1398.33 -71.85,-1424.30" />
    <edge id="-TW.18" from="349" to="40" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="13.42,-1381.64 -30.92,-1398.33" />
    <edge id="Route.17" from="41" to="343" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-50.25,-1364.95 -91.18,-1389.06" />
    <edge id="-TW.19" from="348" to="41" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-7.05,-1348.26 -50.25,-1364.95" />
    <edge id="Route.18" from="42" to="352" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="122.56,-1461.39 78.22,-1491.06" />
    <edge id="-TW.20" from="357" to="42" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="157.80,-1442.84 122.56,-1461.39" />
    <edge id="Route.19" from="43" to="351" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="98.68,-1426.15 54.34,-1452.12" />
    <edge id="-TW.21" from="356" to="43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="130.52,-1402.04 98.68,-1426.15" />
    <edge id="Route.20" from="44" to="350" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="77.08,-1390.91 36.15,-1420.59" />
    <edge id="-TW.22" from="355" to="44" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="107.78,-1368.66 77.08,-1390.91" />
    <edge id="Route.21" from="45" to="349" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="55.48,-1355.68 13.42,-1381.64" />
    <edge id="-TW.23" from="354" to="45" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="85.04,-1331.57 55.48,-1355.68" />
    <edge id="Route.22" from="46" to="348" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="35.02,-1324.15 -7.05,-1348.26" />
    <edge id="-TW.24" from="353" to="46" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="66.85,-1301.90 35.02,-1324.15" />
    <edge id="S_Route.25" from="47" to="357" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="196.46,-1413.17 157.80,-1442.84" />
    <edge id="-S_Route.25" from="357" to="47" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="157.80,-1442.84 196.46,-1413.17" />
    <edge id="S_Route.26" from="48" to="356" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="173.72,-1377.93 130.52,-1402.04" />
    <edge id="-S_Route.26" from="356" to="48" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="130.52,-1402.04 173.72,-1377.93" />
    <edge id="S_Route.27" from="49" to="355" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="152.12,-1346.40 107.78,-1368.66" />
    <edge id="-S_Route.27" from="355" to="49" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="107.78,-1368.66 152.12,-1346.40" />
    <edge id="S_Route.28" from="50" to="354" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="130.51,-1309.31 85.04,-1331.57" />
    <edge id="-S_Route.28" from="354" to="50" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="85.04,-1331.57 130.51,-1309.31" />
    <edge id="S_Route.29" from="51" to="353" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="106.64,-1272.22 66.85,-1301.90" />
    <edge id="-S_Route.29" from="353" to="51" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="66.85,-1301.90 106.64,-1272.22" />
    <edge id="S_Route.30" from="52" to="358" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="224.87,-1207.31 169.17,-1242.55" />
    <edge id="-S_Route.30" from="358" to="52" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="169.17,-1242.55 224.87,-1207.31" />
    <edge id="S_Route.31" from="53" to="359" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="251.02,-1251.82 196.45,-1285.20" />
    <edge id="-S_Route.31" from="359" to="53" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="196.45,-1285.20 251.02,-1251.82" />
    <edge id="S_Route.32" from="54" to="360" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="287.40,-1296.32 226.01,-1333.42" />
    <edge id="-S_Route.32" from="360" to="54" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="226.01,-1333.42 287.40,-1296.32" />
    <edge id="S_Route.33" from="55" to="361" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="314.69,-1346.40 256.71,-1383.49" />
    <edge id="-S_Route.33" from="361" to="55" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="256.71,-1383.49 314.69,-1346.40" />
    <edge id="S_Route.34" from="56" to="367" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="436.33,-1279.62 479.53,-1255.51" />
    <edge id="-S_Route.34" from="367" to="56" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="479.53,-1255.51 436.33,-1279.62" />
    <edge id="S_Route.35" from="57" to="366" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="406.77,-1240.68 457.93,-1216.57" />
    <edge id="-S_Route.35" from="366" to="57" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="457.93,-1216.57 406.77,-1240.68" />
    <edge id="S_Route.36" from="58" to="365" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="380.62,-1199.88 429.50,-1172.06" />
    <edge id="-S_Route.36" from="365" to="58" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="429.50,-1172.06 380.62,-1199.88" />
    <edge id="S_Route.37" from="59" to="364" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="357.88,-1164.65 409.04,-1134.97" />
    <edge id="-S_Route.37" from="364" to="59" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="409.04,-1134.97 357.88,-1164.65" />
    <edge id="S_Route.38" from="60" to="363" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="334.00,-1123.85 386.30,-1090.46" />
    <edge id="-S_Route.38" from="363" to="60" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="386.30,-1090.46 334.00,-1123.85" />
    <edge id="S_Route.39" from="61" to="362" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="313.54,-1088.61 369.24,-1057.08" />
    <edge id="-S_Route.39" from="362" to="61" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="369.24,-1057.08 313.54,-1088.61" />
    <edge id="S_Route.40" from="62" to="369" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="431.76,-947.66 378.33,-981.04" />
    <edge id="-S_Route.40" from="369" to="62" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="378.33,-981.04 431.76,-947.66" />
    <edge id="S_Route.41" from="63" to="370" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="449.95,-981.04 391.97,-1003.30" />
    <edge id="-S_Route.41" from="370" to="63" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="391.97,-1003.30 449.95,-981.04" />
    <edge id="S_Route.42" from="64" to="371" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="469.28,-1010.71 412.44,-1038.53" />
    <edge id="-S_Route.42" from="371" to="64" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="412.44,-1038.53 469.28,-1010.71" />
    <edge id="S_Route.43" from="65" to="372" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="477.24,-1068.20 439.73,-1086.75" />
    <edge id="-S_Route.43" from="372" to="65" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="439.73,-1086.75 477.24,-1068.20" />
    <edge id="S_Route.44" from="66" to="373" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="510.21,-1090.45 448.82,-1107.15" />
    <edge id="-S_Route.44" from="373" to="66" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="448.82,-1107.15 510.21,-1090.45" />
    <edge id="S_Route.45" from="67" to="374" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="519.31,-1140.52 477.25,-1162.78" />
    <edge id="-S_Route.45" from="374" to="67" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="477.25,-1162.78 519.31,-1140.52" />
    <edge id="S_TW.1" from="68" to="557" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="587.53,-1186.88 569.34,-1220.26 589.81,-1259.21" />
    <edge id="-S_TW.1" from="557" to="68" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="589.81,-1259.21 569.34,-1220.26 587.53,-1186.88" />
    <edge id="S_TW.2" from="69" to="558" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="642.10,-1168.33 654.60,-1186.87 668.25,-1212.83" />
    <edge id="-S_TW.2" from="558" to="69" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="668.25,-1212.83 654.60,-1186.87 642.10,-1168.33" />
    <edge id="S_TW.3" from="70" to="559" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="688.70,-1107.12 705.75,-1133.08 729.63,-1172.02" />
    <edge id="-S_TW.3" from="559" to="70" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="729.63,-1172.02 705.75,-1133.08 688.70,-1107.12" />
    <edge id="S_Route.46" from="71" to="379" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="683.00,-1036.65 779.64,-1064.45" />
    <edge id="-S_Route.46" from="379" to="71" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="779.64,-1064.45 683.00,-1036.65" />
    <edge id="S_Route.47" from="72" to="378" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="623.89,-1010.69 639.80,-979.16 703.46,-969.88" />
    <edge id="-S_Route.47" from="378" to="72" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="703.46,-969.88 639.80,-979.16 623.89,-1010.69" />
    <edge id="S_Route.48" from="73" to="377" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="580.68,-962.48 639.79,-947.64" />
    <edge id="-S_Route.48" from="377" to="73" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="639.79,-947.64 580.68,-962.48" />
    <edge id="S_Route.49" from="74" to="376" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="561.35,-916.12 587.50,-906.84 612.50,-906.84" />
    <edge id="-S_Route.49" from="376" to="74" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="612.50,-906.84 587.50,-906.84 561.35,-916.12" />
    <edge id="S_Route.50" from="75" to="709" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="610.21,-765.89 609.08,-801.13" />
    <edge id="-S_Route.50" from="709" to="75" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="609.08,-801.13 610.21,-765.89" />
    <edge id="S_Route.51" from="76" to="383" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="668.19,-769.59 646.60,-815.96" />
    <edge id="-S_Route.51" from="383" to="76" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="646.60,-815.96 668.19,-769.59" />
    <edge id="S_Route.52" from="77" to="384" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="719.35,-799.26 670.47,-827.09" />
    <edge id="-S_Route.52" from="384" to="77" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="670.47,-827.09 719.35,-799.26" />
    <edge id="S_Route.53" from="78" to="385" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="748.91,-840.06 686.39,-853.05" />
    <edge id="-S_Route.53" from="385" to="78" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="686.39,-853.05 748.91,-840.06" />
    <edge id="S_Route.54" from="79" to="387" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="779.61,-867.87 720.50,-903.12" />
    <edge id="-S_Route.54" from="387" to="79" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="720.50,-903.12 779.61,-867.87" />
    <edge id="S_Route.55" from="80" to="388" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="841.00,-873.42 839.87,-929.06" />
    <edge id="-S_Route.55" from="388" to="80" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="839.87,-929.06 841.00,-873.42" />
    <edge id="S_Route.56" from="81" to="389" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="881.92,-873.42 880.79,-929.05" />
    <edge id="-S_Route.56" from="389" to="81" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="880.79,-929.05 881.92,-873.42" />
    <edge id="S_Route.57" from="82" to="390" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="930.80,-878.97 927.40,-934.61" />
    <edge id="-S_Route.57" from="390" to="82" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="927.40,-934.61 930.80,-878.97" />
    <edge id="S_Route.58" from="83" to="391" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="971.73,-880.82 969.46,-934.60" />
    <edge id="-S_Route.58" from="391" to="83" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="969.46,-934.60 971.73,-880.82" />
    <edge id="S_Route.59" from="84" to="392" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1013.79,-882.66 1013.80,-936.45" />
    <edge id="-S_Route.59" from="392" to="84" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1013.80,-936.45 1013.79,-882.66" />
    <edge id="S_Route.60" from="85" to="386" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1058.12,-884.51 1054.73,-940.15" />
    <edge id="-S_Route.60" from="386" to="85" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1054.73,-940.15 1058.12,-884.51" />
    <edge id="S_Route.61" from="86" to="393" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="912.59,-767.70 914.86,-734.32" />
    <edge id="-S_Route.61" from="393" to="86" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="914.86,-734.32 912.59,-767.70" />
    <edge id="S_Route.62" from="87" to="394" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="951.24,-771.40 952.37,-736.17" />
    <edge id="-S_Route.62" from="394" to="87" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="952.37,-736.17 951.24,-771.40" />
    <edge id="S_Route.63" from="88" to="395" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="986.48,-769.54 987.61,-738.01" />
    <edge id="-S_Route.63" from="395" to="88" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="987.61,-738.01 986.48,-769.54" />
    <edge id="S_Route.64" from="89" to="396" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1022.86,-775.10 1023.99,-739.86" />
    <edge id="-S_Route.64" from="396" to="89" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1023.99,-739.86 1022.86,-775.10" />
    <edge id="S_Route.65" from="90" to="397" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1063.78,-776.94 1066.05,-741.71" />
    <edge id="-S_Route.65" from="397" to="90" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1066.05,-741.71 1063.78,-776.94" />
    <edge id="S_Route.66" from="91" to="398" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="562.45,-621.24 564.72,-598.99 590.86,-560.04 620.42,-547.05" />
    <edge id="-S_Route.66" from="398" to="91" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="620.42,-547.05 590.86,-560.04 564.72,-598.99 562.45,-621.24" />
    <edge id="S_Route.67" from="92" to="399" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="618.15,-621.24 619.28,-580.44 634.06,-563.74" />
    <edge id="-S_Route.67" from="399" to="92" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.06,-563.74 619.28,-580.44 618.15,-621.24" />
    <edge id="S_Route.68" from="93" to="400" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="671.58,-621.23 674.98,-569.30" />
    <edge id="-S_Route.68" from="400" to="93" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="674.98,-569.30 671.58,-621.23" />
    <edge id="S_Route.69" from="94" to="401" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="717.05,-598.97 687.49,-560.03" />
    <edge id="-S_Route.69" from="401" to="94" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="687.49,-560.03 717.05,-598.97" />
    <edge id="S_Route.70" from="95" to="402" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="754.55,-556.31 721.58,-517.37" />
    <edge id="-S_Route.70" from="402" to="95" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="721.58,-517.37 754.55,-556.31" />
    <edge id="S_Route.71" from="96" to="409" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1075.10,-533.99 1078.49,-463.52" />
    <edge id="-S_Route.71" from="409" to="96" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1078.49,-463.52 1075.10,-533.99" />
    <edge id="S_Route.72" from="97" to="408" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1028.49,-528.44 1030.75,-461.68" />
    <edge id="-S_Route.72" from="408" to="97" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1030.75,-461.68 1028.49,-528.44" />
    <edge id="S_Route.73" from="98" to="407" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="977.34,-526.60 981.87,-457.98" />
    <edge id="-S_Route.73" from="407" to="98" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="981.87,-457.98 977.34,-526.60" />
    <edge id="S_Route.74" from="99" to="406" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="927.33,-524.75 929.59,-454.28" />
    <edge id="-S_Route.74" from="406" to="99" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="929.59,-454.28 927.33,-524.75" />
    <edge id="S_Route.75" from="100" to="405" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="880.72,-519.20 887.53,-454.29" />
    <edge id="-S_Route.75" from="405" to="100" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="887.53,-454.29 880.72,-519.20" />
    <edge id="S_Route.76" from="101" to="404" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="836.39,-517.35 832.97,-448.73" />
    <edge id="-S_Route.76" from="404" to="101" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="832.97,-448.73 836.39,-517.35" />
    <edge id="S_TW.4" from="102" to="540" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1063.76,-656.40 1063.77,-704.62" />
    <edge id="-S_TW.4" from="540" to="102" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1063.77,-704.62 1063.76,-656.40" />
    <edge id="S_TW.5" from="103" to="541" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1026.25,-654.55 1027.39,-702.77" />
    <edge id="-S_TW.5" from="541" to="103" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1027.39,-702.77 1026.25,-654.55" />
    <edge id="S_TW.6" from="104" to="542" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="988.73,-654.56 991.02,-699.07" />
    <edge id="-S_TW.6" from="542" to="104" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="991.02,-699.07 988.73,-654.56" />
    <edge id="S_TW.7" from="105" to="543" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="951.22,-652.71 955.78,-697.22" />
    <edge id="-S_TW.7" from="543" to="105" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="955.78,-697.22 951.22,-652.71" />
    <edge id="S_TW.8" from="106" to="544" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="913.71,-650.86 915.99,-695.37" />
    <edge id="-S_TW.8" from="544" to="106" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="915.99,-695.37 913.71,-650.86" />
    <edge id="S_TW.9" from="107" to="545" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="878.47,-649.02 877.34,-693.53" />
    <edge id="-S_TW.9" from="545" to="107" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="877.34,-693.53 878.47,-649.02" />
    <edge id="S_TW.10" from="108" to="717" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="855.69,-378.26 859.11,-450.58" />
    <edge id="-S_TW.10" from="717" to="108" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="859.11,-450.58 855.69,-378.26" />
    <edge id="S_TW.11" from="109" to="565" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="944.35,-383.80 944.36,-456.13" />
    <edge id="-S_TW.11" from="565" to="109" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="944.36,-456.13 944.35,-383.80" />
    <edge id="S_TW.12" from="110" to="566" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="987.54,-387.50 987.56,-457.98" />
    <edge id="-S_TW.12" from="566" to="110" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="987.56,-457.98 987.54,-387.50" />
    <edge id="S_TW.13" from="111" to="567" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1030.74,-391.20 1037.57,-463.53" />
    <edge id="-S_TW.13" from="567" to="111" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1037.57,-463.53 1030.74,-391.20" />
    <edge id="S_Route.77" from="112" to="452" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="921.60,-292.93 930.68,-211.33" />
    <edge id="-S_Route.77" from="452" to="112" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="930.68,-211.33 921.60,-292.93" />
    <edge id="S_Route.78" from="113" to="451" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="994.34,-294.77 1003.42,-216.88" />
    <edge id="-S_Route.78" from="451" to="113" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1003.42,-216.88 994.34,-294.77" />
    <edge id="S_Route.79" from="114" to="450" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1067.09,-298.47 1077.30,-218.72" />
    <edge id="-S_Route.79" from="450" to="114" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1077.30,-218.72 1067.09,-298.47" />
    <edge id="S_Route.80" from="115" to="417" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="538.57,-504.41 588.59,-534.08 619.28,-534.07" />
    <edge id="-S_Route.80" from="417" to="115" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="619.28,-534.07 588.59,-534.08 538.57,-504.41" />
    <edge id="S_Route.81" from="116" to="416" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="572.66,-454.33 630.64,-495.13" />
    <edge id="-S_Route.81" from="416" to="116" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="630.64,-495.13 572.66,-454.33" />
    <edge id="S_Route.82" from="117" to="415" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="604.49,-404.26 665.87,-446.90" />
    <edge id="-S_Route.82" from="415" to="117" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="665.87,-446.90 604.49,-404.26" />
    <edge id="S_Route.83" from="118" to="414" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="664.72,-357.88 762.49,-422.78" />
    <edge id="-S_Route.83" from="414" to="118" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="762.49,-422.78 664.72,-357.88" />
    <edge id="S_Route.84" from="119" to="413" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="710.18,-294.82 788.62,-344.88" />
    <edge id="-S_Route.84" from="413" to="119" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="788.62,-344.88 710.18,-294.82" />
    <edge id="S_Route.85" from="120" to="412" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="753.36,-218.78 832.94,-279.97" />
    <edge id="-S_Route.85" from="412" to="120" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="832.94,-279.97 753.36,-218.78" />
    <edge id="S_Route.86" from="121" to="411" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="788.59,-152.01 880.66,-211.34" />
    <edge id="-S_Route.86" from="411" to="121" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="880.66,-211.34 788.59,-152.01" />
    <edge id="S_Route.87" from="122" to="410" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="832.91,-90.80 922.71,-150.13" />
    <edge id="-S_Route.87" from="410" to="122" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="922.71,-150.13 832.91,-90.80" />
    <edge id="S_Route.88" from="123" to="419" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="630.59,-114.94 556.71,-63.02" />
    <edge id="-S_Route.88" from="419" to="123" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="556.71,-63.02 630.59,-114.94" />
    <edge id="S_Route.89" from="124" to="424" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="437.40,-424.67 398.75,-395.00" />
    <edge id="-S_Route.89" from="424" to="124" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="398.75,-395.00 437.40,-424.67" />
    <edge id="S_Route.90" from="125" to="423" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="468.08,-372.74 420.34,-328.24" />
    <edge id="-S_Route.90" from="423" to="125" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="420.34,-328.24 468.08,-372.74" />
    <edge id="S_Route.91" from="126" to="422" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="499.90,-324.52 429.43,-274.46" />
    <edge id="-S_Route.91" from="422" to="126" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="429.43,-274.46 499.90,-324.52" />
    <edge id="S_Route.92" from="127" to="421" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.95,-233.64 470.34,-194.71" />
    <edge id="-S_Route.92" from="421" to="127" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="470.34,-194.71 541.95,-233.64" />
    <edge id="S_Route.93" from="128" to="420" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="579.45,-179.86 511.25,-131.65" />
    <edge id="-S_Route.93" from="420" to="128" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="511.25,-131.65 579.45,-179.86" />
    <edge id="S_Route.94" from="129" to="425" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="336.23,-365.34 399.88,-365.33" />
    <edge id="-S_Route.94" from="425" to="129" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="399.88,-365.33 336.23,-365.34" />
    <edge id="S_TW.14" from="130" to="422" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="325.99,-281.88 379.41,-283.73 429.43,-274.46" />
    <edge id="-S_TW.14" from="422" to="130" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="429.43,-274.46 379.41,-283.73 325.99,-281.88" />
    <edge id="S_Route.95" from="131" to="426" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="341.90,-203.99 382.82,-194.71 433.96,-179.87" />
    <edge id="-S_Route.95" from="426" to="131" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="433.96,-179.87 382.82,-194.71 341.90,-203.99" />
    <edge id="S_Route.96" from="132" to="583" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="322.57,-126.10 349.85,-89.01" />
    <edge id="-S_Route.96" from="583" to="132" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="349.85,-89.01 322.57,-126.10" />
    <edge id="S_TW.15" from="133" to="588" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="246.42,-129.81 241.87,-33.38" />
    <edge id="-S_TW.15" from="588" to="133" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="241.87,-33.38 246.42,-129.81" />
    <edge id="S_TW.16" from="134" to="587" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="174.81,-140.94 112.30,-40.80" />
    <edge id="-S_TW.16" from="587" to="134" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="112.30,-40.80 174.81,-140.94" />
    <edge id="S_TW.17" from="135" to="429" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="174.82,-237.38 83.88,-215.13" />
    <edge id="-S_TW.17" from="429" to="135" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="83.88,-215.13 174.82,-237.38" />
    <edge id="S_TW.18" from="136" to="589" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="185.05,-313.42 90.71,-318.98" />
    <edge id="-S_TW.18" from="589" to="136" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="90.71,-318.98 185.05,-313.42" />
    <edge id="S_Route.97" from="137" to="431" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4.32,-333.82 83.89,-330.11" />
    <edge id="-S_Route.97" from="431" to="137" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="83.89,-330.11 4.32,-333.82" />
    <edge id="S_Route.98" from="138" to="430" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="0.91,-278.18 88.43,-274.47" />
    <edge id="-S_Route.98" from="430" to="138" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="88.43,-274.47 0.91,-278.18" />
    <edge id="S_TW.19" from="139" to="590" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-4.77,-205.86 83.88,-202.15" />
    <edge id="-S_TW.19" from="590" to="139" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="83.88,-202.15 -4.77,-205.86" />
    <edge id="S_Route.99" from="140" to="428" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-9.32,-133.53 80.47,-129.82" />
    <edge id="-S_Route.99" from="428" to="140" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="80.47,-129.82 -9.32,-133.53" />
    <edge id="S_TW.20" from="141" to="597" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-157.08,-148.36 -245.74,-152.07" />
    <edge id="-S_TW.20" from="597" to="141" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-245.74,-152.07 -157.08,-148.36" />
    <edge id="S_Route.100" from="142" to="434" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-151.40,-220.69 -243.47,-228.10" />
    <edge id="-S_Route.100" from="434" to="142" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-243.47,-228.10 -151.40,-220.69" />
    <edge id="S_Route.101" from="143" to="433" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-145.72,-293.02 -237.79,-300.43" />
    <edge id="-S_Route.101" from="433" to="143" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-300.43 -145.72,-293.02" />
    <edge id="S_Route.102" from="144" to="432" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-142.31,-365.35 -236.65,-370.91" />
    <edge id="-S_Route.102" from="432" to="144" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-236.65,-370.91 -142.31,-365.35" />
    <edge id="S_TW.21" from="145" to="432" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-167.32,-459.93 -236.65,-370.91" />
    <edge id="-S_TW.21" from="432" to="145" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-236.65,-370.91 -167.32,-459.93" />
    <edge id="S_TW.22" from="146" to="598" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-204.83,-484.03 -237.79,-432.11" />
    <edge id="-S_TW.22" from="598" to="146" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-432.11 -204.83,-484.03" />
    <edge id="S_TW.23" from="147" to="599" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-241.21,-506.29 -271.90,-459.92" />
    <edge id="-S_TW.23" from="599" to="147" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-271.90,-459.92 -241.21,-506.29" />
    <edge id="S_TW.24" from="148" to="600" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-278.72,-530.39 -308.27,-482.17" />
    <edge id="-S_TW.24" from="600" to="148" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-308.27,-482.17 -278.72,-530.39" />
    <edge id="S_TW.25" from="149" to="597" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-329.85,-159.48 -245.74,-152.07" />
    <edge id="-S_TW.25" from="597" to="149" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-245.74,-152.07 -329.85,-159.48" />
    <edge id="S_TW.26" from="150" to="434" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-326.44,-231.81 -243.47,-228.10" />
    <edge id="-S_TW.26" from="434" to="150" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-243.47,-228.10 -326.44,-231.81" />
    <edge id="S_TW.27" from="151" to="433" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-320.76,-304.14 -237.79,-300.43" />
    <edge id="-S_TW.27" from="433" to="151" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-300.43 -320.76,-304.14" />
    <edge id="S_TW.28" from="152" to="432" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-317.36,-370.90 -236.65,-370.91" />
    <edge id="-S_TW.28" from="432" to="152" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-236.65,-370.91 -317.36,-370.90" />
    <edge id="TW.25" from="153" to="609" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-934.54,-215.04 -1051.61,-209.45" />
    <edge id="-TW.26" from="796" to="153" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-837.93,-220.62 -934.54,-215.04" />
    <edge id="TW.27" from="154" to="226" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-940.24,-315.18 -1057.32,-311.45" />
    <edge id="-TW.28" from="795" to="154" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-842.49,-322.62 -940.24,-315.18" />
    <edge id="TW.29" from="155" to="608" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-945.94,-402.35 -1063.02,-396.76" />
    <edge id="-TW.30" from="794" to="155" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-848.19,-407.93 -945.94,-402.35" />
    <edge id="TW.31" from="156" to="223" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-949.37,-487.66 -1067.59,-482.07" />
    <edge id="-TW.32" from="793" to="156" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-852.75,-495.09 -949.37,-487.66" />
    <edge id="TW.33" from="157" to="611" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-979.05,-1118.20 -1022.25,-1116.34 -1018.82,-1042.15" />
    <edge id="-TW.33" from="611" to="157" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1018.82,-1042.15 -1022.25,-1116.34 -979.05,-1118.20" />
    <edge id="TW.34" from="158" to="611" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-974.49,-1038.45 -1018.82,-1042.15" />
    <edge id="-TW.34" from="611" to="158" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1018.82,-1042.15 -974.49,-1038.45" />
    <edge id="TW.35" from="159" to="611" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-971.06,-969.84 -1014.26,-966.12 -1018.82,-1042.15" />
    <edge id="-TW.35" from="611" to="159" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1018.82,-1042.15 -1014.26,-966.12 -971.06,-969.84" />
    <edge id="S_TW.29" from="160" to="318" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-942.87,-2175.30 -900.81,-2255.05" />
    <edge id="-S_TW.29" from="318" to="160" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-900.81,-2255.05 -942.87,-2175.30" />
    <edge id="S_TW.30" from="161" to="315" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1201.03,-2338.44 -1161.25,-2408.93 -1095.28,-2366.29" />
    <edge id="-S_TW.30" from="315" to="161" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1095.28,-2366.29 -1161.25,-2408.93 -1201.03,-2338.44" />
    <edge id="-TW.36" from="662" to="162" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3074.53,-462.68 3052.92,-442.29" />
    <edge id="TW.37" from="162" to="663" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3052.92,-442.29 3017.66,-414.50" />
    <edge id="-TW.38" from="661" to="163" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3099.52,-434.85 3076.77,-414.46" />
    <edge id="TW.39" from="163" to="664" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3076.77,-414.46 3041.52,-388.52" />
    <edge id="-TW.40" from="660" to="164" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3125.64,-408.87 3100.62,-384.77" />
    <edge id="TW.41" from="164" to="665" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3100.62,-384.77 3071.05,-356.97" />
    <edge id="-TW.42" from="659" to="165" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3149.50,-384.74 3125.61,-358.79" />
    <edge id="TW.43" from="165" to="666" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3125.61,-358.79 3093.77,-331.00" />
    <edge id="-TW.44" from="658" to="166" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3179.03,-355.05 3150.60,-329.11" />
    <edge id="TW.45" from="166" to="667" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3150.60,-329.11 3119.89,-303.16" />
    <edge id="TW.46" from="167" to="178" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3158.53,-286.45 3180.14,-306.83" />
    <edge id="-TW.46" from="178" to="167" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3180.14,-306.83 3158.53,-286.45" />
    <edge id="TW.47" from="167" to="668" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3158.53,-286.45 3142.61,-271.62" />
    <edge id="TW.48" from="168" to="179" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3182.38,-256.76 3206.27,-282.71" />
    <edge id="-TW.48" from="179" to="168" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3206.27,-282.71 3182.38,-256.76" />
    <edge id="TW.49" from="168" to="669" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3182.38,-256.76 3167.60,-245.64" />
    <edge id="TW.50" from="169" to="180" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3205.10,-230.78 3228.98,-251.16" />
    <edge id="-TW.50" from="180" to="169" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3228.98,-251.16 3205.10,-230.78" />
    <edge id="TW.51" from="169" to="670" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3205.10,-230.78 3190.31,-219.66" />
    <edge id="TW.52" from="170" to="655" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3281.29,-297.49 3251.72,-271.55" />
    <edge id="-TW.53" from="673" to="170" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3306.31,-317.88 3281.29,-297.49" />
    <edge id="TW.54" from="171" to="656" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3256.31,-323.47 3227.87,-301.24" />
    <edge id="-TW.55" from="674" to="171" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3280.19,-345.71 3256.31,-323.47" />
    <edge id="TW.56" from="172" to="657" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3230.18,-351.31 3204.02,-329.07" />
    <edge id="-TW.57" from="675" to="172" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3250.65,-371.70 3230.18,-351.31" />
    <edge id="TW.58" from="173" to="658" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3205.19,-377.29 3179.03,-355.05" />
    <edge id="-TW.59" from="676" to="173" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3225.66,-397.68 3205.19,-377.29" />
    <edge id="TW.60" from="174" to="659" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3175.66,-408.84 3149.50,-384.74" />
    <edge id="-TW.61" from="677" to="174" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3192.72,-425.52 3175.66,-408.84" />
    <edge id="TW.62" from="175" to="660" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3150.66,-431.11 3125.64,-408.87" />
    <edge id="-TW.63" from="678" to="175" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3166.59,-449.64 3150.66,-431.11" />
    <edge id="TW.64" from="176" to="661" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3124.54,-457.09 3099.52,-434.85" />
    <edge id="-TW.65" from="679" to="176" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3142.74,-477.48 3124.54,-457.09" />
    <edge id="TW.66" from="177" to="662" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3098.41,-484.92 3074.53,-462.68" />
    <edge id="-TW.67" from="680" to="177" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3117.75,-501.60 3098.41,-484.92" />
    <edge id="TW.68" from="178" to="657" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3180.14,-306.83 3204.02,-329.07" />
    <edge id="-TW.68" from="657" to="178" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3204.02,-329.07 3180.14,-306.83" />
    <edge id="TW.69" from="179" to="656" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3206.27,-282.71 3227.87,-301.24" />
    <edge id="-TW.69" from="656" to="179" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3227.87,-301.24 3206.27,-282.71" />
    <edge id="TW.70" from="180" to="655" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3228.98,-251.16 3251.72,-271.55" />
    <edge id="-TW.70" from="655" to="180" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3251.72,-271.55 3228.98,-251.16" />
    <edge id="TW.71" from="181" to="700" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-26.38,-1576.37 -58.21,-1598.62" />
    <edge id="-TW.72" from="701" to="181" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="20.24,-1552.26 -26.38,-1576.37" />
    <edge id="TW.73" from="182" to="701" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="52.07,-1531.86 20.24,-1552.26" />
    <edge id="-TW.74" from="702" to="182" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="94.14,-1507.75 52.07,-1531.86" />
    <edge id="TW.75" from="183" to="698" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-107.10,-1630.15 -154.86,-1659.82" />
    <edge id="-TW.76" from="700" to="183" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-58.21,-1598.62 -107.10,-1630.15" />
    <edge id="S_TW.31" from="184" to="707" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="547.74,-1173.90 498.86,-1201.73" />
    <edge id="-S_TW.31" from="707" to="184" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="498.86,-1201.73 547.74,-1173.90" />
    <edge id="S_TW.32" from="185" to="409" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1075.07,-396.76 1078.49,-463.52" />
    <edge id="-S_TW.32" from="409" to="185" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1078.49,-463.52 1075.07,-396.76" />
    <edge id="S_TW.33" from="186" to="716" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="900.02,-381.96 901.17,-454.28" />
    <edge id="-S_TW.33" from="716" to="186" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="901.17,-454.28 900.02,-381.96" />
    <edge id="TW.77" from="187" to="793" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-756.13,-504.38 -852.75,-495.09" />
    <edge id="-TW.77" from="793" to="187" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-852.75,-495.09 -756.13,-504.38" />
    <edge id="TW.78" from="188" to="793" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-757.28,-576.71 -857.31,-574.84 -852.75,-495.09" />
    <edge id="-TW.78" from="793" to="188" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-852.75,-495.09 -857.31,-574.84 -757.28,-576.71" />
    <edge id="TW.79" from="189" to="803" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-750.44,-432.05 -849.33,-426.47" />
    <edge id="-TW.79" from="803" to="189" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-849.33,-426.47 -750.44,-432.05" />
    <edge id="TW.80" from="190" to="802" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-745.88,-359.73 -844.77,-354.15" />
    <edge id="-TW.80" from="802" to="190" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-844.77,-354.15 -745.88,-359.73" />
    <edge id="TW.81" from="191" to="801" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-742.46,-287.40 -841.35,-281.82" />
    <edge id="-TW.81" from="801" to="191" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-841.35,-281.82 -742.46,-287.40" />
    <edge id="TW.82" from="192" to="797" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-739.04,-205.80 -835.65,-200.22" />
    <edge id="-TW.82" from="797" to="192" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-835.65,-200.22 -739.04,-205.80" />
    <edge id="S_TW.34" from="193" to="804" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-388.99,-599.01 -417.40,-554.49" />
    <edge id="-S_TW.34" from="804" to="193" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-417.40,-554.49 -388.99,-599.01" />
    <edge id="S_TW.35" from="194" to="805" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-351.47,-576.75 -381.02,-528.53" />
    <edge id="-S_TW.35" from="805" to="194" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-381.02,-528.53 -351.47,-576.75" />
    <edge id="S_TW.36" from="195" to="806" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-316.23,-552.65 -344.65,-504.43" />
    <edge id="-S_TW.36" from="806" to="195" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-344.65,-504.43 -316.23,-552.65" />
    <edge id="TW.83" from="196" to="738" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1060.21,7.53 1088.61,40.92" />
    <edge id="-TW.83" from="738" to="196" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1088.61,40.92 1060.21,7.53" />
    <edge id="TW.84" from="196" to="895" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1060.21,7.53 1019.30,-40.70" />
    <edge id="-TW.84" from="895" to="196" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1019.30,-40.70 1060.21,7.53" />
    <edge id="TW.85" from="197" to="896" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1111.36,-35.11 1062.50,-90.76" />
    <edge id="-TW.85" from="896" to="197" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1062.50,-90.76 1111.36,-35.11" />
    <edge id="TW.86" from="197" to="901" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1111.36,-35.11 1157.95,20.54" />
    <edge id="-TW.86" from="901" to="197" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1157.95,20.54 1111.36,-35.11" />
    <edge id="TW.87" from="198" to="897" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1160.24,-75.90 1114.79,-129.69" />
    <edge id="-TW.87" from="897" to="198" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1114.79,-129.69 1160.24,-75.90" />
    <edge id="TW.88" from="198" to="902" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1160.24,-75.90 1186.38,-46.22" />
    <edge id="-TW.88" from="902" to="198" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1186.38,-46.22 1160.24,-75.90" />
    <edge id="Route.23" from="199" to="hp1" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3256.81,3272.59 -3209.01,3181.61 -3175.50,3114.76" />
    <edge id="-Route.23" from="203" to="hp1" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3119.82,2332.17 -3085.39,2881.10 -3095.57,2955.28 -3175.50,3114.76" />
    <edge id="Route.24" from="201" to="hp44" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3227.60,2547.37 -3209.32,2510.86" />
    <edge id="-Route.24" from="203" to="hp44" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3119.82,2332.17 -3209.32,2510.86" />
    <edge id="TW.89" from="201" to="204" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3227.60,2547.37 -3290.55,2670.03" />
    <edge id="-TW.89" from="204" to="201" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3290.55,2670.03 -3227.60,2547.37" />
    <edge id="TW.90" from="203" to="745" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3119.82,2332.17 -3134.79,2011.34" />
    <edge id="-TW.90" from="745" to="203" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3134.79,2011.34 -3119.82,2332.17" />
    <edge id="Route.25" from="207" to="hp24" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3186.20,1566.28 -3225.99,1540.34 -3263.85,1537.02" />
    <edge id="-Route.25" from="920" to="hp24" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3352.92,1556.00 -3268.03,1536.66 -3263.85,1537.02" />
    <edge id="TW.91" from="207" to="843" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3186.20,1566.28 -3002.01,1772.02" />
    <edge id="-TW.91" from="843" to="207" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3002.01,1772.02 -3186.20,1566.28" />
    <edge id="-Route.26" from="210" to="208" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2643.03,1680.94 -2761.13,1784.86" />
    <edge id="Route.27" from="208" to="744" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2761.13,1784.86 -2821.32,1836.82 -2859.94,1855.39 -2900.84,1855.41 -2944.03,1836.89" />
    <edge id="TW.92" from="208" to="839" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2761.13,1784.86 -2751.00,1621.65" />
    <edge id="-TW.92" from="839" to="208" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2751.00,1621.65 -2761.13,1784.86" />
    <edge id="Route.28" from="209" to="210" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2806.65,1666.19 -2643.03,1680.94" />
    <edge id="-Route.28" from="210" to="209" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2643.03,1680.94 -2806.65,1666.19" />
    <edge id="Route.29" from="209" to="839" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2806.65,1666.19 -2751.00,1621.65" />
    <edge id="-TW.93" from="842" to="209" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2931.56,1779.39 -2806.65,1666.19" />
    <edge id="-Route.30" from="458" to="210" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2453.37,1510.22 -2643.03,1680.94" />
    <edge id="TW.94" from="212" to="459" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1743.49,749.55 -2223.93,1313.53" />
    <edge id="-TW.94" from="459" to="212" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2223.93,1313.53 -1743.49,749.55" />
    <edge id="Route.31" from="212" to="746" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1743.49,749.55 -1678.74,675.34" />
    <edge id="-Route.31" from="746" to="212" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1678.74,675.34 -1743.49,749.55" />
    <edge id="TW.95" from="212" to="835" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1743.49,749.55 -1659.39,738.39" />
    <edge id="-TW.95" from="835" to="212" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1659.39,738.39 -1743.49,749.55" />
    <edge id="Route.32" from="215" to="hp2" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1230.03,1795.20 -1140.08,1791.69" />
    <edge id="-Route.32" from="461" to="hp2" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1036.42,1786.05 -1138.67,1791.63 -1140.08,1791.69" />
    <edge id="Route.33" from="216" to="hp25" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1063.79,1311.29 -1136.51,1313.16 -1161.51,1300.18 -1168.33,1289.64" />
    <edge id="-Route.33" from="217" to="hp25" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1267.06,1136.93 -1168.33,1289.64" />
    <edge id="Route.34" from="216" to="780" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1063.79,1311.29 -1051.24,1535.69" />
    <edge id="-Route.34" from="780" to="216" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1051.24,1535.69 -1063.79,1311.29" />
    <edge id="Route.35" from="216" to="784" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1063.79,1311.29 -1083.19,932.96" />
    <edge id="-Route.35" from="784" to="216" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1083.19,932.96 -1063.79,1311.29" />
    <edge id="Route.36" from="218" to="734" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1301.93,517.24 -1267.37,591.77 -1215.09,615.86" />
    <edge id="-Route.36" from="734" to="218" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1215.09,615.86 -1267.37,591.77 -1301.93,517.24" />
    <edge id="TW.96" from="219" to="778" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1053.71,606.55 -1002.56,654.76" />
    <edge id="-TW.96" from="778" to="219" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1002.56,654.76 -1053.71,606.55" />
    <edge id="Route.37" from="219" to="847" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1053.71,606.55 -1151.45,613.99" />
    <edge id="-Route.37" from="847" to="219" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1151.45,613.99 -1053.71,606.55" />
    <edge id="Route.38" from="219" to="848" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1053.71,606.55 -1100.29,662.20" />
    <edge id="-Route.38" from="848" to="219" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.29,662.20 -1053.71,606.55" />
    <edge id="Route.39" from="219" to="849" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1053.71,606.55 -1107.14,556.49" />
    <edge id="-Route.39" from="849" to="219" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1107.14,556.49 -1053.71,606.55" />
    <edge id="TW.97" from="219" to="850" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1053.71,606.55 -1008.27,552.76" />
    <edge id="-TW.97" from="850" to="219" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1008.27,552.76 -1053.71,606.55" />
    <edge id="Route.40" from="220" to="469" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1312.34,332.24 -1256.10,224.56" />
    <edge id="-Route.40" from="469" to="220" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1256.10,224.56 -1312.34,332.24" />
    <edge id="Route.41" from="221" to="hp5" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1338.76,-137.40 -1314.20,-292.84 -1263.11,-394.98" />
    <edge id="-Route.41" from="224" to="hp5" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1258.53,-404.13 -1263.11,-394.98" />
    <edge id="Route.42" from="222" to="225" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1158.50,-380.05 -1172.19,-602.59" />
    <edge id="-Route.43" from="816" to="222" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1145.94,-146.38 -1158.50,-380.05" />
    <edge id="Route.44" from="222" to="224" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1158.50,-380.05 -1207.39,-426.40 -1258.53,-404.13" />
    <edge id="-Route.45" from="227" to="223" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1074.43,-604.47 -1067.59,-482.07" />
    <edge id="Route.46" from="223" to="608" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1067.59,-482.07 -1063.02,-396.76" />
    <edge id="Route.47" from="224" to="225" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1258.53,-404.13 -1172.19,-602.59" />
    <edge id="TW.98" from="225" to="865" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1172.19,-602.59 -1175.62,-674.92" />
    <edge id="TW.99" from="225" to="791" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1172.19,-602.59 -1158.56,-626.70 -1125.59,-639.69" />
    <edge id="-Route.48" from="608" to="226" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1063.02,-396.76 -1057.32,-311.45" />
    <edge id="Route.49" from="226" to="609" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1057.32,-311.45 -1051.61,-209.45" />
    <edge id="-TW.100" from="791" to="227" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1125.59,-639.69 -1090.35,-628.57 -1074.43,-604.47" />
    <edge id="-TW.101" from="875" to="227" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1093.83,-949.41 -1074.43,-604.47" />
    <edge id="-Route.50" from="865" to="228" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1175.62,-674.92 -1192.74,-949.39" />
    <edge id="Route.51" from="228" to="870" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1192.74,-949.39 -1196.17,-1029.13" />
    <edge id="-Route.51" from="870" to="228" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1196.17,-1029.13 -1192.74,-949.39" />
    <edge id="TW.102" from="228" to="869" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1192.74,-949.39 -1179.10,-980.92 -1149.55,-995.76" />
    <edge id="-TW.102" from="869" to="228" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1149.55,-995.76 -1179.10,-980.92 -1192.74,-949.39" />
    <edge id="TW.103" from="228" to="229" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1192.74,-949.39 -1209.79,-977.20 -1241.63,-988.32" />
    <edge id="-TW.103" from="229" to="228" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1241.63,-988.32 -1209.79,-977.20 -1192.74,-949.39" />
    <edge id="TW.104" from="229" to="869" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1241.63,-988.32 -1149.55,-995.76" />
    <edge id="-TW.104" from="869" to="229" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1149.55,-995.76 -1241.63,-988.32" />
    <edge id="TW.105" from="229" to="870" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1241.63,-988.32 -1212.07,-1005.02 -1196.17,-1029.13" />
    <edge id="-TW.105" from="870" to="229" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1196.17,-1029.13 -1212.07,-1005.02 -1241.63,-988.32" />
    <edge id="Route.52" from="229" to="hp45" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1241.63,-988.32 -1289.37,-966.05 -1294.65,-955.54" />
    <edge id="-Route.52" from="230" to="hp45" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1346.18,-852.91 -1294.65,-955.54" />
    <edge id="TW.106" from="230" to="749" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1346.18,-852.91 -1370.89,-708.58" />
    <edge id="-TW.106" from="749" to="230" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1370.89,-708.58 -1346.18,-852.91" />
    <edge id="Route.53" from="231" to="530" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1023.42,-1301.79 -394.77,-1850.83" />
    <edge id="-Route.53" from="530" to="231" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-394.77,-1850.83 -1023.42,-1301.79" />
    <edge id="Route.54" from="231" to="232" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1023.42,-1301.79 -1071.18,-1309.20 -1112.11,-1346.28" />
    <edge id="-Route.54" from="232" to="231" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1112.11,-1346.28 -1071.18,-1309.20 -1023.42,-1301.79" />
    <edge id="TW.107" from="231" to="820" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1023.42,-1301.79 -1057.52,-1270.26" />
    <edge id="-TW.107" from="820" to="231" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1057.52,-1270.26 -1023.42,-1301.79" />
    <edge id="TW.108" from="231" to="818" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1023.42,-1301.79 -1090.49,-1272.10 -1155.30,-1275.80" />
    <edge id="-TW.108" from="818" to="231" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1155.30,-1275.80 -1090.49,-1272.10 -1023.42,-1301.79" />
    <edge id="TW.109" from="232" to="235" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1112.11,-1346.28 -1103.00,-1270.25 -1108.67,-1225.74" />
    <edge id="-TW.109" from="235" to="232" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1108.67,-1225.74 -1103.00,-1270.25 -1112.11,-1346.28" />
    <edge id="Route.55" from="232" to="823" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1112.11,-1346.28 -1149.65,-1435.29" />
    <edge id="-Route.55" from="823" to="232" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1149.65,-1435.29 -1112.11,-1346.28" />
    <edge id="Route.56" from="233" to="826" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1192.78,-1147.82 -1206.44,-1214.59" />
    <edge id="-Route.56" from="826" to="233" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1206.44,-1214.59 -1192.78,-1147.82" />
    <edge id="TW.110" from="233" to="827" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1192.78,-1147.82 -1163.23,-1177.50" />
    <edge id="-TW.110" from="827" to="233" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1163.23,-1177.50 -1192.78,-1147.82" />
    <edge id="TW.111" from="233" to="829" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1192.78,-1147.82 -1221.21,-1186.76" />
    <edge id="-TW.111" from="829" to="233" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1221.21,-1186.76 -1192.78,-1147.82" />
    <edge id="Route.57" from="233" to="870" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1192.78,-1147.82 -1196.17,-1029.13" />
    <edge id="-Route.57" from="870" to="233" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1196.17,-1029.13 -1192.78,-1147.82" />
    <edge id="Route.58" from="234" to="hp26" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.89,-1329.56 -1299.72,-1418.56 -1321.24,-1428.19" />
    <edge id="-Route.58" from="832" to="hp26" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1411.32,-1427.16 -1357.71,-1444.51 -1321.24,-1428.19" />
    <edge id="TW.112" from="234" to="818" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.89,-1329.56 -1155.30,-1275.80" />
    <edge id="-TW.112" from="818" to="234" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1155.30,-1275.80 -1234.89,-1329.56" />
    <edge id="Route.59" from="234" to="826" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1234.89,-1329.56 -1206.44,-1214.59" />
    <edge id="-Route.59" from="826" to="234" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1206.44,-1214.59 -1234.89,-1329.56" />
    <edge id="TW.113" from="235" to="818" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1108.67,-1225.74 -1155.30,-1275.80" />
    <edge id="-TW.113" from="818" to="235" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1155.30,-1275.80 -1108.67,-1225.74" />
    <edge id="Route.60" from="235" to="819" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1108.67,-1225.74 -1105.25,-1153.41" />
    <edge id="-Route.60" from="819" to="235" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1105.25,-1153.41 -1108.67,-1225.74" />
    <edge id="Route.61" from="239" to="823" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1678.42,-1728.16 -1613.61,-1748.58 -1481.73,-1754.18 -1444.20,-1746.78 -1254.30,-1654.10 -1206.53,-1594.77 -1149.65,-1435.29" />
    <edge id="-Route.61" from="823" to="239" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1149.65,-1435.29 -1206.53,-1594.77 -1254.30,-1654.10 -1444.20,-1746.78 -1481.73,-1754.18 -1613.61,-1748.58 -1678.42,-1728.16" />
    <edge id="Route.62" from="239" to="881" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1678.42,-1728.16 -1711.37,-1681.78 -1718.16,-1594.62" />
    <edge id="-Route.62" from="881" to="239" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1718.16,-1594.62 -1711.37,-1681.78 -1678.42,-1728.16" />
    <edge id="TW.114" from="239" to="468" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1678.42,-1728.16 -1626.08,-1628.03" />
    <edge id="-Route.63" from="468" to="241" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1626.08,-1628.03 -1599.89,-1487.09" />
    <edge id="-Route.64" from="886" to="241" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1593.03,-1372.11 -1599.89,-1487.09" />
    <edge id="Route.65" from="241" to="885" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1599.89,-1487.09 -1583.96,-1448.15 -1546.43,-1431.47" />
    <edge id="-Route.65" from="885" to="241" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1546.43,-1431.47 -1583.96,-1448.15 -1599.89,-1487.09" />
    <edge id="Route.66" from="241" to="884" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1599.89,-1487.09 -1612.38,-1446.29 -1651.03,-1425.88" />
    <edge id="-Route.66" from="884" to="241" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.03,-1425.88 -1612.38,-1446.29 -1599.89,-1487.09" />
    <edge id="Route.67" from="243" to="883" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1705.58,-1377.64 -1711.30,-1461.09" />
    <edge id="-Route.67" from="883" to="243" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1711.30,-1461.09 -1705.58,-1377.64" />
    <edge id="Route.68" from="243" to="884" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1705.58,-1377.64 -1687.40,-1411.03 -1651.03,-1425.88" />
    <edge id="-Route.68" from="884" to="243" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.03,-1425.88 -1687.40,-1411.03 -1705.58,-1377.64" />
    <edge id="Route.69" from="243" to="894" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1705.58,-1377.64 -1697.57,-1218.15" />
    <edge id="-Route.69" from="894" to="243" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1697.57,-1218.15 -1705.58,-1377.64" />
    <edge id="Route.70" from="244" to="248" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-359.53,-1880.50 -327.69,-1930.58" />
    <edge id="-Route.71" from="529" to="244" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-356.11,-1843.41 -359.53,-1880.50" />
    <edge id="Route.72" from="244" to="530" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-359.53,-1880.50 -394.77,-1850.83" />
    <edge id="-Route.72" from="530" to="244" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-394.77,-1850.83 -359.53,-1880.50" />
    <edge id="TW.115" from="244" to="731" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-359.53,-1880.50 -387.96,-1937.99" />
    <edge id="-TW.115" from="731" to="244" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-387.96,-1937.99 -359.53,-1880.50" />
    <edge id="Route.73" from="245" to="498" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-30.93,-1644.99 -113.93,-1696.91 -186.69,-1741.42" />
    <edge id="-Route.73" from="498" to="245" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-186.69,-1741.42 -113.93,-1696.91 -30.93,-1644.99" />
    <edge id="TW.116" from="245" to="700" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-30.93,-1644.99 -58.21,-1598.62" />
    <edge id="-TW.116" from="700" to="245" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-58.21,-1598.62 -30.93,-1644.99" />
    <edge id="Route.74" from="245" to="750" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-30.93,-1644.99 46.39,-1596.77" />
    <edge id="-Route.74" from="750" to="245" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="46.39,-1596.77 -30.93,-1644.99" />
    <edge id="Route.75" from="246" to="249" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="67.99,-1585.64 115.74,-1659.82" />
    <edge id="-Route.75" from="249" to="246" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="115.74,-1659.82 67.99,-1585.64" />
    <edge id="-Route.76" from="496" to="246" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="122.56,-1548.55 67.99,-1585.64" />
    <edge id="Route.77" from="246" to="750" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="67.99,-1585.64 46.39,-1596.77" />
    <edge id="-Route.77" from="750" to="246" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="46.39,-1596.77 67.99,-1585.64" />
    <edge id="Route.78" from="247" to="253" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1012.68,-997.65 1058.16,-1073.67" />
    <edge id="-Route.78" from="253" to="247" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1058.16,-1073.67 1012.68,-997.65" />
    <edge id="-Route.79" from="254" to="247" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1132.02,-923.44 1012.68,-997.65" />
    <edge id="Route.80" from="247" to="489" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1012.68,-997.65 889.91,-1071.85" />
    <edge id="TW.117" from="247" to="386" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1012.68,-997.65 1021.76,-967.97 1054.73,-940.15" />
    <edge id="-TW.117" from="386" to="247" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1054.73,-940.15 1021.76,-967.97 1012.68,-997.65" />
    <edge id="TW.118" from="248" to="731" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-327.69,-1930.58 -387.96,-1937.99" />
    <edge id="-TW.118" from="731" to="248" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-387.96,-1937.99 -327.69,-1930.58" />
    <edge id="Route.81" from="248" to="249" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-327.69,-1930.58 -217.40,-1869.38 115.74,-1659.82" />
    <edge id="Route.82" from="249" to="250" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="115.74,-1659.82 341.99,-1518.87" />
    <edge id="Route.83" from="249" to="hp27" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="115.74,-1659.82 42.77,-1842.43" />
    <edge id="-Route.83" from="263" to="hp27" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-13.91,-1984.27 42.77,-1842.43" />
    <edge id="Route.84" from="250" to="492" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="341.99,-1518.87 654.62,-1324.11" />
    <edge id="Route.85" from="250" to="494" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="341.99,-1518.87 294.23,-1444.69" />
    <edge id="-Route.85" from="494" to="250" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="294.23,-1444.69 341.99,-1518.87" />
    <edge id="Route.86" from="251" to="253" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="941.08,-1146.02 1058.16,-1073.67" />
    <edge id="-Route.87" from="381" to="251" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="859.24,-1197.97 941.08,-1146.02" />
    <edge id="Route.88" from="251" to="489" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="941.08,-1146.02 889.91,-1071.85" />
    <edge id="-Route.88" from="489" to="251" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="889.91,-1071.85 941.08,-1146.02" />
    <edge id="Route.89" from="251" to="hp29" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="941.08,-1146.02 995.67,-1223.91 1013.94,-1232.84" />
    <edge id="-Route.89" from="252" to="hp29" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1052.52,-1251.71 1013.94,-1232.84" />
    <edge id="Route.90" from="252" to="262" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1052.52,-1251.71 1037.74,-1279.53 1006.60,-1343.71" />
    <edge id="-Route.90" from="262" to="252" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1006.60,-1343.71 1037.74,-1279.53 1052.52,-1251.71" />
    <edge id="Route.91" from="252" to="hp28" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1052.52,-1251.71 1083.02,-1189.48" />
    <edge id="-Route.91" from="253" to="hp28" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1058.16,-1073.67 1096.83,-1136.72 1093.43,-1168.25 1083.02,-1189.48" />
    <edge id="Route.92" from="253" to="255" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1058.16,-1073.67 1126.36,-1029.15 1172.97,-1001.32" />
    <edge id="Route.93" from="254" to="255" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1132.02,-923.44 1172.97,-1001.32" />
    <edge id="-Route.93" from="255" to="254" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1172.97,-1001.32 1132.02,-923.44" />
    <edge id="Route.94" from="254" to="386" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1132.02,-923.44 1054.73,-940.15" />
    <edge id="-Route.94" from="386" to="254" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1054.73,-940.15 1132.02,-923.44" />
    <edge id="-Route.95" from="480" to="254" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1126.30,-765.80 1132.02,-923.44" />
    <edge id="-Route.96" from="727" to="254" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1185.45,-921.57 1132.02,-923.44" />
    <edge id="Route.97" from="255" to="257" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1172.97,-1001.32 1241.16,-936.39" />
    <edge id="Route.98" from="255" to="hp30" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1172.97,-1001.32 1224.30,-1100.80" />
    <edge id="-Route.98" from="258" to="hp30" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1267.72,-1179.81 1233.25,-1118.14 1224.30,-1100.80" />
    <edge id="-Route.99" from="257" to="256" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1241.16,-936.39 1220.69,-899.31" />
    <edge id="Route.100" from="256" to="727" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1220.69,-899.31 1185.45,-921.57" />
    <edge id="Route.101" from="256" to="931" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1220.69,-899.31 1219.52,-769.49" />
    <edge id="TW.119" from="257" to="727" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1241.16,-936.39 1185.45,-921.57" />
    <edge id="Route.102" from="257" to="hp31" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1241.16,-936.39 1299.29,-1053.73" />
    <edge id="-Route.102" from="thr24" to="hp31" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1324.33,-1144.28 1312.82,-1081.03 1299.29,-1053.73" />
    <edge id="Route.103" from="259" to="hp6" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1399.01,-1198.40 1436.76,-1183.00 1487.55,-1227.26" />
    <edge id="-Route.103" from="271" to="hp32" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1815.56,-1513.07 1747.70,-1453.94" />
    <edge id="Route.104" from="259" to="hp7" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1399.01,-1198.40 1356.90,-1177.87" />
    <edge id="-Route.104" from="thr24" to="hp33" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1324.33,-1144.28 1340.51,-1161.21" />
    <edge id="TW.120" from="261" to="hp18" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="505.00,-1658.56 522.77,-1598.60 562.28,-1516.34" />
    <edge id="-TW.120" from="492" to="hp18" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="654.62,-1324.11 562.28,-1516.34" />
    <edge id="Route.105" from="264" to="hp8" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1354.50,-2004.99 1381.29,-2028.69 1440.63,-2077.69" />
    <edge id="-Route.105" from="265" to="hp8" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1551.89,-2169.58 1440.63,-2077.69" />
    <edge id="Route.106" from="265" to="270" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1551.89,-2169.58 1713.30,-1991.49 1775.81,-1921.00 1934.93,-1744.76 1998.57,-1674.26 1954.21,-1635.33" />
    <edge id="-Route.106" from="270" to="265" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1954.21,-1635.33 1998.57,-1674.26 1934.93,-1744.76 1775.81,-1921.00 1713.30,-1991.49 1551.89,-2169.58" />
    <edge id="TW.121" from="265" to="hp46" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1551.89,-2169.58 1529.28,-2596.14 1507.69,-2648.07 1462.21,-2666.63 1440.60,-2662.93 1408.76,-2661.08 1408.44,-2661.06" />
    <edge id="-TW.121" from="301" to="hp46" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1318.59,-2655.90 1349.63,-2657.39 1408.44,-2661.06" />
    <edge id="Route.107" from="270" to="hp34" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1954.21,-1635.33 1883.06,-1572.59" />
    <edge id="-Route.107" from="271" to="hp34" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1815.56,-1513.07 1883.06,-1572.59" />
    <edge id="Route.108" from="270" to="440" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1954.21,-1635.33 1998.53,-1581.53" />
    <edge id="-Route.108" from="440" to="270" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1998.53,-1581.53 1954.21,-1635.33" />
    <edge id="Route.109" from="272" to="273" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1224.05,-689.74 1237.65,-550.65" />
    <edge id="-TW.122" from="539" to="272" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1177.45,-726.84 1224.05,-689.74" />
    <edge id="-Route.110" from="931" to="272" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1219.52,-769.49 1224.05,-689.74" />
    <edge id="Route.111" from="273" to="564" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1237.65,-550.65 1187.63,-509.86" />
    <edge id="Route.112" from="273" to="929" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1237.65,-550.65 1236.49,-465.34" />
    <edge id="TW.123" from="274" to="921" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1242.17,-422.68 1197.82,-368.91" />
    <edge id="Route.113" from="274" to="925" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1242.17,-422.68 1243.29,-348.50" />
    <edge id="-Route.114" from="929" to="274" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1236.49,-465.34 1242.17,-422.68" />
    <edge id="Route.115" from="275" to="741" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1427.24,-686.78 1386.59,-635.92" />
    <edge id="-Route.115" from="741" to="275" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1386.59,-635.92 1427.24,-686.78" />
    <edge id="TW.124" from="277" to="645" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1629.68,-135.11 1651.28,-153.65" />
    <edge id="-TW.124" from="645" to="277" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1651.28,-153.65 1629.68,-135.11" />
    <edge id="Route.116" from="277" to="646" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1629.68,-135.11 1662.64,-131.39" />
    <edge id="-Route.116" from="646" to="277" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1662.64,-131.39 1629.68,-135.11" />
    <edge id="Route.117" from="277" to="916" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1629.68,-135.11 1547.85,-136.99" />
    <edge id="-Route.117" from="916" to="277" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1547.85,-136.99 1629.68,-135.11" />
    <edge id="TW.125" from="278" to="279" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1247.81,-265.04 1280.76,-227.94" />
    <edge id="-TW.125" from="279" to="278" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1280.76,-227.94 1247.81,-265.04" />
    <edge id="TW.126" from="278" to="912" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1247.81,-265.04 1252.34,-181.59" />
    <edge id="TW.127" from="278" to="919" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1247.81,-265.04 1203.47,-224.25" />
    <edge id="-TW.127" from="919" to="278" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1203.47,-224.25 1247.81,-265.04" />
    <edge id="-Route.118" from="925" to="278" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1243.29,-348.50 1247.81,-265.04" />
    <edge id="TW.128" from="279" to="913" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1280.76,-227.94 1342.14,-200.11" />
    <edge id="-TW.128" from="913" to="279" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1342.14,-200.11 1280.76,-227.94" />
    <edge id="TW.129" from="279" to="919" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1280.76,-227.94 1203.47,-224.25" />
    <edge id="-TW.129" from="919" to="279" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1203.47,-224.25 1280.76,-227.94" />
    <edge id="Route.119" from="280" to="450" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1152.32,-226.12 1077.30,-218.72" />
    <edge id="-Route.119" from="450" to="280" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1077.30,-218.72 1152.32,-226.12" />
    <edge id="-Route.120" from="478" to="280" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1115.94,-176.06 1152.32,-226.12" />
    <edge id="Route.121" from="280" to="581" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1152.32,-226.12 1160.29,-265.07 1151.21,-324.41" />
    <edge id="TW.130" from="280" to="919" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1152.32,-226.12 1203.47,-224.25" />
    <edge id="-TW.130" from="919" to="280" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1203.47,-224.25 1152.32,-226.12" />
    <edge id="-TW.131" from="900" to="281" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1160.21,61.34 1149.97,109.55" />
    <edge id="Route.122" from="281" to="903" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1149.97,109.55 1235.21,115.14" />
    <edge id="-Route.122" from="903" to="281" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1235.21,115.14 1149.97,109.55" />
    <edge id="Route.123" from="281" to="905" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1149.97,109.55 1061.32,103.97" />
    <edge id="TW.132" from="281" to="hp35" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1149.97,109.55 1156.78,167.05 1194.05,219.44" />
    <edge id="Route.124" from="282" to="283" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="969.26,96.53 588.52,76.07" />
    <edge id="-Route.125" from="289" to="282" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="998.81,102.10 969.26,96.53" />
    <edge id="Route.126" from="282" to="476" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="969.26,96.53 946.55,-5.47" />
    <edge id="-Route.126" from="476" to="282" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="946.55,-5.47 969.26,96.53" />
    <edge id="Route.127" from="282" to="hp11" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="969.26,96.53 772.02,195.75" />
    <edge id="-Route.127" from="482" to="hp11" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="726.02,218.89 772.02,195.75" />
    <edge id="TW.133" from="283" to="284" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="588.52,76.07 591.94,-18.51" />
    <edge id="-TW.133" from="284" to="283" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="591.94,-18.51 588.52,76.07" />
    <edge id="Route.128" from="283" to="288" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="588.52,76.07 499.86,72.35" />
    <edge id="TW.134" from="283" to="764" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="588.52,76.07 583.96,124.29" />
    <edge id="-TW.134" from="764" to="283" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="583.96,124.29 588.52,76.07" />
    <edge id="-TW.135" from="285" to="284" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="436.22,-24.09 591.94,-18.51" />
    <edge id="Route.129" from="284" to="419" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="591.94,-18.51 556.71,-63.02" />
    <edge id="-Route.129" from="419" to="284" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="556.71,-63.02 591.94,-18.51" />
    <edge id="Route.130" from="284" to="476" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="591.94,-18.51 904.49,1.94 946.55,-5.47" />
    <edge id="-Route.131" from="286" to="285" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="382.80,-25.95 436.22,-24.09" />
    <edge id="Route.132" from="285" to="288" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="436.22,-24.09 499.86,72.35" />
    <edge id="-Route.132" from="288" to="285" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="499.86,72.35 436.22,-24.09" />
    <edge id="TW.136" from="285" to="811" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="436.22,-24.09 394.17,3.72" />
    <edge id="-TW.136" from="811" to="285" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="394.17,3.72 436.22,-24.09" />
    <edge id="TW.137" from="286" to="427" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="382.80,-25.95 422.59,-89.00" />
    <edge id="-TW.137" from="427" to="286" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="422.59,-89.00 382.80,-25.95" />
    <edge id="TW.138" from="286" to="583" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="382.80,-25.95 349.85,-89.01" />
    <edge id="-TW.138" from="583" to="286" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="349.85,-89.01 382.80,-25.95" />
    <edge id="-Route.133" from="588" to="286" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="241.87,-33.38 382.80,-25.95" />
    <edge id="TW.139" from="286" to="811" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="382.80,-25.95 394.17,3.72" />
    <edge id="-TW.139" from="811" to="286" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="394.17,3.72 382.80,-25.95" />
    <edge id="-Route.134" from="288" to="287" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="499.86,72.35 306.65,59.36" />
    <edge id="Route.135" from="287" to="310" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="306.65,59.36 161.17,51.93" />
    <edge id="TW.140" from="287" to="811" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="306.65,59.36 394.17,3.72" />
    <edge id="-TW.140" from="811" to="287" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="394.17,3.72 306.65,59.36" />
    <edge id="Route.136" from="288" to="764" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="499.86,72.35 583.96,124.29" />
    <edge id="-Route.136" from="764" to="288" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="583.96,124.29 499.86,72.35" />
    <edge id="-Route.137" from="905" to="289" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1061.32,103.97 998.81,102.10" />
    <edge id="-TW.141" from="579" to="289" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1099.95,155.91 1051.09,126.22 998.81,102.10" />
    <edge id="Route.138" from="290" to="579" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1197.68,224.55 1099.95,155.91" />
    <edge id="Route.139" from="290" to="293" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1197.68,224.55 1262.45,265.36 1280.68,314.44" />
    <edge id="-Route.139" from="293" to="290" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1280.68,314.44 1262.45,265.36 1197.68,224.55" />
    <edge id="Route.140" from="291" to="482" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="614.70,277.06 726.02,218.89" />
    <edge id="-Route.140" from="482" to="291" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="726.02,218.89 614.70,277.06" />
    <edge id="Route.141" from="292" to="hp12" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="827.08,288.98 776.55,253.94" />
    <edge id="-Route.141" from="482" to="hp12" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="726.02,218.89 776.55,253.94" />
    <edge id="Route.142" from="293" to="hp13" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1280.68,314.44 1286.94,404.93" />
    <edge id="-Route.142" from="911" to="hp36" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1504.24,708.64 1431.66,712.36 1413.58,699.23" />
    <edge id="Route.143" from="296" to="646" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2517.35,-71.69 1978.61,-109.02 1662.64,-131.39" />
    <edge id="-Route.143" from="646" to="296" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1662.64,-131.39 1978.61,-109.02 2517.35,-71.69" />
    <edge id="Route.144" from="296" to="hp37" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2517.35,-71.69 2615.04,24.80 2647.96,102.71 2649.08,147.22 2642.13,300.72" />
    <edge id="-Route.144" from="505" to="hp37" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2630.86,390.23 2641.02,325.25 2642.13,300.72" />
    <edge id="Route.145" from="296" to="hp38" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2517.35,-71.69 2569.64,-80.93 2785.31,-270.10" />
    <edge id="-Route.145" from="298" to="hp38" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2852.97,-329.44 2785.31,-270.10" />
    <edge id="Route.146" from="298" to="hp14" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2852.97,-329.44 2921.61,-387.68" />
    <edge id="-Route.146" from="299" to="hp14" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2990.40,-446.04 2921.61,-387.68" />
    <edge id="TW.142" from="299" to="435" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2990.40,-446.04 2859.77,-598.19 2718.90,-755.91 2676.87,-806.01 2629.15,-859.81 2343.98,-1186.36" />
    <edge id="-TW.142" from="435" to="299" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2343.98,-1186.36 2629.15,-859.81 2676.87,-806.01 2718.90,-755.91 2859.77,-598.19 2990.40,-446.04" />
    <edge id="TW.143" from="299" to="663" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2990.40,-446.04 3017.66,-414.50" />
    <edge id="-TW.143" from="663" to="299" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3017.66,-414.50 2990.40,-446.04" />
    <edge id="TW.144" from="299" to="671" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2990.40,-446.04 3048.40,-492.37" />
    <edge id="-TW.144" from="671" to="299" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3048.40,-492.37 2990.40,-446.04" />
    <edge id="TW.145" from="300" to="hp19" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3052.04,-102.32 3080.00,-125.15 3120.95,-160.24" />
    <edge id="-TW.145" from="670" to="hp19" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3190.31,-219.66 3120.95,-160.24" />
    <edge id="-Route.147" from="303" to="302" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-15.00,-50.07 72.51,-42.65" />
    <edge id="Route.148" from="302" to="309" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="72.51,-42.65 72.51,48.22" />
    <edge id="-Route.148" from="309" to="302" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="72.51,48.22 72.51,-42.65" />
    <edge id="Route.149" from="302" to="428" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="72.51,-42.65 80.47,-129.82" />
    <edge id="-Route.149" from="428" to="302" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="80.47,-129.82 72.51,-42.65" />
    <edge id="Route.150" from="302" to="587" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="72.51,-42.65 112.30,-40.80" />
    <edge id="-Route.151" from="304" to="303" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-254.83,-63.05 -15.00,-50.07" />
    <edge id="Route.152" from="303" to="308" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-15.00,-50.07 -18.41,40.80" />
    <edge id="-Route.152" from="308" to="303" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-18.41,40.80 -15.00,-50.07" />
    <edge id="-Route.153" from="305" to="304" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-773.12,-94.52 -254.83,-63.05" />
    <edge id="Route.154" from="304" to="307" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-254.83,-63.05 -254.82,29.68" />
    <edge id="-Route.154" from="307" to="304" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-254.82,29.68 -254.83,-63.05" />
    <edge id="Route.155" from="304" to="597" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-254.83,-63.05 -245.74,-152.07" />
    <edge id="-Route.155" from="597" to="304" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-245.74,-152.07 -254.83,-63.05" />
    <edge id="Route.156" from="305" to="306" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-773.12,-94.52 -777.65,-1.79" />
    <edge id="-Route.156" from="306" to="305" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-777.65,-1.79 -773.12,-94.52" />
    <edge id="TW.146" from="305" to="798" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-773.12,-94.52 -834.51,-152.00" />
    <edge id="-TW.146" from="798" to="305" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-834.51,-152.00 -773.12,-94.52" />
    <edge id="-Route.157" from="799" to="305" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-887.92,-98.21 -773.12,-94.52" />
    <edge id="-Route.158" from="307" to="306" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-254.82,29.68 -777.65,-1.79" />
    <edge id="Route.159" from="306" to="hp39" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-777.65,-1.79 -783.62,108.43" />
    <edge id="-Route.159" from="474" to="hp39" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-772.80,199.18 -785.59,144.72 -783.62,108.43" />
    <edge id="Route.160" from="306" to="852" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-777.65,-1.79 -985.65,-9.17" />
    <edge id="-Route.161" from="308" to="307" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-18.41,40.80 -254.82,29.68" />
    <edge id="-Route.162" from="309" to="308" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="72.51,48.22 -18.41,40.80" />
    <edge id="TW.147" from="308" to="311" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-18.41,40.80 130.48,139.09" />
    <edge id="-TW.147" from="311" to="308" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="130.48,139.09 -18.41,40.80" />
    <edge id="-Route.163" from="310" to="309" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="161.17,51.93 72.51,48.22" />
    <edge id="TW.148" from="310" to="311" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="161.17,51.93 131.61,94.58 130.48,139.09" />
    <edge id="-TW.148" from="311" to="310" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="130.48,139.09 131.61,94.58 161.17,51.93" />
    <edge id="TW.149" from="311" to="hp47" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="130.48,139.09 164.36,161.64" />
    <edge id="-TW.149" from="312" to="hp47" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="312.29,260.09 164.36,161.64" />
    <edge id="Route.164" from="313" to="hp15" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-880.98,-2528.51 -923.60,-2462.76 -929.75,-2452.86" />
    <edge id="-Route.164" from="503" to="hp15" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1000.90,-2338.49 -929.75,-2452.86" />
    <edge id="S_TW.37" from="314" to="315" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1081.64,-2358.87 -1095.28,-2366.29" />
    <edge id="-S_TW.37" from="315" to="314" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1095.28,-2366.29 -1081.64,-2358.87" />
    <edge id="TW.150" from="314" to="316" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1081.64,-2358.87 -1024.78,-2332.92" />
    <edge id="-TW.150" from="316" to="314" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1024.78,-2332.92 -1081.64,-2358.87" />
    <edge id="Route.165" from="314" to="503" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1081.64,-2358.87 -1000.90,-2338.49" />
    <edge id="-Route.165" from="503" to="314" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1000.90,-2338.49 -1081.64,-2358.87" />
    <edge id="S_TW.38" from="314" to="616" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1081.64,-2358.87 -1065.72,-2392.26" />
    <edge id="-S_TW.38" from="616" to="314" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1065.72,-2392.26 -1081.64,-2358.87" />
    <edge id="Route.166" from="316" to="317" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1024.78,-2332.92 -961.09,-2290.28" />
    <edge id="-Route.166" from="317" to="316" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-961.09,-2290.28 -1024.78,-2332.92" />
    <edge id="S_TW.39" from="316" to="617" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1024.78,-2332.92 -1066.85,-2355.17" />
    <edge id="-S_TW.39" from="617" to="316" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1066.85,-2355.17 -1024.78,-2332.92" />
    <edge id="Route.167" from="317" to="318" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-961.09,-2290.28 -900.81,-2255.05" />
    <edge id="-Route.167" from="318" to="317" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-900.81,-2255.05 -961.09,-2290.28" />
    <edge id="TW.151" from="317" to="503" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-961.09,-2290.28 -1000.90,-2338.49" />
    <edge id="-TW.151" from="503" to="317" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1000.90,-2338.49 -961.09,-2290.28" />
    <edge id="S_TW.40" from="317" to="618" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-961.09,-2290.28 -1015.68,-2321.79" />
    <edge id="-S_TW.40" from="618" to="317" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1015.68,-2321.79 -961.09,-2290.28" />
    <edge id="Route.168" from="318" to="319" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-900.81,-2255.05 -835.99,-2219.83" />
    <edge id="-Route.168" from="319" to="318" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-835.99,-2219.83 -900.81,-2255.05" />
    <edge id="S_TW.41" from="318" to="619" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-900.81,-2255.05 -946.30,-2275.44" />
    <edge id="-S_TW.41" from="619" to="318" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-946.30,-2275.44 -900.81,-2255.05" />
    <edge id="Route.169" from="319" to="320" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-835.99,-2219.83 -767.76,-2177.18" />
    <edge id="-Route.169" from="320" to="319" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-767.76,-2177.18 -835.99,-2219.83" />
    <edge id="S_TW.42" from="319" to="620" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-835.99,-2219.83 -886.03,-2243.93" />
    <edge id="-S_TW.42" from="620" to="319" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-886.03,-2243.93 -835.99,-2219.83" />
    <edge id="Route.170" from="320" to="321" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-767.76,-2177.18 -706.35,-2140.10" />
    <edge id="-Route.170" from="321" to="320" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-706.35,-2140.10 -767.76,-2177.18" />
    <edge id="S_TW.43" from="320" to="621" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-767.76,-2177.18 -817.80,-2208.70" />
    <edge id="-S_TW.43" from="621" to="320" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-817.80,-2208.70 -767.76,-2177.18" />
    <edge id="Route.171" from="321" to="322" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-706.35,-2140.10 -638.12,-2101.17" />
    <edge id="-Route.171" from="322" to="321" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-638.12,-2101.17 -706.35,-2140.10" />
    <edge id="S_TW.44" from="321" to="622" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-706.35,-2140.10 -749.57,-2164.21" />
    <edge id="-S_TW.44" from="622" to="321" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-749.57,-2164.21 -706.35,-2140.10" />
    <edge id="Route.172" from="322" to="323" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-638.12,-2101.17 -567.62,-2062.23" />
    <edge id="-Route.172" from="323" to="322" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-567.62,-2062.23 -638.12,-2101.17" />
    <edge id="S_TW.45" from="322" to="623" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-638.12,-2101.17 -681.34,-2127.12" />
    <edge id="-S_TW.45" from="623" to="322" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-681.34,-2127.12 -638.12,-2101.17" />
    <edge id="Route.173" from="323" to="324" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-567.62,-2062.23 -519.86,-2023.29" />
    <edge id="-Route.173" from="324" to="323" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-519.86,-2023.29 -567.62,-2062.23" />
    <edge id="S_TW.46" from="323" to="624" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-567.62,-2062.23 -617.65,-2090.04" />
    <edge id="-S_TW.46" from="624" to="323" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-617.65,-2090.04 -567.62,-2062.23" />
    <edge id="Route.174" from="324" to="325" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-519.86,-2023.29 -436.85,-1967.66" />
    <edge id="-Route.174" from="325" to="324" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-436.85,-1967.66 -519.86,-2023.29" />
    <edge id="S_TW.47" from="324" to="625" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-519.86,-2023.29 -558.52,-2054.81" />
    <edge id="-S_TW.47" from="625" to="324" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-558.52,-2054.81 -519.86,-2023.29" />
    <edge id="TW.152" from="325" to="731" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-436.85,-1967.66 -387.96,-1937.99" />
    <edge id="-TW.152" from="731" to="325" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-387.96,-1937.99 -436.85,-1967.66" />
    <edge id="Route.175" from="326" to="327" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-244.67,-1646.84 -284.47,-1583.78" />
    <edge id="-Route.175" from="327" to="326" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-284.47,-1583.78 -244.67,-1646.84" />
    <edge id="-TW.153" from="330" to="326" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-234.44,-1639.42 -244.67,-1646.84" />
    <edge id="S_TW.48" from="326" to="508" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-244.67,-1646.84 -270.82,-1607.89" />
    <edge id="-S_TW.48" from="508" to="326" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-270.82,-1607.89 -244.67,-1646.84" />
    <edge id="Route.176" from="326" to="699" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-244.67,-1646.84 -213.98,-1696.91" />
    <edge id="-Route.176" from="699" to="326" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-213.98,-1696.91 -244.67,-1646.84" />
    <edge id="Route.177" from="327" to="328" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-284.47,-1583.78 -321.98,-1522.58" />
    <edge id="-Route.177" from="328" to="327" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-321.98,-1522.58 -284.47,-1583.78" />
    <edge id="S_TW.49" from="327" to="507" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-284.47,-1583.78 -294.70,-1565.23" />
    <edge id="-S_TW.49" from="507" to="327" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-294.70,-1565.23 -284.47,-1583.78" />
    <edge id="S_TW.50" from="328" to="506" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-321.98,-1522.58 -295.83,-1505.89" />
    <edge id="-S_TW.50" from="506" to="328" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-295.83,-1505.89 -321.98,-1522.58" />
    <edge id="TW.154" from="329" to="507" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-292.42,-1561.53 -294.70,-1565.23" />
    <edge id="Route.178" from="331" to="332" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-271.95,-1468.80 -258.31,-1489.20" />
    <edge id="-Route.178" from="332" to="331" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-258.31,-1489.20 -271.95,-1468.80" />
    <edge id="Route.179" from="332" to="511" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-258.31,-1489.20 -236.71,-1528.15" />
    <edge id="-Route.179" from="511" to="332" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-236.71,-1528.15 -258.31,-1489.20" />
    <edge id="Route.180" from="333" to="334" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-231.03,-1535.56 -216.25,-1561.53" />
    <edge id="-Route.180" from="334" to="333" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-216.25,-1561.53 -231.03,-1535.56" />
    <edge id="Route.181" from="333" to="511" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-231.03,-1535.56 -236.71,-1528.15" />
    <edge id="-Route.181" from="511" to="333" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-236.71,-1528.15 -231.03,-1535.56" />
    <edge id="Route.182" from="334" to="335" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-216.25,-1561.53 -193.51,-1596.77" />
    <edge id="-Route.182" from="335" to="334" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-193.51,-1596.77 -216.25,-1561.53" />
    <edge id="Route.183" from="335" to="510" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-193.51,-1596.77 -184.41,-1611.60" />
    <edge id="-Route.183" from="510" to="335" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-184.41,-1611.60 -193.51,-1596.77" />
    <edge id="Route.184" from="336" to="510" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-175.32,-1626.44 -184.41,-1611.60" />
    <edge id="-Route.184" from="510" to="336" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-184.41,-1611.60 -175.32,-1626.44" />
    <edge id="TW.155" from="336" to="698" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-175.32,-1626.44 -161.68,-1646.84 -154.86,-1659.82" />
    <edge id="-TW.155" from="698" to="336" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-154.86,-1659.82 -161.68,-1646.84 -175.32,-1626.44" />
    <edge id="Route.185" from="337" to="338" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-182.13,-1413.17 -169.63,-1431.71" />
    <edge id="-Route.185" from="338" to="337" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-169.63,-1431.71 -182.13,-1413.17" />
    <edge id="Route.186" from="338" to="339" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-169.63,-1431.71 -141.21,-1468.80" />
    <edge id="-Route.186" from="339" to="338" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-141.21,-1468.80 -169.63,-1431.71" />
    <edge id="Route.187" from="339" to="340" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-141.21,-1468.80 -123.02,-1498.48" />
    <edge id="-Route.187" from="340" to="339" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-123.02,-1498.48 -141.21,-1468.80" />
    <edge id="Route.188" from="340" to="341" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-123.02,-1498.48 -99.14,-1531.86" />
    <edge id="-Route.188" from="341" to="340" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-99.14,-1531.86 -123.02,-1498.48" />
    <edge id="Route.189" from="341" to="342" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-99.14,-1531.86 -78.68,-1568.95" />
    <edge id="-Route.189" from="342" to="341" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-78.68,-1568.95 -99.14,-1531.86" />
    <edge id="TW.156" from="342" to="700" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-78.68,-1568.95 -58.21,-1598.62" />
    <edge id="-TW.156" from="700" to="342" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-58.21,-1598.62 -78.68,-1568.95" />
    <edge id="Route.190" from="343" to="344" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-91.18,-1389.06 -71.85,-1424.30" />
    <edge id="-Route.190" from="344" to="343" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-71.85,-1424.30 -91.18,-1389.06" />
    <edge id="Route.191" from="344" to="345" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-71.85,-1424.30 -47.98,-1455.82" />
    <edge id="-Route.191" from="345" to="344" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-47.98,-1455.82 -71.85,-1424.30" />
    <edge id="Route.192" from="345" to="346" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-47.98,-1455.82 -24.10,-1487.35" />
    <edge id="-Route.192" from="346" to="345" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-24.10,-1487.35 -47.98,-1455.82" />
    <edge id="Route.193" from="346" to="347" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-24.10,-1487.35 0.91,-1524.44" />
    <edge id="-Route.193" from="347" to="346" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="0.91,-1524.44 -24.10,-1487.35" />
    <edge id="TW.157" from="347" to="701" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="0.91,-1524.44 20.24,-1552.26" />
    <edge id="-TW.157" from="701" to="347" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="20.24,-1552.26 0.91,-1524.44" />
    <edge id="Route.194" from="348" to="349" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-7.05,-1348.26 13.42,-1381.64" />
    <edge id="-Route.194" from="349" to="348" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="13.42,-1381.64 -7.05,-1348.26" />
    <edge id="Route.195" from="349" to="350" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="13.42,-1381.64 36.15,-1420.59" />
    <edge id="-Route.195" from="350" to="349" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="36.15,-1420.59 13.42,-1381.64" />
    <edge id="Route.196" from="350" to="351" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="36.15,-1420.59 54.34,-1452.12" />
    <edge id="-Route.196" from="351" to="350" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="54.34,-1452.12 36.15,-1420.59" />
    <edge id="Route.197" from="351" to="352" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="54.34,-1452.12 78.22,-1491.06" />
    <edge id="-Route.197" from="352" to="351" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.22,-1491.06 54.34,-1452.12" />
    <edge id="TW.158" from="352" to="702" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="78.22,-1491.06 94.14,-1507.75" />
    <edge id="-TW.158" from="702" to="352" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="94.14,-1507.75 78.22,-1491.06" />
    <edge id="Route.198" from="353" to="354" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="66.85,-1301.90 85.04,-1331.57" />
    <edge id="-Route.198" from="354" to="353" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="85.04,-1331.57 66.85,-1301.90" />
    <edge id="S_TW.51" from="353" to="515" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="66.85,-1301.90 54.34,-1285.21" />
    <edge id="-S_TW.51" from="515" to="353" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="54.34,-1285.21 66.85,-1301.90" />
    <edge id="Route.199" from="354" to="355" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="85.04,-1331.57 107.78,-1368.66" />
    <edge id="-Route.199" from="355" to="354" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="107.78,-1368.66 85.04,-1331.57" />
    <edge id="S_TW.52" from="354" to="516" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="85.04,-1331.57 71.40,-1309.31" />
    <edge id="-S_TW.52" from="516" to="354" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="71.40,-1309.31 85.04,-1331.57" />
    <edge id="Route.200" from="355" to="356" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="107.78,-1368.66 130.52,-1402.04" />
    <edge id="-Route.200" from="356" to="355" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="130.52,-1402.04 107.78,-1368.66" />
    <edge id="S_TW.53" from="355" to="517" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="107.78,-1368.66 95.27,-1348.26" />
    <edge id="-S_TW.53" from="517" to="355" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="95.27,-1348.26 107.78,-1368.66" />
    <edge id="Route.201" from="356" to="357" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="130.52,-1402.04 157.80,-1442.84" />
    <edge id="-Route.201" from="357" to="356" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="157.80,-1442.84 130.52,-1402.04" />
    <edge id="S_TW.54" from="356" to="518" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="130.52,-1402.04 115.74,-1379.79" />
    <edge id="-S_TW.54" from="518" to="356" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="115.74,-1379.79 130.52,-1402.04" />
    <edge id="TW.159" from="357" to="495" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="157.80,-1442.84 198.74,-1502.18" />
    <edge id="-TW.159" from="495" to="357" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="198.74,-1502.18 157.80,-1442.84" />
    <edge id="S_TW.55" from="357" to="519" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="157.80,-1442.84 140.75,-1418.73" />
    <edge id="-S_TW.55" from="519" to="357" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="140.75,-1418.73 157.80,-1442.84" />
    <edge id="Route.202" from="358" to="359" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="169.17,-1242.55 196.45,-1285.20" />
    <edge id="-Route.202" from="359" to="358" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="196.45,-1285.20 169.17,-1242.55" />
    <edge id="S_TW.56" from="358" to="512" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="169.17,-1242.55 141.88,-1238.84" />
    <edge id="-S_TW.56" from="512" to="358" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="141.88,-1238.84 169.17,-1242.55" />
    <edge id="Route.203" from="359" to="360" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="196.45,-1285.20 226.01,-1333.42" />
    <edge id="-Route.203" from="360" to="359" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="226.01,-1333.42 196.45,-1285.20" />
    <edge id="S_TW.57" from="359" to="513" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="196.45,-1285.20 175.99,-1262.95" />
    <edge id="-S_TW.57" from="513" to="359" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="175.99,-1262.95 196.45,-1285.20" />
    <edge id="Route.204" from="360" to="361" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="226.01,-1333.42 256.71,-1383.49" />
    <edge id="-Route.204" from="361" to="360" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="256.71,-1383.49 226.01,-1333.42" />
    <edge id="S_TW.58" from="360" to="514" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="226.01,-1333.42 197.59,-1298.18" />
    <edge id="-S_TW.58" from="514" to="360" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="197.59,-1298.18 226.01,-1333.42" />
    <edge id="TW.160" from="361" to="494" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="256.71,-1383.49 294.23,-1444.69" />
    <edge id="-TW.160" from="494" to="361" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="294.23,-1444.69 256.71,-1383.49" />
    <edge id="S_TW.59" from="361" to="520" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="256.71,-1383.49 231.70,-1350.11" />
    <edge id="-S_TW.59" from="520" to="361" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="231.70,-1350.11 256.71,-1383.49" />
    <edge id="Route.205" from="362" to="363" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="369.24,-1057.08 386.30,-1090.46" />
    <edge id="-Route.205" from="363" to="362" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="386.30,-1090.46 369.24,-1057.08" />
    <edge id="S_TW.60" from="362" to="522" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="369.24,-1057.08 368.10,-1045.95" />
    <edge id="-S_TW.60" from="522" to="362" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="368.10,-1045.95 369.24,-1057.08" />
    <edge id="Route.206" from="363" to="364" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="386.30,-1090.46 409.04,-1134.97" />
    <edge id="-Route.206" from="364" to="363" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="409.04,-1134.97 386.30,-1090.46" />
    <edge id="S_TW.61" from="363" to="523" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="386.30,-1090.46 423.81,-1079.33" />
    <edge id="-S_TW.61" from="523" to="363" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="423.81,-1079.33 386.30,-1090.46" />
    <edge id="Route.207" from="364" to="365" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="409.04,-1134.97 429.50,-1172.06" />
    <edge id="-Route.207" from="365" to="364" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="429.50,-1172.06 409.04,-1134.97" />
    <edge id="S_TW.62" from="364" to="524" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="409.04,-1134.97 418.13,-1107.15" />
    <edge id="-S_TW.62" from="524" to="364" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="418.13,-1107.15 409.04,-1134.97" />
    <edge id="Route.208" from="365" to="366" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="429.50,-1172.06 457.93,-1216.57" />
    <edge id="-Route.208" from="366" to="365" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="457.93,-1216.57 429.50,-1172.06" />
    <edge id="S_TW.63" from="365" to="525" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="429.50,-1172.06 407.90,-1133.12" />
    <edge id="-S_TW.63" from="525" to="365" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="407.90,-1133.12 429.50,-1172.06" />
    <edge id="Route.209" from="366" to="367" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="457.93,-1216.57 479.53,-1255.51" />
    <edge id="-Route.209" from="367" to="366" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="479.53,-1255.51 457.93,-1216.57" />
    <edge id="S_TW.64" from="366" to="526" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="457.93,-1216.57 437.46,-1181.33" />
    <edge id="-S_TW.64" from="526" to="366" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="437.46,-1181.33 457.93,-1216.57" />
    <edge id="S_TW.65" from="367" to="527" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="479.53,-1255.51 465.89,-1229.55" />
    <edge id="-S_TW.65" from="527" to="367" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="465.89,-1229.55 479.53,-1255.51" />
    <edge id="TW.161" from="367" to="521" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="479.53,-1255.51 494.32,-1277.76 520.47,-1301.87" />
    <edge id="-TW.161" from="521" to="367" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="520.47,-1301.87 494.32,-1277.76 479.53,-1255.51" />
    <edge id="Route.210" from="369" to="370" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="378.33,-981.04 391.97,-1003.30" />
    <edge id="-Route.210" from="370" to="369" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="391.97,-1003.30 378.33,-981.04" />
    <edge id="S_TW.66" from="369" to="532" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="378.33,-981.04 351.05,-995.88" />
    <edge id="-S_TW.66" from="532" to="369" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="351.05,-995.88 378.33,-981.04" />
    <edge id="Route.211" from="370" to="371" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="391.97,-1003.30 412.44,-1038.53" />
    <edge id="-Route.211" from="371" to="370" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="412.44,-1038.53 391.97,-1003.30" />
    <edge id="S_TW.67" from="370" to="533" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="391.97,-1003.30 379.47,-982.90" />
    <edge id="-S_TW.67" from="533" to="370" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="379.47,-982.90 391.97,-1003.30" />
    <edge id="Route.212" from="371" to="372" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="412.44,-1038.53 439.73,-1086.75" />
    <edge id="-Route.212" from="372" to="371" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="439.73,-1086.75 412.44,-1038.53" />
    <edge id="S_TW.68" from="371" to="534" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="412.44,-1038.53 391.97,-1005.15" />
    <edge id="-S_TW.68" from="534" to="371" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="391.97,-1005.15 412.44,-1038.53" />
    <edge id="Route.213" from="372" to="373" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="439.73,-1086.75 448.82,-1107.15" />
    <edge id="-Route.213" from="373" to="372" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="448.82,-1107.15 439.73,-1086.75" />
    <edge id="S_TW.69" from="372" to="535" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="439.73,-1086.75 409.03,-1032.97" />
    <edge id="-S_TW.69" from="535" to="372" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="409.03,-1032.97 439.73,-1086.75" />
    <edge id="Route.214" from="373" to="374" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="448.82,-1107.15 477.25,-1162.78" />
    <edge id="-Route.214" from="374" to="373" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="477.25,-1162.78 448.82,-1107.15" />
    <edge id="S_TW.70" from="373" to="536" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="448.82,-1107.15 439.73,-1090.46" />
    <edge id="-S_TW.70" from="536" to="373" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="439.73,-1090.46 448.82,-1107.15" />
    <edge id="S_TW.71" from="374" to="537" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="477.25,-1162.78 452.24,-1114.57" />
    <edge id="-S_TW.71" from="537" to="374" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="452.24,-1114.57 477.25,-1162.78" />
    <edge id="Route.215" from="374" to="707" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="477.25,-1162.78 498.86,-1201.73" />
    <edge id="-Route.215" from="707" to="374" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="498.86,-1201.73 477.25,-1162.78" />
    <edge id="S_Route.103" from="375" to="376" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="600.00,-875.31 612.50,-906.84" />
    <edge id="-S_Route.103" from="376" to="375" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="612.50,-906.84 600.00,-875.31" />
    <edge id="Route.216" from="375" to="382" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="600.00,-875.31 612.50,-830.80" />
    <edge id="-Route.216" from="382" to="375" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="612.50,-830.80 600.00,-875.31" />
    <edge id="S_Route.104" from="376" to="377" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="612.50,-906.84 639.79,-947.64" />
    <edge id="-S_Route.104" from="377" to="376" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="639.79,-947.64 612.50,-906.84" />
    <edge id="S_Route.105" from="377" to="378" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="639.79,-947.64 661.40,-966.18 703.46,-969.88" />
    <edge id="-S_Route.105" from="378" to="377" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="703.46,-969.88 661.40,-966.18 639.79,-947.64" />
    <edge id="S_TW.72" from="378" to="561" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="703.46,-969.88 733.02,-990.28" />
    <edge id="-S_TW.72" from="561" to="378" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="733.02,-990.28 703.46,-969.88" />
    <edge id="Route.217" from="379" to="380" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="779.64,-1064.45 811.48,-1121.94" />
    <edge id="-Route.217" from="380" to="379" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="811.48,-1121.94 779.64,-1064.45" />
    <edge id="S_TW.73" from="379" to="561" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="779.64,-1064.45 733.02,-990.28" />
    <edge id="-S_TW.73" from="561" to="379" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="733.02,-990.28 779.64,-1064.45" />
    <edge id="TW.162" from="380" to="381" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="811.48,-1121.94 859.24,-1197.97" />
    <edge id="-TW.162" from="381" to="380" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="859.24,-1197.97 811.48,-1121.94" />
    <edge id="-Route.218" from="489" to="380" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="889.91,-1071.85 811.48,-1121.94" />
    <edge id="Route.219" from="380" to="559" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="811.48,-1121.94 729.63,-1172.02" />
    <edge id="-Route.219" from="559" to="380" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="729.63,-1172.02 811.48,-1121.94" />
    <edge id="-Route.220" from="492" to="381" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="654.62,-1324.11 859.24,-1197.97" />
    <edge id="Route.221" from="382" to="383" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="612.50,-830.80 646.60,-815.96" />
    <edge id="-Route.221" from="383" to="382" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="646.60,-815.96 612.50,-830.80" />
    <edge id="Route.222" from="382" to="709" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="612.50,-830.80 609.08,-801.13" />
    <edge id="-Route.222" from="709" to="382" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="609.08,-801.13 612.50,-830.80" />
    <edge id="S_Route.106" from="383" to="384" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="646.60,-815.96 670.47,-827.09" />
    <edge id="-S_Route.106" from="384" to="383" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="670.47,-827.09 646.60,-815.96" />
    <edge id="S_TW.74" from="383" to="709" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="646.60,-815.96 609.08,-801.13" />
    <edge id="-S_TW.74" from="709" to="383" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="609.08,-801.13 646.60,-815.96" />
    <edge id="S_Route.107" from="384" to="385" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="670.47,-827.09 686.39,-853.05" />
    <edge id="-S_Route.107" from="385" to="384" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="686.39,-853.05 670.47,-827.09" />
    <edge id="S_Route.108" from="385" to="387" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="686.39,-853.05 720.50,-903.12" />
    <edge id="-S_Route.108" from="387" to="385" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="720.50,-903.12 686.39,-853.05" />
    <edge id="Route.223" from="386" to="392" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1054.73,-940.15 1013.80,-936.45" />
    <edge id="-Route.223" from="392" to="386" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1013.80,-936.45 1054.73,-940.15" />
    <edge id="S_TW.75" from="386" to="687" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1054.73,-940.15 1024.03,-938.30" />
    <edge id="-S_TW.75" from="687" to="386" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1024.03,-938.30 1054.73,-940.15" />
    <edge id="TW.163" from="387" to="490" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="720.50,-903.12 753.47,-923.51" />
    <edge id="-TW.163" from="490" to="387" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="753.47,-923.51 720.50,-903.12" />
    <edge id="S_TW.76" from="387" to="560" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="720.50,-903.12 727.33,-962.46" />
    <edge id="-S_TW.76" from="560" to="387" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="727.33,-962.46 720.50,-903.12" />
    <edge id="Route.224" from="388" to="389" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="839.87,-929.06 880.79,-929.05" />
    <edge id="-Route.224" from="389" to="388" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="880.79,-929.05 839.87,-929.06" />
    <edge id="S_TW.77" from="388" to="682" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="839.87,-929.06 812.58,-929.06" />
    <edge id="-S_TW.77" from="682" to="388" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="812.58,-929.06 839.87,-929.06" />
    <edge id="Route.225" from="388" to="710" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="839.87,-929.06 801.22,-925.36" />
    <edge id="-Route.225" from="710" to="388" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="801.22,-925.36 839.87,-929.06" />
    <edge id="Route.226" from="389" to="390" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="880.79,-929.05 927.40,-934.61" />
    <edge id="-Route.226" from="390" to="389" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="927.40,-934.61 880.79,-929.05" />
    <edge id="S_TW.78" from="389" to="683" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="880.79,-929.05 847.83,-929.06" />
    <edge id="-S_TW.78" from="683" to="389" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="847.83,-929.06 880.79,-929.05" />
    <edge id="Route.227" from="390" to="391" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="927.40,-934.61 969.46,-934.60" />
    <edge id="-Route.227" from="391" to="390" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="969.46,-934.60 927.40,-934.61" />
    <edge id="S_TW.79" from="390" to="684" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="927.40,-934.61 902.39,-930.90" />
    <edge id="-S_TW.79" from="684" to="390" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="902.39,-930.90 927.40,-934.61" />
    <edge id="Route.228" from="391" to="392" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="969.46,-934.60 1013.80,-936.45" />
    <edge id="-Route.228" from="392" to="391" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1013.80,-936.45 969.46,-934.60" />
    <edge id="S_TW.80" from="391" to="685" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="969.46,-934.60 937.63,-932.75" />
    <edge id="-S_TW.80" from="685" to="391" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="937.63,-932.75 969.46,-934.60" />
    <edge id="S_TW.81" from="392" to="686" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1013.80,-936.45 977.42,-934.60" />
    <edge id="-S_TW.81" from="686" to="392" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="977.42,-934.60 1013.80,-936.45" />
    <edge id="Route.229" from="393" to="394" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="914.86,-734.32 952.37,-736.17" />
    <edge id="-Route.229" from="394" to="393" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="952.37,-736.17 914.86,-734.32" />
    <edge id="S_TW.82" from="393" to="546" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="914.86,-734.32 915.99,-719.48 896.67,-706.50" />
    <edge id="-S_TW.82" from="546" to="393" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="896.67,-706.50 915.99,-719.48 914.86,-734.32" />
    <edge id="Route.230" from="394" to="395" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="952.37,-736.17 987.61,-738.01" />
    <edge id="-Route.230" from="395" to="394" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="987.61,-738.01 952.37,-736.17" />
    <edge id="S_TW.83" from="394" to="547" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="952.37,-736.17 936.46,-734.31" />
    <edge id="-S_TW.83" from="547" to="394" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="936.46,-734.31 952.37,-736.17" />
    <edge id="Route.231" from="395" to="396" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="987.61,-738.01 1023.99,-739.86" />
    <edge id="-Route.231" from="396" to="395" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1023.99,-739.86 987.61,-738.01" />
    <edge id="S_TW.84" from="395" to="548" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="987.61,-738.01 972.84,-736.16" />
    <edge id="-S_TW.84" from="548" to="395" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="972.84,-736.16 987.61,-738.01" />
    <edge id="Route.232" from="396" to="397" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1023.99,-739.86 1066.05,-741.71" />
    <edge id="-Route.232" from="397" to="396" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1066.05,-741.71 1023.99,-739.86" />
    <edge id="S_TW.85" from="396" to="549" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1023.99,-739.86 1005.80,-739.86" />
    <edge id="-S_TW.85" from="549" to="396" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1005.80,-739.86 1023.99,-739.86" />
    <edge id="S_TW.86" from="397" to="550" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1066.05,-741.71 1046.73,-739.86" />
    <edge id="-S_TW.86" from="550" to="397" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1046.73,-739.86 1066.05,-741.71" />
    <edge id="Route.233" from="397" to="933" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1066.05,-741.71 1106.97,-741.70" />
    <edge id="-Route.233" from="933" to="397" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1106.97,-741.70 1066.05,-741.71" />
    <edge id="S_Route.109" from="398" to="399" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="620.42,-547.05 634.06,-563.74" />
    <edge id="-S_Route.109" from="399" to="398" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.06,-563.74 620.42,-547.05" />
    <edge id="Route.234" from="398" to="417" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="620.42,-547.05 619.28,-534.07" />
    <edge id="-Route.234" from="417" to="398" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="619.28,-534.07 620.42,-547.05" />
    <edge id="S_Route.110" from="399" to="400" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.06,-563.74 674.98,-569.30" />
    <edge id="-S_Route.110" from="400" to="399" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="674.98,-569.30 634.06,-563.74" />
    <edge id="S_Route.111" from="400" to="401" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="674.98,-569.30 687.49,-560.03" />
    <edge id="-S_Route.111" from="401" to="400" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="687.49,-560.03 674.98,-569.30" />
    <edge id="S_Route.112" from="401" to="402" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="687.49,-560.03 721.58,-517.37" />
    <edge id="-S_Route.112" from="402" to="401" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="721.58,-517.37 687.49,-560.03" />
    <edge id="S_Route.113" from="402" to="403" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="721.58,-517.37 786.36,-461.72" />
    <edge id="-S_Route.113" from="403" to="402" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="786.36,-461.72 721.58,-517.37" />
    <edge id="Route.235" from="403" to="404" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="786.36,-461.72 832.97,-448.73" />
    <edge id="-Route.235" from="404" to="403" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="832.97,-448.73 786.36,-461.72" />
    <edge id="S_TW.87" from="403" to="538" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="786.36,-461.72 797.73,-445.03" />
    <edge id="-S_TW.87" from="538" to="403" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="797.73,-445.03 786.36,-461.72" />
    <edge id="S_TW.88" from="404" to="538" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="832.97,-448.73 797.73,-445.03" />
    <edge id="-S_TW.88" from="538" to="404" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="797.73,-445.03 832.97,-448.73" />
    <edge id="Route.236" from="404" to="717" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="832.97,-448.73 859.11,-450.58" />
    <edge id="-Route.236" from="717" to="404" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="859.11,-450.58 832.97,-448.73" />
    <edge id="S_TW.89" from="405" to="568" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="887.53,-454.29 869.34,-446.87" />
    <edge id="-S_TW.89" from="568" to="405" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="869.34,-446.87 887.53,-454.29" />
    <edge id="Route.237" from="405" to="716" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="887.53,-454.29 901.17,-454.28" />
    <edge id="-Route.237" from="716" to="405" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="901.17,-454.28 887.53,-454.29" />
    <edge id="Route.238" from="405" to="717" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="887.53,-454.29 859.11,-450.58" />
    <edge id="-Route.238" from="717" to="405" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="859.11,-450.58 887.53,-454.29" />
    <edge id="Route.239" from="406" to="565" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="929.59,-454.28 944.36,-456.13" />
    <edge id="-Route.239" from="565" to="406" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="944.36,-456.13 929.59,-454.28" />
    <edge id="S_TW.90" from="406" to="569" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="929.59,-454.28 914.81,-448.72" />
    <edge id="-S_TW.90" from="569" to="406" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="914.81,-448.72 929.59,-454.28" />
    <edge id="Route.240" from="406" to="716" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="929.59,-454.28 901.17,-454.28" />
    <edge id="-Route.240" from="716" to="406" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="901.17,-454.28 929.59,-454.28" />
    <edge id="Route.241" from="407" to="565" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="981.87,-457.98 944.36,-456.13" />
    <edge id="-Route.241" from="565" to="407" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="944.36,-456.13 981.87,-457.98" />
    <edge id="Route.242" from="407" to="566" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="981.87,-457.98 987.56,-457.98" />
    <edge id="-Route.242" from="566" to="407" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="987.56,-457.98 981.87,-457.98" />
    <edge id="S_TW.91" from="407" to="570" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="981.87,-457.98 960.28,-452.42" />
    <edge id="-S_TW.91" from="570" to="407" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="960.28,-452.42 981.87,-457.98" />
    <edge id="Route.243" from="408" to="566" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1030.75,-461.68 987.56,-457.98" />
    <edge id="-Route.243" from="566" to="408" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="987.56,-457.98 1030.75,-461.68" />
    <edge id="Route.244" from="408" to="567" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1030.75,-461.68 1037.57,-463.53" />
    <edge id="-Route.244" from="567" to="408" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1037.57,-463.53 1030.75,-461.68" />
    <edge id="S_TW.92" from="408" to="573" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1030.75,-461.68 1008.02,-456.12" />
    <edge id="-S_TW.92" from="573" to="408" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1008.02,-456.12 1030.75,-461.68" />
    <edge id="Route.245" from="409" to="479" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1078.49,-463.52 1098.95,-463.52" />
    <edge id="-Route.245" from="479" to="409" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1098.95,-463.52 1078.49,-463.52" />
    <edge id="Route.246" from="409" to="567" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1078.49,-463.52 1037.57,-463.53" />
    <edge id="-Route.246" from="567" to="409" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1037.57,-463.53 1078.49,-463.52" />
    <edge id="S_TW.93" from="409" to="575" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1078.49,-463.52 1053.49,-463.53" />
    <edge id="-S_TW.93" from="575" to="409" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1053.49,-463.53 1078.49,-463.52" />
    <edge id="Route.247" from="410" to="411" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="922.71,-150.13 880.66,-211.34" />
    <edge id="-Route.247" from="411" to="410" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="880.66,-211.34 922.71,-150.13" />
    <edge id="Route.248" from="410" to="476" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="922.71,-150.13 944.30,-118.60 946.55,-5.47" />
    <edge id="-Route.248" from="476" to="410" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="946.55,-5.47 944.30,-118.60 922.71,-150.13" />
    <edge id="S_Route.114" from="410" to="453" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="922.71,-150.13 898.85,-213.19" />
    <edge id="-S_Route.114" from="453" to="410" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="898.85,-213.19 922.71,-150.13" />
    <edge id="Route.249" from="411" to="412" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="880.66,-211.34 832.94,-279.97" />
    <edge id="-Route.249" from="412" to="411" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="832.94,-279.97 880.66,-211.34" />
    <edge id="S_TW.94" from="411" to="453" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="880.66,-211.34 898.85,-213.19" />
    <edge id="-S_TW.94" from="453" to="411" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="898.85,-213.19 880.66,-211.34" />
    <edge id="S_Route.115" from="412" to="413" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="832.94,-279.97 788.62,-344.88" />
    <edge id="-S_Route.115" from="413" to="412" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="788.62,-344.88 832.94,-279.97" />
    <edge id="S_Route.116" from="413" to="414" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="788.62,-344.88 762.49,-422.78" />
    <edge id="-S_Route.116" from="414" to="413" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="762.49,-422.78 788.62,-344.88" />
    <edge id="Route.250" from="414" to="531" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="762.49,-422.78 699.97,-430.21" />
    <edge id="-Route.250" from="531" to="414" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="699.97,-430.21 762.49,-422.78" />
    <edge id="S_TW.95" from="414" to="563" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="762.49,-422.78 756.81,-437.62" />
    <edge id="-S_TW.95" from="563" to="414" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="756.81,-437.62 762.49,-422.78" />
    <edge id="S_Route.117" from="415" to="416" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="665.87,-446.90 630.64,-495.13" />
    <edge id="-S_Route.117" from="416" to="415" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="630.64,-495.13 665.87,-446.90" />
    <edge id="S_Route.118" from="415" to="531" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="665.87,-446.90 699.97,-430.21" />
    <edge id="-S_Route.118" from="531" to="415" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="699.97,-430.21 665.87,-446.90" />
    <edge id="S_Route.119" from="416" to="417" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="630.64,-495.13 619.28,-534.07" />
    <edge id="-S_Route.119" from="417" to="416" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="619.28,-534.07 630.64,-495.13" />
    <edge id="Route.251" from="419" to="420" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="556.71,-63.02 511.25,-131.65" />
    <edge id="-Route.251" from="420" to="419" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="511.25,-131.65 556.71,-63.02" />
    <edge id="S_TW.96" from="419" to="586" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="556.71,-63.02 535.12,-98.26" />
    <edge id="-S_TW.96" from="586" to="419" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="535.12,-98.26 556.71,-63.02" />
    <edge id="Route.252" from="420" to="421" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="511.25,-131.65 470.34,-194.71" />
    <edge id="-Route.252" from="421" to="420" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="470.34,-194.71 511.25,-131.65" />
    <edge id="S_TW.97" from="420" to="582" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="511.25,-131.65 471.47,-165.03 428.28,-146.49" />
    <edge id="-S_TW.97" from="582" to="420" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="428.28,-146.49 471.47,-165.03 511.25,-131.65" />
    <edge id="S_Route.120" from="421" to="422" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="470.34,-194.71 429.43,-274.46" />
    <edge id="-S_Route.120" from="422" to="421" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="429.43,-274.46 470.34,-194.71" />
    <edge id="S_TW.98" from="421" to="582" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="470.34,-194.71 428.28,-146.49" />
    <edge id="-S_TW.98" from="582" to="421" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="428.28,-146.49 470.34,-194.71" />
    <edge id="S_Route.121" from="422" to="423" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="429.43,-274.46 420.34,-328.24" />
    <edge id="-S_Route.121" from="423" to="422" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="420.34,-328.24 429.43,-274.46" />
    <edge id="S_TW.99" from="422" to="426" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="429.43,-274.46 437.38,-228.09 433.96,-179.87" />
    <edge id="-S_TW.99" from="426" to="422" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="433.96,-179.87 437.38,-228.09 429.43,-274.46" />
    <edge id="S_TW.100" from="423" to="425" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="420.34,-328.24 399.88,-365.33" />
    <edge id="-S_TW.100" from="425" to="423" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="399.88,-365.33 420.34,-328.24" />
    <edge id="S_TW.101" from="424" to="425" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="398.75,-395.00 399.88,-365.33" />
    <edge id="-S_TW.101" from="425" to="424" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="399.88,-365.33 398.75,-395.00" />
    <edge id="S_Route.122" from="426" to="584" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="433.96,-179.87 432.83,-168.75" />
    <edge id="-S_Route.122" from="584" to="426" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="432.83,-168.75 433.96,-179.87" />
    <edge id="S_TW.102" from="427" to="582" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="422.59,-89.00 428.28,-146.49" />
    <edge id="-S_TW.102" from="582" to="427" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="428.28,-146.49 422.59,-89.00" />
    <edge id="S_Route.123" from="427" to="583" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="422.59,-89.00 349.85,-89.01" />
    <edge id="-S_Route.123" from="583" to="427" name="Route" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="349.85,-89.01 422.59,-89.00" />
    <edge id="Route.253" from="428" to="590" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="80.47,-129.82 83.88,-202.15" />
    <edge id="-Route.253" from="590" to="428" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="83.88,-202.15 80.47,-129.82" />
    <edge id="S_TW.103" from="428" to="596" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="80.47,-129.82 94.11,-165.05" />
    <edge id="-S_TW.103" from="596" to="428" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="94.11,-165.05 80.47,-129.82" />
    <edge id="Route.254" from="429" to="430" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="83.88,-215.13 88.43,-274.47" />
    <edge id="-Route.254" from="430" to="429" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="88.43,-274.47 83.88,-215.13" />
    <edge id="Route.255" from="429" to="590" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="83.88,-215.13 83.88,-202.15" />
    <edge id="-Route.255" from="590" to="429" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="83.88,-202.15 83.88,-215.13" />
    <edge id="S_TW.104" from="429" to="594" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="83.88,-215.13 77.06,-244.80" />
    <edge id="-S_TW.104" from="594" to="429" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="77.06,-244.80 83.88,-215.13" />
    <edge id="Route.256" from="430" to="589" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="88.43,-274.47 90.71,-318.98" />
    <edge id="-Route.256" from="589" to="430" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="90.71,-318.98 88.43,-274.47" />
    <edge id="S_TW.105" from="430" to="593" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="88.43,-274.47 98.66,-304.15" />
    <edge id="-S_TW.105" from="593" to="430" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="98.66,-304.15 88.43,-274.47" />
    <edge id="Route.257" from="431" to="589" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="83.89,-330.11 90.71,-318.98" />
    <edge id="-Route.257" from="589" to="431" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="90.71,-318.98 83.89,-330.11" />
    <edge id="S_TW.106" from="431" to="591" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="83.89,-330.11 104.35,-341.24" />
    <edge id="-S_TW.106" from="591" to="431" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="104.35,-341.24 83.89,-330.11" />
    <edge id="Route.258" from="432" to="433" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-236.65,-370.91 -237.79,-300.43" />
    <edge id="-Route.258" from="433" to="432" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-300.43 -236.65,-370.91" />
    <edge id="TW.164" from="432" to="598" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-236.65,-370.91 -237.79,-432.11" />
    <edge id="-TW.164" from="598" to="432" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-432.11 -236.65,-370.91" />
    <edge id="S_TW.107" from="432" to="604" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-236.65,-370.91 -278.71,-407.99" />
    <edge id="-S_TW.107" from="604" to="432" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-278.71,-407.99 -236.65,-370.91" />
    <edge id="TW.165" from="432" to="805" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-236.65,-370.91 -333.28,-446.94 -381.02,-528.53" />
    <edge id="-TW.165" from="805" to="432" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-381.02,-528.53 -333.28,-446.94 -236.65,-370.91" />
    <edge id="Route.259" from="433" to="434" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-300.43 -243.47,-228.10" />
    <edge id="-Route.259" from="434" to="433" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-243.47,-228.10 -237.79,-300.43" />
    <edge id="S_TW.108" from="433" to="605" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-300.43 -237.79,-330.11" />
    <edge id="-S_TW.108" from="605" to="433" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-330.11 -237.79,-300.43" />
    <edge id="Route.260" from="434" to="597" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-243.47,-228.10 -245.74,-152.07" />
    <edge id="-Route.260" from="597" to="434" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-245.74,-152.07 -243.47,-228.10" />
    <edge id="S_TW.109" from="434" to="606" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-243.47,-228.10 -240.06,-267.05" />
    <edge id="-S_TW.109" from="606" to="434" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-240.06,-267.05 -243.47,-228.10" />
    <edge id="Route.261" from="435" to="436" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2343.98,-1186.36 2204.21,-1345.91" />
    <edge id="-Route.261" from="436" to="435" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2204.21,-1345.91 2343.98,-1186.36" />
    <edge id="TW.166" from="435" to="hp48" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2343.98,-1186.36 2273.64,-1126.97" />
    <edge id="-TW.166" from="639" to="hp48" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2204.68,-1069.11 2249.58,-1106.66 2273.64,-1126.97" />
    <edge id="Route.262" from="436" to="437" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2204.21,-1345.91 2153.08,-1403.43" />
    <edge id="-Route.262" from="437" to="436" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2153.08,-1403.43 2204.21,-1345.91" />
    <edge id="Route.263" from="437" to="438" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2153.08,-1403.43 2104.22,-1459.09" />
    <edge id="-Route.263" from="438" to="437" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2104.22,-1459.09 2153.08,-1403.43" />
    <edge id="Route.264" from="438" to="439" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2104.22,-1459.09 2054.21,-1516.60" />
    <edge id="-Route.264" from="439" to="438" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2054.21,-1516.60 2104.22,-1459.09" />
    <edge id="Route.265" from="439" to="440" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2054.21,-1516.60 1998.53,-1581.53" />
    <edge id="-Route.265" from="440" to="439" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1998.53,-1581.53 2054.21,-1516.60" />
    <edge id="Route.266" from="443" to="444" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="421.62,-1982.50 359.08,-2025.16" />
    <edge id="-Route.266" from="444" to="443" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="359.08,-2025.16 421.62,-1982.50" />
    <edge id="S_TW.110" from="443" to="632" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="421.62,-1982.50 473.92,-1949.11" />
    <edge id="-S_TW.110" from="632" to="443" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="473.92,-1949.11 421.62,-1982.50" />
    <edge id="Route.267" from="444" to="445" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="359.08,-2025.16 293.13,-2064.11" />
    <edge id="-Route.267" from="445" to="444" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="293.13,-2064.11 359.08,-2025.16" />
    <edge id="S_TW.111" from="444" to="631" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="359.08,-2025.16 398.88,-1999.19" />
    <edge id="-S_TW.111" from="631" to="444" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="398.88,-1999.19 359.08,-2025.16" />
    <edge id="Route.268" from="445" to="446" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="293.13,-2064.11 226.05,-2104.91" />
    <edge id="-Route.268" from="446" to="445" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="226.05,-2104.91 293.13,-2064.11" />
    <edge id="S_TW.112" from="445" to="630" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="293.13,-2064.11 326.11,-2041.85" />
    <edge id="-S_TW.112" from="630" to="445" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="326.11,-2041.85 293.13,-2064.11" />
    <edge id="Route.269" from="446" to="447" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="226.05,-2104.91 154.42,-2145.71" />
    <edge id="-Route.269" from="447" to="446" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="154.42,-2145.71 226.05,-2104.91" />
    <edge id="S_TW.113" from="446" to="629" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="226.05,-2104.91 260.16,-2080.80" />
    <edge id="-S_TW.113" from="629" to="446" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="260.16,-2080.80 226.05,-2104.91" />
    <edge id="Route.270" from="447" to="448" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="154.42,-2145.71 93.01,-2180.95" />
    <edge id="-Route.270" from="448" to="447" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="93.01,-2180.95 154.42,-2145.71" />
    <edge id="S_TW.114" from="447" to="628" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="154.42,-2145.71 198.76,-2119.75" />
    <edge id="-S_TW.114" from="628" to="447" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="198.76,-2119.75 154.42,-2145.71" />
    <edge id="Route.271" from="448" to="449" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="93.01,-2180.95 15.69,-2216.19" />
    <edge id="-Route.271" from="449" to="448" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="15.69,-2216.19 93.01,-2180.95" />
    <edge id="S_TW.115" from="448" to="627" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="93.01,-2180.95 132.81,-2156.84" />
    <edge id="-S_TW.115" from="627" to="448" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="132.81,-2156.84 93.01,-2180.95" />
    <edge id="Route.272" from="449" to="hp40" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="15.69,-2216.19 -3.64,-2221.75 -41.16,-2231.03 -111.66,-2273.68 -157.15,-2281.10 -192.40,-2253.28 -214.85,-2216.65" />
    <edge id="-Route.272" from="500" to="hp40" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-261.86,-2139.90 -227.65,-2195.78 -214.85,-2216.65" />
    <edge id="S_TW.116" from="449" to="626" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="15.69,-2216.19 77.09,-2186.52" />
    <edge id="-S_TW.116" from="626" to="449" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="77.09,-2186.52 15.69,-2216.19" />
    <edge id="Route.273" from="450" to="451" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1077.30,-218.72 1003.42,-216.88" />
    <edge id="-Route.273" from="451" to="450" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1003.42,-216.88 1077.30,-218.72" />
    <edge id="S_TW.117" from="450" to="578" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1077.30,-218.72 1032.97,-213.17" />
    <edge id="-S_TW.117" from="578" to="450" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1032.97,-213.17 1077.30,-218.72" />
    <edge id="TW.167" from="451" to="452" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1003.42,-216.88 930.68,-211.33" />
    <edge id="-TW.167" from="452" to="451" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="930.68,-211.33 1003.42,-216.88" />
    <edge id="S_TW.118" from="451" to="577" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1003.42,-216.88 952.27,-202.05" />
    <edge id="-S_TW.118" from="577" to="451" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="952.27,-202.05 1003.42,-216.88" />
    <edge id="TW.168" from="452" to="453" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="930.68,-211.33 898.85,-213.19" />
    <edge id="-TW.168" from="453" to="452" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="898.85,-213.19 930.68,-211.33" />
    <edge id="S_TW.119" from="452" to="576" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="930.68,-211.33 896.58,-213.19" />
    <edge id="-S_TW.119" from="576" to="452" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="896.58,-213.19 930.68,-211.33" />
    <edge id="S_TW.120" from="453" to="576" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="898.85,-213.19 896.58,-213.19" />
    <edge id="-S_TW.120" from="576" to="453" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="896.58,-213.19 898.85,-213.19" />
    <edge id="Route.274" from="456" to="hp41" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3128.01,1951.99 -3235.19,2048.86" />
    <edge id="-Route.274" from="457" to="hp41" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3320.99,2126.25 -3277.89,2087.47 -3235.19,2048.86" />
    <edge id="Route.275" from="456" to="745" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3128.01,1951.99 -3134.79,2011.34" />
    <edge id="-Route.275" from="745" to="456" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3134.79,2011.34 -3128.01,1951.99" />
    <edge id="TW.169" from="456" to="840" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3128.01,1951.99 -3001.97,1840.63" />
    <edge id="-TW.169" from="840" to="456" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3001.97,1840.63 -3128.01,1951.99" />
    <edge id="-Route.276" from="839" to="458" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2751.00,1621.65 -2630.62,1517.73 -2582.90,1502.87 -2453.37,1510.22" />
    <edge id="Route.277" from="458" to="459" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2453.37,1510.22 -2223.93,1313.53" />
    <edge id="-Route.277" from="459" to="458" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2223.93,1313.53 -2453.37,1510.22" />
    <edge id="Route.278" from="461" to="780" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1036.42,1786.05 -1039.84,1728.56 -1051.24,1535.69" />
    <edge id="-Route.278" from="780" to="461" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1051.24,1535.69 -1039.84,1728.56 -1036.42,1786.05" />
    <edge id="TW.170" from="461" to="776" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1036.42,1786.05 -938.71,1782.32" />
    <edge id="-TW.170" from="776" to="461" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-938.71,1782.32 -1036.42,1786.05" />
    <edge id="TW.171" from="464" to="746" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1691.85,-1130.99 -1598.10,502.84 -1611.72,582.59 -1678.74,675.34" />
    <edge id="-TW.171" from="746" to="464" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1678.74,675.34 -1611.72,582.59 -1598.10,502.84 -1691.85,-1130.99" />
    <edge id="Route.279" from="464" to="893" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1691.85,-1130.99 -1632.75,-1179.23" />
    <edge id="-Route.279" from="893" to="464" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1632.75,-1179.23 -1691.85,-1130.99" />
    <edge id="Route.280" from="464" to="894" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1691.85,-1130.99 -1697.57,-1218.15" />
    <edge id="-Route.280" from="894" to="464" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1697.57,-1218.15 -1691.85,-1130.99" />
    <edge id="Route.281" from="465" to="466" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1585.02,-1229.31 -1528.17,-1186.68" />
    <edge id="-Route.281" from="466" to="465" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1528.17,-1186.68 -1585.02,-1229.31" />
    <edge id="Route.282" from="465" to="886" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1585.02,-1229.31 -1593.03,-1372.11" />
    <edge id="Route.283" from="465" to="893" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1585.02,-1229.31 -1632.75,-1179.23" />
    <edge id="-Route.283" from="893" to="465" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1632.75,-1179.23 -1585.02,-1229.31" />
    <edge id="Route.284" from="466" to="hp42" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1528.17,-1186.68 -1488.03,-1188.36" />
    <edge id="-Route.284" from="467" to="hp42" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1398.10,-1192.12 -1488.03,-1188.36" />
    <edge id="TW.172" from="466" to="893" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1528.17,-1186.68 -1632.75,-1179.23" />
    <edge id="-TW.172" from="893" to="466" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1632.75,-1179.23 -1528.17,-1186.68" />
    <edge id="TW.173" from="467" to="hp20" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1398.10,-1192.12 -1308.22,-1196.88" />
    <edge id="-TW.173" from="829" to="hp20" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1221.21,-1186.76 -1254.19,-1199.74 -1308.22,-1196.88" />
    <edge id="TW.174" from="468" to="881" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1626.08,-1628.03 -1681.79,-1635.43 -1718.16,-1594.62" />
    <edge id="-TW.174" from="881" to="468" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1718.16,-1594.62 -1681.79,-1635.43 -1626.08,-1628.03" />
    <edge id="TW.175" from="469" to="hp4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1256.10,224.56 -1231.15,172.98" />
    <edge id="-TW.175" from="813" to="hp4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1140.24,-92.60 -1153.86,13.12 -1231.15,172.98" />
    <edge id="TW.176" from="470" to="611" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1056.34,-1040.29 -1018.82,-1042.15" />
    <edge id="-TW.176" from="611" to="470" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1018.82,-1042.15 -1056.34,-1040.29" />
    <edge id="Route.285" from="470" to="872" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1056.34,-1040.29 -1084.76,-1027.30" />
    <edge id="-Route.285" from="872" to="470" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1084.76,-1027.30 -1056.34,-1040.29" />
    <edge id="Route.286" from="470" to="871" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1056.34,-1040.29 -1088.17,-1049.56 -1100.68,-1073.66" />
    <edge id="-Route.286" from="871" to="470" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.68,-1073.66 -1088.17,-1049.56 -1056.34,-1040.29" />
    <edge id="TW.177" from="471" to="871" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1096.12,-1003.19 -1100.68,-1073.66" />
    <edge id="-TW.177" from="871" to="471" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.68,-1073.66 -1096.12,-1003.19" />
    <edge id="-Route.287" from="872" to="471" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1084.76,-1027.30 -1096.12,-1003.19" />
    <edge id="TW.178" from="471" to="875" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1096.12,-1003.19 -1093.83,-949.41" />
    <edge id="Route.288" from="472" to="473" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1045.89,-12.87 -1098.17,5.69 -1131.13,16.82" />
    <edge id="TW.179" from="472" to="813" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1045.89,-12.87 -1105.00,-33.26 -1140.24,-92.60" />
    <edge id="-Route.289" from="852" to="472" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-985.65,-9.17 -1045.89,-12.87" />
    <edge id="Route.290" from="473" to="813" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1131.13,16.82 -1140.24,-92.60" />
    <edge id="-Route.290" from="813" to="473" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1140.24,-92.60 -1131.13,16.82" />
    <edge id="Route.291" from="473" to="849" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1131.13,16.82 -1107.14,556.49" />
    <edge id="-Route.291" from="849" to="473" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1107.14,556.49 -1131.13,16.82" />
    <edge id="Route.292" from="476" to="477" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="946.55,-5.47 962.47,-42.56" />
    <edge id="TW.180" from="477" to="895" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="962.47,-42.56 1019.30,-40.70" />
    <edge id="Route.293" from="477" to="899" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="962.47,-42.56 1020.45,-94.48" />
    <edge id="-TW.181" from="897" to="478" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1114.79,-129.69 1115.94,-176.06" />
    <edge id="-TW.182" from="898" to="478" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1063.65,-131.56 1115.94,-176.06" />
    <edge id="Route.294" from="479" to="564" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1098.95,-463.52 1187.63,-509.86" />
    <edge id="-Route.294" from="564" to="479" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1187.63,-509.86 1098.95,-463.52" />
    <edge id="-TW.183" from="926" to="479" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1146.68,-415.29 1098.95,-463.52" />
    <edge id="Route.295" from="479" to="927" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1098.95,-463.52 1141.02,-504.31" />
    <edge id="-Route.295" from="927" to="479" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1141.02,-504.31 1098.95,-463.52" />
    <edge id="Route.296" from="480" to="539" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1126.30,-765.80 1177.45,-726.84" />
    <edge id="-Route.296" from="539" to="480" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1177.45,-726.84 1126.30,-765.80" />
    <edge id="Route.297" from="480" to="933" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1126.30,-765.80 1106.97,-741.70" />
    <edge id="-Route.297" from="933" to="480" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1106.97,-741.70 1126.30,-765.80" />
    <edge id="-TW.184" from="934" to="480" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1128.57,-723.15 1126.30,-765.80" />
    <edge id="Route.298" from="481" to="539" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1131.97,-684.20 1177.45,-726.84" />
    <edge id="-TW.185" from="928" to="481" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1138.76,-558.09 1131.97,-684.20" />
    <edge id="TW.186" from="481" to="932" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1131.97,-684.20 1112.65,-702.75" />
    <edge id="TW.187" from="481" to="934" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1131.97,-684.20 1128.57,-723.15" />
    <edge id="Route.299" from="482" to="hp10" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="726.02,218.89 683.83,190.80" />
    <edge id="-Route.299" from="764" to="hp10" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="583.96,124.29 683.83,190.80" />
    <edge id="Route.300" from="484" to="hp16" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1472.07,125.61 1381.79,123.12" />
    <edge id="-Route.300" from="903" to="hp16" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1235.21,115.14 1362.51,122.59 1381.79,123.12" />
    <edge id="TW.188" from="489" to="710" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="889.91,-1071.85 801.22,-925.36" />
    <edge id="-TW.188" from="710" to="489" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="801.22,-925.36 889.91,-1071.85" />
    <edge id="TW.189" from="490" to="560" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="753.47,-923.51 727.33,-962.46" />
    <edge id="-TW.189" from="560" to="490" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="727.33,-962.46 753.47,-923.51" />
    <edge id="Route.301" from="490" to="710" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="753.47,-923.51 801.22,-925.36" />
    <edge id="-Route.301" from="710" to="490" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="801.22,-925.36 753.47,-923.51" />
    <edge id="-Route.302" from="521" to="494" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="520.47,-1301.87 407.92,-1372.35 294.23,-1444.69" />
    <edge id="Route.303" from="494" to="495" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="294.23,-1444.69 198.74,-1502.18" />
    <edge id="-Route.303" from="495" to="494" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="198.74,-1502.18 294.23,-1444.69" />
    <edge id="Route.304" from="495" to="496" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="198.74,-1502.18 122.56,-1548.55" />
    <edge id="-Route.304" from="496" to="495" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="122.56,-1548.55 198.74,-1502.18" />
    <edge id="TW.190" from="496" to="702" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="122.56,-1548.55 94.14,-1507.75" />
    <edge id="-TW.190" from="702" to="496" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="94.14,-1507.75 122.56,-1548.55" />
    <edge id="Route.305" from="498" to="529" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-186.69,-1741.42 -356.11,-1843.41" />
    <edge id="Route.306" from="498" to="699" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-186.69,-1741.42 -213.98,-1696.91" />
    <edge id="-Route.306" from="699" to="498" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-213.98,-1696.91 -186.69,-1741.42" />
    <edge id="Route.307" from="499" to="500" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-291.32,-2093.78 -261.86,-2139.90" />
    <edge id="-Route.307" from="500" to="499" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-261.86,-2139.90 -291.32,-2093.78" />
    <edge id="TW.191" from="499" to="hp43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-291.32,-2093.78 -309.91,-2063.80" />
    <edge id="-TW.191" from="731" to="hp43" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-387.96,-1937.99 -309.91,-2063.80" />
    <edge id="TW.192" from="508" to="509" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-270.82,-1607.89 -262.86,-1604.18" />
    <edge id="-TW.192" from="509" to="508" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-262.86,-1604.18 -270.82,-1607.89" />
    <edge id="Route.308" from="521" to="703" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="520.47,-1301.87 556.84,-1281.47" />
    <edge id="-Route.308" from="703" to="521" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="556.84,-1281.47 520.47,-1301.87" />
    <edge id="TW.193" from="529" to="530" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-356.11,-1843.41 -394.77,-1850.83" />
    <edge id="S_TW.121" from="531" to="563" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="699.97,-430.21 756.81,-437.62" />
    <edge id="-S_TW.121" from="563" to="531" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="756.81,-437.62 699.97,-430.21" />
    <edge id="TW.194" from="538" to="563" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="797.73,-445.03 756.81,-437.62" />
    <edge id="-TW.194" from="563" to="538" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="756.81,-437.62 797.73,-445.03" />
    <edge id="-TW.195" from="931" to="539" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1219.52,-769.49 1177.45,-726.84" />
    <edge id="TW.196" from="539" to="932" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1177.45,-726.84 1112.65,-702.75" />
    <edge id="-TW.196" from="932" to="539" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1112.65,-702.75 1177.45,-726.84" />
    <edge id="TW.197" from="539" to="933" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1177.45,-726.84 1106.97,-741.70" />
    <edge id="-TW.197" from="933" to="539" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1106.97,-741.70 1177.45,-726.84" />
    <edge id="TW.198" from="540" to="541" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1063.77,-704.62 1027.39,-702.77" />
    <edge id="-TW.198" from="541" to="540" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1027.39,-702.77 1063.77,-704.62" />
    <edge id="S_TW.122" from="540" to="551" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1063.77,-704.62 1048.99,-702.76" />
    <edge id="-S_TW.122" from="551" to="540" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1048.99,-702.76 1063.77,-704.62" />
    <edge id="TW.199" from="540" to="932" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1063.77,-704.62 1112.65,-702.75" />
    <edge id="-TW.199" from="932" to="540" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1112.65,-702.75 1063.77,-704.62" />
    <edge id="TW.200" from="541" to="542" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1027.39,-702.77 991.02,-699.07" />
    <edge id="-TW.200" from="542" to="541" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="991.02,-699.07 1027.39,-702.77" />
    <edge id="S_TW.123" from="541" to="552" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1027.39,-702.77 1009.20,-700.92" />
    <edge id="-S_TW.123" from="552" to="541" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1009.20,-700.92 1027.39,-702.77" />
    <edge id="TW.201" from="542" to="543" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="991.02,-699.07 955.78,-697.22" />
    <edge id="-TW.201" from="543" to="542" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="955.78,-697.22 991.02,-699.07" />
    <edge id="S_TW.124" from="542" to="553" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="991.02,-699.07 976.24,-700.93" />
    <edge id="-S_TW.124" from="553" to="542" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="976.24,-700.93 991.02,-699.07" />
    <edge id="TW.202" from="543" to="544" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="955.78,-697.22 915.99,-695.37" />
    <edge id="-TW.202" from="544" to="543" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="915.99,-695.37 955.78,-697.22" />
    <edge id="S_TW.125" from="543" to="554" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="955.78,-697.22 941.00,-699.08" />
    <edge id="-S_TW.125" from="554" to="543" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="941.00,-699.08 955.78,-697.22" />
    <edge id="TW.203" from="544" to="545" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="915.99,-695.37 877.34,-693.53" />
    <edge id="-TW.203" from="545" to="544" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="877.34,-693.53 915.99,-695.37" />
    <edge id="S_TW.126" from="544" to="555" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="915.99,-695.37 900.08,-695.38" />
    <edge id="-S_TW.126" from="555" to="544" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="900.08,-695.38 915.99,-695.37" />
    <edge id="S_TW.127" from="545" to="556" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="877.34,-693.53 861.43,-693.53" />
    <edge id="-S_TW.127" from="556" to="545" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="861.43,-693.53 877.34,-693.53" />
    <edge id="Route.309" from="557" to="558" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="589.81,-1259.21 668.25,-1212.83" />
    <edge id="-Route.309" from="558" to="557" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="668.25,-1212.83 589.81,-1259.21" />
    <edge id="Route.310" from="557" to="703" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="589.81,-1259.21 556.84,-1281.47" />
    <edge id="-Route.310" from="703" to="557" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="556.84,-1281.47 589.81,-1259.21" />
    <edge id="Route.311" from="558" to="559" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="668.25,-1212.83 729.63,-1172.02" />
    <edge id="-Route.311" from="559" to="558" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="729.63,-1172.02 668.25,-1212.83" />
    <edge id="TW.204" from="564" to="928" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1187.63,-509.86 1138.76,-558.09" />
    <edge id="TW.205" from="564" to="929" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1187.63,-509.86 1236.49,-465.34" />
    <edge id="-TW.206" from="930" to="564" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1144.42,-461.65 1187.63,-509.86" />
    <edge id="S_TW.128" from="565" to="571" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="944.36,-456.13 915.95,-459.84" />
    <edge id="-S_TW.128" from="571" to="565" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="915.95,-459.84 944.36,-456.13" />
    <edge id="S_TW.129" from="566" to="572" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="987.56,-457.98 960.28,-461.69" />
    <edge id="-S_TW.129" from="572" to="566" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="960.28,-461.69 987.56,-457.98" />
    <edge id="S_TW.130" from="567" to="574" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1037.57,-463.53 1008.02,-465.39" />
    <edge id="-S_TW.130" from="574" to="567" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1008.02,-465.39 1037.57,-463.53" />
    <edge id="TW.207" from="581" to="921" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1151.21,-324.41 1197.82,-368.91" />
    <edge id="Route.312" from="581" to="926" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1151.21,-324.41 1146.68,-415.29" />
    <edge id="S_TW.131" from="582" to="584" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="428.28,-146.49 432.83,-168.75" />
    <edge id="-S_TW.131" from="584" to="582" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="432.83,-168.75 428.28,-146.49" />
    <edge id="Route.313" from="587" to="588" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="112.30,-40.80 241.87,-33.38" />
    <edge id="S_TW.132" from="589" to="592" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="90.71,-318.98 91.84,-341.24" />
    <edge id="-S_TW.132" from="592" to="589" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="91.84,-341.24 90.71,-318.98" />
    <edge id="S_TW.133" from="590" to="595" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="83.88,-202.15 95.25,-241.09" />
    <edge id="-S_TW.133" from="595" to="590" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="95.25,-241.09 83.88,-202.15" />
    <edge id="S_TW.134" from="597" to="607" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-245.74,-152.07 -244.60,-191.01" />
    <edge id="-S_TW.134" from="607" to="597" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-244.60,-191.01 -245.74,-152.07" />
    <edge id="TW.208" from="598" to="599" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-432.11 -271.90,-459.92" />
    <edge id="-TW.208" from="599" to="598" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-271.90,-459.92 -237.79,-432.11" />
    <edge id="S_TW.135" from="598" to="603" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-237.79,-432.11 -276.44,-452.50" />
    <edge id="-S_TW.135" from="603" to="598" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-276.44,-452.50 -237.79,-432.11" />
    <edge id="TW.209" from="599" to="600" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-271.90,-459.92 -308.27,-482.17" />
    <edge id="-TW.209" from="600" to="599" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-308.27,-482.17 -271.90,-459.92" />
    <edge id="S_TW.136" from="599" to="602" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-271.90,-459.92 -311.68,-476.61" />
    <edge id="-S_TW.136" from="602" to="599" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-311.68,-476.61 -271.90,-459.92" />
    <edge id="S_TW.137" from="600" to="601" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-308.27,-482.17 -343.51,-495.15" />
    <edge id="-S_TW.137" from="601" to="600" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-343.51,-495.15 -308.27,-482.17" />
    <edge id="TW.210" from="600" to="806" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-308.27,-482.17 -344.65,-504.43" />
    <edge id="-TW.210" from="806" to="600" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-344.65,-504.43 -308.27,-482.17" />
    <edge id="Route.314" from="609" to="857" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1051.61,-209.45 -1049.33,-153.82" />
    <edge id="TW.211" from="639" to="hp21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2204.68,-1069.11 2159.74,-1030.66 2136.66,-1010.17" />
    <edge id="-TW.211" from="643" to="hp21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1676.33,-264.92 1751.47,-607.98 1765.12,-645.07 1782.19,-680.30 1804.93,-711.82 1829.95,-737.77 2136.66,-1010.17" />
    <edge id="TW.212" from="643" to="644" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1676.33,-264.92 1669.50,-231.54" />
    <edge id="-TW.212" from="644" to="643" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1669.50,-231.54 1676.33,-264.92" />
    <edge id="TW.213" from="643" to="648" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1676.33,-264.92 1649.04,-253.80" />
    <edge id="-TW.213" from="648" to="643" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1649.04,-253.80 1676.33,-264.92" />
    <edge id="TW.214" from="644" to="645" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1669.50,-231.54 1651.28,-153.65" />
    <edge id="-TW.214" from="645" to="644" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1651.28,-153.65 1669.50,-231.54" />
    <edge id="TW.215" from="644" to="648" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1669.50,-231.54 1649.04,-253.80" />
    <edge id="-TW.215" from="648" to="644" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1649.04,-253.80 1669.50,-231.54" />
    <edge id="TW.216" from="645" to="646" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1651.28,-153.65 1662.64,-131.39" />
    <edge id="-TW.216" from="646" to="645" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1662.64,-131.39 1651.28,-153.65" />
    <edge id="TW.217" from="647" to="hp22" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1450.36,-267.68 1397.85,-279.84 1357.73,-312.99" />
    <edge id="-TW.217" from="922" to="hp22" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1267.16,-372.60 1303.53,-357.76 1357.73,-312.99" />
    <edge id="TW.218" from="647" to="hp23" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1450.36,-267.68 1540.85,-261.36" />
    <edge id="-TW.218" from="648" to="hp23" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1649.04,-253.80 1540.85,-261.36" />
    <edge id="TW.219" from="654" to="670" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3274.45,-252.99 3208.48,-199.25 3190.31,-219.66" />
    <edge id="-TW.219" from="670" to="654" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3190.31,-219.66 3208.48,-199.25 3274.45,-252.99" />
    <edge id="TW.220" from="654" to="655" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3274.45,-252.99 3251.72,-271.55" />
    <edge id="-TW.220" from="655" to="654" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3251.72,-271.55 3274.45,-252.99" />
    <edge id="TW.221" from="654" to="673" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3274.45,-252.99 3326.76,-297.46 3306.31,-317.88" />
    <edge id="-TW.221" from="673" to="654" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3306.31,-317.88 3326.76,-297.46 3274.45,-252.99" />
    <edge id="TW.222" from="655" to="656" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3251.72,-271.55 3227.87,-301.24" />
    <edge id="-TW.222" from="656" to="655" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3227.87,-301.24 3251.72,-271.55" />
    <edge id="TW.223" from="656" to="657" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3227.87,-301.24 3204.02,-329.07" />
    <edge id="-TW.223" from="657" to="656" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3204.02,-329.07 3227.87,-301.24" />
    <edge id="TW.224" from="657" to="658" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3204.02,-329.07 3179.03,-355.05" />
    <edge id="-TW.224" from="658" to="657" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3179.03,-355.05 3204.02,-329.07" />
    <edge id="TW.225" from="658" to="659" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3179.03,-355.05 3149.50,-384.74" />
    <edge id="-TW.225" from="659" to="658" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3149.50,-384.74 3179.03,-355.05" />
    <edge id="TW.226" from="659" to="660" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3149.50,-384.74 3125.64,-408.87" />
    <edge id="-TW.226" from="660" to="659" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3125.64,-408.87 3149.50,-384.74" />
    <edge id="TW.227" from="660" to="661" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3125.64,-408.87 3099.52,-434.85" />
    <edge id="-TW.227" from="661" to="660" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3099.52,-434.85 3125.64,-408.87" />
    <edge id="TW.228" from="661" to="662" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3099.52,-434.85 3074.53,-462.68" />
    <edge id="-TW.228" from="662" to="661" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3074.53,-462.68 3099.52,-434.85" />
    <edge id="TW.229" from="662" to="671" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3074.53,-462.68 3048.40,-492.37" />
    <edge id="-TW.229" from="671" to="662" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3048.40,-492.37 3074.53,-462.68" />
    <edge id="TW.230" from="663" to="664" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3017.66,-414.50 3041.52,-388.52" />
    <edge id="-TW.230" from="664" to="663" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3041.52,-388.52 3017.66,-414.50" />
    <edge id="TW.231" from="664" to="665" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3041.52,-388.52 3071.05,-356.97" />
    <edge id="-TW.231" from="665" to="664" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3071.05,-356.97 3041.52,-388.52" />
    <edge id="TW.232" from="665" to="666" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3071.05,-356.97 3093.77,-331.00" />
    <edge id="-TW.232" from="666" to="665" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3093.77,-331.00 3071.05,-356.97" />
    <edge id="TW.233" from="666" to="667" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3093.77,-331.00 3119.89,-303.16" />
    <edge id="-TW.233" from="667" to="666" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3119.89,-303.16 3093.77,-331.00" />
    <edge id="TW.234" from="667" to="668" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3119.89,-303.16 3142.61,-271.62" />
    <edge id="-TW.234" from="668" to="667" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3142.61,-271.62 3119.89,-303.16" />
    <edge id="TW.235" from="668" to="669" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3142.61,-271.62 3167.60,-245.64" />
    <edge id="-TW.235" from="669" to="668" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3167.60,-245.64 3142.61,-271.62" />
    <edge id="TW.236" from="669" to="670" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3167.60,-245.64 3190.31,-219.66" />
    <edge id="-TW.236" from="670" to="669" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3190.31,-219.66 3167.60,-245.64" />
    <edge id="TW.237" from="671" to="680" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3048.40,-492.37 3088.21,-525.73 3117.75,-501.60" />
    <edge id="-TW.237" from="680" to="671" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3117.75,-501.60 3088.21,-525.73 3048.40,-492.37" />
    <edge id="TW.238" from="673" to="674" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3306.31,-317.88 3280.19,-345.71" />
    <edge id="-TW.238" from="674" to="673" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3280.19,-345.71 3306.31,-317.88" />
    <edge id="TW.239" from="674" to="675" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3280.19,-345.71 3250.65,-371.70" />
    <edge id="-TW.239" from="675" to="674" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3250.65,-371.70 3280.19,-345.71" />
    <edge id="TW.240" from="675" to="676" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3250.65,-371.70 3225.66,-397.68" />
    <edge id="-TW.240" from="676" to="675" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3225.66,-397.68 3250.65,-371.70" />
    <edge id="TW.241" from="676" to="677" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3225.66,-397.68 3192.72,-425.52" />
    <edge id="-TW.241" from="677" to="676" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3192.72,-425.52 3225.66,-397.68" />
    <edge id="TW.242" from="677" to="678" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3192.72,-425.52 3166.59,-449.64" />
    <edge id="-TW.242" from="678" to="677" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3166.59,-449.64 3192.72,-425.52" />
    <edge id="TW.243" from="678" to="679" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3166.59,-449.64 3142.74,-477.48" />
    <edge id="-TW.243" from="679" to="678" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3142.74,-477.48 3166.59,-449.64" />
    <edge id="TW.244" from="679" to="680" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3142.74,-477.48 3117.75,-501.60" />
    <edge id="-TW.244" from="680" to="679" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3117.75,-501.60 3142.74,-477.48" />
    <edge id="TW.245" from="698" to="699" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-154.86,-1659.82 -213.98,-1696.91" />
    <edge id="-TW.245" from="699" to="698" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-213.98,-1696.91 -154.86,-1659.82" />
    <edge id="TW.246" from="701" to="750" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="20.24,-1552.26 46.39,-1596.77" />
    <edge id="-TW.246" from="750" to="701" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="46.39,-1596.77 20.24,-1552.26" />
    <edge id="Route.315" from="703" to="707" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="556.84,-1281.47 527.28,-1233.25 498.86,-1201.73" />
    <edge id="-Route.315" from="707" to="703" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="498.86,-1201.73 527.28,-1233.25 556.84,-1281.47" />
    <edge id="S_TW.138" from="707" to="708" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="498.86,-1201.73 478.39,-1175.76" />
    <edge id="-S_TW.138" from="708" to="707" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="478.39,-1175.76 498.86,-1201.73" />
    <edge id="S_TW.139" from="716" to="719" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="901.17,-454.28 879.57,-459.85" />
    <edge id="-S_TW.139" from="719" to="716" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="879.57,-459.85 901.17,-454.28" />
    <edge id="S_TW.140" from="717" to="718" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="859.11,-450.58 844.33,-454.29" />
    <edge id="-S_TW.140" from="718" to="717" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="844.33,-454.29 859.11,-450.58" />
    <edge id="Route.316" from="733" to="746" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1456.01,630.76 -1587.83,638.22 -1678.74,675.34" />
    <edge id="-Route.316" from="746" to="733" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1678.74,675.34 -1587.83,638.22 -1456.01,630.76" />
    <edge id="TW.247" from="733" to="hp49" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1456.01,630.76 -1385.93,626.43" />
    <edge id="-TW.247" from="x1" to="hp49" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1296.10,620.87 -1385.93,626.43" />
    <edge id="Route.317" from="734" to="hp3" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1215.09,615.86 -1206.25,615.60" />
    <edge id="-Route.317" from="847" to="hp3" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1151.45,613.99 -1206.25,615.60" />
    <edge id="TW.248" from="734" to="hp50" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1215.09,615.86 -1255.59,618.37" />
    <edge id="-TW.248" from="x1" to="hp50" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1296.10,620.87 -1255.59,618.37" />
    <edge id="TW.249" from="738" to="900" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1088.61,40.92 1160.21,61.34" />
    <edge id="TW.250" from="738" to="905" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1088.61,40.92 1094.29,81.72 1061.32,103.97" />
    <edge id="TW.251" from="741" to="hp9" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1386.59,-635.92 1344.45,-553.61" />
    <edge id="-TW.251" from="924" to="hp9" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1271.72,-411.55 1344.45,-553.61" />
    <edge id="TW.252" from="744" to="840" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2944.03,1836.89 -2971.30,1831.34 -3001.97,1840.63" />
    <edge id="TW.253" from="744" to="843" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2944.03,1836.89 -3002.01,1772.02" />
    <edge id="TW.254" from="746" to="835" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1678.74,675.34 -1687.81,716.15 -1659.39,738.39" />
    <edge id="-TW.254" from="835" to="746" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1659.39,738.39 -1687.81,716.15 -1678.74,675.34" />
    <edge id="Route.318" from="759" to="760" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1252.31,-61.04 1198.87,22.40" />
    <edge id="TW.255" from="759" to="902" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1252.31,-61.04 1186.38,-46.22" />
    <edge id="-TW.256" from="912" to="759" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1252.34,-181.59 1252.31,-61.04" />
    <edge id="TW.257" from="760" to="900" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1198.87,22.40 1160.21,61.34" />
    <edge id="TW.258" from="760" to="901" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1198.87,22.40 1157.95,20.54" />
    <edge id="-TW.259" from="902" to="760" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1186.38,-46.22 1198.87,22.40" />
    <edge id="TW.260" from="760" to="903" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1198.87,22.40 1188.62,79.89 1235.21,115.14" />
    <edge id="-TW.260" from="903" to="760" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1235.21,115.14 1188.62,79.89 1198.87,22.40" />
    <edge id="TW.261" from="776" to="835" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-938.71,1782.32 -922.74,2092.03 -935.23,2149.52 -962.49,2184.76 -1010.20,2203.32 -1380.56,2223.81 -1439.64,2208.99 -1493.04,2170.06 -1513.51,2119.99 -1582.10,794.00 -1595.75,758.77 -1634.39,738.38 -1659.39,738.39" />
    <edge id="-TW.261" from="835" to="776" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1659.39,738.39 -1634.39,738.38 -1595.75,758.77 -1582.10,794.00 -1513.51,2119.99 -1493.04,2170.06 -1439.64,2208.99 -1380.56,2223.81 -1010.20,2203.32 -962.49,2184.76 -935.23,2149.52 -922.74,2092.03 -938.71,1782.32" />
    <edge id="TW.262" from="776" to="778" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-938.71,1782.32 -966.07,1303.85 -1002.56,654.76" />
    <edge id="-TW.262" from="778" to="776" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1002.56,654.76 -966.07,1303.85 -938.71,1782.32" />
    <edge id="TW.263" from="778" to="850" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1002.56,654.76 -1008.27,552.76" />
    <edge id="-TW.263" from="850" to="778" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1008.27,552.76 -1002.56,654.76" />
    <edge id="TW.264" from="780" to="hp51" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1051.24,1535.69 -1102.37,1541.26 -1154.10,1542.48" />
    <edge id="-TW.264" from="783" to="hp51" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1243.92,1548.24 -1181.91,1543.13 -1154.10,1542.48" />
    <edge id="TW.265" from="784" to="hp52" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1083.19,932.96 -1119.55,966.35 -1159.32,970.07 -1184.32,957.09 -1187.30,952.39" />
    <edge id="-TW.265" from="789" to="hp52" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1286.17,797.35 -1253.67,847.69 -1187.30,952.39" />
    <edge id="Route.319" from="784" to="848" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1083.19,932.96 -1100.29,662.20" />
    <edge id="-Route.319" from="848" to="784" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.29,662.20 -1083.19,932.96" />
    <edge id="TW.266" from="791" to="865" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1125.59,-639.69 -1160.84,-652.67 -1175.62,-674.92" />
    <edge id="TW.267" from="793" to="803" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-852.75,-495.09 -849.33,-426.47" />
    <edge id="-TW.267" from="803" to="793" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-849.33,-426.47 -852.75,-495.09" />
    <edge id="TW.268" from="794" to="802" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-848.19,-407.93 -844.77,-354.15" />
    <edge id="-TW.268" from="802" to="794" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-844.77,-354.15 -848.19,-407.93" />
    <edge id="TW.269" from="794" to="803" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-848.19,-407.93 -849.33,-426.47" />
    <edge id="-TW.269" from="803" to="794" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-849.33,-426.47 -848.19,-407.93" />
    <edge id="TW.270" from="795" to="801" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-842.49,-322.62 -841.35,-281.82" />
    <edge id="-TW.270" from="801" to="795" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-841.35,-281.82 -842.49,-322.62" />
    <edge id="TW.271" from="795" to="802" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-842.49,-322.62 -844.77,-354.15" />
    <edge id="-TW.271" from="802" to="795" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-844.77,-354.15 -842.49,-322.62" />
    <edge id="TW.272" from="796" to="797" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-837.93,-220.62 -835.65,-200.22" />
    <edge id="-TW.272" from="797" to="796" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-835.65,-200.22 -837.93,-220.62" />
    <edge id="TW.273" from="796" to="801" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-837.93,-220.62 -841.35,-281.82" />
    <edge id="-TW.273" from="801" to="796" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-841.35,-281.82 -837.93,-220.62" />
    <edge id="TW.274" from="797" to="798" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-835.65,-200.22 -834.51,-152.00" />
    <edge id="-TW.274" from="798" to="797" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-834.51,-152.00 -835.65,-200.22" />
    <edge id="TW.275" from="798" to="799" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-834.51,-152.00 -887.92,-98.21" />
    <edge id="-TW.275" from="799" to="798" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-887.92,-98.21 -834.51,-152.00" />
    <edge id="-TW.276" from="856" to="799" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1000.44,-103.75 -887.92,-98.21" />
    <edge id="TW.277" from="804" to="805" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-417.40,-554.49 -381.02,-528.53" />
    <edge id="-TW.277" from="805" to="804" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-381.02,-528.53 -417.40,-554.49" />
    <edge id="S_TW.141" from="804" to="810" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-417.40,-554.49 -457.19,-561.91" />
    <edge id="-S_TW.141" from="810" to="804" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-457.19,-561.91 -417.40,-554.49" />
    <edge id="TW.278" from="805" to="806" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-381.02,-528.53 -344.65,-504.43" />
    <edge id="-TW.278" from="806" to="805" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-344.65,-504.43 -381.02,-528.53" />
    <edge id="S_TW.142" from="805" to="809" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-381.02,-528.53 -407.17,-543.37" />
    <edge id="-S_TW.142" from="809" to="805" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-407.17,-543.37 -381.02,-528.53" />
    <edge id="S_TW.143" from="806" to="808" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-344.65,-504.43 -375.34,-517.41" />
    <edge id="-S_TW.143" from="808" to="806" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-375.34,-517.41 -344.65,-504.43" />
    <edge id="TW.279" from="813" to="816" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1140.24,-92.60 -1145.94,-146.38" />
    <edge id="-TW.279" from="816" to="813" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1145.94,-146.38 -1140.24,-92.60" />
    <edge id="TW.280" from="813" to="815" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1140.24,-92.60 -1131.15,-96.31 -1100.47,-109.30" />
    <edge id="-TW.280" from="815" to="813" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.47,-109.30 -1131.15,-96.31 -1140.24,-92.60" />
    <edge id="TW.281" from="815" to="856" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.47,-109.30 -1000.44,-103.75" />
    <edge id="-TW.282" from="857" to="815" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1049.33,-153.82 -1062.96,-124.14 -1100.47,-109.30" />
    <edge id="TW.283" from="815" to="854" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.47,-109.30 -1058.41,-96.32 -1043.63,-59.24" />
    <edge id="-TW.283" from="854" to="815" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1043.63,-59.24 -1058.41,-96.32 -1100.47,-109.30" />
    <edge id="TW.284" from="815" to="816" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.47,-109.30 -1131.16,-120.42 -1145.94,-146.38" />
    <edge id="-TW.284" from="816" to="815" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1145.94,-146.38 -1131.16,-120.42 -1100.47,-109.30" />
    <edge id="Route.320" from="819" to="871" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1105.25,-1153.41 -1100.68,-1073.66" />
    <edge id="-Route.320" from="871" to="819" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.68,-1073.66 -1105.25,-1153.41" />
    <edge id="TW.285" from="819" to="820" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1105.25,-1153.41 -1091.62,-1220.18 -1057.52,-1270.26" />
    <edge id="-TW.285" from="820" to="819" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1057.52,-1270.26 -1091.62,-1220.18 -1105.25,-1153.41" />
    <edge id="TW.286" from="820" to="827" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1057.52,-1270.26 -1163.23,-1177.50" />
    <edge id="-TW.286" from="827" to="820" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1163.23,-1177.50 -1057.52,-1270.26" />
    <edge id="TW.287" from="823" to="826" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1149.65,-1435.29 -1147.35,-1344.42 -1182.58,-1281.35 -1206.44,-1214.59" />
    <edge id="-TW.287" from="826" to="823" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1206.44,-1214.59 -1182.58,-1281.35 -1147.35,-1344.42 -1149.65,-1435.29" />
    <edge id="TW.288" from="827" to="829" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1163.23,-1177.50 -1221.21,-1186.76" />
    <edge id="-TW.288" from="829" to="827" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1221.21,-1186.76 -1163.23,-1177.50" />
    <edge id="Route.321" from="833" to="hp17" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1411.01,-1421.60 -1470.26,-1435.21 -1501.83,-1433.66" />
    <edge id="-Route.321" from="885" to="hp17" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1546.43,-1431.47 -1501.83,-1433.66" />
    <edge id="TW.289" from="840" to="842" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3001.97,1840.63 -2931.56,1779.39" />
    <edge id="-TW.289" from="842" to="840" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2931.56,1779.39 -3001.97,1840.63" />
    <edge id="-TW.290" from="843" to="842" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3002.01,1772.02 -2964.51,1788.68 -2931.56,1779.39" />
    <edge id="TW.291" from="847" to="849" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1151.45,613.99 -1107.14,556.49" />
    <edge id="-TW.291" from="849" to="847" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1107.14,556.49 -1151.45,613.99" />
    <edge id="TW.292" from="848" to="849" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1100.29,662.20 -1107.14,556.49" />
    <edge id="-TW.292" from="849" to="848" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1107.14,556.49 -1100.29,662.20" />
    <edge id="TW.293" from="850" to="851" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1008.27,552.76 -1036.78,46.47" />
    <edge id="-TW.293" from="851" to="850" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1036.78,46.47 -1008.27,552.76" />
    <edge id="-TW.294" from="852" to="851" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-985.65,-9.17 -1023.15,9.38 -1036.78,46.47" />
    <edge id="TW.295" from="851" to="854" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1036.78,46.47 -1043.63,-59.24" />
    <edge id="-TW.295" from="854" to="851" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1043.63,-59.24 -1036.78,46.47" />
    <edge id="TW.296" from="852" to="854" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-985.65,-9.17 -1026.57,-25.86 -1043.63,-59.24" />
    <edge id="-TW.297" from="857" to="854" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1049.33,-153.82 -1043.63,-59.24" />
    <edge id="TW.298" from="854" to="856" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1043.63,-59.24 -1032.27,-92.62 -1000.44,-103.75" />
    <edge id="-TW.299" from="857" to="856" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1049.33,-153.82 -1030.00,-120.44 -1000.44,-103.75" />
    <edge id="TW.300" from="869" to="872" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1149.55,-995.76 -1084.76,-1027.30" />
    <edge id="-TW.300" from="872" to="869" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1084.76,-1027.30 -1149.55,-995.76" />
    <edge id="TW.301" from="869" to="875" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1149.55,-995.76 -1108.62,-980.93 -1093.83,-949.41" />
    <edge id="Route.322" from="881" to="883" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1718.16,-1594.62 -1711.30,-1461.09" />
    <edge id="-Route.322" from="883" to="881" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1711.30,-1461.09 -1718.16,-1594.62" />
    <edge id="TW.302" from="883" to="884" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1711.30,-1461.09 -1689.69,-1436.99 -1651.03,-1425.88" />
    <edge id="-TW.302" from="884" to="883" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.03,-1425.88 -1689.69,-1436.99 -1711.30,-1461.09" />
    <edge id="TW.303" from="884" to="885" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.03,-1425.88 -1546.43,-1431.47" />
    <edge id="-TW.303" from="885" to="884" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1546.43,-1431.47 -1651.03,-1425.88" />
    <edge id="TW.304" from="884" to="886" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1651.03,-1425.88 -1608.96,-1409.20 -1593.03,-1372.11" />
    <edge id="-TW.304" from="886" to="884" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1593.03,-1372.11 -1608.96,-1409.20 -1651.03,-1425.88" />
    <edge id="TW.305" from="885" to="886" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1546.43,-1431.47 -1581.67,-1412.92 -1593.03,-1372.11" />
    <edge id="-TW.305" from="886" to="885" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1593.03,-1372.11 -1581.67,-1412.92 -1546.43,-1431.47" />
    <edge id="TW.306" from="893" to="894" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1632.75,-1179.23 -1697.57,-1218.15" />
    <edge id="-TW.306" from="894" to="893" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1697.57,-1218.15 -1632.75,-1179.23" />
    <edge id="TW.307" from="895" to="899" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1019.30,-40.70 1020.45,-94.48" />
    <edge id="TW.308" from="896" to="898" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1062.50,-90.76 1063.65,-131.56" />
    <edge id="-TW.309" from="899" to="896" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1020.45,-94.48 1062.50,-90.76" />
    <edge id="-TW.310" from="898" to="897" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1063.65,-131.56 1114.79,-129.69" />
    <edge id="-Route.323" from="899" to="898" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1020.45,-94.48 1063.65,-131.56" />
    <edge id="-TW.311" from="901" to="900" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1157.95,20.54 1160.21,61.34" />
    <edge id="TW.312" from="900" to="905" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1160.21,61.34 1123.84,87.29 1061.32,103.97" />
    <edge id="-TW.313" from="913" to="912" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1342.14,-200.11 1286.44,-207.54 1252.34,-181.59" />
    <edge id="-TW.314" from="919" to="912" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1203.47,-224.25 1252.34,-181.59" />
    <edge id="TW.315" from="913" to="hp53" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1342.14,-200.11 1365.04,-180.48" />
    <edge id="-TW.315" from="915" to="hp53" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1387.59,-161.15 1365.04,-180.48" />
    <edge id="TW.316" from="915" to="917" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1387.59,-161.15 1457.09,-145.77" />
    <edge id="-TW.316" from="917" to="915" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1457.09,-145.77 1387.59,-161.15" />
    <edge id="TW.317" from="915" to="hp54" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1387.59,-161.15 1420.94,-178.84" />
    <edge id="-TW.317" from="918" to="hp54" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1454.29,-196.54 1420.94,-178.84" />
    <edge id="TW.318" from="916" to="hp55" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1547.85,-136.99 1542.87,-137.48" />
    <edge id="-TW.318" from="917" to="hp55" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1457.09,-145.77 1542.87,-137.48" />
    <edge id="TW.319" from="921" to="922" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1197.82,-368.91 1267.16,-372.60" />
    <edge id="-TW.319" from="922" to="921" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1267.16,-372.60 1197.82,-368.91" />
    <edge id="TW.320" from="921" to="924" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1197.82,-368.91 1271.72,-411.55" />
    <edge id="-TW.320" from="924" to="921" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1271.72,-411.55 1197.82,-368.91" />
    <edge id="TW.321" from="921" to="926" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1197.82,-368.91 1146.68,-415.29" />
    <edge id="TW.322" from="922" to="925" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1267.16,-372.60 1243.29,-348.50" />
    <edge id="-TW.322" from="925" to="922" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1243.29,-348.50 1267.16,-372.60" />
    <edge id="TW.323" from="924" to="925" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1271.72,-411.55 1243.29,-348.50" />
    <edge id="-TW.323" from="925" to="924" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1243.29,-348.50 1271.72,-411.55" />
    <edge id="TW.324" from="926" to="930" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1146.68,-415.29 1144.42,-461.65" />
    <edge id="TW.325" from="927" to="928" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1141.02,-504.31 1138.76,-558.09" />
    <edge id="-Route.324" from="930" to="927" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1144.42,-461.65 1141.02,-504.31" />
    <edge id="TW.326" from="932" to="934" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1112.65,-702.75 1128.57,-723.15" />
    <edge id="-TW.326" from="934" to="932" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1128.57,-723.15 1112.65,-702.75" />
    <edge id="TW.327" from="933" to="934" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1106.97,-741.70 1128.57,-723.15" />
    <edge id="-TW.327" from="934" to="933" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1128.57,-723.15 1106.97,-741.70" />
    <edge id="RWY04.1" from="thr04" to="271" name="04" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1730.25,-1610.40 1815.56,-1513.07" />
    <edge id="RWY22.1" from="271" to="thr04" name="22" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1815.56,-1513.07 1730.25,-1610.40" />
    <edge id="RWY04.2" from="271" to="639" name="04" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1815.56,-1513.07 2204.68,-1069.11" />
    <edge id="RWY22.2" from="639" to="271" name="22" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="2204.68,-1069.11 1815.56,-1513.07" />
    <edge id="RWY04.3" from="639" to="298" name="04" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="2204.68,-1069.11 2852.97,-329.44" />
    <edge id="RWY22.3" from="298" to="639" name="22" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="2852.97,-329.44 2204.68,-1069.11" />
    <edge id="RWY04.4" from="298" to="300" name="04" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="2852.97,-329.44 3052.04,-102.32" />
    <edge id="RWY22.4" from="300" to="298" name="22" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3052.04,-102.32 2852.97,-329.44" />
    <edge id="RWY04.5" from="300" to="thr22" name="04" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3052.04,-102.32 3062.31,-90.60" />
    <edge id="RWY22.5" from="thr22" to="300" name="22" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3062.31,-90.60 3052.04,-102.32" />
    <edge id="RWY06.1" from="thr06" to="313" name="06" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1635.42,-3002.05 -880.98,-2528.51" />
    <edge id="RWY24.1" from="313" to="thr06" name="24" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-880.98,-2528.51 -1635.42,-3002.05" />
    <edge id="RWY06.2" from="313" to="500" name="06" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-880.98,-2528.51 -261.86,-2139.90" />
    <edge id="RWY24.2" from="500" to="313" name="24" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-261.86,-2139.90 -880.98,-2528.51" />
    <edge id="RWY06.3" from="500" to="263" name="06" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-261.86,-2139.90 -13.91,-1984.27" />
    <edge id="RWY24.3" from="263" to="500" name="24" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-13.91,-1984.27 -261.86,-2139.90" />
    <edge id="RWY06.4" from="263" to="261" name="06" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-13.91,-1984.27 505.00,-1658.56" />
    <edge id="RWY24.4" from="261" to="263" name="24" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="505.00,-1658.56 -13.91,-1984.27" />
    <edge id="RWY06.5" from="261" to="262" name="06" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="505.00,-1658.56 1006.60,-1343.71" />
    <edge id="RWY24.5" from="262" to="261" name="24" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1006.60,-1343.71 505.00,-1658.56" />
    <edge id="RWY06.6" from="262" to="258" name="06" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1006.60,-1343.71 1267.72,-1179.81" />
    <edge id="RWY24.6" from="258" to="262" name="24" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1267.72,-1179.81 1006.60,-1343.71" />
    <edge id="RWY06.7" from="258" to="thr24" name="06" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1267.72,-1179.81 1324.33,-1144.28" />
    <edge id="RWY24.7" from="thr24" to="258" name="24" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1324.33,-1144.28 1267.72,-1179.81" />
    <edge id="RWY09.1" from="thr09" to="474" name="09" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-806.14,197.31 -772.80,199.18" />
    <edge id="RWY27.1" from="474" to="thr09" name="27" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-772.80,199.18 -806.14,197.31" />
    <edge id="RWY09.2" from="474" to="312" name="09" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-772.80,199.18 312.29,260.09" />
    <edge id="RWY27.2" from="312" to="474" name="27" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="312.29,260.09 -772.80,199.18" />
    <edge id="RWY09.3" from="312" to="291" name="09" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="312.29,260.09 614.70,277.06" />
    <edge id="RWY27.3" from="291" to="312" name="27" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="614.70,277.06 312.29,260.09" />
    <edge id="RWY09.4" from="291" to="292" name="09" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="614.70,277.06 827.08,288.98" />
    <edge id="RWY27.4" from="292" to="291" name="27" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="827.08,288.98 614.70,277.06" />
    <edge id="RWY09.5" from="292" to="293" name="09" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="827.08,288.98 1280.68,314.44" />
    <edge id="RWY27.5" from="293" to="292" name="27" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1280.68,314.44 827.08,288.98" />
    <edge id="RWY09.6" from="293" to="xr09_18L" name="09" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1280.68,314.44 1483.11,325.80" />
    <edge id="RWY27.6" from="xr09_18L" to="293" name="27" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1483.11,325.80 1280.68,314.44" />
    <edge id="RWY09.7" from="xr09_18L" to="505" name="09" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1483.11,325.80 2630.86,390.23" />
    <edge id="RWY27.7" from="505" to="xr09_18L" name="27" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="2630.86,390.23 1483.11,325.80" />
    <edge id="RWY09.8" from="505" to="thr27" name="09" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="2630.86,390.23 2645.99,391.08" />
    <edge id="RWY27.8" from="thr27" to="505" name="27" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="2645.99,391.08 2630.86,390.23" />
    <edge id="RWY18C.1" from="thr18C" to="215" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1227.43,1841.40 -1230.03,1795.20" />
    <edge id="RWY36C.1" from="215" to="thr18C" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1230.03,1795.20 -1227.43,1841.40" />
    <edge id="RWY18C.2" from="215" to="783" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1230.03,1795.20 -1243.92,1548.24" />
    <edge id="RWY36C.2" from="783" to="215" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1243.92,1548.24 -1230.03,1795.20" />
    <edge id="RWY18C.3" from="783" to="217" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1243.92,1548.24 -1267.06,1136.93" />
    <edge id="RWY36C.3" from="217" to="783" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1267.06,1136.93 -1243.92,1548.24" />
    <edge id="RWY18C.4" from="217" to="789" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1267.06,1136.93 -1286.17,797.35" />
    <edge id="RWY36C.4" from="789" to="217" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1286.17,797.35 -1267.06,1136.93" />
    <edge id="RWY18C.5" from="789" to="x1" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1286.17,797.35 -1296.10,620.87" />
    <edge id="RWY36C.5" from="x1" to="789" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1296.10,620.87 -1286.17,797.35" />
    <edge id="RWY18C.6" from="x1" to="218" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1296.10,620.87 -1301.93,517.24" />
    <edge id="RWY36C.6" from="218" to="x1" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1301.93,517.24 -1296.10,620.87" />
    <edge id="RWY18C.7" from="218" to="220" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1301.93,517.24 -1312.34,332.24" />
    <edge id="RWY36C.7" from="220" to="218" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1312.34,332.24 -1301.93,517.24" />
    <edge id="RWY18C.8" from="220" to="221" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1312.34,332.24 -1338.76,-137.40" />
    <edge id="RWY36C.8" from="221" to="220" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1338.76,-137.40 -1312.34,332.24" />
    <edge id="RWY18C.9" from="221" to="749" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1338.76,-137.40 -1370.89,-708.58" />
    <edge id="RWY36C.9" from="749" to="221" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1370.89,-708.58 -1338.76,-137.40" />
    <edge id="RWY18C.10" from="749" to="467" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1370.89,-708.58 -1398.10,-1192.12" />
    <edge id="RWY36C.10" from="467" to="749" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1398.10,-1192.12 -1370.89,-708.58" />
    <edge id="RWY18C.11" from="467" to="242" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1398.10,-1192.12 -1408.87,-1383.61" />
    <edge id="RWY36C.11" from="242" to="467" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1408.87,-1383.61 -1398.10,-1192.12" />
    <edge id="RWY18C.12" from="242" to="833" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1408.87,-1383.61 -1411.01,-1421.60" />
    <edge id="RWY36C.12" from="833" to="242" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1411.01,-1421.60 -1408.87,-1383.61" />
    <edge id="RWY18C.13" from="833" to="832" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1411.01,-1421.60 -1411.32,-1427.16" />
    <edge id="RWY36C.13" from="832" to="833" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1411.32,-1427.16 -1411.01,-1421.60" />
    <edge id="RWY18C.14" from="832" to="thr36C" name="18C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1411.32,-1427.16 -1413.15,-1459.57" />
    <edge id="RWY36C.14" from="thr36C" to="832" name="36C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1413.15,-1459.57 -1411.32,-1427.16" />
    <edge id="RWY18L.1" from="thr18L" to="911" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1504.87,720.21 1504.24,708.64" />
    <edge id="RWY36R.1" from="911" to="thr18L" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1504.24,708.64 1504.87,720.21" />
    <edge id="RWY18L.2" from="911" to="294" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1504.24,708.64 1502.49,677.06" />
    <edge id="RWY36R.2" from="294" to="911" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1502.49,677.06 1504.24,708.64" />
    <edge id="RWY18L.3" from="294" to="xr09_18L" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1502.49,677.06 1483.11,325.80" />
    <edge id="RWY36R.3" from="xr09_18L" to="294" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1483.11,325.80 1502.49,677.06" />
    <edge id="RWY18L.4" from="xr09_18L" to="484" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1483.11,325.80 1472.07,125.61" />
    <edge id="RWY36R.4" from="484" to="xr09_18L" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1472.07,125.61 1483.11,325.80" />
    <edge id="RWY18L.5" from="484" to="917" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1472.07,125.61 1457.09,-145.77" />
    <edge id="RWY36R.5" from="917" to="484" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1457.09,-145.77 1472.07,125.61" />
    <edge id="RWY18L.6" from="917" to="918" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1457.09,-145.77 1454.29,-196.54" />
    <edge id="RWY36R.6" from="918" to="917" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1454.29,-196.54 1457.09,-145.77" />
    <edge id="RWY18L.7" from="918" to="647" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1454.29,-196.54 1450.36,-267.68" />
    <edge id="RWY36R.7" from="647" to="918" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1450.36,-267.68 1454.29,-196.54" />
    <edge id="RWY18L.8" from="647" to="275" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1450.36,-267.68 1427.24,-686.78" />
    <edge id="RWY36R.8" from="275" to="647" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1427.24,-686.78 1450.36,-267.68" />
    <edge id="RWY18L.9" from="275" to="259" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1427.24,-686.78 1399.01,-1198.40" />
    <edge id="RWY36R.9" from="259" to="275" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1399.01,-1198.40 1427.24,-686.78" />
    <edge id="RWY18L.10" from="259" to="264" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1399.01,-1198.40 1354.50,-2004.99" />
    <edge id="RWY36R.10" from="264" to="259" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1354.50,-2004.99 1399.01,-1198.40" />
    <edge id="RWY18L.11" from="264" to="301" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1354.50,-2004.99 1318.59,-2655.90" />
    <edge id="RWY36R.11" from="301" to="264" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1318.59,-2655.90 1354.50,-2004.99" />
    <edge id="RWY18L.12" from="301" to="thr36R" name="18L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1318.59,-2655.90 1317.62,-2673.33" />
    <edge id="RWY36R.12" from="thr36R" to="301" name="36R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="1317.62,-2673.33 1318.59,-2655.90" />
    <edge id="RWY18R.1" from="thr18R" to="199" name="18R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3142.16,5320.14 -3256.81,3272.59" />
    <edge id="RWY36L.1" from="199" to="thr18R" name="36L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3256.81,3272.59 -3142.16,5320.14" />
    <edge id="RWY18R.2" from="199" to="204" name="18R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3256.81,3272.59 -3290.55,2670.03" />
    <edge id="RWY36L.2" from="204" to="199" name="36L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3290.55,2670.03 -3256.81,3272.59" />
    <edge id="RWY18R.3" from="204" to="457" name="18R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3290.55,2670.03 -3320.99,2126.25" />
    <edge id="RWY36L.3" from="457" to="204" name="36L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3320.99,2126.25 -3290.55,2670.03" />
    <edge id="RWY18R.4" from="457" to="205" name="18R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3320.99,2126.25 -3350.91,1591.97" />
    <edge id="RWY36L.4" from="205" to="457" name="36L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3350.91,1591.97 -3320.99,2126.25" />
    <edge id="RWY18R.5" from="205" to="920" name="18R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3350.91,1591.97 -3352.92,1556.00" />
    <edge id="RWY36L.5" from="920" to="205" name="36L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3352.92,1556.00 -3350.91,1591.97" />
    <edge id="RWY18R.6" from="920" to="thr36L" name="18R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3352.92,1556.00 -3355.20,1515.35" />
    <edge id="RWY36L.6" from="thr36L" to="920" name="36L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3355.20,1515.35 -3352.92,1556.00" />
    <edge id="Route.23h" from="hp1" to="203" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3175.50,3114.76 -3095.57,2955.28 -3085.39,2881.10 -3119.82,2332.17" />
    <edge id="-Route.23h" from="hp1" to="199" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3175.50,3114.76 -3209.01,3181.61 -3256.81,3272.59" />
    <edge id="Route.32h" from="hp2" to="461" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1140.08,1791.69 -1138.67,1791.63 -1036.42,1786.05" />
    <edge id="-Route.32h" from="hp2" to="215" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1140.08,1791.69 -1230.03,1795.20" />
    <edge id="Route.317h" from="hp3" to="847" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1206.25,615.60 -1151.45,613.99" />
    <edge id="-Route.317h" from="hp3" to="734" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1206.25,615.60 -1215.09,615.86" />
    <edge id="TW.175h" from="hp4" to="813" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1231.15,172.98 -1153.86,13.12 -1140.24,-92.60" />
    <edge id="-TW.175h" from="hp4" to="469" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1231.15,172.98 -1256.10,224.56" />
    <edge id="Route.41h" from="hp5" to="224" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1263.11,-394.98 -1258.53,-404.13" />
    <edge id="-Route.41h" from="hp5" to="221" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1263.11,-394.98 -1314.20,-292.84 -1338.76,-137.40" />
    <edge id="Route.103h" from="hp6" to="hp32" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1487.55,-1227.26 1747.70,-1453.94" />
    <edge id="-Route.103h" from="hp6" to="259" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1487.55,-1227.26 1436.76,-1183.00 1399.01,-1198.40" />
    <edge id="Route.104h" from="hp7" to="hp33" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1356.90,-1177.87 1356.04,-1177.46 1340.51,-1161.21" />
    <edge id="-Route.104h" from="hp7" to="259" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1356.90,-1177.87 1399.01,-1198.40" />
    <edge id="Route.105h" from="hp8" to="265" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1440.63,-2077.69 1551.89,-2169.58" />
    <edge id="-Route.105h" from="hp8" to="264" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1440.63,-2077.69 1381.29,-2028.69 1354.50,-2004.99" />
    <edge id="TW.251h" from="hp9" to="924" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1344.45,-553.61 1271.72,-411.55" />
    <edge id="-TW.251h" from="hp9" to="741" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1344.45,-553.61 1386.59,-635.92" />
    <edge id="Route.299h" from="hp10" to="764" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="683.83,190.80 583.96,124.29" />
    <edge id="-Route.299h" from="hp10" to="482" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="683.83,190.80 726.02,218.89" />
    <edge id="-Route.127h" from="hp11" to="282" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="772.02,195.75 969.26,96.53" />
    <edge id="Route.127h" from="hp11" to="482" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="772.02,195.75 726.02,218.89" />
    <edge id="Route.141h" from="hp12" to="482" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="776.55,253.94 726.02,218.89" />
    <edge id="-Route.141h" from="hp12" to="292" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="776.55,253.94 827.08,288.98" />
    <edge id="Route.142h" from="hp13" to="hp36" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1286.94,404.93 1287.42,411.88 1295.34,541.70 1302.15,569.52 1318.05,595.49 1400.99,690.09 1413.58,699.23" />
    <edge id="-Route.142h" from="hp13" to="293" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1286.94,404.93 1280.68,314.44" />
    <edge id="Route.146h" from="hp14" to="299" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2921.61,-387.68 2990.40,-446.04" />
    <edge id="-Route.146h" from="hp14" to="298" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2921.61,-387.68 2852.97,-329.44" />
    <edge id="Route.164h" from="hp15" to="503" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-929.75,-2452.86 -1000.90,-2338.49" />
    <edge id="-Route.164h" from="hp15" to="313" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-929.75,-2452.86 -923.60,-2462.76 -880.98,-2528.51" />
    <edge id="Route.300h" from="hp16" to="903" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1381.79,123.12 1362.51,122.59 1235.21,115.14" />
    <edge id="-Route.300h" from="hp16" to="484" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1381.79,123.12 1472.07,125.61" />
    <edge id="Route.321h" from="hp17" to="885" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1501.83,-1433.66 -1546.43,-1431.47" />
    <edge id="-Route.321h" from="hp17" to="833" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1501.83,-1433.66 -1470.26,-1435.21 -1411.01,-1421.60" />
    <edge id="TW.120h" from="hp18" to="492" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="562.28,-1516.34 654.62,-1324.11" />
    <edge id="-TW.120h" from="hp18" to="261" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="562.28,-1516.34 522.77,-1598.60 505.00,-1658.56" />
    <edge id="TW.145h" from="hp19" to="670" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3120.95,-160.24 3190.31,-219.66" />
    <edge id="-TW.145h" from="hp19" to="300" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3120.95,-160.24 3080.00,-125.15 3052.04,-102.32" />
    <edge id="TW.173h" from="hp20" to="829" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1308.22,-1196.88 -1254.19,-1199.74 -1221.21,-1186.76" />
    <edge id="-TW.173h" from="hp20" to="467" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1308.22,-1196.88 -1398.10,-1192.12" />
    <edge id="TW.211h" from="hp21" to="643" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2136.66,-1010.17 1829.95,-737.77 1804.93,-711.82 1782.19,-680.30 1765.12,-645.07 1751.47,-607.98 1676.33,-264.92" />
    <edge id="-TW.211h" from="hp21" to="639" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2136.66,-1010.17 2159.74,-1030.66 2204.68,-1069.11" />
    <edge id="TW.217h" from="hp22" to="922" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1357.73,-312.99 1303.53,-357.76 1267.16,-372.60" />
    <edge id="-TW.217h" from="hp22" to="647" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1357.73,-312.99 1397.85,-279.84 1450.36,-267.68" />
    <edge id="TW.218h" from="hp23" to="648" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1540.85,-261.36 1649.04,-253.80" />
    <edge id="-TW.218h" from="hp23" to="647" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1540.85,-261.36 1450.36,-267.68" />
    <edge id="-Route.25h" from="hp24" to="207" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3263.85,1537.02 -3225.99,1540.34 -3186.20,1566.28" />
    <edge id="Route.25h" from="hp24" to="920" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3263.85,1537.02 -3268.03,1536.66 -3352.92,1556.00" />
    <edge id="-Route.33h" from="hp25" to="216" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1168.33,1289.64 -1161.51,1300.18 -1136.51,1313.16 -1063.79,1311.29" />
    <edge id="Route.33h" from="hp25" to="217" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1168.33,1289.64 -1267.06,1136.93" />
    <edge id="-Route.58h" from="hp26" to="234" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1321.24,-1428.19 -1299.72,-1418.56 -1234.89,-1329.56" />
    <edge id="Route.58h" from="hp26" to="832" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1321.24,-1428.19 -1357.71,-1444.51 -1411.32,-1427.16" />
    <edge id="-Route.83h" from="hp27" to="249" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="42.77,-1842.43 115.74,-1659.82" />
    <edge id="Route.83h" from="hp27" to="263" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="42.77,-1842.43 -13.91,-1984.27" />
    <edge id="Route.91h" from="hp28" to="253" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1083.02,-1189.48 1093.43,-1168.25 1096.83,-1136.72 1058.16,-1073.67" />
    <edge id="-Route.91h" from="hp28" to="252" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1083.02,-1189.48 1052.52,-1251.71" />
    <edge id="-Route.89h" from="hp29" to="251" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1013.94,-1232.84 995.67,-1223.91 941.08,-1146.02" />
    <edge id="Route.89h" from="hp29" to="252" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1013.94,-1232.84 1052.52,-1251.71" />
    <edge id="-Route.98h" from="hp30" to="255" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1224.30,-1100.80 1172.97,-1001.32" />
    <edge id="Route.98h" from="hp30" to="258" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1224.30,-1100.80 1233.25,-1118.14 1267.72,-1179.81" />
    <edge id="-Route.102h" from="hp31" to="257" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1299.29,-1053.73 1241.16,-936.39" />
    <edge id="Route.102h" from="hp31" to="thr24" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1299.29,-1053.73 1312.82,-1081.03 1324.33,-1144.28" />
    <edge id="-Route.103h2" from="hp32" to="hp6" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1747.70,-1453.94 1487.55,-1227.26" />
    <edge id="Route.103hh" from="hp32" to="271" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1747.70,-1453.94 1815.56,-1513.07" />
    <edge id="-Route.104h2" from="hp33" to="hp7" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1340.51,-1161.21 1356.04,-1177.46 1356.90,-1177.87" />
    <edge id="Route.104hh" from="hp33" to="thr24" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1340.51,-1161.21 1324.33,-1144.28" />
    <edge id="-Route.107h" from="hp34" to="270" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1883.06,-1572.59 1954.21,-1635.33" />
    <edge id="Route.107h" from="hp34" to="271" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1883.06,-1572.59 1815.56,-1513.07" />
    <edge id="TW.132h" from="hp35" to="290" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1194.05,219.44 1197.68,224.55" />
    <edge id="-Route.142h2" from="hp36" to="hp13" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1413.58,699.23 1400.99,690.09 1318.05,595.49 1302.15,569.52 1295.34,541.70 1287.42,411.88 1286.94,404.93" />
    <edge id="Route.142hh" from="hp36" to="911" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1413.58,699.23 1431.66,712.36 1504.24,708.64" />
    <edge id="-Route.144h" from="hp37" to="296" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2642.13,300.72 2649.08,147.22 2647.96,102.71 2615.04,24.80 2517.35,-71.69" />
    <edge id="Route.144h" from="hp37" to="505" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2642.13,300.72 2641.02,325.25 2630.86,390.23" />
    <edge id="-Route.145h" from="hp38" to="296" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2785.31,-270.10 2569.64,-80.93 2517.35,-71.69" />
    <edge id="Route.145h" from="hp38" to="298" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2785.31,-270.10 2852.97,-329.44" />
    <edge id="-Route.159h" from="hp39" to="306" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-783.62,108.43 -777.65,-1.79" />
    <edge id="Route.159h" from="hp39" to="474" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-783.62,108.43 -785.59,144.72 -772.80,199.18" />
    <edge id="-Route.272h" from="hp40" to="449" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-214.85,-2216.65 -192.40,-2253.28 -157.15,-2281.10 -111.66,-2273.68 -41.16,-2231.03 -3.64,-2221.75 15.69,-2216.19" />
    <edge id="Route.272h" from="hp40" to="500" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-214.85,-2216.65 -227.65,-2195.78 -261.86,-2139.90" />
    <edge id="-Route.274h" from="hp41" to="456" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3235.19,2048.86 -3128.01,1951.99" />
    <edge id="Route.274h" from="hp41" to="457" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3235.19,2048.86 -3277.89,2087.47 -3320.99,2126.25" />
    <edge id="-Route.284h" from="hp42" to="466" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1488.03,-1188.36 -1528.17,-1186.68" />
    <edge id="Route.284h" from="hp42" to="467" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1488.03,-1188.36 -1398.10,-1192.12" />
    <edge id="TW.191h" from="hp43" to="731" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-309.91,-2063.80 -387.96,-1937.99" />
    <edge id="-TW.191h" from="hp43" to="499" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-309.91,-2063.80 -291.32,-2093.78" />
    <edge id="Route.24h" from="hp44" to="203" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3209.32,2510.86 -3119.82,2332.17" />
    <edge id="-Route.24h" from="hp44" to="201" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3209.32,2510.86 -3227.60,2547.37" />
    <edge id="-Route.52h" from="hp45" to="229" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1294.65,-955.54 -1289.37,-966.05 -1241.63,-988.32" />
    <edge id="Route.52h" from="hp45" to="230" name="Route" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1294.65,-955.54 -1346.18,-852.91" />
    <edge id="-TW.121h" from="hp46" to="265" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1408.44,-2661.06 1408.76,-2661.08 1440.60,-2662.93 1462.21,-2666.63 1507.69,-2648.07 1529.28,-2596.14 1551.89,-2169.58" />
    <edge id="TW.121h" from="hp46" to="301" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1408.44,-2661.06 1349.63,-2657.39 1318.59,-2655.90" />
    <edge id="-TW.149h" from="hp47" to="311" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="164.36,161.64 130.48,139.09" />
    <edge id="TW.149h" from="hp47" to="312" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="164.36,161.64 312.29,260.09" />
    <edge id="-TW.166h" from="hp48" to="435" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2273.64,-1126.97 2343.98,-1186.36" />
    <edge id="TW.166h" from="hp48" to="639" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2273.64,-1126.97 2249.58,-1106.66 2204.68,-1069.11" />
    <edge id="-TW.247h" from="hp49" to="733" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1385.93,626.43 -1456.01,630.76" />
    <edge id="TW.247h" from="hp49" to="x1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1385.93,626.43 -1296.10,620.87" />
    <edge id="-TW.248h" from="hp50" to="734" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1255.59,618.37 -1215.09,615.86" />
    <edge id="TW.248h" from="hp50" to="x1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1255.59,618.37 -1296.10,620.87" />
    <edge id="-TW.264h" from="hp51" to="780" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1154.10,1542.48 -1102.37,1541.26 -1051.24,1535.69" />
    <edge id="TW.264h" from="hp51" to="783" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1154.10,1542.48 -1181.91,1543.13 -1243.92,1548.24" />
    <edge id="-TW.265h" from="hp52" to="784" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1187.30,952.39 -1184.32,957.09 -1159.32,970.07 -1119.55,966.35 -1083.19,932.96" />
    <edge id="TW.265h" from="hp52" to="789" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1187.30,952.39 -1253.67,847.69 -1286.17,797.35" />
    <edge id="-TW.315h" from="hp53" to="913" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1365.04,-180.48 1342.14,-200.11" />
    <edge id="TW.315h" from="hp53" to="915" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1365.04,-180.48 1387.59,-161.15" />
    <edge id="-TW.317h" from="hp54" to="915" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.94,-178.84 1387.59,-161.15" />
    <edge id="TW.317h" from="hp54" to="918" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1420.94,-178.84 1454.29,-196.54" />
    <edge id="-TW.318h" from="hp55" to="916" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1542.87,-137.48 1547.85,-136.99" />
    <edge id="TW.318h" from="hp55" to="917" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1542.87,-137.48 1457.09,-145.77" />
</edges>