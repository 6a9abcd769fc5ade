<?xml version="1.0" encoding="UTF-8"?>
<!-- The reduced weakness sweep for the benchmark (docs/results.md): the five groups of
     sweep.xml x strength 1.0, 0.5 (continuation), 3 optimizer iterations.
     gaitapp sweep examples/weakness_sweep/sweep_bench.xml --bench --threads 2 -->
<GaitSweep name="weakness_sweep_bench">
  <study>study.xml</study>
  <output>../../out/weakness_sweep_bench</output>
  <axes>
    <setting path="optimizer/max_iterations">3</setting>
    <weakness>
      <group name="hip_abductors">glut_med*_r glut_med*_l glut_min*_r glut_min*_l</group>
      <group name="gmax">glut_max*_r glut_max*_l</group>
      <group name="vasti">vas_*_r vas_*_l</group>
      <group name="plantarflexors">soleus_r soleus_l med_gas_r med_gas_l lat_gas_r lat_gas_l</group>
      <group name="hip_flexors">iliacus_r iliacus_l psoas_r psoas_l</group>
    </weakness>
    <strength continuation="true">1 0.5</strength>
  </axes>
</GaitSweep>
