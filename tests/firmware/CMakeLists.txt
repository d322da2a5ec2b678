chromocap_add_test(NAME appliance_config_test SOURCES appliance_config_test.cpp
  LIBS chromocap_appliance LABELS firmware)

if(TARGET chromocapd)
  chromocap_add_test(NAME firmware_pipeline_parts_test SOURCES pipeline_parts_test.cpp
    LIBS chromocap_daemon chromocap_allocation_counter chromocap_test_files LABELS firmware)
endif()

# chromocapd itself, as systemd runs it, on a small database built once per run.
if(TARGET chromocapd)
  set(FIRMWARE_TEST_DB ${CMAKE_CURRENT_BINARY_DIR}/firmware-test.chromodb)
  add_test(NAME build_firmware_test_database
    COMMAND chromocap db build -q -n 300 --seed 5 -o ${FIRMWARE_TEST_DB})
  set_tests_properties(build_firmware_test_database PROPERTIES FIXTURES_SETUP firmware_test_database
    LABELS firmware TIMEOUT 900)
  chromocap_add_test(NAME chromocapd_service_test SOURCES chromocapd_service_test.cpp
    LIBS chromocap_daemon chromocap_test_files LABELS firmware)
  target_compile_definitions(chromocapd_service_test PRIVATE CHROMOCAPD_PATH="$<TARGET_FILE:chromocapd>")
  add_dependencies(chromocapd_service_test chromocapd)
  set_tests_properties(chromocapd_service_test PROPERTIES FIXTURES_REQUIRED firmware_test_database
    ENVIRONMENT "CHROMOCAP_TEST_DB=${FIRMWARE_TEST_DB};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

  # The soak's short form (tools/soak/soak.sh, docs/RESULTS.md "Soak"): chromocapd on a looping
  # recording for 3,000 frames; after the warm-up its RSS may not grow by more than 2 MiB and its
  # fd count not at all.
  add_test(NAME chromocapd_soak_short
    COMMAND ${PROJECT_SOURCE_DIR}/tools/soak/soak.sh --check --no-plot --chromocapd $<TARGET_FILE:chromocapd>
            --db ${FIRMWARE_TEST_DB} --frames 3000 --record-frames 60 --every 2 --rss-tolerance-kb 2048
            --out ${CMAKE_CURRENT_BINARY_DIR}/soak-short)
  set_tests_properties(chromocapd_soak_short PROPERTIES FIXTURES_REQUIRED firmware_test_database
    LABELS firmware TIMEOUT 600)
endif()

# chromocapd in the live modes of issue 11 (two gloves, two cameras, the body), on small
# databases of the right glove and the shirt built here by the CLI.
if(TARGET chromocapd)
  set(FIRMWARE_TEST_DB_RIGHT ${CMAKE_CURRENT_BINARY_DIR}/firmware-test-right.chromodb)
  set(FIRMWARE_TEST_BODY_DB ${CMAKE_CURRENT_BINARY_DIR}/firmware-test-body.chromodb)
  add_test(NAME build_firmware_test_database_right
    COMMAND chromocap db build -q -n 300 --seed 5 --hand right
            --garment ${PROJECT_SOURCE_DIR}/deploy/garments/glove20-right.garment -o ${FIRMWARE_TEST_DB_RIGHT})
  add_test(NAME build_firmware_test_body_database
    COMMAND chromocap body db build -q -n 300 -o ${FIRMWARE_TEST_BODY_DB})
  set_tests_properties(build_firmware_test_database_right build_firmware_test_body_database PROPERTIES
    FIXTURES_SETUP firmware_live_databases LABELS firmware TIMEOUT 900)
  chromocap_add_test(NAME chromocapd_live_test SOURCES chromocapd_live_test.cpp
    LIBS chromocap::platform chromocap_test_files LABELS firmware)
  target_compile_definitions(chromocapd_live_test PRIVATE CHROMOCAPD_PATH="$<TARGET_FILE:chromocapd>")
  add_dependencies(chromocapd_live_test chromocapd)
  set_tests_properties(chromocapd_live_test PROPERTIES
    FIXTURES_REQUIRED "firmware_test_database;firmware_live_databases"
    ENVIRONMENT "CHROMOCAP_TEST_DB=${FIRMWARE_TEST_DB};CHROMOCAP_TEST_DB_RIGHT=${FIRMWARE_TEST_DB_RIGHT};CHROMOCAP_TEST_BODY_DB=${FIRMWARE_TEST_BODY_DB};CHROMOCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The root set-up / unprivileged service split on dummy_hcd (tests/firmware/vm).
if(TARGET chromocapd AND TARGET chromocap-host AND CHROMOCAP_HAVE_LIBUSBGX)
  include(${PROJECT_SOURCE_DIR}/tests/vm/vm_test.cmake)
  chromocap_add_vm_test(NAME vm_firmware_split_service SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/vm/split_service.sh
    ARGS $<TARGET_FILE:chromocap-gadget> $<TARGET_FILE:chromocapd> $<TARGET_FILE:chromocap-host> ${FIRMWARE_TEST_DB}
    TIMEOUT 400)
  set_tests_properties(vm_firmware_split_service PROPERTIES FIXTURES_REQUIRED firmware_test_database)
endif()
