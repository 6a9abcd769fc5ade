<?xml version="0" encoding="UTF-8"?>
<GaitSweep name="fuzz_range">
  <study>base.xml</study>
  <axes>
    <weakness><group name="flex">flexor</group><group name="all">*</group></weakness>
    <strength from="0x1p-1074" to="0" step="0x1p-1074" continuation="true"/>
    <setting path="sample_rate">-inf 0x1p-1074</setting>€
  </axes>
</GaitSweep>
