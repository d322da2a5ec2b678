# tests/tools/export: glTF and BVH export (tools/export) and `chromocap export`.
chromocap_add_test(NAME export_test SOURCES export_test.cpp LIBS chromocap::export LABELS tools)

# The command end to end: a tracked session (a small database, 10 simulated frames) exported
# in all three formats, each glTF checked by the Khronos glTF-Validator (npm gltf-validator,
# installed into the build tree by the fixture; node and npm come from debian-packages.txt).
find_program(NODE_EXECUTABLE node REQUIRED)
find_program(NPM_EXECUTABLE npm REQUIRED)
set(EXPORT_DIR ${CMAKE_CURRENT_BINARY_DIR}/export-out)
set(NPM_DIR ${CMAKE_CURRENT_BINARY_DIR}/npm)
add_test(NAME install_gltf_validator
  COMMAND sh -c "test -f \"$1/node_modules/gltf-validator/package.json\" || \"$2\" install --prefix \"$1\" --no-audit --no-fund gltf-validator"
    sh ${NPM_DIR} ${NPM_EXECUTABLE})
set_tests_properties(install_gltf_validator PROPERTIES FIXTURES_SETUP gltf_validator LABELS tools TIMEOUT 600)
add_test(NAME export_session_setup
  COMMAND sh -c "mkdir -p \"$2\" && \"$1\" db build -q -n 300 --seed 5 -o \"$2/db.chromodb\" && \"$1\" track --db \"$2/db.chromodb\" sim:open-close --frames 10 --sink \"json:$2/track.jsonl\" >/dev/null"
    sh $<TARGET_FILE:chromocap> ${EXPORT_DIR})
set_tests_properties(export_session_setup PROPERTIES FIXTURES_SETUP export_session LABELS tools TIMEOUT 900)
add_test(NAME export_command
  COMMAND sh -c "set -e; C=\"$1\"; D=\"$2\"; S=\"$3\"
    \"$C\" export glb --session \"$D/track.jsonl\" --frame 3 -o \"$D/frame.glb\"
    \"$C\" export glb --poses \"$S/poses.txt\" --line 2 -o \"$D/pose.glb\"
    \"$C\" export gltf-anim --session \"$D/track.jsonl\" -o \"$D/session.glb\"
    \"$C\" export bvh --session \"$D/track.jsonl\" -o \"$D/session.bvh\"
    grep -q 'Frames: 10' \"$D/session.bvh\"
    NODE_PATH=\"$4/node_modules\" \"$5\" \"$S/validate_gltf.js\" \"$D/frame.glb\" \"$D/pose.glb\" \"$D/session.glb\""
    sh $<TARGET_FILE:chromocap> ${EXPORT_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${NPM_DIR} ${NODE_EXECUTABLE})
set_tests_properties(export_command PROPERTIES FIXTURES_REQUIRED "export_session;gltf_validator" LABELS tools TIMEOUT 900)
add_test(NAME export_refuses_bad_pose
  COMMAND chromocap export glb --pose 1,2,3 -o ${CMAKE_CURRENT_BINARY_DIR}/never.glb)
set_tests_properties(export_refuses_bad_pose PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "--pose: a pose is 26 numbers \\(got 3\\)")
add_test(NAME export_refuses_bad_poses_file
  COMMAND chromocap export bvh --poses ${CMAKE_CURRENT_SOURCE_DIR}/export_test.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/never.bvh)
set_tests_properties(export_refuses_bad_poses_file PROPERTIES LABELS tools
  PASS_REGULAR_EXPRESSION "export_test.cpp:1: '//' is not a number")
