# Every problem of a graph is reported at once.
# expect: 9:11: node 'b': unknown node type 'testing.acumulate' (did you mean 'testing.accumulate'
# expect: 12:21: node 'c': unknown parameter 'stepp' for testing.accumulate (did you mean 'step'?)
# expect: 13:5: node 'a': duplicate node id 'a'
nodes:
  - id: a
    type: testing.accumulate
  - id: b
    type: testing.acumulate
  - id: c
    type: testing.accumulate
    params: {stepp: 2}
  - id: a
    type: testing.accumulate
