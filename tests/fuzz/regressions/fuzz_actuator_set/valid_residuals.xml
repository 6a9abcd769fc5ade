<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
	<ForceSet name="residuals">
		<defaults />
		<objects>
			<PointActuator name="FX">
				<isDisabled>false</isDisabled>
				<min_control>-infinity</min_control>
				<max_control>infinity</max_control>
				<socket_body>/bodyset/pelvis</socket_body>
				<point>0 0.08 0</point>
				<point_is_global>false</point_is_global>
				<direction>1 0 0</direction>
				<force_is_global>true</force_is_global>
				<optimal_force>4</optimal_force>
			</PointActuator>
			<TorqueActuator name="MX">
				<bodyA>pelvis</bodyA>
				<bodyB>ground</bodyB>
				<axis>1 0 0</axis>
				<torque_is_global>true</torque_is_global>
				<optimal_force>2</optimal_force>
			</TorqueActuator>
			<CoordinateActuator name="knee_r_reserve">
				<appliesForce>true</appliesForce>
				<coordinate>knee_angle_r</coordinate>
				<optimal_force>10</optimal_force>
				<min_control>-5</min_control>
				<max_control>5</max_control>
			</CoordinateActuator>
		</objects>
	</ForceSet>
</OpenSimDocument>
