# tools/export — glTF 2.0 (tinygltf) and BVH export of posed gloves and tracked sessions.
