# expect: 6:5: feedback edge acc.out -> acc.previous needs 'initial:'
nodes:
  - id: acc
    type: testing.accumulate
edges:
  - {from: acc.out, to: acc.previous, feedback: true}
