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
chromocap_add_test(NAME garment_study_test SOURCES patch_study_test.cpp
  LIBS chromocap::garment LABELS tools)

# The commands end to end on small sizes: each writes its files; bad inputs are named.
set(GARMENT_OUT ${CMAKE_CURRENT_BINARY_DIR}/garment-out)
add_test(NAME garment_command
  COMMAND sh -c "set -e; C=\"$1\"; D=\"$2\"; mkdir -p \"$D\"
    \"$C\" garment chart --illuminant tungsten -o \"$D/tungsten.model\"
    \"$C\" garment select --chart \"$D/tungsten.model\" | grep -q 'separation S = '
    \"$C\" garment select --hue-count 16 -k 5 --brute-force | grep -q 'brute-force search: 4368 subsets'
    \"$C\" garment assign --chart \"$D/tungsten.model\" --tries 20000 --images 150 -o \"$D/designed.garment\" --plot \"$D/convergence.png\"
    test -s \"$D/convergence.png\"
    grep -q '^patch 20 palm-ulnar-proximal' \"$D/designed.garment\"
    \"$C\" garment study --database 120 --queries 20 --patches 1,3,20 --plot \"$D/study.png\" | grep -q '^     20       10'
    test -s \"$D/study.png\""
    sh $<TARGET_FILE:chromocap> ${GARMENT_OUT})
set_tests_properties(garment_command PROPERTIES LABELS tools TIMEOUT 900)
if(CHROMOCAP_HAVE_CAIRO)
  add_test(NAME garment_pattern_command
    COMMAND sh -c "set -e; C=\"$1\"; D=\"$2\"; mkdir -p \"$D\"
      \"$C\" garment pattern chart -o \"$D/chart.svg\"
      \"$C\" garment pattern glove --garment \"$3/deploy/garments/glove20.garment\" -o \"$D/glove.pdf\"
      \"$4\" -r 20 -png -singlefile \"$D/glove.pdf\" \"$D/glove\"
      test -s \"$D/glove.png\""
      sh $<TARGET_FILE:chromocap> ${GARMENT_OUT}-pattern ${PROJECT_SOURCE_DIR} ${PDFTOPPM_EXECUTABLE})
  set_tests_properties(garment_pattern_command PROPERTIES LABELS tools)
endif()
add_test(NAME garment_refuses_bad_chart
  COMMAND chromocap garment select --chart ${PROJECT_SOURCE_DIR}/deploy/garments/glove20.garment)
set_tests_properties(garment_refuses_bad_chart PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "glove20.garment:1: expected 'chromocap-chart-model 1'")
add_test(NAME garment_refuses_bad_hues
  COMMAND chromocap garment assign --hues 1,2,3 -o ${CMAKE_CURRENT_BINARY_DIR}/never.garment)
set_tests_properties(garment_refuses_bad_hues PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "--hues needs 10 chart indices \\(got 3\\)")
add_test(NAME garment_refuses_unlabelled_photo
  COMMAND chromocap garment chart --photo ${PROJECT_SOURCE_DIR}/missing.png --labels x.png -o ${CMAKE_CURRENT_BINARY_DIR}/never.model)
set_tests_properties(garment_refuses_unlabelled_photo PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "missing.png")
chromocap_add_test(NAME garment_twin_test SOURCES twin_garment_test.cpp
  LIBS chromocap::garment LABELS tools)
