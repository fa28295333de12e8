# expect: node 'a': cycle not marked as feedback: a -> b -> a
nodes:
  - id: a
    type: testing.accumulate
  - id: b
    type: testing.accumulate
edges:
  - a.out -> b.previous
  - b.out -> a.previous
