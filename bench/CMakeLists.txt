# benchmarks: see bench/README
