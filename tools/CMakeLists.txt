# Host-side tools: the pose library and sequences, the photometric simulator, the database
# builder, calibration, garment design (ch. 3), export (glTF, BVH) and the `chromocap` command-line program. None of this runs on the frame path.
foreach(dir poses sim dbbuild calib common garment export chromocap hostclient)
  add_subdirectory(${dir})
endforeach()
