<?xml version="1.0" encoding="UTF-8"?>
<GaitSweep name="fuzz_range">
  <study>base.xml</study>
  <axes>
    <weakness><group name="flex">flexor</group><group name="all">*</group></weakness>
    <strength from="1" to="0" step="0.25" continuation="true"/>
    <setting path="sample_rate">50 100</setting>
  </axes>
</GaitSweep>
