<?xml version='1.0' encoding='UTF-8'?>
<edges version="1.20">
    <edge id="S_A1.1" from="0" to="247" name="A1" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2161.95,1842.01 2129.97,1849.90 2160.90,1774.77" />
    <edge id="-S_A1.1" from="247" to="0" name="A1" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2160.90,1774.77 2129.97,1849.90 2161.95,1842.01" />
    <edge id="S_A11.1" from="1" to="247" name="A11" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2095.52,1814.25 2124.92,1793.16 2160.90,1774.77" />
    <edge id="-S_A11.1" from="247" to="1" name="A11" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2160.90,1774.77 2124.92,1793.16 2095.52,1814.25" />
    <edge id="S_A13.1" from="2" to="246" name="A13" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2063.45,1765.84 2092.85,1744.75 2117.44,1680.47" />
    <edge id="-S_A13.1" from="246" to="2" name="A13" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2117.44,1680.47 2092.85,1744.75 2063.45,1765.84" />
    <edge id="S_A14.1" from="3" to="260" name="A14" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1938.31,1691.66 1908.90,1712.73 1774.18,1588.70" />
    <edge id="-S_A14.1" from="260" to="3" name="A14" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1908.90,1712.73 1938.31,1691.66" />
    <edge id="S_A15.1" from="4" to="246" name="A15" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2035.43,1712.88 2064.83,1691.79 2117.44,1680.47" />
    <edge id="-S_A15.1" from="246" to="4" name="A15" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2117.44,1680.47 2064.83,1691.79 2035.43,1712.88" />
    <edge id="S_A16.1" from="5" to="260" name="A16" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1920.12,1638.43 1890.71,1659.50 1774.18,1588.70" />
    <edge id="-S_A16.1" from="260" to="5" name="A16" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1890.71,1659.50 1920.12,1638.43" />
    <edge id="S_A17.1" from="6" to="245" name="A17" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2018.51,1654.76 2048.08,1634.27 2090.01,1620.76" />
    <edge id="-S_A17.1" from="245" to="6" name="A17" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2090.01,1620.76 2048.08,1634.27 2018.51,1654.76" />
    <edge id="S_A18.1" from="7" to="260" name="A18" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1890.73,1585.94 1861.32,1607.01 1774.18,1588.70" />
    <edge id="-S_A18.1" from="260" to="7" name="A18" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1861.32,1607.01 1890.73,1585.94" />
    <edge id="S_A19.1" from="8" to="245" name="A19" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1983.58,1603.89 2013.11,1583.25 2090.01,1620.76" />
    <edge id="-S_A19.1" from="245" to="8" name="A19" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2090.01,1620.76 2013.11,1583.25 1983.58,1603.89" />
    <edge id="S_A20.1" from="9" to="260" name="A20" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1865.31,1531.27 1835.91,1552.35 1774.18,1588.70" />
    <edge id="-S_A20.1" from="260" to="9" name="A20" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1835.91,1552.35 1865.31,1531.27" />
    <edge id="S_A21.1" from="10" to="244" name="A21" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1962.40,1548.18 1991.87,1527.32 1996.32,1418.30" />
    <edge id="-S_A21.1" from="244" to="10" name="A21" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1996.32,1418.30 1991.87,1527.32 1962.40,1548.18" />
    <edge id="S_A22.1" from="11" to="260" name="A22" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1838.63,1464.88 1809.23,1485.96 1774.18,1588.70" />
    <edge id="-S_A22.1" from="260" to="11" name="A22" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1809.23,1485.96 1838.63,1464.88" />
    <edge id="S_A23.1" from="12" to="244" name="A23" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1935.87,1494.92 1965.34,1474.06 1996.32,1418.30" />
    <edge id="-S_A23.1" from="244" to="12" name="A23" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1996.32,1418.30 1965.34,1474.06 1935.87,1494.92" />
    <edge id="S_A24.1" from="13" to="260" name="A24" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1808.85,1413.93 1779.45,1435.00 1774.18,1588.70" />
    <edge id="-S_A24.1" from="260" to="13" name="A24" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1779.45,1435.00 1808.85,1413.93" />
    <edge id="S_A25.1" from="14" to="244" name="A25" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1905.92,1429.13 1935.88,1410.01 1996.32,1418.30" />
    <edge id="-S_A25.1" from="244" to="14" name="A25" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1996.32,1418.30 1935.88,1410.01 1905.92,1429.13" />
    <edge id="S_A26.1" from="15" to="259" name="A26" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1773.72,1355.91 1765.06,1404.37 1689.21,1403.31" />
    <edge id="-S_A26.1" from="259" to="15" name="A26" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1689.21,1403.31 1765.06,1404.37 1773.72,1355.91" />
    <edge id="S_A28.1" from="16" to="259" name="A28" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1735.16,1343.09 1723.56,1390.05 1689.21,1403.31" />
    <edge id="-S_A28.1" from="259" to="16" name="A28" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1689.21,1403.31 1723.56,1390.05 1735.16,1343.09" />
    <edge id="S_A30.1" from="17" to="259" name="A30" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1696.32,1326.82 1682.60,1372.37 1689.21,1403.31" />
    <edge id="-S_A30.1" from="259" to="17" name="A30" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1689.21,1403.31 1682.60,1372.37 1696.32,1326.82" />
    <edge id="S_A34.1" from="18" to="259" name="A34" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1625.22,1303.66 1619.39,1353.13 1689.21,1403.31" />
    <edge id="-S_A34.1" from="259" to="18" name="A34" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1689.21,1403.31 1619.39,1353.13 1625.22,1303.66" />
    <edge id="S_A36.1" from="19" to="258" name="A36" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1585.19,1288.63 1576.88,1337.23 1484.33,1325.72" />
    <edge id="-S_A36.1" from="258" to="19" name="A36" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1484.33,1325.72 1576.88,1337.23 1585.19,1288.63" />
    <edge id="S_A38.1" from="20" to="258" name="A38" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1548.72,1270.16 1537.27,1317.20 1484.33,1325.72" />
    <edge id="-S_A38.1" from="258" to="20" name="A38" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1484.33,1325.72 1537.27,1317.20 1548.72,1270.16" />
    <edge id="S_A40.1" from="21" to="258" name="A40" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1509.19,1257.73 1495.96,1303.64 1484.33,1325.72" />
    <edge id="-S_A40.1" from="258" to="21" name="A40" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1484.33,1325.72 1495.96,1303.64 1509.19,1257.73" />
    <edge id="S_A50.1" from="22" to="260" name="A50" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1804.26,1719.24 1815.48,1672.06 1774.18,1588.70" />
    <edge id="-S_A50.1" from="260" to="22" name="A50" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1815.48,1672.06 1804.26,1719.24" />
    <edge id="S_A52.1" from="23" to="260" name="A52" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1735.46,1694.16 1746.41,1646.83 1774.18,1588.70" />
    <edge id="-S_A52.1" from="260" to="23" name="A52" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1746.41,1646.83 1735.46,1694.16" />
    <edge id="S_A54.1" from="24" to="254" name="A54" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1661.17,1666.35 1672.12,1619.02 1704.19,1563.46" />
    <edge id="-S_A54.1" from="254" to="24" name="A54" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1704.19,1563.46 1672.12,1619.02 1661.17,1666.35" />
    <edge id="S_A58.1" from="25" to="254" name="A58" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1578.58,1636.22 1589.56,1588.91 1704.19,1563.46" />
    <edge id="-S_A58.1" from="254" to="25" name="A58" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1704.19,1563.46 1589.56,1588.91 1578.58,1636.22" />
    <edge id="S_A62.1" from="26" to="253" name="A62" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1497.67,1605.12 1508.66,1557.81 1442.56,1466.07" />
    <edge id="-S_A62.1" from="253" to="26" name="A62" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1442.56,1466.07 1508.66,1557.81 1497.67,1605.12" />
    <edge id="S_A66.1" from="27" to="253" name="A66" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1414.11,1576.77 1425.05,1529.43 1442.56,1466.07" />
    <edge id="-S_A66.1" from="253" to="27" name="A66" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1442.56,1466.07 1425.05,1529.43 1414.11,1576.77" />
    <edge id="S_A69.1" from="28" to="252" name="A69" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1339.82,1548.03 1350.75,1500.70 1361.58,1430.10" />
    <edge id="-S_A69.1" from="252" to="28" name="A69" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1361.58,1430.10 1350.75,1500.70 1339.82,1548.03" />
    <edge id="S_B10.1" from="29" to="247" name="B10" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2211.52,1809.25 2200.74,1856.67 2160.90,1774.77" />
    <edge id="-S_B10.1" from="247" to="29" name="B10" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2160.90,1774.77 2200.74,1856.67 2211.52,1809.25" />
    <edge id="S_B20.1" from="30" to="247" name="B20" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2236.19,1725.98 2206.96,1747.62 2160.90,1774.77" />
    <edge id="-S_B20.1" from="247" to="30" name="B20" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2160.90,1774.77 2206.96,1747.62 2236.19,1725.98" />
    <edge id="S_B22.1" from="31" to="246" name="B22" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2204.53,1652.13 2176.45,1677.17 2117.44,1680.47" />
    <edge id="-S_B22.1" from="246" to="31" name="B22" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2117.44,1680.47 2176.45,1677.17 2204.53,1652.13" />
    <edge id="S_B23.1" from="32" to="242" name="B23" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2294.09,1610.57 2326.30,1605.38 2387.40,1570.47" />
    <edge id="-S_B23.1" from="242" to="32" name="B23" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2387.40,1570.47 2326.30,1605.38 2294.09,1610.57" />
    <edge id="S_B24.1" from="33" to="245" name="B24" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2172.95,1597.43 2143.50,1618.33 2090.01,1620.76" />
    <edge id="-S_B24.1" from="245" to="33" name="B24" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2090.01,1620.76 2143.50,1618.33 2172.95,1597.43" />
    <edge id="S_B25.1" from="34" to="245" name="B25" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2157.61,1545.69 2125.23,1546.26 2090.01,1620.76" />
    <edge id="-S_B25.1" from="245" to="34" name="B25" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2090.01,1620.76 2125.23,1546.26 2157.61,1545.69" />
    <edge id="S_B26.1" from="35" to="319" name="B26" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2162.01,1489.64 2133.99,1464.47 2086.60,1360.78" />
    <edge id="-S_B26.1" from="319" to="35" name="B26" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2086.60,1360.78 2133.99,1464.47 2162.01,1489.64" />
    <edge id="S_B27.1" from="36" to="319" name="B27" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2245.82,1496.77 2243.96,1446.57 2086.60,1360.78" />
    <edge id="-S_B27.1" from="319" to="36" name="B27" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2086.60,1360.78 2243.96,1446.57 2245.82,1496.77" />
    <edge id="S_B28.1" from="37" to="242" name="B28" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2276.05,1543.24 2304.62,1519.56 2387.40,1570.47" />
    <edge id="-S_B28.1" from="242" to="37" name="B28" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2387.40,1570.47 2304.62,1519.56 2276.05,1543.24" />
    <edge id="S_B42.1" from="38" to="242" name="B42" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2440.14,1662.03 2416.97,1626.91 2387.40,1570.47" />
    <edge id="-S_B42.1" from="242" to="38" name="B42" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2387.40,1570.47 2416.97,1626.91 2440.14,1662.03" />
    <edge id="S_B43.1" from="39" to="239" name="B43" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2471.89,1767.10 2484.98,1813.09 2443.99,1876.71" />
    <edge id="-S_B43.1" from="239" to="39" name="B43" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2443.99,1876.71 2484.98,1813.09 2471.89,1767.10" />
    <edge id="S_B44.1" from="40" to="238" name="B44" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2543.86,1736.76 2557.89,1782.07 2572.88,1819.76" />
    <edge id="-S_B44.1" from="238" to="40" name="B44" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2572.88,1819.76 2557.89,1782.07 2543.86,1736.76" />
    <edge id="S_B45.1" from="41" to="237" name="B45" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2593.96,1712.17 2619.70,1742.64 2648.19,1784.91" />
    <edge id="-S_B45.1" from="237" to="41" name="B45" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2648.19,1784.91 2619.70,1742.64 2593.96,1712.17" />
    <edge id="S_B46.1" from="42" to="237" name="B46" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2627.71,1667.53 2660.09,1667.23 2648.19,1784.91" />
    <edge id="-S_B46.1" from="237" to="42" name="B46" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2648.19,1784.91 2660.09,1667.23 2627.71,1667.53" />
    <edge id="S_B47.1" from="43" to="320" name="B47" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2551.12,1613.56 2537.63,1567.85 2451.12,1496.15" />
    <edge id="-S_B47.1" from="320" to="43" name="B47" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2451.12,1496.15 2537.63,1567.85 2551.12,1613.56" />
    <edge id="S_B48.1" from="44" to="320" name="B48" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2496.26,1631.81 2481.04,1587.43 2451.12,1496.15" />
    <edge id="-S_B48.1" from="320" to="44" name="B48" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2451.12,1496.15 2481.04,1587.43 2496.26,1631.81" />
    <edge id="S_C2.1" from="45" to="239" name="C2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2406.98,1935.92 2375.14,1926.85 2443.99,1876.71" />
    <edge id="-S_C2.1" from="239" to="45" name="C2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2443.99,1876.71 2375.14,1926.85 2406.98,1935.92" />
    <edge id="S_C4.1" from="46" to="239" name="C4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2479.51,1952.61 2467.60,1905.86 2443.99,1876.71" />
    <edge id="-S_C4.1" from="239" to="46" name="C4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2443.99,1876.71 2467.60,1905.86 2479.51,1952.61" />
    <edge id="S_C5.1" from="47" to="239" name="C5" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2536.69,1930.83 2524.97,1883.96 2443.99,1876.71" />
    <edge id="-S_C5.1" from="239" to="47" name="C5" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2443.99,1876.71 2524.97,1883.96 2536.69,1930.83" />
    <edge id="S_C6.1" from="48" to="238" name="C6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2596.60,1910.20 2584.88,1863.34 2572.88,1819.76" />
    <edge id="-S_C6.1" from="238" to="48" name="C6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2572.88,1819.76 2584.88,1863.34 2596.60,1910.20" />
    <edge id="S_C8.1" from="49" to="237" name="C8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2671.49,1876.88 2659.74,1830.03 2648.19,1784.91" />
    <edge id="-S_C8.1" from="237" to="49" name="C8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2648.19,1784.91 2659.74,1830.03 2671.49,1876.88" />
    <edge id="S_C11.1" from="50" to="236" name="C11" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2736.34,1850.19 2724.28,1803.53 2735.36,1742.98" />
    <edge id="-S_C11.1" from="236" to="50" name="C11" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2735.36,1742.98 2724.28,1803.53 2736.34,1850.19" />
    <edge id="S_C13.1" from="51" to="310" name="C13" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2804.61,1817.00 2797.74,1767.87 2831.84,1701.55" />
    <edge id="-S_C13.1" from="310" to="51" name="C13" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2831.84,1701.55 2797.74,1767.87 2804.61,1817.00" />
    <edge id="S_C14.1" from="52" to="311" name="C14" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2860.66,1833.60 2871.66,1786.30 2901.96,1726.51" />
    <edge id="-S_C14.1" from="311" to="52" name="C14" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2901.96,1726.51 2871.66,1786.30 2860.66,1833.60" />
    <edge id="S_C15.1" from="53" to="311" name="C15" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2942.72,1863.36 2954.09,1816.27 2901.96,1726.51" />
    <edge id="-S_C15.1" from="311" to="53" name="C15" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2901.96,1726.51 2954.09,1816.27 2942.72,1863.36" />
    <edge id="S_C16.1" from="54" to="312" name="C16" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3022.37,1895.69 3033.74,1848.59 3067.92,1789.87" />
    <edge id="-S_C16.1" from="312" to="54" name="C16" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3067.92,1789.87 3033.74,1848.59 3022.37,1895.69" />
    <edge id="S_D1.1" from="55" to="314" name="D1" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3350.38,2015.17 3360.03,1967.16 3406.24,1915.28" />
    <edge id="-S_D1.1" from="314" to="55" name="D1" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3406.24,1915.28 3360.03,1967.16 3350.38,2015.17" />
    <edge id="S_D5.1" from="56" to="313" name="D5" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3200.37,1960.51 3211.13,1913.08 3285.45,1871.00" />
    <edge id="-S_D5.1" from="313" to="56" name="D5" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3285.45,1871.00 3211.13,1913.08 3200.37,1960.51" />
    <edge id="S_D8.1" from="57" to="312" name="D8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3124.02,1933.80 3134.78,1886.37 3067.92,1789.87" />
    <edge id="-S_D8.1" from="312" to="57" name="D8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3067.92,1789.87 3134.78,1886.37 3124.02,1933.80" />
    <edge id="S_D4.1" from="58" to="313" name="D4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3275.74,1987.51 3286.50,1940.08 3285.45,1871.00" />
    <edge id="-S_D4.1" from="313" to="58" name="D4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3285.45,1871.00 3286.50,1940.08 3275.74,1987.51" />
    <edge id="S_E2.1" from="59" to="314" name="E2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3424.26,2044.30 3435.01,1996.86 3406.24,1915.28" />
    <edge id="-S_E2.1" from="314" to="59" name="E2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3406.24,1915.28 3435.01,1996.86 3424.26,2044.30" />
    <edge id="S_E5.1" from="60" to="315" name="E5" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3513.67,2077.13 3524.42,2029.69 3551.98,1969.70" />
    <edge id="-S_E5.1" from="315" to="60" name="E5" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3551.98,1969.70 3524.42,2029.69 3513.67,2077.13" />
    <edge id="S_E6.1" from="61" to="316" name="E6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3588.45,2105.72 3599.50,2058.44 3610.87,1990.67" />
    <edge id="-S_E6.1" from="316" to="61" name="E6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3610.87,1990.67 3599.50,2058.44 3588.45,2105.72" />
    <edge id="S_E9.1" from="62" to="308" name="E9" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3662.61,2131.70 3673.65,2084.42 3677.44,2015.49" />
    <edge id="-S_E9.1" from="308" to="62" name="E9" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3677.44,2015.49 3673.65,2084.42 3662.61,2131.70" />
    <edge id="S_F211.1" from="63" to="325" name="F211" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="238.53,780.79 208.07,763.72 236.65,673.77" />
    <edge id="-S_F211.1" from="325" to="63" name="F211" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="236.65,673.77 208.07,763.72 238.53,780.79" />
    <edge id="S_F212.1" from="64" to="235" name="F212" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="211.02,850.53 180.68,832.94 126.40,780.04" />
    <edge id="-S_F212.1" from="235" to="64" name="F212" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="126.40,780.04 180.68,832.94 211.02,850.53" />
    <edge id="S_F213.1" from="65" to="325" name="F213" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="327.54,818.00 357.92,835.42 236.65,673.77" />
    <edge id="-S_F213.1" from="325" to="65" name="F213" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="236.65,673.77 357.92,835.42 327.54,818.00" />
    <edge id="S_F214.1" from="66" to="325" name="F214" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="302.71,888.43 333.09,905.85 236.65,673.77" />
    <edge id="-S_F214.1" from="325" to="66" name="F214" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="236.65,673.77 333.09,905.85 302.71,888.43" />
    <edge id="S_F215.1" from="67" to="326" name="F215" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="515.74,883.26 485.53,865.16 634.91,821.71" />
    <edge id="-S_F215.1" from="326" to="67" name="F215" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 485.53,865.16 515.74,883.26" />
    <edge id="S_F216.1" from="68" to="261" name="F216" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="489.87,954.08 459.66,935.97 511.60,1154.88" />
    <edge id="-S_F216.1" from="261" to="68" name="F216" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="511.60,1154.88 459.66,935.97 489.87,954.08" />
    <edge id="S_F218.1" from="69" to="326" name="F218" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="691.66,948.35 661.20,931.28 634.91,821.71" />
    <edge id="-S_F218.1" from="326" to="69" name="F218" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 661.20,931.28 691.66,948.35" />
    <edge id="S_F219.1" from="70" to="326" name="F219" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="667.69,1008.92 637.23,991.85 634.91,821.71" />
    <edge id="-S_F219.1" from="326" to="70" name="F219" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 637.23,991.85 667.69,1008.92" />
    <edge id="S_F221.1" from="71" to="235" name="F221" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="57.13,682.26 87.51,699.70 126.40,780.04" />
    <edge id="-S_F221.1" from="235" to="71" name="F221" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="126.40,780.04 87.51,699.70 57.13,682.26" />
    <edge id="S_F223.1" from="72" to="235" name="F223" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="41.01,719.51 71.39,736.95 126.40,780.04" />
    <edge id="-S_F223.1" from="235" to="72" name="F223" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="126.40,780.04 71.39,736.95 41.01,719.51" />
    <edge id="S_F225.1" from="73" to="235" name="F225" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="25.69,756.76 56.07,774.20 126.40,780.04" />
    <edge id="-S_F225.1" from="235" to="73" name="F225" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="126.40,780.04 56.07,774.20 25.69,756.76" />
    <edge id="S_F231.1" from="74" to="221" name="F231" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-410.11,615.89 -398.87,568.73 -380.53,505.93" />
    <edge id="-S_F231.1" from="221" to="74" name="F231" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-380.53,505.93 -398.87,568.73 -410.11,615.89" />
    <edge id="S_F232.1" from="75" to="221" name="F232" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-505.90,579.09 -494.67,531.93 -380.53,505.93" />
    <edge id="-S_F232.1" from="221" to="75" name="F232" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-380.53,505.93 -494.67,531.93 -505.90,579.09" />
    <edge id="S_F233.1" from="76" to="329" name="F233" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-603.92,544.15 -592.69,496.99 -605.74,325.01" />
    <edge id="-S_F233.1" from="329" to="76" name="F233" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-605.74,325.01 -592.69,496.99 -603.92,544.15" />
    <edge id="S_F234.1" from="77" to="222" name="F234" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-699.27,508.72 -688.04,461.55 -750.68,368.46" />
    <edge id="-S_F234.1" from="222" to="77" name="F234" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-750.68,368.46 -688.04,461.55 -699.27,508.72" />
    <edge id="S_F235.1" from="78" to="222" name="F235" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-786.09,477.90 -774.73,430.81 -750.68,368.46" />
    <edge id="-S_F235.1" from="222" to="78" name="F235" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-750.68,368.46 -774.73,430.81 -786.09,477.90" />
    <edge id="S_F237.1" from="79" to="229" name="F237" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-928.52,524.40 -916.93,477.45 -868.47,420.93" />
    <edge id="-S_F237.1" from="229" to="79" name="F237" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-868.47,420.93 -916.93,477.45 -928.52,524.40" />
    <edge id="S_F238.1" from="80" to="228" name="F238" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1017.93,496.53 -1006.33,449.58 -1012.64,372.49" />
    <edge id="-S_F238.1" from="228" to="80" name="F238" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1012.64,372.49 -1006.33,449.58 -1017.93,496.53" />
    <edge id="S_G1.1" from="81" to="353" name="G1" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3051.37,-103.47 3021.99,-82.27 3333.61,630.31" />
    <edge id="-S_G1.1" from="353" to="81" name="G1" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3021.99,-82.27 3051.37,-103.47" />
    <edge id="S_G2.1" from="82" to="353" name="G2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3198.81,-123.39 3228.27,-144.33 3333.61,630.31" />
    <edge id="-S_G2.1" from="353" to="82" name="G2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3228.27,-144.33 3198.81,-123.39" />
    <edge id="S_G3.1" from="83" to="353" name="G3" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3068.99,-63.03 3039.61,-41.84 3333.61,630.31" />
    <edge id="-S_G3.1" from="353" to="83" name="G3" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3039.61,-41.84 3068.99,-63.03" />
    <edge id="S_G4.1" from="84" to="353" name="G4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3229.07,-54.05 3258.53,-74.99 3333.61,630.31" />
    <edge id="-S_G4.1" from="353" to="84" name="G4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3258.53,-74.99 3229.07,-54.05" />
    <edge id="S_G5.1" from="85" to="353" name="G5" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3086.91,-24.14 3057.53,-2.95 3333.61,630.31" />
    <edge id="-S_G5.1" from="353" to="85" name="G5" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3057.53,-2.95 3086.91,-24.14" />
    <edge id="S_G6.1" from="86" to="353" name="G6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3262.00,13.51 3291.46,-7.43 3333.61,630.31" />
    <edge id="-S_G6.1" from="353" to="86" name="G6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3291.46,-7.43 3262.00,13.51" />
    <edge id="S_G7.1" from="87" to="353" name="G7" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3118.11,33.89 3088.73,55.09 3333.61,630.31" />
    <edge id="-S_G7.1" from="353" to="87" name="G7" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3088.73,55.09 3118.11,33.89" />
    <edge id="S_G8.1" from="88" to="353" name="G8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3288.69,83.74 3318.15,62.80 3333.61,630.31" />
    <edge id="-S_G8.1" from="353" to="88" name="G8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3318.15,62.80 3288.69,83.74" />
    <edge id="S_G9.1" from="89" to="353" name="G9" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3156.55,115.31 3127.17,136.50 3333.61,630.31" />
    <edge id="-S_G9.1" from="353" to="89" name="G9" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3127.17,136.50 3156.55,115.31" />
    <edge id="S_G10.1" from="90" to="353" name="G10" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3326.51,179.74 3355.97,158.80 3333.61,630.31" />
    <edge id="-S_G10.1" from="353" to="90" name="G10" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3355.97,158.80 3326.51,179.74" />
    <edge id="S_G11.1" from="91" to="353" name="G11" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3203.73,216.65 3174.35,237.85 3333.61,630.31" />
    <edge id="-S_G11.1" from="353" to="91" name="G11" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3174.35,237.85 3203.73,216.65" />
    <edge id="S_G12.1" from="92" to="353" name="G12" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3355.88,249.08 3385.33,228.14 3333.61,630.31" />
    <edge id="-S_G12.1" from="353" to="92" name="G12" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3385.33,228.14 3355.88,249.08" />
    <edge id="S_G13.1" from="93" to="353" name="G13" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3243.78,297.55 3214.40,318.74 3333.61,630.31" />
    <edge id="-S_G13.1" from="353" to="93" name="G13" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3214.40,318.74 3243.78,297.55" />
    <edge id="S_G14.1" from="94" to="353" name="G14" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3387.91,317.09 3417.37,296.15 3333.61,630.31" />
    <edge id="-S_G14.1" from="353" to="94" name="G14" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3417.37,296.15 3387.91,317.09" />
    <edge id="S_G15.1" from="95" to="353" name="G15" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3274.03,374.44 3244.65,395.64 3333.61,630.31" />
    <edge id="-S_G15.1" from="353" to="95" name="G15" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3244.65,395.64 3274.03,374.44" />
    <edge id="S_H2.1" from="96" to="353" name="H2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2914.92,-84.05 2945.46,-67.30 3333.61,630.31" />
    <edge id="-S_H2.1" from="353" to="96" name="H2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 2945.46,-67.30 2914.92,-84.05" />
    <edge id="S_H4.1" from="97" to="353" name="H4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2895.64,-29.67 2926.18,-12.92 3333.61,630.31" />
    <edge id="-S_H4.1" from="353" to="97" name="H4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 2926.18,-12.92 2895.64,-29.67" />
    <edge id="S_H6.1" from="98" to="353" name="H6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2873.79,32.38 2904.33,49.14 3333.61,630.31" />
    <edge id="-S_H6.1" from="353" to="98" name="H6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 2904.33,49.14 2873.79,32.38" />
    <edge id="S_H8.1" from="99" to="353" name="H8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2845.53,99.56 2876.06,116.31 3333.61,630.31" />
    <edge id="-S_H8.1" from="353" to="99" name="H8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 2876.06,116.31 2845.53,99.56" />
    <edge id="S_H12.1" from="100" to="353" name="H12" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2815.97,185.28 2846.50,202.04 3333.61,630.31" />
    <edge id="-S_H12.1" from="353" to="100" name="H12" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 2846.50,202.04 2815.97,185.28" />
    <edge id="S_H322.1" from="101" to="210" name="H322" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3561.17,320.05 3531.64,340.72 3549.88,606.82" />
    <edge id="-S_H322.1" from="210" to="101" name="H322" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3549.88,606.82 3531.64,340.72 3561.17,320.05" />
    <edge id="S_H323.1" from="102" to="210" name="H323" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3547.53,281.73 3518.00,302.39 3549.88,606.82" />
    <edge id="-S_H323.1" from="210" to="102" name="H323" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3549.88,606.82 3518.00,302.39 3547.53,281.73" />
    <edge id="S_H322.2" from="103" to="210" name="H322" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3561.17,320.05 3531.64,340.72 3549.88,606.82" />
    <edge id="-S_H322.2" from="210" to="103" name="H322" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3549.88,606.82 3531.64,340.72 3561.17,320.05" />
    <edge id="S_J2.1" from="104" to="209" name="J2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2598.97,-48.27 2584.87,-93.53 1975.28,20.72" />
    <edge id="-S_J2.1" from="209" to="104" name="J2" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 2584.87,-93.53 2598.97,-48.27" />
    <edge id="S_J4.1" from="105" to="209" name="J4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2538.75,-20.47 2524.66,-65.73 1975.28,20.72" />
    <edge id="-S_J4.1" from="209" to="105" name="J4" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 2524.66,-65.73 2538.75,-20.47" />
    <edge id="S_J6.1" from="106" to="209" name="J6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2498.83,-1.66 2484.73,-46.92 1975.28,20.72" />
    <edge id="-S_J6.1" from="209" to="106" name="J6" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 2484.73,-46.92 2498.83,-1.66" />
    <edge id="S_J8.1" from="107" to="209" name="J8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2458.28,16.84 2444.19,-28.43 1975.28,20.72" />
    <edge id="-S_J8.1" from="209" to="107" name="J8" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 2444.19,-28.43 2458.28,16.84" />
    <edge id="S_J10.1" from="108" to="209" name="J10" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2401.03,30.39 2386.93,-14.88 1975.28,20.72" />
    <edge id="-S_J10.1" from="209" to="108" name="J10" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 2386.93,-14.88 2401.03,30.39" />
    <edge id="S_J12.1" from="109" to="209" name="J12" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2363.23,64.40 2332.68,47.72 1975.28,20.72" />
    <edge id="-S_J12.1" from="209" to="109" name="J12" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 2332.68,47.72 2363.23,64.40" />
    <edge id="S_S_H401.1" from="110" to="197" name="S/H401" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1198.15,-281.21 1187.21,-233.87 541.91,-407.23" />
    <edge id="-S_S_H401.1" from="197" to="110" name="S/H401" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 1187.21,-233.87 1198.15,-281.21" />
    <edge id="S_S_H402.1" from="111" to="197" name="S/H402" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1101.46,-314.14 1090.52,-266.81 541.91,-407.23" />
    <edge id="-S_S_H402.1" from="197" to="111" name="S/H402" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 1090.52,-266.81 1101.46,-314.14" />
    <edge id="S_S403.1" from="112" to="197" name="S403" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1230.99,-271.48 1220.05,-224.14 541.91,-407.23" />
    <edge id="-S_S403.1" from="197" to="112" name="S403" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 1220.05,-224.14 1230.99,-271.48" />
    <edge id="S_S404.1" from="113" to="197" name="S404" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1072.72,-323.52 1061.78,-276.19 541.91,-407.23" />
    <edge id="-S_S404.1" from="197" to="113" name="S404" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 1061.78,-276.19 1072.72,-323.52" />
    <edge id="S_S406.1" from="114" to="197" name="S406" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1044.05,-333.66 1033.11,-286.32 541.91,-407.23" />
    <edge id="-S_S406.1" from="197" to="114" name="S406" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 1033.11,-286.32 1044.05,-333.66" />
    <edge id="S_S408.1" from="115" to="197" name="S408" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1015.18,-343.87 1004.24,-296.54 541.91,-407.23" />
    <edge id="-S_S408.1" from="197" to="115" name="S408" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 1004.24,-296.54 1015.18,-343.87" />
    <edge id="S_S410.1" from="116" to="197" name="S410" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="986.40,-353.92 975.46,-306.59 541.91,-407.23" />
    <edge id="-S_S410.1" from="197" to="116" name="S410" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 975.46,-306.59 986.40,-353.92" />
    <edge id="S_S412.1" from="117" to="197" name="S412" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="956.37,-367.12 945.43,-319.79 541.91,-407.23" />
    <edge id="-S_S412.1" from="197" to="117" name="S412" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 945.43,-319.79 956.37,-367.12" />
    <edge id="S_S414.1" from="118" to="197" name="S414" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="927.40,-377.21 916.46,-329.87 541.91,-407.23" />
    <edge id="-S_S414.1" from="197" to="118" name="S414" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 916.46,-329.87 927.40,-377.21" />
    <edge id="S_S416.1" from="119" to="197" name="S416" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="895.50,-388.59 884.57,-341.26 541.91,-407.23" />
    <edge id="-S_S416.1" from="197" to="119" name="S416" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 884.57,-341.26 895.50,-388.59" />
    <edge id="S_S418.1" from="120" to="197" name="S418" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="866.51,-398.35 855.57,-351.01 541.91,-407.23" />
    <edge id="-S_S418.1" from="197" to="120" name="S418" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 855.57,-351.01 866.51,-398.35" />
    <edge id="S_S420.1" from="121" to="197" name="S420" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="837.96,-409.67 827.02,-362.34 541.91,-407.23" />
    <edge id="-S_S420.1" from="197" to="121" name="S420" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 827.02,-362.34 837.96,-409.67" />
    <edge id="S_S501.1" from="122" to="209" name="S501" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1689.52,-291.79 1659.27,-309.80 1975.28,20.72" />
    <edge id="-S_S501.1" from="209" to="122" name="S501" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1659.27,-309.80 1689.52,-291.79" />
    <edge id="S_S503.1" from="123" to="209" name="S503" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1663.07,-236.30 1632.83,-254.30 1975.28,20.72" />
    <edge id="-S_S503.1" from="209" to="123" name="S503" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1632.83,-254.30 1663.07,-236.30" />
    <edge id="S_S504.1" from="124" to="209" name="S504" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1500.46,-291.44 1530.91,-274.30 1975.28,20.72" />
    <edge id="-S_S504.1" from="209" to="124" name="S504" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1530.91,-274.30 1500.46,-291.44" />
    <edge id="S_S505.1" from="125" to="209" name="S505" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1640.05,-169.87 1609.81,-187.88 1975.28,20.72" />
    <edge id="-S_S505.1" from="209" to="125" name="S505" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1609.81,-187.88 1640.05,-169.87" />
    <edge id="S_S506.1" from="126" to="209" name="S506" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1475.73,-228.01 1506.18,-210.88 1975.28,20.72" />
    <edge id="-S_S506.1" from="209" to="126" name="S506" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1506.18,-210.88 1475.73,-228.01" />
    <edge id="S_S507.1" from="127" to="209" name="S507" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1618.69,-110.63 1588.45,-128.64 1975.28,20.72" />
    <edge id="-S_S507.1" from="209" to="127" name="S507" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1588.45,-128.64 1618.69,-110.63" />
    <edge id="S_S508.1" from="128" to="209" name="S508" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1453.80,-167.22 1484.25,-150.09 1975.28,20.72" />
    <edge id="-S_S508.1" from="209" to="128" name="S508" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1484.25,-150.09 1453.80,-167.22" />
    <edge id="S_S601.1" from="129" to="209" name="S601" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1933.70,-134.91 1903.46,-152.92 1975.28,20.72" />
    <edge id="-S_S601.1" from="209" to="129" name="S601" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1903.46,-152.92 1933.70,-134.91" />
    <edge id="S_S602.1" from="130" to="209" name="S602" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1746.80,-198.10 1777.16,-180.57 1975.28,20.72" />
    <edge id="-S_S602.1" from="209" to="130" name="S602" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1777.16,-180.57 1746.80,-198.10" />
    <edge id="S_S603.1" from="131" to="209" name="S603" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1905.12,-58.50 1874.88,-76.50 1975.28,20.72" />
    <edge id="-S_S603.1" from="209" to="131" name="S603" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1874.88,-76.50 1905.12,-58.50" />
    <edge id="S_S604.1" from="132" to="209" name="S604" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1721.42,-121.60 1751.77,-104.08 1975.28,20.72" />
    <edge id="-S_S604.1" from="209" to="132" name="S604" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1751.77,-104.08 1721.42,-121.60" />
    <edge id="S_V92.1" from="133" to="302" name="V92" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4278.38,1922.19 4288.72,1874.53 4296.05,1889.43" />
    <edge id="-S_V92.1" from="302" to="133" name="V92" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4296.05,1889.43 4288.72,1874.53 4278.38,1922.19" />
    <edge id="S_V93.1" from="134" to="302" name="V93" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4244.28,1909.84 4254.62,1862.18 4296.05,1889.43" />
    <edge id="-S_V93.1" from="302" to="134" name="V93" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4296.05,1889.43 4254.62,1862.18 4244.28,1909.84" />
    <edge id="S_V94.1" from="135" to="303" name="V94" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4209.99,1897.68 4220.33,1850.01 4190.04,1850.48" />
    <edge id="-S_V94.1" from="303" to="135" name="V94" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4190.04,1850.48 4220.33,1850.01 4209.99,1897.68" />
    <edge id="S_V95.1" from="136" to="303" name="V95" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4176.50,1884.58 4186.84,1836.91 4190.04,1850.48" />
    <edge id="-S_V95.1" from="303" to="136" name="V95" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4190.04,1850.48 4186.84,1836.91 4176.50,1884.58" />
    <edge id="S_V96.1" from="137" to="303" name="V96" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4142.88,1870.74 4153.22,1823.08 4190.04,1850.48" />
    <edge id="-S_V96.1" from="303" to="137" name="V96" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4190.04,1850.48 4153.22,1823.08 4142.88,1870.74" />
    <edge id="S_V97.1" from="138" to="303" name="V97" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4108.16,1857.37 4118.50,1809.71 4190.04,1850.48" />
    <edge id="-S_V97.1" from="303" to="138" name="V97" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4190.04,1850.48 4118.50,1809.71 4108.16,1857.37" />
    <edge id="S_V98.1" from="139" to="304" name="V98" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4074.72,1843.68 4085.05,1796.02 4020.01,1788.67" />
    <edge id="-S_V98.1" from="304" to="139" name="V98" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4020.01,1788.67 4085.05,1796.02 4074.72,1843.68" />
    <edge id="S_V99.1" from="140" to="304" name="V99" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4039.99,1833.17 4050.33,1785.51 4020.01,1788.67" />
    <edge id="-S_V99.1" from="304" to="140" name="V99" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4020.01,1788.67 4050.33,1785.51 4039.99,1833.17" />
    <edge id="S_V100.1" from="141" to="304" name="V100" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4005.92,1819.35 4016.26,1771.68 4020.01,1788.67" />
    <edge id="-S_V100.1" from="304" to="141" name="V100" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4020.01,1788.67 4016.26,1771.68 4005.92,1819.35" />
    <edge id="S_V101.1" from="142" to="304" name="V101" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3971.40,1806.80 3982.58,1759.60 4020.01,1788.67" />
    <edge id="-S_V101.1" from="304" to="142" name="V101" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="4020.01,1788.67 3982.58,1759.60 3971.40,1806.80" />
    <edge id="S_V102.1" from="143" to="220" name="V102" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3936.68,1795.33 3947.86,1748.13 3952.66,1665.02" />
    <edge id="-S_V102.1" from="220" to="143" name="V102" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3952.66,1665.02 3947.86,1748.13 3936.68,1795.33" />
    <edge id="S_V106.1" from="144" to="296" name="V106" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3714.41,1856.26 3724.74,1808.60 3709.88,1755.19" />
    <edge id="-S_V106.1" from="296" to="144" name="V106" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3709.88,1755.19 3724.74,1808.60 3714.41,1856.26" />
    <edge id="S_V107.1" from="145" to="308" name="V107" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3690.26,1934.07 3679.48,1981.49 3677.44,2015.49" />
    <edge id="-S_V107.1" from="308" to="145" name="V107" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3677.44,2015.49 3679.48,1981.49 3690.26,1934.07" />
    <edge id="S_V108.1" from="146" to="296" name="V108" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3666.63,1839.07 3676.96,1791.41 3709.88,1755.19" />
    <edge id="-S_V108.1" from="296" to="146" name="V108" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3709.88,1755.19 3676.96,1791.41 3666.63,1839.07" />
    <edge id="S_V109.1" from="147" to="316" name="V109" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3642.90,1917.30 3632.11,1964.72 3610.87,1990.67" />
    <edge id="-S_V109.1" from="316" to="147" name="V109" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3610.87,1990.67 3632.11,1964.72 3642.90,1917.30" />
    <edge id="S_V110.1" from="148" to="297" name="V110" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3611.45,1820.07 3621.78,1772.40 3643.81,1730.40" />
    <edge id="-S_V110.1" from="297" to="148" name="V110" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3643.81,1730.40 3621.78,1772.40 3611.45,1820.07" />
    <edge id="S_V111.1" from="149" to="315" name="V111" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3587.66,1897.22 3576.87,1944.64 3551.98,1969.70" />
    <edge id="-S_V111.1" from="315" to="149" name="V111" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3551.98,1969.70 3576.87,1944.64 3587.66,1897.22" />
    <edge id="S_V112.1" from="150" to="297" name="V112" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3566.01,1796.69 3576.34,1749.03 3643.81,1730.40" />
    <edge id="-S_V112.1" from="297" to="150" name="V112" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3643.81,1730.40 3576.34,1749.03 3566.01,1796.69" />
    <edge id="S_V113.1" from="151" to="314" name="V113" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3493.05,1859.03 3482.27,1906.45 3406.24,1915.28" />
    <edge id="-S_V113.1" from="314" to="151" name="V113" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3406.24,1915.28 3482.27,1906.45 3493.05,1859.03" />
    <edge id="S_V114.1" from="152" to="297" name="V114" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3516.36,1783.15 3526.69,1735.49 3643.81,1730.40" />
    <edge id="-S_V114.1" from="297" to="152" name="V114" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3643.81,1730.40 3526.69,1735.49 3516.36,1783.15" />
    <edge id="S_V115.1" from="153" to="314" name="V115" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3438.26,1840.88 3427.47,1888.30 3406.24,1915.28" />
    <edge id="-S_V115.1" from="314" to="153" name="V115" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3406.24,1915.28 3427.47,1888.30 3438.26,1840.88" />
    <edge id="S_V116.1" from="154" to="298" name="V116" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3461.47,1762.70 3471.80,1715.03 3448.01,1658.31" />
    <edge id="-S_V116.1" from="298" to="154" name="V116" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3448.01,1658.31 3471.80,1715.03 3461.47,1762.70" />
    <edge id="S_V117.1" from="155" to="314" name="V117" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3390.16,1824.33 3379.37,1871.75 3406.24,1915.28" />
    <edge id="-S_V117.1" from="314" to="155" name="V117" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3406.24,1915.28 3379.37,1871.75 3390.16,1824.33" />
    <edge id="S_V118.1" from="156" to="298" name="V118" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3415.61,1737.95 3425.94,1690.29 3448.01,1658.31" />
    <edge id="-S_V118.1" from="298" to="156" name="V118" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3448.01,1658.31 3425.94,1690.29 3415.61,1737.95" />
    <edge id="S_V119.1" from="157" to="313" name="V119" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3232.22,1759.68 3221.27,1807.01 3285.45,1871.00" />
    <edge id="-S_V119.1" from="313" to="157" name="V119" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3285.45,1871.00 3221.27,1807.01 3232.22,1759.68" />
    <edge id="S_V121.1" from="158" to="312" name="V121" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3175.45,1736.68 3163.17,1783.22 3067.92,1789.87" />
    <edge id="-S_V121.1" from="312" to="158" name="V121" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3067.92,1789.87 3163.17,1783.22 3175.45,1736.68" />
    <edge id="S_V123.1" from="159" to="312" name="V123" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3121.30,1719.12 3109.01,1765.66 3067.92,1789.87" />
    <edge id="-S_V123.1" from="312" to="159" name="V123" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3067.92,1789.87 3109.01,1765.66 3121.30,1719.12" />
    <edge id="S_V125.1" from="160" to="312" name="V125" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3062.22,1699.93 3051.31,1747.28 3067.92,1789.87" />
    <edge id="-S_V125.1" from="312" to="160" name="V125" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="3067.92,1789.87 3051.31,1747.28 3062.22,1699.93" />
    <edge id="S_V127.1" from="161" to="311" name="V127" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2977.84,1650.23 2966.93,1697.58 2901.96,1726.51" />
    <edge id="-S_V127.1" from="311" to="161" name="V127" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2901.96,1726.51 2966.93,1697.58 2977.84,1650.23" />
    <edge id="S_V130.1" from="162" to="311" name="V130" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2889.02,1630.85 2878.11,1678.20 2901.96,1726.51" />
    <edge id="-S_V130.1" from="311" to="162" name="V130" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="2901.96,1726.51 2878.11,1678.20 2889.02,1630.85" />
    <edge id="S_V144.1" from="163" to="259" name="V144" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1612.34,1445.41 1591.51,1406.92 1689.21,1403.31" />
    <edge id="-S_V144.1" from="259" to="163" name="V144" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1689.21,1403.31 1591.51,1406.92 1612.34,1445.41" />
    <edge id="S_V153.1" from="164" to="321" name="V153" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1357.29,992.83 1345.72,1039.79 1321.52,1076.85" />
    <edge id="-S_V153.1" from="321" to="164" name="V153" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1321.52,1076.85 1345.72,1039.79 1357.29,992.83" />
    <edge id="S_V155.1" from="165" to="321" name="V155" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1306.68,972.44 1295.11,1019.41 1321.52,1076.85" />
    <edge id="-S_V155.1" from="321" to="165" name="V155" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1321.52,1076.85 1295.11,1019.41 1306.68,972.44" />
    <edge id="S_V157.1" from="166" to="321" name="V157" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1261.64,953.90 1250.07,1000.87 1321.52,1076.85" />
    <edge id="-S_V157.1" from="321" to="166" name="V157" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1321.52,1076.85 1250.07,1000.87 1261.64,953.90" />
    <edge id="S_V158.1" from="167" to="287" name="V158" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1210.25,933.53 1198.68,980.50 1234.56,829.05" />
    <edge id="-S_V158.1" from="287" to="167" name="V158" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1234.56,829.05 1198.68,980.50 1210.25,933.53" />
    <edge id="S_V160.1" from="168" to="287" name="V160" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1157.22,916.00 1146.02,963.19 1234.56,829.05" />
    <edge id="-S_V160.1" from="287" to="168" name="V160" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1234.56,829.05 1146.02,963.19 1157.22,916.00" />
    <edge id="S_V162.1" from="169" to="287" name="V162" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1112.88,896.69 1101.69,943.88 1234.56,829.05" />
    <edge id="-S_V162.1" from="287" to="169" name="V162" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1234.56,829.05 1101.69,943.88 1112.88,896.69" />
    <edge id="S_V163.1" from="170" to="287" name="V163" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1061.31,872.30 1050.17,919.52 1234.56,829.05" />
    <edge id="-S_V163.1" from="287" to="170" name="V163" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="1234.56,829.05 1050.17,919.52 1061.31,872.30" />
    <edge id="S_V164.1" from="171" to="326" name="V164" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="753.72,761.83 742.39,808.94 634.91,821.71" />
    <edge id="-S_V164.1" from="326" to="171" name="V164" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 742.39,808.94 753.72,761.83" />
    <edge id="S_V166.1" from="172" to="326" name="V166" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="588.23,693.13 576.90,740.24 634.91,821.71" />
    <edge id="-S_V166.1" from="326" to="172" name="V166" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 576.90,740.24 588.23,693.13" />
    <edge id="S_V167.1" from="173" to="326" name="V167" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="520.83,668.04 509.50,715.15 634.91,821.71" />
    <edge id="-S_V167.1" from="326" to="173" name="V167" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 509.50,715.15 520.83,668.04" />
    <edge id="S_V168.1" from="174" to="281" name="V168" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="453.43,641.98 442.11,689.09 409.65,523.30" />
    <edge id="-S_V168.1" from="281" to="174" name="V168" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="409.65,523.30 442.11,689.09 453.43,641.98" />
    <edge id="S_V169.1" from="175" to="281" name="V169" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="375.87,611.32 364.54,658.43 409.65,523.30" />
    <edge id="-S_V169.1" from="281" to="175" name="V169" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="409.65,523.30 364.54,658.43 375.87,611.32" />
    <edge id="S_V170.1" from="176" to="325" name="V170" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="307.99,587.94 296.67,635.05 236.65,673.77" />
    <edge id="-S_V170.1" from="325" to="176" name="V170" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="236.65,673.77 296.67,635.05 307.99,587.94" />
    <edge id="S_V171A.1" from="177" to="327" name="V171A" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="113.80,519.89 102.48,567.00 119.22,598.82" />
    <edge id="-S_V171A.1" from="327" to="177" name="V171A" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="119.22,598.82 102.48,567.00 113.80,519.89" />
    <edge id="S_V171B.1" from="178" to="327" name="V171B" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="83.33,501.24 72.01,548.35 119.22,598.82" />
    <edge id="-S_V171B.1" from="327" to="178" name="V171B" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="119.22,598.82 72.01,548.35 83.33,501.24" />
    <edge id="S_V172.1" from="179" to="327" name="V172" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="51.28,487.31 39.96,534.42 119.22,598.82" />
    <edge id="-S_V172.1" from="327" to="179" name="V172" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="119.22,598.82 39.96,534.42 51.28,487.31" />
    <edge id="S_V173A.1" from="180" to="327" name="V173A" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="17.72,477.72 6.40,524.84 119.22,598.82" />
    <edge id="-S_V173A.1" from="327" to="180" name="V173A" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="119.22,598.82 6.40,524.84 17.72,477.72" />
    <edge id="S_V173B.1" from="181" to="282" name="V173B" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-16.32,467.95 -27.64,515.06 -56.72,350.03" />
    <edge id="-S_V173B.1" from="282" to="181" name="V173B" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-56.72,350.03 -27.64,515.06 -16.32,467.95" />
    <edge id="S_V174.1" from="182" to="282" name="V174" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-86.95,433.88 -98.27,480.99 -56.72,350.03" />
    <edge id="-S_V174.1" from="282" to="182" name="V174" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-56.72,350.03 -98.27,480.99 -86.95,433.88" />
    <edge id="S_V175.1" from="183" to="282" name="V175" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-140.46,415.09 -151.66,462.27 -56.72,350.03" />
    <edge id="-S_V175.1" from="282" to="183" name="V175" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-56.72,350.03 -151.66,462.27 -140.46,415.09" />
    <edge id="S_V176.1" from="184" to="330" name="V176" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-194.51,392.97 -205.71,440.15 -333.01,427.83" />
    <edge id="-S_V176.1" from="330" to="184" name="V176" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-333.01,427.83 -205.71,440.15 -194.51,392.97" />
    <edge id="S_V177.1" from="185" to="330" name="V177" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-242.69,377.06 -253.89,424.24 -333.01,427.83" />
    <edge id="-S_V177.1" from="330" to="185" name="V177" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-333.01,427.83 -253.89,424.24 -242.69,377.06" />
    <edge id="S_V178.1" from="186" to="330" name="V178" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-289.68,357.15 -300.88,404.33 -333.01,427.83" />
    <edge id="-S_V178.1" from="330" to="186" name="V178" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-333.01,427.83 -300.88,404.33 -289.68,357.15" />
    <edge id="S_V266.1" from="187" to="234" name="V266" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1122.81,529.40 -1111.44,482.31 -1086.23,485.84" />
    <edge id="-S_V266.1" from="234" to="187" name="V266" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1086.23,485.84 -1111.44,482.31 -1122.81,529.40" />
    <edge id="S_V267.1" from="188" to="233" name="V267" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1162.96,515.08 -1151.56,468.01 -1178.24,452.08" />
    <edge id="-S_V267.1" from="233" to="188" name="V267" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1178.24,452.08 -1151.56,468.01 -1162.96,515.08" />
    <edge id="S_V268.1" from="189" to="233" name="V268" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1203.33,500.61 -1191.93,453.54 -1178.24,452.08" />
    <edge id="-S_V268.1" from="233" to="189" name="V268" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1178.24,452.08 -1191.93,453.54 -1203.33,500.61" />
    <edge id="S_V269.1" from="190" to="232" name="V269" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1242.44,482.75 -1230.90,435.77 -1204.67,441.52" />
    <edge id="-S_V269.1" from="232" to="190" name="V269" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1204.67,441.52 -1230.90,435.77 -1242.44,482.75" />
    <edge id="S_V270.1" from="191" to="232" name="V270" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1280.78,463.64 -1269.24,416.66 -1204.67,441.52" />
    <edge id="-S_V270.1" from="232" to="191" name="V270" priority="1" numLanes="1" speed="5.14" width="15.00" allow="aircraft" spreadType="center" shape="-1204.67,441.52 -1269.24,416.66 -1280.78,463.64" />
    <edge id="S.1" from="197" to="355" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 573.35,-499.88 91.69,-666.80 -339.11,-826.62" />
    <edge id="-S.1" from="355" to="197" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-339.11,-826.62 91.69,-666.80 573.35,-499.88 541.91,-407.23" />
    <edge id="R.1" from="197" to="208" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="541.91,-407.23 1943.12,113.83" />
    <edge id="-R.1" from="208" to="197" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1943.12,113.83 541.91,-407.23" />
    <edge id="S.2" from="208" to="209" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1943.12,113.83 1975.28,20.72" />
    <edge id="-S.2" from="209" to="208" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 1943.12,113.83" />
    <edge id="R.2" from="208" to="353" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1943.12,113.83 3333.61,630.31" />
    <edge id="-R.2" from="353" to="208" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 1943.12,113.83" />
    <edge id="S.3" from="209" to="210" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1975.28,20.72 3549.88,606.82" />
    <edge id="-S.3" from="210" to="209" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3549.88,606.82 1975.28,20.72" />
    <edge id="S.4" from="210" to="220" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3549.88,606.82 3725.34,670.63 3810.29,723.60 3876.62,788.84 3929.36,880.40 3972.27,994.28 3989.57,1065.50 3993.28,1148.00 3977.65,1535.15 3974.84,1593.57 3952.66,1665.02" />
    <edge id="-S.4" from="220" to="210" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3952.66,1665.02 3974.84,1593.57 3977.65,1535.15 3993.28,1148.00 3989.57,1065.50 3972.27,994.28 3929.36,880.40 3876.62,788.84 3810.29,723.60 3725.34,670.63 3549.88,606.82" />
    <edge id="S.5" from="220" to="305" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3952.66,1665.02 3891.60,1741.21" />
    <edge id="-S.5" from="305" to="220" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3891.60,1741.21 3952.66,1665.02" />
    <edge id="NN.1" from="221" to="222" name="NN" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-380.53,505.93 -750.68,368.46" />
    <edge id="-NN.1" from="222" to="221" name="NN" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-750.68,368.46 -380.53,505.93" />
    <edge id="NN.2" from="221" to="330" name="NN" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-380.53,505.93 -333.01,427.83" />
    <edge id="-NN.2" from="330" to="221" name="NN" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-333.01,427.83 -380.53,505.93" />
    <edge id="NN.3" from="222" to="230" name="NN" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-750.68,368.46 -838.11,335.31" />
    <edge id="-NN.3" from="230" to="222" name="NN" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-838.11,335.31 -750.68,368.46" />
    <edge id="P1.1" from="228" to="231" name="P1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1012.64,372.49 -1128.45,363.23 -1169.35,349.10" />
    <edge id="-P1.1" from="231" to="228" name="P1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1169.35,349.10 -1128.45,363.23 -1012.64,372.49" />
    <edge id="P1.2" from="228" to="229" name="P1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1012.64,372.49 -868.47,420.93" />
    <edge id="-P1.2" from="229" to="228" name="P1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-868.47,420.93 -1012.64,372.49" />
    <edge id="P1.3" from="229" to="230" name="P1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-868.47,420.93 -838.11,335.31" />
    <edge id="-P1.3" from="230" to="229" name="P1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-838.11,335.31 -868.47,420.93" />
    <edge id="P1.4" from="231" to="270" name="P1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1169.35,349.10 -1230.60,327.99 -1420.89,297.97 -1653.78,272.11 -1690.29,284.53 -2270.18,567.47" />
    <edge id="-P1.4" from="270" to="231" name="P1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2270.18,567.47 -1690.29,284.53 -1653.78,272.11 -1420.89,297.97 -1230.60,327.99 -1169.35,349.10" />
    <edge id="N19.1" from="231" to="232" name="N19" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1169.35,349.10 -1204.67,441.52" />
    <edge id="-N19.1" from="232" to="231" name="N19" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1204.67,441.52 -1169.35,349.10" />
    <edge id="N19.2" from="232" to="233" name="N19" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1204.67,441.52 -1178.24,452.08" />
    <edge id="-N19.2" from="233" to="232" name="N19" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1178.24,452.08 -1204.67,441.52" />
    <edge id="N19.3" from="233" to="234" name="N19" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1178.24,452.08 -1086.23,485.84" />
    <edge id="-N19.3" from="234" to="233" name="N19" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1086.23,485.84 -1178.24,452.08" />
    <edge id="N14.1" from="235" to="328" name="N14" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="126.40,780.04 178.66,635.60" />
    <edge id="-N14.1" from="328" to="235" name="N14" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="178.66,635.60 126.40,780.04" />
    <edge id="N3.1" from="236" to="237" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2735.36,1742.98 2648.19,1784.91" />
    <edge id="-N3.1" from="237" to="236" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2648.19,1784.91 2735.36,1742.98" />
    <edge id="N3.2" from="236" to="318" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2735.36,1742.98 2774.12,1645.10" />
    <edge id="-N3.2" from="318" to="236" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2774.12,1645.10 2735.36,1742.98" />
    <edge id="N3.3" from="237" to="238" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2648.19,1784.91 2572.88,1819.76" />
    <edge id="-N3.3" from="238" to="237" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2572.88,1819.76 2648.19,1784.91" />
    <edge id="N3.4" from="238" to="239" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2572.88,1819.76 2443.99,1876.71" />
    <edge id="-N3.4" from="239" to="238" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2443.99,1876.71 2572.88,1819.76" />
    <edge id="N4.1" from="242" to="320" name="N4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2387.40,1570.47 2432.24,1523.34 2451.12,1496.15" />
    <edge id="-N4.1" from="320" to="242" name="N4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2451.12,1496.15 2432.24,1523.34 2387.40,1570.47" />
    <edge id="N5.1" from="244" to="245" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1996.32,1418.30 2090.01,1620.76" />
    <edge id="-N5.1" from="245" to="244" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2090.01,1620.76 1996.32,1418.30" />
    <edge id="N5.2" from="244" to="324" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1996.32,1418.30 1993.04,1326.06" />
    <edge id="-N5.2" from="324" to="244" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1993.04,1326.06 1996.32,1418.30" />
    <edge id="N5.3" from="245" to="246" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2090.01,1620.76 2117.44,1680.47" />
    <edge id="-N5.3" from="246" to="245" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2117.44,1680.47 2090.01,1620.76" />
    <edge id="N5.4" from="246" to="247" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2117.44,1680.47 2160.90,1774.77" />
    <edge id="-N5.4" from="247" to="246" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2160.90,1774.77 2117.44,1680.47" />
    <edge id="N8.1" from="252" to="322" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1361.58,1430.10 1318.29,1277.04 1330.46,1210.41 1367.33,1121.98 1392.09,1103.03" />
    <edge id="-N8.1" from="322" to="252" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1392.09,1103.03 1367.33,1121.98 1330.46,1210.41 1318.29,1277.04 1361.58,1430.10" />
    <edge id="N8.2" from="252" to="253" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1361.58,1430.10 1442.56,1466.07" />
    <edge id="-N8.2" from="253" to="252" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1442.56,1466.07 1361.58,1430.10" />
    <edge id="N8.3" from="253" to="254" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1442.56,1466.07 1704.19,1563.46" />
    <edge id="-N8.3" from="254" to="253" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1704.19,1563.46 1442.56,1466.07" />
    <edge id="N8.4" from="254" to="260" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1704.19,1563.46 1774.18,1588.70" />
    <edge id="-N8.4" from="260" to="254" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1704.19,1563.46" />
    <edge id="N7.1" from="258" to="323" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1484.33,1325.72 1398.77,1294.73 1444.29,1154.48 1497.69,1142.22" />
    <edge id="-N7.1" from="323" to="258" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1497.69,1142.22 1444.29,1154.48 1398.77,1294.73 1484.33,1325.72" />
    <edge id="N7.2" from="258" to="259" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1484.33,1325.72 1689.21,1403.31" />
    <edge id="-N7.2" from="259" to="258" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1689.21,1403.31 1484.33,1325.72" />
    <edge id="N7.3" from="259" to="260" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1689.21,1403.31 1774.18,1588.70" />
    <edge id="-N7.3" from="260" to="259" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1774.18,1588.70 1689.21,1403.31" />
    <edge id="P.1" from="261" to="267" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="511.60,1154.88 484.83,1204.27 421.23,1269.35 335.56,1313.06 233.15,1322.40 -360.55,1262.00 -433.85,1252.33" />
    <edge id="-P.1" from="267" to="261" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-433.85,1252.33 -360.55,1262.00 233.15,1322.40 335.56,1313.06 421.23,1269.35 484.83,1204.27 511.60,1154.88" />
    <edge id="N11.1" from="261" to="326" name="N11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="511.60,1154.88 634.91,821.71" />
    <edge id="-N11.1" from="326" to="261" name="N11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 511.60,1154.88" />
    <edge id="P.2" from="267" to="270" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-433.85,1252.33 -724.01,1141.22 -2270.18,567.47" />
    <edge id="-P.2" from="270" to="267" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2270.18,567.47 -724.01,1141.22 -433.85,1252.33" />
    <edge id="P4.1" from="267" to="274" name="P4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-433.85,1252.33 -479.17,1369.01" />
    <edge id="-P4.1" from="274" to="267" name="P4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-479.17,1369.01 -433.85,1252.33" />
    <edge id="P.3" from="270" to="hp7" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-2270.18,567.47 -2917.01,327.95 -2945.79,319.62 -3000.68,325.66 -3044.50,350.71 -3070.32,396.97 -3074.98,414.00" />
    <edge id="-P.3" from="352" to="hp7" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3098.83,501.15 -3074.98,414.00" />
    <edge id="P.4" from="274" to="hp8" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-479.17,1369.01 -482.89,1376.55" />
    <edge id="-P.4" from="351" to="hp8" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-522.96,1457.67 -482.89,1376.55" />
    <edge id="L21.1" from="277" to="hp4" name="L21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-551.72,166.05 -489.38,82.25 -479.80,75.92" />
    <edge id="-L21.1" from="350" to="hp4" name="L21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-386.77,14.47 -479.80,75.92" />
    <edge id="L.1" from="277" to="282" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-551.72,166.05 -381.98,229.28 -262.52,273.19 -56.72,350.03" />
    <edge id="-L.1" from="282" to="277" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-56.72,350.03 -262.52,273.19 -381.98,229.28 -551.72,166.05" />
    <edge id="L.2" from="277" to="335" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-551.72,166.05 -892.26,39.90" />
    <edge id="-L.2" from="335" to="277" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-892.26,39.90 -551.72,166.05" />
    <edge id="L.3" from="280" to="287" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="705.05,632.20 786.48,663.27 829.18,678.68 1234.56,829.05" />
    <edge id="-L.3" from="287" to="280" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1234.56,829.05 829.18,678.68 786.48,663.27 705.05,632.20" />
    <edge id="L.4" from="280" to="281" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="705.05,632.20 409.65,523.30" />
    <edge id="-L.4" from="281" to="280" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="409.65,523.30 705.05,632.20" />
    <edge id="N11.2" from="280" to="326" name="N11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="705.05,632.20 634.91,821.71" />
    <edge id="-N11.2" from="326" to="280" name="N11" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 705.05,632.20" />
    <edge id="L.5" from="281" to="282" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="409.65,523.30 -56.72,350.03" />
    <edge id="-L.5" from="282" to="281" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-56.72,350.03 409.65,523.30" />
    <edge id="N7.4" from="285" to="323" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1601.86,965.52 1542.69,1131.89 1497.69,1142.22" />
    <edge id="-N7.4" from="323" to="285" name="N7" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1497.69,1142.22 1542.69,1131.89 1601.86,965.52" />
    <edge id="L.6" from="285" to="290" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1601.86,965.52 1746.08,1018.72 1957.18,1096.89" />
    <edge id="-L.6" from="290" to="285" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1957.18,1096.89 1746.08,1018.72 1601.86,965.52" />
    <edge id="L.7" from="285" to="286" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1601.86,965.52 1471.46,916.86" />
    <edge id="-L.7" from="286" to="285" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1471.46,916.86 1601.86,965.52" />
    <edge id="N8.5" from="286" to="322" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1471.46,916.86 1407.43,1091.30 1392.09,1103.03" />
    <edge id="-N8.5" from="322" to="286" name="N8" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1392.09,1103.03 1407.43,1091.30 1471.46,916.86" />
    <edge id="L.8" from="286" to="287" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1471.46,916.86 1234.56,829.05" />
    <edge id="-L.8" from="287" to="286" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1234.56,829.05 1471.46,916.86" />
    <edge id="N4.2" from="289" to="320" name="N4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2530.96,1310.43 2464.26,1465.45 2451.12,1496.15" />
    <edge id="-N4.2" from="320" to="289" name="N4" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2451.12,1496.15 2464.26,1465.45 2530.96,1310.43" />
    <edge id="L.9" from="289" to="292" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2530.96,1310.43 2789.76,1406.92 2858.25,1432.63" />
    <edge id="-L.9" from="292" to="289" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2858.25,1432.63 2789.76,1406.92 2530.96,1310.43" />
    <edge id="L.10" from="289" to="290" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2530.96,1310.43 1957.18,1096.89" />
    <edge id="-L.10" from="290" to="289" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1957.18,1096.89 2530.96,1310.43" />
    <edge id="N5.5" from="290" to="324" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1957.18,1096.89 1993.41,1275.88 1993.04,1326.06" />
    <edge id="-N5.5" from="324" to="290" name="N5" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1993.04,1326.06 1993.41,1275.88 1957.18,1096.89" />
    <edge id="L.11" from="292" to="295" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2858.25,1432.63 3274.62,1587.42 3357.27,1622.07" />
    <edge id="-L.11" from="295" to="292" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3357.27,1622.07 3274.62,1587.42 2858.25,1432.63" />
    <edge id="N3.5" from="292" to="318" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2858.25,1432.63 2774.12,1645.10" />
    <edge id="-N3.5" from="318" to="292" name="N3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2774.12,1645.10 2858.25,1432.63" />
    <edge id="L.12" from="294" to="298" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3369.16,1628.06 3391.11,1637.25 3448.01,1658.31" />
    <edge id="-L.12" from="298" to="294" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3448.01,1658.31 3391.11,1637.25 3369.16,1628.06" />
    <edge id="L.13" from="294" to="295" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3369.16,1628.06 3357.27,1622.07" />
    <edge id="-L.13" from="295" to="294" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3357.27,1622.07 3369.16,1628.06" />
    <edge id="N1.1" from="294" to="313" name="N1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3369.16,1628.06 3285.45,1871.00" />
    <edge id="-N1.1" from="313" to="294" name="N1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3285.45,1871.00 3369.16,1628.06" />
    <edge id="L1.1" from="295" to="hp3" name="L1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3357.27,1622.07 3354.58,1503.97 3350.10,1498.24" />
    <edge id="-L1.1" from="349" to="hp3" name="L1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3278.43,1375.62 3289.76,1421.18 3350.10,1498.24" />
    <edge id="L.14" from="296" to="297" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3709.88,1755.19 3643.81,1730.40" />
    <edge id="-L.14" from="297" to="296" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3643.81,1730.40 3709.88,1755.19" />
    <edge id="L.15" from="296" to="300" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3709.88,1755.19 3776.54,1777.26" />
    <edge id="-L.15" from="300" to="296" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3776.54,1777.26 3709.88,1755.19" />
    <edge id="L.16" from="297" to="298" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3643.81,1730.40 3448.01,1658.31" />
    <edge id="-L.16" from="298" to="297" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3448.01,1658.31 3643.81,1730.40" />
    <edge id="L.17" from="299" to="300" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3827.59,1794.11 3776.54,1777.26" />
    <edge id="-L.17" from="300" to="299" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3776.54,1777.26 3827.59,1794.11" />
    <edge id="L.18" from="299" to="305" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3827.59,1794.11 3869.36,1765.35 3891.60,1741.21" />
    <edge id="-L.18" from="305" to="299" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3891.60,1741.21 3869.36,1765.35 3827.59,1794.11" />
    <edge id="N.1" from="299" to="308" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3827.59,1794.11 3756.26,1985.20 3733.12,2017.04 3696.63,2015.69 3677.44,2015.49" />
    <edge id="-N.1" from="308" to="299" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3677.44,2015.49 3696.63,2015.69 3733.12,2017.04 3756.26,1985.20 3827.59,1794.11" />
    <edge id="R.3" from="300" to="353" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3776.54,1777.26 3815.45,1697.92 3856.26,1587.07 3868.58,1511.24 3878.33,1241.84 3884.48,1069.22 3864.79,988.59 3842.58,926.17 3803.33,855.68 3748.02,798.18 3679.10,758.38 3333.61,630.31" />
    <edge id="-R.3" from="353" to="300" name="R" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3679.10,758.38 3748.02,798.18 3803.33,855.68 3842.58,926.17 3864.79,988.59 3884.48,1069.22 3878.33,1241.84 3868.58,1511.24 3856.26,1587.07 3815.45,1697.92 3776.54,1777.26" />
    <edge id="L.19" from="302" to="303" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="4296.05,1889.43 4190.04,1850.48" />
    <edge id="-L.19" from="303" to="302" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="4190.04,1850.48 4296.05,1889.43" />
    <edge id="L.20" from="303" to="304" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="4190.04,1850.48 4020.01,1788.67" />
    <edge id="-L.20" from="304" to="303" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="4020.01,1788.67 4190.04,1850.48" />
    <edge id="L.21" from="304" to="305" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="4020.01,1788.67 3891.60,1741.21" />
    <edge id="-L.21" from="305" to="304" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3891.60,1741.21 4020.01,1788.67" />
    <edge id="N.2" from="308" to="316" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3677.44,2015.49 3610.87,1990.67" />
    <edge id="-N.2" from="316" to="308" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3610.87,1990.67 3677.44,2015.49" />
    <edge id="N.3" from="310" to="311" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2831.84,1701.55 2901.96,1726.51" />
    <edge id="-N.3" from="311" to="310" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2901.96,1726.51 2831.84,1701.55" />
    <edge id="N.4" from="310" to="318" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2831.84,1701.55 2774.12,1645.10" />
    <edge id="-N.4" from="318" to="310" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2774.12,1645.10 2831.84,1701.55" />
    <edge id="N.5" from="311" to="312" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2901.96,1726.51 3067.92,1789.87" />
    <edge id="-N.5" from="312" to="311" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3067.92,1789.87 2901.96,1726.51" />
    <edge id="N.6" from="312" to="313" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3067.92,1789.87 3285.45,1871.00" />
    <edge id="-N.6" from="313" to="312" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3285.45,1871.00 3067.92,1789.87" />
    <edge id="N.7" from="313" to="314" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3285.45,1871.00 3406.24,1915.28" />
    <edge id="-N.7" from="314" to="313" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3406.24,1915.28 3285.45,1871.00" />
    <edge id="N.8" from="314" to="315" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3406.24,1915.28 3551.98,1969.70" />
    <edge id="-N.8" from="315" to="314" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3551.98,1969.70 3406.24,1915.28" />
    <edge id="N.9" from="315" to="316" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3551.98,1969.70 3610.87,1990.67" />
    <edge id="-N.9" from="316" to="315" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3610.87,1990.67 3551.98,1969.70" />
    <edge id="N.10" from="318" to="320" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2774.12,1645.10 2726.62,1598.64 2451.12,1496.15" />
    <edge id="-N.10" from="320" to="318" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2451.12,1496.15 2726.62,1598.64 2774.12,1645.10" />
    <edge id="N.11" from="319" to="320" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2086.60,1360.78 2451.12,1496.15" />
    <edge id="-N.11" from="320" to="319" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2451.12,1496.15 2086.60,1360.78" />
    <edge id="N.12" from="319" to="324" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="2086.60,1360.78 1993.04,1326.06" />
    <edge id="-N.12" from="324" to="319" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1993.04,1326.06 2086.60,1360.78" />
    <edge id="N.13" from="321" to="322" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1321.52,1076.85 1392.09,1103.03" />
    <edge id="-N.13" from="322" to="321" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1392.09,1103.03 1321.52,1076.85" />
    <edge id="N.14" from="321" to="326" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1321.52,1076.85 634.91,821.71" />
    <edge id="-N.14" from="326" to="321" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 1321.52,1076.85" />
    <edge id="N.15" from="322" to="323" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1392.09,1103.03 1497.69,1142.22" />
    <edge id="-N.15" from="323" to="322" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1497.69,1142.22 1392.09,1103.03" />
    <edge id="N.16" from="323" to="324" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1497.69,1142.22 1993.04,1326.06" />
    <edge id="-N.16" from="324" to="323" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="1993.04,1326.06 1497.69,1142.22" />
    <edge id="N.17" from="325" to="326" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="236.65,673.77 634.91,821.71" />
    <edge id="-N.17" from="326" to="325" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="634.91,821.71 236.65,673.77" />
    <edge id="N.18" from="325" to="328" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="236.65,673.77 178.66,635.60" />
    <edge id="-N.18" from="328" to="325" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="178.66,635.60 236.65,673.77" />
    <edge id="N.19" from="327" to="328" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="119.22,598.82 178.66,635.60" />
    <edge id="-N.19" from="328" to="327" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="178.66,635.60 119.22,598.82" />
    <edge id="N.20" from="327" to="330" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="119.22,598.82 -333.01,427.83" />
    <edge id="-N.20" from="330" to="327" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-333.01,427.83 119.22,598.82" />
    <edge id="N.21" from="329" to="330" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-605.74,325.01 -333.01,427.83" />
    <edge id="-N.21" from="330" to="329" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-333.01,427.83 -605.74,325.01" />
    <edge id="N.22" from="329" to="333" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-605.74,325.01 -817.90,246.48 -894.06,212.24" />
    <edge id="-N.22" from="333" to="329" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-894.06,212.24 -817.90,246.48 -605.74,325.01" />
    <edge id="N.23" from="333" to="hp6" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-894.06,212.24 -964.01,185.45" />
    <edge id="-N.23" from="344" to="hp6" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1053.92,148.25 -977.53,180.28 -964.01,185.45" />
    <edge id="Y.1" from="333" to="335" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-894.06,212.24 -892.26,39.90" />
    <edge id="-Y.1" from="335" to="333" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-892.26,39.90 -894.06,212.24" />
    <edge id="Y.2" from="335" to="338" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-892.26,39.90 -891.87,2.56 -887.96,-585.59 -885.05,-1028.70" />
    <edge id="-Y.2" from="338" to="335" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-885.05,-1028.70 -887.96,-585.59 -891.87,2.56 -892.26,39.90" />
    <edge id="L.22" from="335" to="hp5" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-892.26,39.90 -953.94,17.01 -963.57,13.49" />
    <edge id="-L.22" from="346" to="hp5" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1053.48,-19.32 -963.57,13.49" />
    <edge id="Y.3" from="338" to="340" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-885.05,-1028.70 -869.02,-3631.91 -871.57,-3677.22 -920.08,-3733.21" />
    <edge id="-Y.3" from="340" to="338" name="Y" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-920.08,-3733.21 -871.57,-3677.22 -869.02,-3631.91 -885.05,-1028.70" />
    <edge id="S.6" from="338" to="355" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-885.05,-1028.70 -339.11,-826.62" />
    <edge id="-S.6" from="355" to="338" name="S" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-339.11,-826.62 -885.05,-1028.70" />
    <edge id="TW.1" from="340" to="hp9" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-920.08,-3733.21 -946.19,-3761.91 -953.72,-3765.47" />
    <edge id="-TW.1" from="345" to="hp9" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-1043.72,-3767.49 -971.62,-3773.92 -953.72,-3765.47" />
    <edge id="R3.1" from="347" to="hp1" name="R3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3242.04,809.58 3272.23,790.56 3294.29,732.98" />
    <edge id="-R3.1" from="353" to="hp1" name="R3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3333.61,630.31 3294.29,732.98" />
    <edge id="R17.1" from="348" to="hp2" name="R17" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-435.06,-555.96 -404.98,-640.79" />
    <edge id="-R17.1" from="355" to="hp2" name="R17" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-339.11,-826.62 -404.98,-640.79" />
    <edge id="RWY07C.1" from="thr07C" to="350" name="07C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-430.17,-1.65 -386.77,14.47" />
    <edge id="RWY25C.1" from="350" to="thr07C" name="25C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-386.77,14.47 -430.17,-1.65" />
    <edge id="RWY07C.2" from="350" to="349" name="07C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-386.77,14.47 3278.43,1375.62" />
    <edge id="RWY25C.2" from="349" to="350" name="25C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3278.43,1375.62 -386.77,14.47" />
    <edge id="RWY07C.3" from="349" to="thr25C" name="07C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3278.43,1375.62 3319.47,1390.86" />
    <edge id="RWY25C.3" from="thr25C" to="349" name="25C" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3319.47,1390.86 3278.43,1375.62" />
    <edge id="RWY07L.1" from="thr07L" to="352" name="07L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3120.81,492.99 -3098.83,501.15" />
    <edge id="RWY25R.1" from="352" to="thr07L" name="25R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3098.83,501.15 -3120.81,492.99" />
    <edge id="RWY07L.2" from="352" to="351" name="07L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-3098.83,501.15 -522.96,1457.67" />
    <edge id="RWY25R.2" from="351" to="352" name="25R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-522.96,1457.67 -3098.83,501.15" />
    <edge id="RWY07L.3" from="351" to="thr25R" name="07L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-522.96,1457.67 -495.95,1467.70" />
    <edge id="RWY25R.3" from="thr25R" to="351" name="25R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-495.95,1467.70 -522.96,1457.67" />
    <edge id="RWY07R.1" from="thr07R" to="348" name="07R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-462.91,-566.30 -435.06,-555.96" />
    <edge id="RWY25L.1" from="348" to="thr07R" name="25L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-435.06,-555.96 -462.91,-566.30" />
    <edge id="RWY07R.2" from="348" to="347" name="07R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-435.06,-555.96 3242.04,809.58" />
    <edge id="RWY25L.2" from="347" to="348" name="25L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3242.04,809.58 -435.06,-555.96" />
    <edge id="RWY07R.3" from="347" to="thr25L" name="07R" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3242.04,809.58 3287.60,826.50" />
    <edge id="RWY25L.3" from="thr25L" to="347" name="25L" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="3287.60,826.50 3242.04,809.58" />
    <edge id="RWY18.1" from="thr18" to="344" name="18" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1054.06,201.24 -1053.92,148.25" />
    <edge id="RWY36.1" from="344" to="thr18" name="36" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1053.92,148.25 -1054.06,201.24" />
    <edge id="RWY18.2" from="344" to="346" name="18" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1053.92,148.25 -1053.48,-19.32" />
    <edge id="RWY36.2" from="346" to="344" name="36" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1053.48,-19.32 -1053.92,148.25" />
    <edge id="RWY18.3" from="346" to="345" name="18" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1053.48,-19.32 -1043.72,-3767.49" />
    <edge id="RWY36.3" from="345" to="346" name="36" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1043.72,-3767.49 -1053.48,-19.32" />
    <edge id="RWY18.4" from="345" to="thr36" name="18" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1043.72,-3767.49 -1043.62,-3805.32" />
    <edge id="RWY36.4" from="thr36" to="345" name="36" priority="3" numLanes="1" speed="80.00" width="45.00" allow="aircraft" spreadType="center" shape="-1043.62,-3805.32 -1043.72,-3767.49" />
    <edge id="R3.1h" from="hp1" to="353" name="R3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3294.29,732.98 3333.61,630.31" />
    <edge id="-R3.1h" from="hp1" to="347" name="R3" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3294.29,732.98 3272.23,790.56 3242.04,809.58" />
    <edge id="R17.1h" from="hp2" to="355" name="R17" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-404.98,-640.79 -339.11,-826.62" />
    <edge id="-R17.1h" from="hp2" to="348" name="R17" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-404.98,-640.79 -435.06,-555.96" />
    <edge id="-L1.1h" from="hp3" to="295" name="L1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3350.10,1498.24 3354.58,1503.97 3357.27,1622.07" />
    <edge id="L1.1h" from="hp3" to="349" name="L1" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="3350.10,1498.24 3289.76,1421.18 3278.43,1375.62" />
    <edge id="-L21.1h" from="hp4" to="277" name="L21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-479.80,75.92 -489.38,82.25 -551.72,166.05" />
    <edge id="L21.1h" from="hp4" to="350" name="L21" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-479.80,75.92 -386.77,14.47" />
    <edge id="-L.22h" from="hp5" to="335" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-963.57,13.49 -953.94,17.01 -892.26,39.90" />
    <edge id="L.22h" from="hp5" to="346" name="L" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-963.57,13.49 -1053.48,-19.32" />
    <edge id="-N.23h" from="hp6" to="333" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-964.01,185.45 -894.06,212.24" />
    <edge id="N.23h" from="hp6" to="344" name="N" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-964.01,185.45 -977.53,180.28 -1053.92,148.25" />
    <edge id="-P.3h" from="hp7" to="270" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3074.98,414.00 -3070.32,396.97 -3044.50,350.71 -3000.68,325.66 -2945.79,319.62 -2917.01,327.95 -2270.18,567.47" />
    <edge id="P.3h" from="hp7" to="352" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-3074.98,414.00 -3098.83,501.15" />
    <edge id="-P.4h" from="hp8" to="274" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-482.89,1376.55 -479.17,1369.01" />
    <edge id="P.4h" from="hp8" to="351" name="P" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-482.89,1376.55 -522.96,1457.67" />
    <edge id="-TW.1h" from="hp9" to="340" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-953.72,-3765.47 -946.19,-3761.91 -920.08,-3733.21" />
    <edge id="TW.1h" from="hp9" to="345" priority="2" numLanes="1" speed="12.86" width="15.00" allow="aircraft" spreadType="center" shape="-953.72,-3765.47 -971.62,-3773.92 -1043.72,-3767.49" />
</edges>