# core/locate: §5.1 histogram-based localisation of the glove and the optional background
# model of a static camera.
set(locate_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/background_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/chroma_bins.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/histogram_locator.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/locator_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/locator_regions.cpp)
target_sources(chromocap_core PRIVATE ${locate_sources})
# As in core/vision: no fused multiply-add, so the few float steps round alike on every CPU.
set_source_files_properties(${locate_sources} TARGET_DIRECTORY chromocap_core PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
