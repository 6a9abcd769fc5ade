<?xml version="1.0" encoding="UTF-8"?>
<!-- The all-or-nothing comparison and the sweep benchmark (docs/results.md): the paper's GMED
     study (examples/gmed_weakness, objective GMED force integral + reserve penalty) at
     k = 1.0, 0.8, ..., 0.0 without continuation (k = 1: the healthy gait; 0 < k < 1: GMED force
     capacity x k; k = 0: deactivated, the paper's experiment). docs/sweep.md.
     gaitapp sweep examples/gmed_sweep/sweep_force_integral.xml  ->  out/gmed_sweep_force_integral/ -->
<GaitSweep name="gmed_sweep_force_integral">
  <study>../gmed_weakness/study.xml</study>
  <output>../../out/gmed_sweep_force_integral</output>
  <axes>
    <strength from="1" to="0" step="0.2"/>
  </axes>
</GaitSweep>
