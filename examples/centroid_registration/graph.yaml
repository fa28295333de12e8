# Uses the out-of-tree plugin next to the built-in ones.
graph: centroid_example
nodes:
  - {id: model, type: testing.synthetic_cloud, params: {count: 500, seed: 1}}
  - {id: scene, type: testing.synthetic_cloud, params: {count: 500, seed: 2, center_m: [1, 2, 3]}}
  - {id: model_normals, type: features.normals, params: {radius_m: 0.2}}
  - {id: scene_normals, type: features.normals, params: {radius_m: 0.2}}
  - {id: model_keypoints, type: features.vector_pair_keypoints, params: {count: 50, l1_m: 0.3, l2_m: 0.2, l_th_m: 0.05, i_th: -1, c: 0}}
  - {id: scene_keypoints, type: features.vector_pair_keypoints, params: {count: 50, l1_m: 0.3, l2_m: 0.2, l_th_m: 0.05, i_th: -1, c: 0}}
  - {id: align, type: registration.centroid}
edges:
  - model.out -> model_normals.in
  - scene.out -> scene_normals.in
  - model_normals.out -> model_keypoints.in
  - scene_normals.out -> scene_keypoints.in
  - model_keypoints.keypoints -> align.source
  - scene_keypoints.keypoints -> align.target
outputs: {pose: align.pose}
