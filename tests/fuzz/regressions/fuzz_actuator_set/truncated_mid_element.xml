<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
	<ForceSet name="residuals">
		<defaults />
		<objects>
			<PointActuator name="FX">
				<isDisabled>false</isDisabled>
				<min_control>-infinity</min_control>
				<max_control>infinity</max_control>
				<socket_body>/bodyset