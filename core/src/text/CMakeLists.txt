# core/text: the statement reader shared by the text formats (colour model, IK covariances,
# calibration profile).
target_sources(chromocap_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/statement_reader.cpp)
