foreach(module hand render vision database codes lookup ik tracker simd)
  add_subdirectory(${module})
endforeach()
