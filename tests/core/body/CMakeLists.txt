# tests/core/body
foreach(t body_model_test shirt_garment_test)
  chromocap_add_test(NAME ${t} SOURCES ${t}.cpp LIBS chromocap::core LABELS core)
endforeach()
