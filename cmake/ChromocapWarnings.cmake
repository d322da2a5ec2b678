# One place for the warning policy: every chromocap target calls chromocap_warnings().
add_library(chromocap_warnings INTERFACE)
target_compile_options(chromocap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual -Wno-psabi)
if(CHROMOCAP_WERROR)
  target_compile_options(chromocap_warnings INTERFACE -Werror)
endif()
add_library(chromocap::warnings ALIAS chromocap_warnings)
# GCC 12 reports impossible overlaps in std::string concatenation at -O3 (GCC bug 105651,
# fixed in 13): a false positive that would break Release builds under -Werror.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(chromocap_warnings INTERFACE -Wno-restrict)
endif()
