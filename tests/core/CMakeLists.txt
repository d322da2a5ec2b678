foreach(module hand body render vision colour locate database codes lookup ik tracker simd profile)
  add_subdirectory(${module})
endforeach()
