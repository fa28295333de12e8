# ladderflow's default ladder detector: two steps in one graph.
#   First the scan is turned into a level frame (geometry.gravity_frame:
#     gravity given, or estimated from the floor and walls), so no stage
#     below assumes the sensor is level; the pose is turned back at the end.
#   Pass 1 (rough): the paper's candidate extraction (a round room's wall,
#     planes, drums, patches and noise removed), then registration.ladder_axis:
#     a pose from each upright cluster shaped like a ladder, a pair of rails,
#     (edge on) one rail or (close up) a short band of its face (a cluster
#     the field of view cuts short is kept), standing on the floor, its
#     rungs level (a ladder leans back, never sideways).
#   Pass 2 (fine): a feedback edge places a box at the rough pose; the
#     visible side of the model is fitted to the points inside it by
#     point-to-plane ICP (first slid into the rungs' phase when no floor
#     is known), turned parallel to a wall behind it, snapped to the floor,
#     and verified:
#     `found` is false when the scan does not confirm enough of the model.
#   Pass 3, only when pass 2's pose is not confirmed (`until`): the same
#     fine steps from the rough search's runner-up (geometry.next_hypothesis);
#     when that is not confirmed either, the result is the runner-up's.
#     `rough_pose` is the pose the last fine pass started from.
# The rough branch does not depend on the feedback, so pass 2 reuses it.
graph: ladder
doc: Rough ladder hypotheses from cluster shape under gravity and floor priors, fine point-to-plane ICP, verification.
passes: 3
until: next.done
params:
  scene: {default: "${graph_dir}/../data/scans/pattern1.pcd", doc: "the scan (PCD or PLY), sensor frame"}
  model: {default: "${graph_dir}/../data/models/ladder.stl", doc: "the ladder model (STL, PLY, OBJ or PCD), model frame"}
  seed: {default: 1, doc: seed of every random stage}
  min_coverage: {default: 0.5, doc: share of the visible model the scan must confirm}
  refine_distances_m: {default: [0.08, 0.04, 0.02], doc: "the fine ICP's correspondence distance at each stage, largest first"}
  gravity: {default: auto, doc: "gravity in the sensor frame, [x, y, z] (an IMU, a TF tree; only the direction counts), or auto: estimated from the scan"}
  sensor_height: {default: auto, doc: "the sensor's height above the floor the ladder stands on, in metres (a TF tree), or auto: the floor only where the scan shows it"}

nodes:
  - id: scan
    type: io.read_cloud
    params: {path: "${scene}"}
  - id: model
    type: io.read_model
    params: {path: "${model}", points: 5000, seed: "${seed}"}

  - id: level                    # the level frame: sensor at the origin, z against gravity
    type: geometry.gravity_frame
    params: {gravity: "${gravity}", sensor_height: "${sensor_height}", clutter_tie_break: true, seed: "${seed}"}

  # --- pass 1: rough ---
  - id: search_volume            # all around the sensor (a 360 deg lidar sees behind it): 8 m each way, 3 m below to 4 m above
    type: filters.crop_box
    params: {center_m: [0.0, 0.0, 0.5], size_m: [16.0, 16.0, 7.0]}
  - id: downsample               # 3 cm: enough for a rough pose, and every stage after it is cheaper; each voxel summed in scan order (half the time of PCL's)
    type: filters.voxel_grid
    params: {leaf_m: 0.03, method: scan_order}
  - id: round_wall             # inside a tower or a tank: no plane takes a curved wall without the ladder in front of it
    type: filters.remove_round_walls
    params: {distance_m: 0.05, max_distance_m: 0.1, max_iterations: 200, seed: "${seed}"}
  - id: planes                   # the noise lies along the beams: a floor seen face on under the sensor spreads most
    type: filters.remove_planes
    params: {distance_m: 0.02, min_area_m2: 1.5, max_kept_planes: 3, max_fit_points: 4000, max_iterations: 150, cell_m: 0.03, noise_adaptive: true, along_beams: true, ransac: own, seed: "${seed}"}
  - id: veil                     # the mixed pixels behind every depth edge, a sheet along the beams: a ladder
    type: filters.remove_veil_points  # before a wall would look as thick as the gap (they stay: they hold far ladders together)
    params: {radius_m: 0.08, max_cosine: 0.2}
  - id: nonplanar
    type: filters.remove_large_clusters
    params: {tolerance_m: 0.05, max_thickness_m: 0.10, min_extent_m: 0.3}
  - id: patches                  # 4 cm more per metre: the points of a 64-ring, 90 deg lidar (1.4 deg apart) stay one cluster
    type: filters.remove_small_patches
    params: {tolerance_m: 0.05, tolerance_per_m: 0.04, min_extent_m: 0.8, min_points: 20, cut_min_extent_m: 0.4}
  - id: noise
    type: filters.remove_outliers
    params: {method: radius, radius_m: 0.08, min_neighbours: 3}
  - id: planar_downsample        # the kept planes are dense; hypotheses need their shape, not every point
    type: filters.voxel_grid
    params: {leaf_m: 0.04}
  - id: hypotheses               # whole ladders, rail pairs, lone rails (edge on), short faces (close up); verification judges them
    type: registration.ladder_axis
    params: {tolerance_m: 0.12, tolerance_per_m: 0.02, min_points: 20, max_lean_deg: 30, single_rails: true, min_face_height_m: 0.35, max_face_fill: 0.6, level_rungs: true}

  # --- pass 2: fine, in a box at the rough pose ---
  - id: roi
    type: geometry.box_from_pose
    params:
      size_m: [0.9, 0.6, 4.0]          # across the rungs, through the face, along the rails
      center_in_model_m: [0.0, 0.0, 1.7]
      follow_pose: true                # lean included: thin through the face, so little of a wall behind comes along
      fallback_size_m: [0.0, 0.0, 0.0]   # pass 1 has no pose: nothing to refine yet
  - id: fine_crop
    type: filters.crop_box
  - id: fine_downsample
    type: filters.voxel_grid
    params: {leaf_m: 0.015}
  - id: fine_normals
    type: features.normals
    params: {radius_m: 0.03, viewpoint_m: [0, 0, 0]}
  - id: start
    type: geometry.select_pose
  - id: floor                    # the plane removal's floor; the level frame's when tracking skips the planes or they found none
    type: geometry.select_scalar
    params: {skip_nan: true}
  - id: refine                   # a short view pins the lean poorly: under 5 deg it is taken as none, and under 2 deg by a wall (a fixed ladder)
    type: registration.icp_cloud
    params: {distances_m: "${refine_distances_m}", iterations: 5, max_source_points: 1000, upright_short_views_deg: 5, rung_phase_search: true, rung_phase_from: rungs, wall_yaw: true, upright_by_a_wall_deg: 2}
  - id: describe                 # rungs, pitch, width, lean, foot, face normal: for the climbing planner
    type: geometry.ladder_description
  - id: verify                   # a pose the rails' ends in view put whole rung pitches off is moved there and judged again
    type: verification.model_coverage
    params: {inlier_m: 0.03, min_coverage: "${min_coverage}", coverage_sigmas: 2, min_coverage_partial: 0.65, max_origin_steps: 12}
  - id: next                     # pass 3 tries the runner-up, when pass 2 is not confirmed and there is one
    type: geometry.next_hypothesis
  - id: to_sensor                # T_sensor_model = T_sensor_level * T_level_model
    type: geometry.compose_poses
  - id: rough_to_sensor
    type: geometry.compose_poses

edges:
  - scan.out -> level.in
  - level.out -> search_volume.in
  - search_volume.out -> downsample.in
  - downsample.out -> round_wall.in
  - round_wall.out -> planes.in
  - planes.out -> veil.in
  - planes.out -> nonplanar.in
  - veil.surface -> nonplanar.surface
  - planes.noise_sigma_m -> nonplanar.noise_sigma
  - planes.noise_sigma_m -> hypotheses.noise_sigma
  - nonplanar.out -> patches.in
  - patches.out -> noise.in
  - scan.out -> patches.view
  - level.sensor_from_level -> patches.sensor_from_level
  - noise.out -> hypotheses.candidates
  - model.model -> hypotheses.model
  - floor.value -> hypotheses.floor_z
  - planes.kept_planes -> planar_downsample.in
  - nonplanar.removed_points -> hypotheses.attached
  - planar_downsample.out -> hypotheses.planar
  - level.out -> fine_crop.in
  - roi.box -> fine_crop.box
  - fine_crop.out -> fine_downsample.in
  - fine_downsample.out -> fine_normals.in
  - hypotheses.pose -> start.fallback
  - start.pose -> refine.initial
  - model.cloud -> refine.model
  - fine_normals.out -> refine.scene
  - floor.value -> refine.floor_z
  - model.cloud -> verify.model
  - fine_downsample.out -> verify.scene
  - refine.pose -> verify.pose
  - hypotheses.found -> verify.hypothesis
  - scan.out -> verify.view
  - level.sensor_from_level -> verify.sensor_from_level
  - level.lowest_z_m -> verify.lowest_z
  - floor.value -> verify.floor_z
  - model.cloud -> roi.model
  - planes.floor_z_m -> floor.preferred
  - level.floor_z_m -> floor.fallback
  - level.sensor_from_level -> to_sensor.a
  - verify.pose -> to_sensor.b
  - level.sensor_from_level -> rough_to_sensor.a
  - start.pose -> rough_to_sensor.b
  - model.model -> describe.model
  - to_sensor.pose -> describe.pose
  - level.level_from_sensor -> describe.level_from_sensor
  # The feedback edges: pass 2's box and starting pose come from pass 1,
  # pass 3's from the runner-up.
  # Over a sequence of scans (ladderflow track), a confirmed pose is also
  # the next scan's first-pass box and start (next_scan_if).
  - verify.found -> next.confirmed
  - verify.pose -> next.pose
  - hypotheses.runner_up -> next.runner_up
  - hypotheses.has_runner_up -> next.has_runner_up
  - {from: next.next, to: roi.pose, feedback: true, initial: null, next_scan_if: verify.found}
  - {from: next.next, to: start.preferred, feedback: true, initial: null, next_scan_if: verify.found}
  # tracking: the next scan follows this one's floor instead of searching its planes for it
  - {from: level.level_from_sensor, to: level.prior_level, feedback: true, initial: null, next_scan_if: verify.found, scans_only: true}
  - {from: level.floor_z_m, to: level.prior_floor_z, feedback: true, initial: null, next_scan_if: verify.found, scans_only: true}

# A scan with a prior from the last one: one fine pass at the prior, and
# the global search (the crop, the 3 cm voxels, the planes, the candidate
# filters and the hypotheses) does not run; the floor is the one the level
# frame fitted. When verify does not confirm it, the scan is detected from
# scratch.
tracking:
  passes: 1
  params: {refine_distances_m: [0.12, 0.04, 0.02]}   # the sensor moved since the last scan: a wider first step, under a fixed ladder's standoff from its wall
  skip: [search_volume, downsample, round_wall, planes, veil, nonplanar, patches, noise, planar_downsample, hypotheses, rough_to_sensor]

outputs:
  pose: to_sensor.pose
  found: verify.found
  score: verify.score
  reason: verify.reason
  ladder: describe.json
  rough_pose: rough_to_sensor.pose
  gravity: level.json
  origin: verify.origin
  model: model.model
