# One place for the warning policy: every chromocap target calls chromocap_warnings().
add_library(chromocap_warnings INTERFACE)
target_compile_options(chromocap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual -Wno-psabi)
if(CHROMOCAP_WERROR)
  target_compile_options(chromocap_warnings INTERFACE -Werror)
endif()
add_library(chromocap::warnings ALIAS chromocap_warnings)
