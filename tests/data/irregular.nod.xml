<?xml version="1.0" encoding="UTF-8"?>
<!-- Small irregular network for tests/envs (real-world style): varying lane counts, a curved
     road, a one-way dead end, a sidewalk lane that cars may not use, junction internal lanes.
     Regenerate irregular.net.xml with tests/data/make_irregular_net.sh. -->
<nodes>
  <node id="n0" x="0" y="0" type="priority"/>
  <node id="n1" x="110" y="0" type="priority"/>
  <node id="n2" x="220" y="35" type="priority"/>
  <node id="n3" x="105" y="130" type="dead_end"/>
  <node id="n4" x="330" y="0" type="priority"/>
  <node id="n5" x="190" y="-95" type="priority"/>
  <node id="n6" x="-80" y="60" type="priority"/>
</nodes>
