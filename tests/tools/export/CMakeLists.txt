# tests/tools/export: glTF and BVH export (tools/export) and `chromocap export`.
