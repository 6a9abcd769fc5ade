<?xml version="1.0" encoding="UTF-8"?>
<!-- Gluteus medius strength from full (k = 1) to none (k = 0) on the bundled model, with the
     effort objective of study.xml beside this file. Continuation: the studies run from k = 1
     down, each starting its optimization from the previous k's optimum p, so the sweep traces
     one branch of solutions (k = 1: the effort optimum at full strength; k = 0: GMED capacity
     x 0.001). docs/sweep.md, docs/results.md ("Gluteus medius strength sweep").
     gaitapp sweep examples/gmed_sweep/sweep.xml   ->  out/gmed_sweep/sweep.tsv, strength.png -->
<GaitSweep name="gmed_sweep">
  <study>study.xml</study>
  <output>../../out/gmed_sweep</output>
  <axes>
    <strength from="1" to="0" step="0.1" continuation="true"/>
  </axes>
</GaitSweep>
