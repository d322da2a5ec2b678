// The upper body's tube mesh (body_model.h): one closed tube per bone, built in the bone's
// frame, with the shirt patches of body_layout.h assigned by where each triangle lies.
#pragma once

#include "chromocap/mesh.h"

namespace chromocap::body {

struct BodyDimensions {
  float waistY = 0, neckY = 0, shoulderY = 0;  // hips -> chest, chest -> head, chest -> shoulders
  float shoulderHalfWidth = 0;
  float upperArm = 0, forearm = 0;
};

// A mesh whose vertices are in the frame of their bone (vertexBone), normals likewise;
// patch 0 marks uncovered skin (head, neck, hands).
Mesh buildLocalBodyMesh(const BodyDimensions& d);

}  // namespace chromocap::body
