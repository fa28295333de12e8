# expect: 10:34: node 'crop': input 'box' expects 'box', but 'roi_source.count' gives 'integer'
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: roi_source
    type: testing.cloud_sink
  - id: crop
    type: filters.crop_box
edges:
  - {from: roi_source.count, to: crop.box}
  - source.out -> crop.in
  - source.out -> roi_source.in
