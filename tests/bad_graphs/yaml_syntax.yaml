# expect: 6:7: YAML syntax error
nodes:
  - id: source
    type: testing.synthetic_cloud
    params: {count: 10
  - id: sink
    type: testing.cloud_sink
