# Google Benchmark programs (added per stage).
