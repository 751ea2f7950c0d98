# The field (DESIGN section 8). Metres. Field frame: origin at the centre
# spot, +x toward the yellow goal, +y to the left facing +x.
length_m: 3.0            # goal line to goal line (seed 1.2.2)
width_m: 2.0             # side wall to side wall
corner_bevel_m: 0.15     # the angled border cuts each corner
wall_height_m: 0.10
goal_width_m: 0.6        # assumed: not in the seed's text
goal_height_m: 0.3
goal_depth_m: 0.25
penalty_depth_m: 0.65    # the one-defender region in front of each goal
penalty_width_m: 1.0
beacon_diameter_m: 0.10
beacon_band_m: 0.10      # two coloured bands ...
beacon_base_m: 0.20      # ... on a white base
beacon_outside_m: 0.10   # beacons stand just outside the border
ball_diameter_m: 0.085
side_band_m: 0.30        # behaviour regions: band along each side wall
pink_on_top_at_positive_y: true
