# The standard baseline, as a new user would build it from PCL's tutorials:
# down-sample, normals, FPFH + SampleConsensusPrerejective against the
# model, then ICP. "found" is what PCL says: hasConverged. There is no
# verification - which is what this graph is here to measure.
graph: baseline_fpfh
doc: PCL FPFH + SampleConsensusPrerejective, then point-to-plane ICP (the comparison baseline).
passes: 1
params:
  scene: {default: "${graph_dir}/../data/scans/pattern1.pcd", doc: "the scan (PCD or PLY), sensor frame"}
  model: {default: "${graph_dir}/../data/models/ladder.stl", doc: "the ladder model (STL, PLY, OBJ or PCD), model frame"}
  seed: {default: 1, doc: seed of every random stage}
  gravity: {default: auto, doc: "gravity in the sensor frame, [x, y, z] (only the direction counts), or auto: estimated from the scan"}

nodes:
  - id: scan
    type: io.read_cloud
    params: {path: "${scene}"}
  - id: search_volume            # the same volume as graphs/ladder.yaml searches
    type: filters.crop_box
    params: {center_m: [0.0, 0.0, 0.5], size_m: [16.0, 16.0, 7.0]}
  - id: downsample
    type: filters.voxel_grid
    params: {leaf_m: 0.05}
  - id: scene_normals
    type: features.normals
    params: {radius_m: 0.12}
  - id: model
    type: io.read_model
    params: {path: "${model}", points: 20000, seed: "${seed}"}
  - id: model_downsample
    type: filters.voxel_grid
    params: {leaf_m: 0.05}
  - id: model_normals
    type: features.normals
    params: {radius_m: 0.12, viewpoint_m: [0, 10, 1.5]}
  - id: align
    type: registration.fpfh_ransac
    params: {feature_radius_m: 0.25, max_iterations: 20000, max_correspondence_m: 0.1, seed: "${seed}"}
  - id: refine
    type: registration.icp_cloud
    params: {distances_m: [0.1, 0.05], iterations: 15, snap_to_floor: false}

  - id: level                    # the level frame (sensor at the origin, z against gravity), as in ladder.yaml
    type: geometry.gravity_frame
    params: {gravity: "${gravity}", seed: "${seed}"}
  - id: to_sensor                # T_sensor_model = T_sensor_level * T_level_model
    type: geometry.compose_poses

edges:
  - scan.out -> level.in
  - level.sensor_from_level -> to_sensor.a
  - refine.pose -> to_sensor.b
  - level.out -> search_volume.in
  - search_volume.out -> downsample.in
  - downsample.out -> scene_normals.in
  - model.cloud -> model_downsample.in
  - model_downsample.out -> model_normals.in
  - model_normals.out -> align.source
  - scene_normals.out -> align.target
  - align.pose -> refine.initial
  - model.cloud -> refine.model
  - scene_normals.out -> refine.scene

outputs:
  pose: to_sensor.pose
  gravity: level.json
  found: align.converged
  score: align.inlier_fraction
  model: model.model
