foreach(module hand render vision colour database codes lookup tracker simd)
  add_subdirectory(${module})
endforeach()
