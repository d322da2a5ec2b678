foreach(module hand render vision colour locate database codes lookup ik tracker simd)
  add_subdirectory(${module})
endforeach()
