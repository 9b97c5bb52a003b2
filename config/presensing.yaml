# Pre-sensing (paper Sec. III-A): segmentation and box-fit tuning for a D435i-class camera.
# Every key is optional (defaults in include/flyaware/perception/{segmentation,box_fit}.h).
segmentation:
  depth_sigma_at_1m_m: 0.0025   # stereo depth noise sigma(z) = s z^2 (D435: 0.08 px, 50 mm base)
  min_depth_m: 0.2
  max_depth_m: 4.0
  flying_pixel_jump: 0.03       # between a nearer and a farther neighbour by 3 % of z: dropped
  smoothing_radius_px: 2        # edge-aware 5x5 mean of the depth
  plane_distance_m: 0.012       # RANSAC inlier distance
  plane_subsample_px: 3         # RANSAC on every 3rd row and column (of the decimated frame)
  max_planes: 3                 # table, floor, shelf
  gravity_eps_deg: 15.0         # support normal within 15 deg of up (when tf gives gravity)
  min_height_m: 0.008
  cluster_tolerance_m: 0.02
  min_cluster_points: 40
  max_object_extent_m: 0.6
  split_by_color: true
box:
  extent_percentile: 0.5        # robust extents: 0.5th to 99.5th percentile
  cylinder_max_rectangularity: 0.89
