<?xml version="1.0" encoding="UTF-8"?>
<!-- Robustness to weakness (issue 18, point 4; docs/sweep.md, docs/results.md): five muscle
     groups x strength 1.0, 0.9, ..., 0.1, each group a continuation chain (each strength starts
     from the previous one's optimum). The five chains are independent and run in parallel.
     thresholds.tsv and thresholds.png: per group, the strength below which no feasible gait
     (docs/study.md, "Feasibility") was found.
     gaitapp sweep examples/weakness_sweep/sweep.xml  ->  out/weakness_sweep/ -->
<GaitSweep name="weakness_sweep">
  <study>study.xml</study>
  <output>../../out/weakness_sweep</output>
  <axes>
    <weakness>
      <group name="hip_abductors">glut_med*_r glut_med*_l glut_min*_r glut_min*_l</group>
      <group name="gmax">glut_max*_r glut_max*_l</group>
      <group name="vasti">vas_*_r vas_*_l</group>
      <group name="plantarflexors">soleus_r soleus_l med_gas_r med_gas_l lat_gas_r lat_gas_l</group>
      <group name="hip_flexors">iliacus_r iliacus_l psoas_r psoas_l</group>
    </weakness>
    <strength from="1" to="0.1" step="0.1" continuation="true"/>
  </axes>
</GaitSweep>
