# A room of the reconstructed / predicted layout (thesis §4.3).
uint32 id
# Room polygon in the map frame [m], exterior ring, not repeated closing point.
# For a predicted room this is the observed part plus the predicted extension.
geometry_msgs/Polygon polygon
# The room as observed, before the geometric prediction of §4.3.4
# (equal to polygon when predicted is false).
geometry_msgs/Polygon observed_polygon
# Partially observed: at least frontier_threshold frontier points in its faces.
bool partial
# The polygon was extended by the geometric prediction of §4.3.4.
bool predicted
# Frontier tied to this room (Frontier.id), -1 when none.
int32 frontier_id
# Unknown area inside the polygon [m^2] (§4.3.5).
float64 real_area
# Polygon minus its intersection with the map contour, enclosed pockets
# excluded [m^2] (§4.3.5, doc/thesis_choices.md item 5).
float64 external_area
