# tests/platform/files: mapped and atomic files, and the database opened from disk.
chromocap_add_test(NAME platform_files_test SOURCES mapped_file_test.cpp mapped_truncation_test.cpp atomic_file_test.cpp
  LIBS chromocap::platform LABELS platform)
