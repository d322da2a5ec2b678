# tests/core/body
foreach(t body_model_test shirt_garment_test)
  chromocap_add_test(NAME ${t} SOURCES ${t}.cpp LIBS chromocap::core LABELS core)
endforeach()
# The body tracker's private IK (core/src/body).
chromocap_add_test(NAME body_ik_test SOURCES body_ik_test.cpp LIBS chromocap::core LABELS core)
target_include_directories(body_ik_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
