# expect: 6:11: node 'down': unknown node type 'filters.voxel_gird' (did you mean 'filters.voxel_grid'
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: down
    type: filters.voxel_gird
edges:
  - source.out -> down.in
