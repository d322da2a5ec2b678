target_sources(chromocap_platform PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/steady_clock.cpp)
