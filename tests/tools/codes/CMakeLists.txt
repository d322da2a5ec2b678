# tests/tools/codes: §4.2 code training through the real builder, and the code benchmark.
chromocap_add_test(NAME code_training_test SOURCES code_training_test.cpp
  LIBS chromocap::dbbuild chromocap::session LABELS tools)

# Not a test: regenerates the numbers of docs/bench-codes.md (see that file for the command).
add_executable(codes_bench codes_bench.cpp)
target_link_libraries(codes_bench PRIVATE chromocap::dbbuild chromocap::session chromocap::platform
  chromocap::warnings)
