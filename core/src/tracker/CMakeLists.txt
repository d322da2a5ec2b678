target_sources(chromocap_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tracker.cpp)
