# tools/export — the posed glove and tracked sessions as glTF 2.0 binary (Debian's tinygltf)
# and BVH, with readers for both (the tests round-trip through them).
find_package(TinyGLTF REQUIRED)
add_library(chromocap_export STATIC
  bvh.cpp
  bvh_body.cpp
  gltf_export.cpp
  hand_rig.cpp
  session_file.cpp)
add_library(chromocap::export ALIAS chromocap_export)
target_include_directories(chromocap_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_export PUBLIC chromocap::core PRIVATE chromocap::sim TinyGLTF::TinyGLTF
  nlohmann_json::nlohmann_json chromocap::warnings)
