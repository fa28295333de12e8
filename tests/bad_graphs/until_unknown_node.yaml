# expect: 3:8: until: no node 'ac' (did you mean 'acc'?)
passes: 3
until: ac.reached
nodes:
  - id: acc
    type: testing.accumulate
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
