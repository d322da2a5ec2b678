# Test-only support shared by several test directories.
# An OBJECT library, so the replacement operators are always linked in.
add_library(chromocap_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(chromocap_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_allocation_counter PRIVATE chromocap::warnings)

# test_files.h, json_lines.h: header-only helpers of the tests that run a program and read its
# files back (tests/firmware, tests/tools/live); not in a core-only (cross) build, which has
# neither those programs nor nlohmann_json.
if(NOT CHROMOCAP_CORE_ONLY)
  add_library(chromocap_test_files INTERFACE)
  target_include_directories(chromocap_test_files INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(chromocap_test_files INTERFACE GTest::gtest nlohmann_json::nlohmann_json)

  # test_session.h: the end-to-end tests' shared session on the fixture's database.
  add_library(chromocap_test_session INTERFACE)
  target_include_directories(chromocap_test_session INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(chromocap_test_session INTERFACE GTest::gtest chromocap::session)

  chromocap_add_test(NAME test_files_test SOURCES test_files_test.cpp LIBS chromocap_test_files LABELS tools)
endif()
