# expect: 8:5: node 'down': node 'down' (filters.voxel_grid) has no input 'input' (did you mean 'in'?)
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: down
    type: filters.voxel_grid
edges:
  - source.out -> down.input
