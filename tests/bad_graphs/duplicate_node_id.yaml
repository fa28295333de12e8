# expect: 5:5: node 'source': duplicate node id 'source'
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: source
    type: testing.synthetic_cloud
