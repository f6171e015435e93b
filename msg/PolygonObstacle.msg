# A simple polygon obstacle in the XY plane of the message's frame (a vertical prism seen from
# above): 3..64 vertices in either orientation, edges that do not cross, no two consecutive
# vertices equal (nor the last and the first). z is ignored.
geometry_msgs/Point[] vertices  # m
float64 height  # m, the prism's top above the base plane; 0 (the default) or +inf = full height;
                # > 0 finite = a low obstacle (see Circle.msg). Negative or NaN is rejected
