# tools/garment — ch. 3 garment design: the measured 36-hue chart (§3.1), the exact max-min
# colour selection, the §3.3 colour assignment, the Figure 3-5 patch-count study and the
# printable patterns (cairo PDF/SVG, optional).
add_library(chromocap_garment STATIC
  chart_model_text.cpp
  chart_sources.cpp
  colour_assignment.cpp
  colour_selection.cpp
  hand_images.cpp
  patch_study.cpp
  patch_unfold.cpp
  hue_chart.cpp
  twin_garment.cpp)
add_library(chromocap::garment ALIAS chromocap_garment)
target_include_directories(chromocap_garment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromocap_garment PUBLIC chromocap::core chromocap::sim chromocap::poses
  chromocap::dbbuild chromocap::platform PRIVATE chromocap::warnings)
if(CHROMOCAP_HAVE_CAIRO)
  target_sources(chromocap_garment PRIVATE pattern.cpp)
  target_link_libraries(chromocap_garment PRIVATE PkgConfig::CAIRO)
endif()
