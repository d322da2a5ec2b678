# tests/tools/body: the shirt simulator's ground truth, the body database round trip, body
# tracking accuracy with and without the pose prior (and allocation-free frames), body BVH, and
# the command as a user runs it.
chromocap_add_test(NAME body_simulator_test SOURCES body_simulator_test.cpp
  LIBS chromocap::sim LABELS tools)
chromocap_add_test(NAME body_database_test SOURCES body_database_test.cpp
  LIBS chromocap::dbbuild chromocap::sim LABELS tools)
chromocap_add_test(NAME body_tracking_test SOURCES body_tracking_test.cpp
  LIBS chromocap::body_eval chromocap::dbbuild chromocap_allocation_counter LABELS tools)
chromocap_add_test(NAME body_bvh_test SOURCES body_bvh_test.cpp LIBS chromocap::export LABELS tools)

set(BODY_DIR ${CMAKE_CURRENT_BINARY_DIR}/body-out)
add_test(NAME body_command
  COMMAND sh -c "set -e; C=\"$1\"; D=\"$2\"; G=\"$3/deploy/garments\"; mkdir -p \"$D\"
    \"$C\" db build --garment \"$G/shirt20.garment\" -n 600 --code-bits 64 -q -o \"$D/shirt.chromodb\"
    \"$C\" db info \"$D/shirt.chromodb\" | grep -q 'body arm_mm'
    \"$C\" body simulate --sequence reach --frames 3 -o \"$D/frames\" >/dev/null
    test -f \"$D/frames/view1_0002.png\" && test $(wc -l < \"$D/frames/truth.jsonl\") -eq 3
    \"$C\" body evaluate --db \"$D/shirt.chromodb\" --garment \"$G/shirt20.garment\" --sequences reach --frames 8 --jsonl \"$D/joints.jsonl\" --bvh \"$D/body.bvh\" --picture \"$D/views.png\" --picture-frame 5 > \"$D/report.txt\"
    grep -q 'prior+wb' \"$D/report.txt\" && grep -q 'no prior, no wb' \"$D/report.txt\"
    test $(wc -l < \"$D/joints.jsonl\") -eq 8 && grep -q '\"RightWrist\"' \"$D/joints.jsonl\"
    grep -q 'Frames: 8' \"$D/body.bvh\" && test -s \"$D/views.png\"
    if \"$C\" body evaluate --db \"$D/shirt.chromodb\" --garment \"$G/glove20.garment\" 2> \"$D/err.txt\"; then exit 1; fi
    grep -q 'is a hand garment' \"$D/err.txt\"
    \"$C\" evaluate --db \"$D/shirt.chromodb\" --garment \"$G/shirt20.garment\" > \"$D/dispatch.txt\"
    grep -q 'prior+wb' \"$D/dispatch.txt\"
    if \"$C\" track --db \"$D/shirt.chromodb\" --garment \"$G/shirt20.garment\" sim:open-close --frames 2 2> \"$D/track.txt\"; then exit 1; fi
    grep -q 'is a body garment' \"$D/track.txt\""
    sh $<TARGET_FILE:chromocap> ${BODY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(body_command PROPERTIES LABELS tools TIMEOUT 900)
