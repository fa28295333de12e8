# expect: 6:25: node 'acc': feedback edge to missing port: node 'acc' (testing.accumulate) has no input 'prev' (did you mean 'previous'?)
nodes:
  - id: acc
    type: testing.accumulate
edges:
  - {from: acc.out, to: acc.prev, feedback: true, initial: 0}
