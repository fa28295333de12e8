# expect: 3:5: node 'read': missing required parameter 'path' of io.read_cloud
nodes:
  - id: read
    type: io.read_cloud
