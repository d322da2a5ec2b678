foreach(module hand render vision locate database codes lookup ik tracker simd)
  add_subdirectory(${module})
endforeach()
