# Host-side tools: the pose library and sequences, the photometric simulator, the database
# builder, calibration, garment design (ch. 3), export (glTF, BVH) and the `chromocap` command-line program. None of this runs on the frame path.
# CHROMOCAP_WITH_CLI=OFF (the deb-arm64 preset) leaves out the `chromocap` command and the two
# libraries only it uses, calibration (OpenCV) and export (tinygltf), whose arm64 -dev packages
# the cross build does not install; chromocapd needs neither.
option(CHROMOCAP_WITH_CLI "Build the chromocap command with its calibration (OpenCV) and export (tinygltf) libraries" ON)
set(_dirs poses sim dbbuild common garment hostclient)
if(CHROMOCAP_WITH_CLI)
  list(APPEND _dirs calib export chromocap)
endif()
foreach(dir ${_dirs})
  add_subdirectory(${dir})
endforeach()
