# expect: 3:8: node 'acc': until: 'acc.out' must be a boolean output
passes: 3
until: acc.out
nodes:
  - id: acc
    type: testing.accumulate
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
