cmake_minimum_required(VERSION 3.25)
project(chromocap VERSION 0.1.0 LANGUAGES CXX)

# Build switches. The cross builds set CHROMOCAP_CORE_ONLY: the portable core, its SIMD
# kernels and their tests are what must run on every architecture (under qemu-user).
option(CHROMOCAP_CORE_ONLY "Build only core/ and its tests (cross builds)" OFF)
option(CHROMOCAP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CHROMOCAP_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(CHROMOCAP_GTEST_FROM_SOURCE "Build GoogleTest from /usr/src/googletest (cross builds)" OFF)
option(CHROMOCAP_WERROR "Treat warnings as errors" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ChromocapCompilerCache)
include(ChromocapWarnings)
include(ChromocapDependencies)
include(ChromocapTest)

configure_file(cmake/config.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/chromocap/config.h)

add_subdirectory(core)
if(NOT CHROMOCAP_CORE_ONLY)
  add_subdirectory(tools)
  add_subdirectory(platform)
  add_subdirectory(firmware)
  if(CHROMOCAP_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
elseif(CHROMOCAP_BUILD_BENCH)
  add_subdirectory(bench)  # core-only: just the instruction-count driver, for qemu
endif()
if(CHROMOCAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NOT CHROMOCAP_CORE_ONLY)
  include(ChromocapPackaging)  # install() rules and the CPack .deb packages
endif()
