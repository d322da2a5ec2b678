# tests/tools/garment: ch. 3 garment design (tools/garment) and `chromocap garment`.
chromocap_add_test(NAME garment_selection_test SOURCES colour_selection_test.cpp
  LIBS chromocap::garment LABELS tools)
chromocap_add_test(NAME garment_assignment_test SOURCES colour_assignment_test.cpp
  LIBS chromocap::garment LABELS tools)
chromocap_add_test(NAME garment_chart_model_test SOURCES chart_model_test.cpp
  LIBS chromocap::garment chromocap::platform LABELS tools)
if(CHROMOCAP_HAVE_CAIRO)
  find_program(PDFTOPPM_EXECUTABLE pdftoppm REQUIRED)  # poppler-utils
  chromocap_add_test(NAME garment_pattern_test SOURCES pattern_test.cpp
    LIBS chromocap::garment chromocap::platform LABELS tools)
  target_compile_definitions(garment_pattern_test PRIVATE CHROMOCAP_PDFTOPPM="${PDFTOPPM_EXECUTABLE}")
endif()
