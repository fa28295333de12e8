# expect: 6:5: 'scans_only' is for an edge carried to the next scan (add 'next_scan_if: node.port')
nodes:
  - id: acc
    type: testing.accumulate
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null, scans_only: true}
