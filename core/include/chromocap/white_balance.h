// The white balance W of §5.2 and §5.3.5: a 3x3 matrix taking camera RGB to the RGB of the
// colour model, W = argmin_W sum_k w_k ||W p'_k - mu_k||^2 over matched pairs of an observed
// mean colour p'_k and the model's mean mu_k (manual labels, the automatic peak alignment, or
// the rasterized final pose of the previous frame). No allocation.
#pragma once

#include "chromocap/types.h"

#include <span>

namespace chromocap {

// Solves the weighted least-squares problem above (the normal equations, one 3x3 system
// shared by the three rows of W). Needs at least three pairs whose observed colours span RGB
// (a well-conditioned sum of w_k p'_k p'_k^T); otherwise returns false and leaves `w` as it
// was. Spans must have equal sizes; weights must be >= 0.
bool solveWhiteBalance(std::span<const Vec3f> observed, std::span<const Vec3f> model,
                       std::span<const float> weights, Mat3f& w);

}  // namespace chromocap
