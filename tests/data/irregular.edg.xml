<?xml version="1.0" encoding="UTF-8"?>
<edges>
  <edge id="e01" from="n0" to="n1" numLanes="2" speed="13.89" sidewalkWidth="2.0"/>
  <edge id="e10" from="n1" to="n0" numLanes="2" speed="13.89" sidewalkWidth="2.0"/>
  <edge id="e12" from="n1" to="n2" numLanes="1" speed="11.0" shape="110,0 160,45 220,35"/>
  <edge id="e21" from="n2" to="n1" numLanes="1" speed="11.0" shape="220,35 160,45 110,0"/>
  <edge id="e24" from="n2" to="n4" numLanes="3" speed="13.89"/>
  <edge id="e42" from="n4" to="n2" numLanes="2" speed="13.89"/>
  <edge id="e13" from="n1" to="n3" numLanes="1" speed="8.0"/>
  <edge id="e15" from="n1" to="n5" numLanes="2" speed="13.89"/>
  <edge id="e51" from="n5" to="n1" numLanes="2" speed="13.89"/>
  <edge id="e54" from="n5" to="n4" numLanes="1" speed="11.0" shape="190,-95 280,-80 330,0"/>
  <edge id="e45" from="n4" to="n5" numLanes="1" speed="11.0" shape="330,0 280,-80 190,-95"/>
  <edge id="e06" from="n0" to="n6" numLanes="1" speed="11.0"/>
  <edge id="e60" from="n6" to="n0" numLanes="1" speed="11.0"/>
</edges>
