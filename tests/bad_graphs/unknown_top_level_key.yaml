# expect: 2:1: unknown top-level key 'node' (expected graph, doc, passes, until, params, nodes, edges, outputs, tracking)
node:
  - id: a
    type: testing.accumulate
nodes: []
