# The live paths (issue 11): `chromocap track` in every mode through the CLI as a user runs it,
# on the tracking tests' glove databases and a small body database built here by the CLI.
set(TEST_DB ${PROJECT_BINARY_DIR}/tests/tools/tracking/e2e-test.chromodb)
set(TEST_DB_RIGHT ${PROJECT_BINARY_DIR}/tests/tools/tracking/e2e-test-right.chromodb)
set(TEST_BODY_DB ${CMAKE_CURRENT_BINARY_DIR}/live-body.chromodb)
add_test(NAME build_live_body_database COMMAND chromocap body db build -q -n 3000 -o ${TEST_BODY_DB})
set_tests_properties(build_live_body_database PROPERTIES FIXTURES_SETUP live_body_database LABELS tools TIMEOUT 900)

chromocap_add_test(NAME live_track_cli_test SOURCES live_track_cli_test.cpp
  LIBS chromocap::session chromocap_test_files LABELS tools)
target_compile_definitions(live_track_cli_test PRIVATE CHROMOCAP_CLI="$<TARGET_FILE:chromocap>")
add_dependencies(live_track_cli_test chromocap)
set_tests_properties(live_track_cli_test PROPERTIES
  FIXTURES_REQUIRED "test_database;test_database_right;live_body_database"
  ENVIRONMENT "CHROMOCAP_TEST_DB=${TEST_DB};CHROMOCAP_TEST_DB_RIGHT=${TEST_DB_RIGHT};CHROMOCAP_TEST_BODY_DB=${TEST_BODY_DB};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# The seam itself: every mode's track() allocation-free after the first frame.
chromocap_add_test(NAME live_session_test SOURCES live_session_test.cpp
  LIBS chromocap::session chromocap_allocation_counter chromocap_test_files LABELS tools)
set_tests_properties(live_session_test PROPERTIES
  FIXTURES_REQUIRED "test_database;test_database_right;live_body_database"
  ENVIRONMENT "CHROMOCAP_TEST_DB=${TEST_DB};CHROMOCAP_TEST_DB_RIGHT=${TEST_DB_RIGHT};CHROMOCAP_TEST_BODY_DB=${TEST_BODY_DB};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
