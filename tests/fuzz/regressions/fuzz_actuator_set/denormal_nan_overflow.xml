<?xml version="1.0"?>
<OpenSimDocument Version="40000"><ForceSet name="r"><objects><CoordinateActuator name="c"><coordinate>knee_angle_r</coordinate><optimal_force>0x1p-1074</optimal_force><min_control>nan</min_control><max_control>1e309</max_control></CoordinateActuator></objects></ForceSet></OpenSimDocument>
