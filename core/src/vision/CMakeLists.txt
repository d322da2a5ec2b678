# core/vision: colour classification, mean-shift crop, tiny-image normalisation, distance
# field and the Hausdorff-like distance (§4.1.2, §4.1.3, §4.2, §5.3.1).
set(vision_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/colour_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/colour_model_text.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/colour_classifier.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/id_denoise.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mean_shift_crop.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tiny_normalise.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/distance_field.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tiny_distance.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/white_balance.cpp)
target_sources(chromocap_core PRIVATE ${vision_sources})
# GCC contracts a * b + c into a fused multiply-add by default in C++ (even with -std=c++20),
# and aarch64/armhf have FMA while baseline x86-64 does not: that would change rounding
# between architectures. The bit-exact code here is integer, but keep the few float steps
# (fixed-point conversions) identical too.
set_source_files_properties(${vision_sources} TARGET_DIRECTORY chromocap_core PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
