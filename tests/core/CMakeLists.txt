foreach(module hand render vision database codes lookup tracker simd profile)
  add_subdirectory(${module})
endforeach()
