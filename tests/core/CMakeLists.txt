foreach(module hand render vision locate database codes lookup tracker simd)
  add_subdirectory(${module})
endforeach()
