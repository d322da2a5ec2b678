# chromocap::core — the portable tracking library. C++20 and Eigen only: no OS calls, no
# allocation on the per-frame path. Each module folder adds its sources to the one target.
add_library(chromocap_core STATIC)
add_library(chromocap::core ALIAS chromocap_core)
target_include_directories(chromocap_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_core PUBLIC Eigen3::Eigen PRIVATE chromocap::warnings)
set_target_properties(chromocap_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(simd)
foreach(module text hand body render vision colour locate database codes lookup ik tracker profile stereo)
  add_subdirectory(src/${module})
endforeach()
