# The paper's method (Fig. 1) as one graph: step 1 (rough) and step 2
# (fine) are the two passes; a feedback edge from the ICP pose to the box
# node places the step-2 pass-through box at the rough pose. Every stage
# is a plugin; swap one by changing its `type`.
graph: ladder_paper
doc: Rough-then-fine ladder pose from 3D Vector Pair key-points and ICP (the seed paper).
passes: 2
params:
  scene: {default: "${graph_dir}/../data/scans/pattern1.pcd", doc: "the scan (PCD or PLY), sensor frame"}
  model: {default: "${graph_dir}/../data/models/ladder.stl", doc: "the ladder model (STL, PLY, OBJ or PCD), model frame"}
  seed: {default: 1, doc: seed of every random stage}
  gravity: {default: auto, doc: "gravity in the sensor frame, [x, y, z] (only the direction counts), or auto: estimated from the scan"}
  c: {default: 1.0, doc: "Eq. (7) coefficient: K = G + c S, or (G, c S)"}
  # concat: the reading that reproduces the paper best (docs/results.md, section 1)
  keypoint_form: {default: concat, doc: "concat: the key-point is the 6-vector (G, c S) (2.2.3 A), ICP moving G alone; sum: K = G + c S (Eq. 7)"}

nodes:
  # --- the scene ---
  - id: scan
    type: io.read_cloud
    params: {path: "${scene}"}
  - id: roi                      # step 1: the 5 x 5 x 2.5 m box; step 2: 0.9 x 0.9 x 5 m at the rough pose
    type: geometry.box_from_pose
    params:
      fallback_center_m: [1.25, 0.0, 0.0]
      fallback_size_m: [2.5, 5.0, 5.0]
      size_m: [0.9, 0.9, 5.0]
      center_in_model_m: [0.0, 0.0, 2.5]
  - id: pass_through
    type: filters.crop_box
  # 2 cm: the spinning laser is far denser near its pole (straight ahead)
  # than above and below; a leaf coarser than its sparsest line spacing at
  # the ladder's top evens the density, which key-point centroids follow.
  - id: downsample
    type: filters.voxel_grid
    params: {leaf_m: 0.02}
  - id: planes
    type: filters.remove_planes
    params: {distance_m: 0.02, min_area_m2: 1.5, seed: "${seed}"}
  - id: nonplanar
    type: filters.remove_large_clusters
    params: {tolerance_m: 0.05, max_thickness_m: 0.10, min_extent_m: 0.3}
  - id: patches
    type: filters.remove_small_patches
    params: {tolerance_m: 0.05, min_extent_m: 1.0}
  # Radius, not statistical: the statistical test takes the sparse top of
  # the ladder for noise.
  - id: noise
    type: filters.remove_outliers
    params: {method: radius, radius_m: 0.05, min_neighbours: 4}
  - id: scene_normals
    type: features.normals
    params: {radius_m: 0.03, viewpoint_m: [0, 0, 0]}
  - id: scene_keypoints
    type: features.vector_pair_keypoints
    params: {count: 800, c: "${c}", keypoint_form: "${keypoint_form}", seed: "${seed}"}

  # --- the model ---
  - id: model
    type: io.read_model
    params: {path: "${model}", points: 20000, seed: "${seed}"}
  # Only the side a sensor in front of the ladder can see (our addition:
  # the paper samples the whole CAD surface); the scene never shows the
  # back of the rails, and key-point centroids follow what is sampled.
  - id: visible_side
    type: filters.facing_viewpoint
    params: {viewpoint_m: [0, 10, 1.5]}
  - id: model_downsample
    type: filters.voxel_grid
    params: {leaf_m: 0.02}
  # The paper's CAD model lay in the sensor frame facing the sensor, and
  # its key-points (K = G + c S) only match the scene's in that rotation:
  # lay ours the same way (yaw 90 deg: rungs along sensor y, climbing face
  # toward -x, the sensor), and undo it after ICP.
  - id: present
    type: geometry.transform_cloud
    params: {rpy_deg: [0, 0, 90]}
  - id: model_normals            # faced toward a viewer in front of the climbing face
    type: features.normals
    params: {radius_m: 0.03, viewpoint_m: [-10, 0, 1.5]}
  - id: model_keypoints
    type: features.vector_pair_keypoints
    params: {count: 800, c: "${c}", keypoint_form: "${keypoint_form}", seed: "${seed}"}

  # --- registration (Eq. 8) ---
  # Pass 1 starts from the key-point centroids aligned (the paper gives no
  # initial pose); pass 2 from the rough pose.
  - id: icp
    type: registration.icp
    params: {max_correspondence_m: 1.0, max_iterations: 100, transformation_epsilon: 1.0e-6, keypoint_form: "${keypoint_form}"}
  - id: pose
    type: geometry.compose_poses

  - id: level                    # the level frame (sensor at the origin, z against gravity), as in ladder.yaml
    type: geometry.gravity_frame
    params: {gravity: "${gravity}", seed: "${seed}"}
  - id: to_sensor                # T_sensor_model = T_sensor_level * T_level_model
    type: geometry.compose_poses

edges:
  - scan.out -> level.in
  - level.sensor_from_level -> to_sensor.a
  - pose.pose -> to_sensor.b
  - level.out -> pass_through.in
  - roi.box -> pass_through.box
  - pass_through.out -> downsample.in
  - downsample.out -> planes.in
  - planes.out -> nonplanar.in
  - nonplanar.out -> patches.in
  - patches.out -> noise.in
  - noise.out -> scene_normals.in
  - scene_normals.out -> scene_keypoints.in
  - model.cloud -> visible_side.in
  - visible_side.out -> model_downsample.in
  - model_downsample.out -> present.in
  - present.out -> model_normals.in
  - model_normals.out -> model_keypoints.in
  - model_keypoints.keypoints -> icp.source
  - scene_keypoints.keypoints -> icp.target
  - icp.pose -> pose.a
  - present.transform -> pose.b
  # Step 2 starts where step 1 ended: the box, and ICP's initial pose.
  - {from: pose.pose, to: roi.pose, feedback: true, initial: null}
  - {from: icp.pose, to: icp.initial, feedback: true, initial: null}

outputs:
  pose: to_sensor.pose
  gravity: level.json
  score: icp.fitness
  found: icp.converged
  model: model.model
  candidates: noise.out
