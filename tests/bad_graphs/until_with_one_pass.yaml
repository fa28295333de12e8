# expect: 2:8: node 'acc': 'until' has no effect: the graph runs one pass (set 'passes' above 1)
until: acc.reached
nodes:
  - id: acc
    type: testing.accumulate
