# expect: 5:5: node 'down': input 'in' (cloud) has no source
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: down
    type: filters.voxel_grid
