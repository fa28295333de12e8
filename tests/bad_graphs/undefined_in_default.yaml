# expect: 3:20: undefined graph parameter '${scen_dir}' in the default of graph parameter 'scene' (did you mean 'scene_dir'?)
params:
  scene: {default: "${scen_dir}/pattern1.pcd"}
  scene_dir: "${graph_dir}/../../data/scans"
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${scene}"}
