<?xml version="1.0" encoding="UTF-8"?>
<GaitSweep name="bad_sweep">
  <study>normal.xml</study>
  <output>sweep_out</output>
  <threads>1e12</threads>
  <axes>
    <setting path="planner/step_length">0.5 0.55</setting>
  </axes>
</GaitSweep>
