# tests/tools/figures: `chromocap figure chapter4` (tools/common/ch4_*) on a small database built
# by the CLI, as a user builds one, queried with the entries of a held-out database (another seed).
set(CH4_DB ${CMAKE_CURRENT_BINARY_DIR}/ch4-test.chromodb)
set(CH4_QUERIES ${CMAKE_CURRENT_BINARY_DIR}/ch4-test-queries.chromodb)
add_test(NAME build_ch4_databases
  COMMAND sh -c "\"$1\" db build -q -n 1000 --seed 21 -o \"$2\" && \"$1\" db build -q -n 40 --seed 22 --code-bits 0 -o \"$3\""
    sh $<TARGET_FILE:chromocap> ${CH4_DB} ${CH4_QUERIES})
set_tests_properties(build_ch4_databases PROPERTIES FIXTURES_SETUP ch4_databases LABELS tools TIMEOUT 900)

chromocap_add_test(NAME chapter4_test SOURCES chapter4_test.cpp
  LIBS chromocap::session chromocap::dbbuild chromocap::platform LABELS tools)
set_tests_properties(chapter4_test PROPERTIES FIXTURES_REQUIRED ch4_databases
  ENVIRONMENT "CH4_TEST_DB=${CH4_DB};CH4_TEST_QUERIES=${CH4_QUERIES};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# The command itself, end to end: writes its files and exits 0; refuses a database without codes.
add_test(NAME chapter4_command
  COMMAND chromocap figure chapter4 --db ${CH4_DB} --queries ${CH4_QUERIES} --max-queries 8
    --timed-queries 2 --rerank 50,300 --bits 19,192 --out ${CMAKE_CURRENT_BINARY_DIR}/ch4-out)
set_tests_properties(chapter4_command PROPERTIES FIXTURES_REQUIRED ch4_databases LABELS tools TIMEOUT 900)
add_test(NAME chapter4_command_refuses_no_codes
  COMMAND chromocap figure chapter4 --db ${CH4_QUERIES} --queries ${CH4_QUERIES}
    --out ${CMAKE_CURRENT_BINARY_DIR}/ch4-refused)
set_tests_properties(chapter4_command_refuses_no_codes PROPERTIES FIXTURES_REQUIRED ch4_databases
  LABELS tools PASS_REGULAR_EXPRESSION "no .*codes \\(rebuild it with --code-bits")
