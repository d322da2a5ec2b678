# bench: Google Benchmark programs
