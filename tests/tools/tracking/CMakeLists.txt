# End-to-end: database builder + simulator + tracker. The database is built once per test run
# by the chromocap CLI (a CTest fixture), exactly as a user builds one.
set(TEST_DB ${CMAKE_CURRENT_BINARY_DIR}/e2e-test.chromodb)
add_test(NAME build_test_database
  COMMAND chromocap db build -q -n 4000 --seed 3 -o ${TEST_DB})
set_tests_properties(build_test_database PROPERTIES FIXTURES_SETUP test_database LABELS tools TIMEOUT 900)

chromocap_add_test(NAME tracker_end_to_end_test SOURCES tracker_end_to_end_test.cpp
  LIBS chromocap::session chromocap::dbbuild chromocap_allocation_counter LABELS tools)
set_tests_properties(tracker_end_to_end_test PROPERTIES FIXTURES_REQUIRED test_database
  ENVIRONMENT "CHROMOCAP_TEST_DB=${TEST_DB};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# Issue 8's clutter failures staged on purpose: an object touching the hand from the first
# frame, a gate held on a wrong track (touch_cut.h, Tracker::tryRelease).
chromocap_add_test(NAME tracker_clutter_test SOURCES tracker_clutter_test.cpp
  LIBS chromocap::session chromocap_test_session LABELS tools)
set_tests_properties(tracker_clutter_test PROPERTIES FIXTURES_REQUIRED test_database
  ENVIRONMENT "CHROMOCAP_TEST_DB=${TEST_DB};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# The demo's strip of hand tiles and its overlay video, on the same database.
find_package(OpenCV REQUIRED COMPONENTS core videoio)
chromocap_add_test(NAME demo_picture_test SOURCES demo_picture_test.cpp
  LIBS chromocap::session chromocap_test_session chromocap::video ${OpenCV_LIBS} LABELS tools)
target_include_directories(demo_picture_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_tests_properties(demo_picture_test PROPERTIES FIXTURES_REQUIRED test_database
  ENVIRONMENT "CHROMOCAP_TEST_DB=${TEST_DB};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# Two hands (issue 11): the right glove's database, built by the CLI as a user builds one.
set(TEST_DB_RIGHT ${CMAKE_CURRENT_BINARY_DIR}/e2e-test-right.chromodb)
add_test(NAME build_test_database_right
  COMMAND chromocap db build -q -n 4000 --seed 3 --hand right
          --garment ${PROJECT_SOURCE_DIR}/deploy/garments/glove20-right.garment -o ${TEST_DB_RIGHT})
set_tests_properties(build_test_database_right PROPERTIES FIXTURES_SETUP test_database_right LABELS tools TIMEOUT 900)
chromocap_add_test(NAME two_hands_test SOURCES two_hands_test.cpp
  LIBS chromocap::session chromocap::dbbuild chromocap_allocation_counter LABELS tools)
set_tests_properties(two_hands_test PROPERTIES FIXTURES_REQUIRED "test_database;test_database_right"
  ENVIRONMENT "CHROMOCAP_TEST_DB=${TEST_DB};CHROMOCAP_TEST_DB_RIGHT=${TEST_DB_RIGHT};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# The user's command: chromocap evaluate --hands 2 on the crossing sequence.
add_test(NAME evaluate_two_hands_cli
  COMMAND chromocap evaluate --hands 2 --db ${TEST_DB} --db2 ${TEST_DB_RIGHT} --sequence crossing --frames 60)
set_tests_properties(evaluate_two_hands_cli PROPERTIES FIXTURES_REQUIRED "test_database;test_database_right"
  LABELS tools TIMEOUT 900 PASS_REGULAR_EXPRESSION "\\| crossing \\| 1 \\| 60 \\|")
