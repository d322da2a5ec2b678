# ccache, when installed, caches compiles across build trees and runs (CI reruns the same
# sources in a fresh clone). CCACHE_BASEDIR makes paths inside the source tree relative, so
# two clones at different paths share cache entries. CHROMOCAP_CCACHE=OFF disables it.
option(CHROMOCAP_CCACHE "Compile through ccache when it is installed" ON)
if(CHROMOCAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(CHROMOCAP_CCACHE_PROGRAM ccache)
  if(CHROMOCAP_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
        ${CHROMOCAP_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_CXX_COMPILER_LAUNCHER})
  endif()
endif()
