<?xml version="1.0" encoding="UTF-8"?>
<GaitSweep name="fuzz_models">
  <study>base.xml</study>
  <axes>
    <models><model name="bundled"/></models>
    <setting path="planner/v_oto">1.1 1.2 1.3</setting>
    <setting path="static_optimization/reserve_optimal_force">1 2</setting>
  </axes>
</GaitSweep>
