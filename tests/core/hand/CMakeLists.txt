# tests/core/hand
foreach(t hand_model_test hand_side_test glove_mesh_test garment_test pose_math_test)
  chromocap_add_test(NAME ${t} SOURCES ${t}.cpp LIBS chromocap::core LABELS core)
endforeach()
