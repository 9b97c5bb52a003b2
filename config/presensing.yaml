# Pre-sensing (paper Sec. III-A): segmentation and box-fit tuning for a D435i-class camera.
# Every key is optional (defaults in include/flyaware/perception/{presense,segmentation,box_fit}.h).
decimation: 2                   # a near frame (median depth <= 1.6 m, >= 600 px wide) is
decimation_min_width: 600       # segmented at every 2nd pixel of every 2nd row; pixel-counted
decimation_max_depth_m: 1.6     # keys below are scaled to it
mask_server_below_confidence: 0.5  # below it (or nothing found) ~mask_server_url answers instead
segmentation:
  depth_sigma_at_1m_m: 0.0025   # stereo depth noise sigma(z) = s z^2 (D435: 0.08 px, 50 mm base)
  min_depth_m: 0.2
  max_depth_m: 4.0
  flying_pixel_jump: 0.03       # between a nearer and a farther neighbour by 3 % of z: dropped
  edge_slope_per_px: 0.02       # steeper depth ramps are occlusion edges: cut out of clustering
  smoothing_radius_px: 2        # edge-aware 5x5 mean of the depth
  plane_distance_m: 0.012       # RANSAC inlier distance
  plane_subsample_px: 3         # RANSAC on every 3rd row and column (of the decimated frame)
  max_planes: 3                 # the support (nearest), then a floor or a table behind it
  gravity_eps_deg: 15.0         # support normal within 15 deg of up (when tf gives gravity)
  support_cell_m: 0.02          # a plane's connected region on a 2 cm grid: larger than any
  max_object_extent_m: 0.6      # object (0.6 m) to be a support; clusters larger are furniture
  support_margin_m: 0.03        # objects stand within the support's hull grown by 3 cm
  plane_separation_m: 0.04      # a further plane clears the support's region by 4 cm
  support_color_max_height_m: 0.06  # depth smear coloured like the support below 6 cm: support
  white_balance_max_gain: 1.5   # bright neutral pixels taken as white, gains within [1/1.5, 1.5]
  min_height_m: 0.008
  cluster_tolerance_m: 0.02
  min_cluster_points: 40
  lccp: false                   # supervoxels + LCCP instead of Euclidean clusters (RESULTS.md
  lccp_voxel_m: 0.008           # compares them): 8 mm voxels, 3 cm seeds, concave edges up to
  lccp_seed_m: 0.03             # 10 deg join
  lccp_concavity_deg: 10.0
  split_by_color: true
  threads: 2                    # the colour split and box fits per cluster on 2 threads
box:
  extent_percentile: 0.5        # robust extents: 0.5th to 99.5th percentile
  cylinder_max_rectangularity: 0.89
