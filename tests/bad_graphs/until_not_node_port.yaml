# expect: 3:8: until 'done' must be written node.port
passes: 3
until: done
nodes:
  - id: acc
    type: testing.accumulate
