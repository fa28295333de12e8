# expect: 7:20: node 'read': undefined graph parameter '${scen}' (did you mean 'scene'?)
params:
  scene: data/scans/pattern1.pcd
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${scen}"}
