foreach(module hand render vision database codes lookup tracker simd)
  add_subdirectory(${module})
endforeach()
