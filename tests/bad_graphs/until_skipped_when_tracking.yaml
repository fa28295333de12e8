# expect: 11:10: node 'acc': tracking: skip names 'acc', whose output 'reached' is the graph's 'until'
passes: 3
until: acc.reached
nodes:
  - id: acc
    type: testing.accumulate
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
tracking:
  passes: 1
  skip: [acc]
