# A circular obstacle in the XY plane of the message's frame: a vertical cylinder seen from above.
float64 x       # m, centre
float64 y       # m, centre
float64 radius  # m, >= 0
float64 height  # m, its top above the base plane; 0 (the default) or +inf = full height (blocks the
                # links and the tool everywhere, as before heights existed); > 0 finite = a low
                # obstacle (only with the node's z_stroke does it let the links or the tool pass
                # over it). Negative or NaN is rejected (invalid_obstacle)
