# benchmarks live in the hydem executable (hydem bench); see bench/README.md
