# tools/dbbuild: the pose database builder (§4.1), host-side.
add_library(chromocap_dbbuild STATIC
  natural_poses.cpp
  orientation_sampler.cpp
  entry_batch.cpp
  entry_renderer.cpp
  database_builder.cpp
  code_trainer.cpp
  body_database.cpp)
add_library(chromocap::dbbuild ALIAS chromocap_dbbuild)
target_include_directories(chromocap_dbbuild PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_dbbuild PUBLIC chromocap::core chromocap::poses Threads::Threads
  PRIVATE chromocap::warnings)
