<?xml version="1.0" encoding="UTF-8"?>
<!-- Gluteus medius strength from full (k = 1) to none (k = 0) on the bundled model: the GMED
     study of examples/gmed_weakness at k = 1.0, 0.8, ..., 0.0 (k = 1: the healthy gait; 0 < k < 1:
     GMED force capacity x k; k = 0: deactivated, the paper's experiment). docs/sweep.md,
     docs/results.md ("Gluteus medius strength sweep").
     gaitapp sweep examples/gmed_sweep/sweep.xml   ->  out/gmed_sweep/sweep.tsv, strength.png -->
<GaitSweep name="gmed_sweep">
  <study>../gmed_weakness/study.xml</study>
  <output>../../out/gmed_sweep</output>
  <axes>
    <strength from="1" to="0" step="0.2"/>
  </axes>
</GaitSweep>
