<?xml version="1.0" encoding="UTF-8" ?>
<!-- Pelvis residuals for static optimization of Rajagopal2016 on its walk (gaitapp tests, issue 19):
     one CoordinateActuator per pelvis coordinate, unbounded, optimal force 100 N m or N. -->
<OpenSimDocument Version="40000">
	<ForceSet name="rajagopal_walk_residuals">
		<objects>
			<CoordinateActuator name="residual_pelvis_tilt">
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
				<coordinate>pelvis_tilt</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="residual_pelvis_list">
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
				<coordinate>pelvis_list</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="residual_pelvis_rotation">
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
				<coordinate>pelvis_rotation</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="residual_pelvis_tx">
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
				<coordinate>pelvis_tx</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="residual_pelvis_ty">
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
				<coordinate>pelvis_ty</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="residual_pelvis_tz">
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
				<coordinate>pelvis_tz</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
		</objects>
		<groups />
	</ForceSet>
</OpenSimDocument>
