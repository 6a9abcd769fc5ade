<?xml version="1.0" encoding="UTF-8"?>
<GaitSweep name="bad_sweep">
  <study>normal.xml</study>
  <output>sweep_out</output>
  <axes>
    <setting path="./model">0.5 0.55</setting>
  </axes>
</GaitSweep>
