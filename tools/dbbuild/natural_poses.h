// §4.1.1 database sampling: a dense collection of natural hand configurations and its
// low-dispersion subset under the RMS vertex distance.
#pragma once

#include "chromocap/hand_model.h"
#include "chromocap/types.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace chromocap::dbbuild {

using Progress = std::function<void(const char* stage, std::size_t done, std::size_t total)>;

// The thesis records 18,000 CyberGlove configurations spanning the sign-language alphabet,
// gestures and jiggling. We synthesise the equivalent from the authored pose library: every
// library pose, blends of random pairs (transitions between gestures) and jiggles (library
// poses with Gaussian joint noise), all clamped to the joint limits. Global DOFs are zero.
std::vector<HandPose> naturalPoseCollection(const HandModel& model, std::size_t count,
                                            std::uint64_t seed);

// Greedy farthest-point sampling (§4.1.1): each new sample is the candidate farthest, in RMS
// vertex distance, from all samples chosen so far. The first `seeded` candidates are taken as
// they are (the authored library poses: farthest-point sampling alone favours the extremes of
// the collection, and a small database would then miss the gestures people actually make).
// Returns indices in selection order, so every prefix is itself a low-dispersion sample.
std::vector<std::size_t> lowDispersionSample(const HandModel& model,
                                             const std::vector<HandPose>& candidates,
                                             std::size_t count, std::size_t seeded, int threads,
                                             const Progress& progress = {});

// How many of naturalPoseCollection()'s first poses are the library's own.
std::size_t libraryPoseCount();

// The vertices (every k-th, about 240) of the posed hand with the wrist at the origin, as
// x,y,z floats: with or without the global rotation. The RMS distance between two poses is
// sqrt(|a - b|^2 / (size / 3)).
std::vector<float> vertexSignature(const HandModel& model, const HandPose& pose,
                                   bool withRotation, PosedMesh& scratch);

// RMS distance (mm) between the vertices of two articulations (global DOFs ignored), over the
// same vertex subset lowDispersionSample() uses.
float rmsVertexDistance(const HandModel& model, const HandPose& a, const HandPose& b);

}  // namespace chromocap::dbbuild
