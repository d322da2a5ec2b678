# core/body: the upper-body model of ch. 6 (kinematic tree, tube mesh wearing the shirt) and
# the two-camera body tracker (§6.3), built on the shared lookup, colour and rendering code.
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/body_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/body_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/body_ik.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/body_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/body_tracker.cpp)
