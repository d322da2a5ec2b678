foreach(module hand render vision database lookup tracker simd)
  add_subdirectory(${module})
endforeach()
