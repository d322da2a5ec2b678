foreach(module hand body render vision colour locate database codes lookup ik tracker simd profile stereo)
  add_subdirectory(${module})
endforeach()
