# expect: 5:21: node 'source': parameter 'count' expects integer, got 'many'
nodes:
  - id: source
    type: testing.synthetic_cloud
    params: {count: many}
