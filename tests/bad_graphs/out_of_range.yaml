# expect: 9:15: node 'down': parameter 'leaf_m' is -0.5, out of range (from 0.0005 to 10 m)
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: down
    type: filters.voxel_grid
    params:
      # a negative voxel makes no sense
      leaf_m: -0.5
edges:
  - source.out -> down.in
