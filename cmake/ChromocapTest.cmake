# chromocap_add_test(NAME name SOURCES a_test.cpp ... [LIBS lib ...] [LABELS l ...])
# One GoogleTest executable registered with CTest. Cross builds run it through
# CMAKE_CROSSCOMPILING_EMULATOR (qemu-user), which add_test applies by itself.
function(chromocap_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main chromocap::warnings)
  # Allocation tests replace the global operator new/delete with malloc/free; GCC 12 at -O2
  # inlines them into static initialisers and reports a new/delete mismatch that is not one.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${T_NAME} PRIVATE -Wno-mismatched-new-delete)
  endif()
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES
    ENVIRONMENT "CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    LABELS "${T_LABELS}" TIMEOUT 900)
endfunction()
