# core/database: the pose database file (§4.1): format, writer, validated zero-copy reader.
target_sources(chromocap_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/checksum.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/entry_codec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tiny_runs.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/metadata_codec.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/database_writer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/database_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/database_access.cpp)
