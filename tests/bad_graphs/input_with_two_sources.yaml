# expect: 11:5: node 'down': input 'in' has two sources: 'a.out' and 'b.out'
nodes:
  - id: a
    type: testing.synthetic_cloud
  - id: b
    type: testing.synthetic_cloud
  - id: down
    type: filters.voxel_grid
edges:
  - a.out -> down.in
  - b.out -> down.in
