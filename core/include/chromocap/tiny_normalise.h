// Normalisation of a cropped id map to the 40x40 tiny image (§4.1, §4.1.2).
//
// The same function turns database renders and camera queries into tiny images, so the two
// are comparable: any change here changes every database built before it.
#pragma once

#include "chromocap/image.h"
#include "chromocap/mean_shift_crop.h"
#include "chromocap/tiny_image.h"
#include "chromocap/types.h"

namespace chromocap {

// Resamples the square `crop` of a colour-id map to kTinySize x kTinySize. Each tiny pixel
// owns a cell of source pixels (those whose centres fall in its 1/40 of the crop; a cell
// narrower than one pixel takes the pixel nearest its centre). Pixels outside the image are
// background. The cell's value:
//   - if at least 1/4 of the cell's pixels are glove pixels, the most frequent glove colour
//     (ties: the lowest id);
//   - otherwise background.
// The 1/4 rule keeps thin fingers: a bar of width w source pixels survives wherever it falls
// when w >= cell width / 2 (split over two cells, one still holds half the bar), e.g. a 2-px
// bar at 4x downsampling; a majority rule would erase it. It slightly thickens silhouettes,
// equally for database and query.
//
// Cell bounds are integers computed from the crop converted once to Q16 fixed point, so the
// result is bit-identical on every architecture. No allocation.
// Ids above kColourCount are a caller bug (asserted; counted as background in release). A crop
// with a non-positive, non-finite or absurd (beyond 2^20 px) size or centre, or an empty
// image, gives an all-background tiny image.
void normaliseToTiny(ConstIdImageView colourIds, const Crop& crop, TinyImage& out);

// Maps between image pixels and tiny-image pixels (same centre convention: tiny pixel (i, j)
// covers [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5]). For centroids and 2-D constraints, not
// bit-exact.
Vec2f imageToTiny(const Crop& crop, Vec2f pixel);
Vec2f tinyToImage(const Crop& crop, Vec2f tinyPixel);

}  // namespace chromocap
