# tools/sim
