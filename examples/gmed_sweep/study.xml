<?xml version="1.0" encoding="UTF-8"?>
<!-- The base study of the GMED strength sweep (examples/gmed_sweep/sweep.xml): gluteus medius on
     both sides weakened to a fraction k of its force capacity; the outer optimization over the
     EIPM parameters p minimizes the effort of all muscles (sum of squared stresses F/F0 over
     the cycle, F0 the weakened capacity) plus the penalty for the torque the weakened muscles
     cannot supply and a small penalty on all reserves. Unlike the paper's objective (GMED
     force integral, examples/gmed_weakness), this one depends on k, so the gait changes
     gradually as k falls. Planner and bounds: those of examples/gmed_weakness/study.xml.
     docs/sweep.md, docs/results.md ("Gluteus medius strength sweep"). -->
<GaitStudy name="gmed_effort">
  <output>../../out/gmed_effort</output>
  <planner type="eipm">
    <height>0.94</height>
    <vertical_amplitude>0.02</vertical_amplitude>
    <step_length>0.52</step_length>
    <pivot_height>0.15</pivot_height>
    <x_oto>-0.14</x_oto>
    <x_hr>0.14</x_hr>
    <x_oic>0.28</x_oic>
    <v_oto>1.2</v_oto>
    <s>0.065</s>
    <c_y>1.0</c_y>
    <bounds>
      <x_oto>-0.22 -0.10</x_oto>
      <x_hr>0.08 0.16</x_hr>
      <x_oic>0.22 0.30</x_oic>
      <v_oto>1.05 1.35</v_oto>
      <s>0.03 0.12</s>
      <c_y>0.5 2.5</c_y>
    </bounds>
  </planner>
  <sample_rate>100</sample_rate>
  <pipeline><foot><clearance>0.01</clearance><apex_time>0.15</apex_time><tip_roll>0.6</tip_roll><l_s>0.3</l_s></foot></pipeline>
  <weakness>
    <muscles>glut_med*_r glut_med*_l</muscles>
    <mode>weaken</mode>
    <strength>0.6</strength>
  </weakness>
  <objectives>
    <objective type="muscle_stress" weight="1"/>
    <objective type="muscle_capacity_penalty" weight="1"/>
    <objective type="reserve_penalty" weight="0.1"/>
  </objectives>
  <optimizer>
    <max_iterations>25</max_iterations>
    <tolerance>1e-5</tolerance>
    <finite_difference_step>0.02</finite_difference_step>
  </optimizer>
</GaitStudy>
