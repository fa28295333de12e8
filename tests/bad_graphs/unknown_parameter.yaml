# expect: 6:20: node 'down': unknown parameter 'leaf' for filters.voxel_grid (did you mean 'leaf_m'?)
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: down
    params: {leaf: 0.01}
    type: filters.voxel_grid
edges:
  - source.out -> down.in
