# Two cameras end to end (§8.2.1), on the database tests/tools/tracking's fixture builds.
set(TEST_DB ${PROJECT_BINARY_DIR}/tests/tools/tracking/e2e-test.chromodb)
chromocap_add_test(NAME stereo_end_to_end_test SOURCES stereo_end_to_end_test.cpp
  LIBS chromocap::session chromocap_test_session chromocap_allocation_counter LABELS tools)
set_tests_properties(stereo_end_to_end_test PROPERTIES FIXTURES_REQUIRED test_database
  ENVIRONMENT "CHROMOCAP_TEST_DB=${TEST_DB};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# The CLI as a user runs it: a profile without a second camera names the missing field.
add_test(NAME evaluate_stereo_refuses_profile_without_stereo
  COMMAND chromocap evaluate --db ${TEST_DB} --stereo --scale-hand --frames 2 --sequence rigid
          --profile ${PROJECT_SOURCE_DIR}/fuzz/corpus/profile/simulated.profile)
set_tests_properties(evaluate_stereo_refuses_profile_without_stereo PROPERTIES LABELS tools
  FIXTURES_REQUIRED test_database
  PASS_REGULAR_EXPRESSION "simulated.profile: field 'stereo': missing")

# The two-camera evaluation through the CLI, camera 2 30 ms late: every pair tracked, the mean
# wrist depth error with two cameras under 2 cm (issue 11's target; 7.0 mm here, one camera
# 26.2 mm).
add_test(NAME evaluate_stereo_cli
  COMMAND chromocap evaluate --db ${TEST_DB} --stereo --stereo-offset-ms 30 --sequence medley --frames 10)
set_tests_properties(evaluate_stereo_cli PROPERTIES LABELS tools FIXTURES_REQUIRED test_database TIMEOUT 900
  PASS_REGULAR_EXPRESSION "\\| medley \\| 30 \\| 10 \\| 10 / 10 / 10 \\| [0-9.]+ / [0-9.]+ \\| 1?[0-9]\\.[0-9] / ")
