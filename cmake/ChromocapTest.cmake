# chromocap_add_test(NAME name SOURCES a_test.cpp ... [LIBS lib ...] [LABELS l ...])
# One GoogleTest executable registered with CTest. Cross builds run it through
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-user), which add_test applies by itself.
function(chromocap_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main chromocap::warnings)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES
    ENVIRONMENT "CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    LABELS "${T_LABELS}" TIMEOUT 900)
endfunction()
