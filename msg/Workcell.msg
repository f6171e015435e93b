# The complete obstacle set of the cell (each message replaces the previous set): circles,
# polygons (boxes are polygons of 4 vertices) and an optional keep-in fence that every link
# must stay inside. header.frame_id: any frame that tf2 can transform into the planner's base
# frame by a planar transform; empty means the base frame. Obstacles are numbered from 0 in
# each array (circles[0], polygons[0]); logs and error messages use those names.
std_msgs/Header header
Circle[] circles
PolygonObstacle[] polygons
geometry_msgs/Point[] keep_in   # the fence's vertices (m, z ignored); empty = no fence
