<?xml version="1.0" encoding="UTF-8"?>
<GaitStudy name="bad_study">
  <output>out</output>
  <sample_rate>100</sample_rate>
  <static_optimization><reserve_optimal_force>1</reserve_optimal_force></static_optimization>
  <weakness>
    <muscles>glut_med*_r glut_med*_l</muscles>
    <mode>deactivate</mode>
  </weakness>
  <objectives>
    <objective type="muscle_force_integral" weight="1"/>
    <objective type="reserve_penalty" weight="0.1"/>
  </objectives>
  <optimizer>
    <max_iterations>25</max_iterations>
    <finite_difference_step>0.02</finite_difference_step>
  </optimizer>
</GaitStudy>
