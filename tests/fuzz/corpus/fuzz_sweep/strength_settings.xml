<?xml version="1.0" encoding="UTF-8"?>
<GaitSweep name="fuzz">
  <study>base.xml</study>
  <output>out</output>
  <threads>2</threads>
  <axes>
    <strength>1 0.8 0.5 0</strength>
    <setting path="planner/step_length">0.45 0.5 0.55</setting>
    <setting path="planner/bounds/s"><value>0.03 0.12</value><value>0.03 0.08</value></setting>
  </axes>
</GaitSweep>
