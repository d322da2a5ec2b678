# core/simd: Hamming scan + top-K, and the colour classifiers' white balance + table index
# (colour_kernels.h), each with a scalar reference and one kernel per ISA, laid out like
# Eigen's arch folders. Only the files under x86/ are built with -m flags, each with its own, so
# the rest of chromocap_core stays baseline x86-64; dispatch.cpp picks one at run time (cpuid).
# ARM kernels are chosen at compile time (NEON is baseline on aarch64; armv7 gets it from the
# toolchain's -mfpu=neon-vfpv4).
set(_simd ${CMAKE_CURRENT_SOURCE_DIR})
target_sources(chromocap_core PRIVATE
  ${_simd}/dispatch.cpp
  ${_simd}/hamming_topk.cpp
  ${_simd}/scalar/hamming_scalar.cpp
  ${_simd}/colour_dispatch.cpp
  ${_simd}/scalar/colour_scalar.cpp)

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(chromocap_core PRIVATE ${_simd}/x86/sse42.cpp ${_simd}/x86/avx2.cpp
    ${_simd}/x86/avx512.cpp ${_simd}/x86/colour_sse41.cpp)
  set_source_files_properties(${_simd}/x86/colour_sse41.cpp TARGET_DIRECTORY chromocap_core
    PROPERTIES COMPILE_OPTIONS "-msse4.1")
  set_source_files_properties(${_simd}/x86/sse42.cpp TARGET_DIRECTORY chromocap_core
    PROPERTIES COMPILE_OPTIONS "-msse4.2;-mpopcnt")
  set_source_files_properties(${_simd}/x86/avx2.cpp TARGET_DIRECTORY chromocap_core
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt")
  set_source_files_properties(${_simd}/x86/avx512.cpp TARGET_DIRECTORY chromocap_core
    PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vpopcntdq;-mpopcnt")
  set(_simd_isa CHROMOCAP_SIMD_X86=1)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|arm)")
  target_sources(chromocap_core PRIVATE ${_simd}/arm/neon.cpp ${_simd}/arm/colour_neon.cpp)
  set(_simd_isa CHROMOCAP_SIMD_ARM=1)
else()
  set(_simd_isa CHROMOCAP_SIMD_GENERIC=1)
endif()
# Every file of the module sees the same ISA switch as hamming_kernels.h expects.
get_target_property(_simd_sources chromocap_core SOURCES)
foreach(_src IN LISTS _simd_sources)
  if(_src MATCHES "^${_simd}/")
    set_property(SOURCE ${_src} TARGET_DIRECTORY chromocap_core APPEND PROPERTY
      COMPILE_DEFINITIONS ${_simd_isa})
  endif()
endforeach()
