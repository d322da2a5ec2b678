# tests/tools/codes: §4.2 code training through the real builder. (The code benchmark that
# was here is now `chromocap figure chapter4`: tools/common/ch4_measure.h.)
chromocap_add_test(NAME code_training_test SOURCES code_training_test.cpp
  LIBS chromocap::dbbuild chromocap::session LABELS tools)

