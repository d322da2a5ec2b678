# fuzz: libFuzzer targets for every parser of outside data (issue 10 point 5). Built by the
# `fuzz` preset (clang, -fsanitize=fuzzer,address,undefined); see docs/FUZZING.md.
#
# Each target <name>_fuzzer has a checked-in seed corpus in corpus/<name>/ (regression inputs
# for the bugs fuzzing found are there too). CTest (label fuzz) runs each one briefly on it:
# new inputs go to a scratch corpus in the build tree, never into the source tree.
# tools/fuzz/run-fuzzers.sh runs the long campaign.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (use the fuzz preset)")
endif()

set(CHROMOCAP_FUZZ_SECONDS 5 CACHE STRING "Seconds each fuzz target runs under CTest")
add_custom_target(chromocap_fuzzers)

function(chromocap_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE ${F_LIBS} chromocap::warnings)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  add_dependencies(chromocap_fuzzers ${name}_fuzzer)
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${name})
  file(MAKE_DIRECTORY ${scratch})
  # -runs bounds the work if the machine is fast; -max_total_time bounds the time if it is
  # slow; either way the checked-in corpus is replayed first. A crash fails the test.
  add_test(NAME fuzz_${name}
    COMMAND ${name}_fuzzer -max_total_time=${CHROMOCAP_FUZZ_SECONDS} -runs=2000000 -timeout=10
      -rss_limit_mb=2048 -print_final_stats=1 ${scratch} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

chromocap_add_fuzzer(database LIBS chromocap::core)
chromocap_add_fuzzer(garment LIBS chromocap::core)
chromocap_add_fuzzer(colour_model LIBS chromocap::core)
chromocap_add_fuzzer(profile LIBS chromocap::core)
chromocap_add_fuzzer(ik_covariances LIBS chromocap::core)
chromocap_add_fuzzer(appliance_config LIBS chromocap_appliance)
chromocap_add_fuzzer(recording LIBS chromocap::platform)
chromocap_add_fuzzer(uri LIBS chromocap::platform)
chromocap_add_fuzzer(pose_report LIBS chromocap::platform)
if(CHROMOCAP_HAVE_LIBJPEG)
  chromocap_add_fuzzer(mjpeg LIBS chromocap::platform PkgConfig::TURBOJPEG)
else()
  add_test(NAME fuzz_mjpeg COMMAND sh -c "echo 'fuzz_mjpeg: needs libturbojpeg0-dev' >&2; exit 1")
  set_tests_properties(fuzz_mjpeg PROPERTIES LABELS fuzz)
endif()
