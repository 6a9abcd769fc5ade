<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40600">
	<ControlSet name="Control Set">
		<objects>
			<ControlLinear name="glut_med1_r">
				<is_model_control>true</is_model_control>
				<extrapolate>true</extrapolate>
				<default_min>0.02</default_min>
				<default_max>1</default_max>
				<filter_on>false</filter_on>
				<use_steps>false</use_steps>
				<x_nodes>
					<ControlLinearNode>
						<t>0.5999992599999322</t>
						<value>0.073301901418728235</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.61666591999993159</t>
						<value>0.051785053495056875</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.63333257999993098</t>
						<value>0.043554972845303727</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.64999923999993037</t>
						<value>0.014408403722520967</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.66666589999992976</t>
						<value>0.010045933236259175</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.68333255999992915</t>
						<value>0.012939807260266455</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.69999921999992853</t>
						<value>0.045655804796913904</value>
					</ControlLinearNode>
				</x_nodes>
				<min_nodes />
				<max_nodes />
				<kp>100</kp>
				<kv>20</kv>
			</ControlLinear>
			<ControlLinear name="glut_med2_r">
				<is_model_control>true</is_model_control>
				<extrapolate>true</extrapolate>
				<default_min>0.02</default_min>
				<default_max>1</default_max>
				<filter_on>false</filter_on>
				<use_steps>false</use_steps>
				<x_nodes>
					<ControlLinearNode>
						<t>0.5999992599999322</t>
						<value>0.14238756319439913</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.61666591999993159</t>
						<value>0.1193398397143967</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.63333257999993098</t>
						<value>0.09989875234343322</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.64999923999993037</t>
						<value>0.025051156356542714</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.66666589999992976</t>
						<value>0.010093014579271052</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.68333255999992915</t>
						<value>0.010316296902705727</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.69999921999992853</t>
						<value>0.020021225602234422</value>
					</ControlLinearNode>
				</x_nodes>
				<min_nodes />
				<max_nodes />
				<kp>100</kp>
				<kv>20</kv>
			</ControlLinear>
			<ControlLinear name="MZ">
				<is_model_control>true</is_model_control>
				<extrapolate>true</extrapolate>
				<default_min>0.02</default_min>
				<default_max>1</default_max>
				<filter_on>false</filter_on>
				<use_steps>false</use_steps>
				<x_nodes>
					<ControlLinearNode>
						<t>0.5999992599999322</t>
						<value>-0.12823521354699099</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.61666591999993159</t>
						<value>-0.27585104242431352</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.63333257999993098</t>
						<value>-0.16366063546008383</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.64999923999993037</t>
						<value>0.031405697506190322</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.66666589999992976</t>
						<value>-0.13990774172254641</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.68333255999992915</t>
						<value>-0.28711493366469293</value>
					</ControlLinearNode>
					<ControlLinearNode>
						<t>0.69999921999992853</t>
						<value>-0.32254244234656604</value>
					</ControlLinearNode>
				</x_nodes>
				<min_nodes />
				<max_nodes />
				<kp>100</kp>
				<kv>20</kv>
			</ControlLinear>
		</objects>
		<groups />
	</ControlSet>
</OpenSimDocument>
