// What one reference::Draw is given beside the model, the mesh and the image: the draw's state
// as every command judges by it (DrawState), and what a draw asks beyond the image a GPU is
// judged by (DrawQuery).
#pragma once

#include <cstdint>
#include <vector>

namespace shadecheck::reference {

/// Fixed-function state of a draw that the reference mirrors, and how it computes the image.
struct DrawState {
  bool depth_test = false;  // GL_LESS against ReferenceImage::depth, writing it on a pass
  bool provoking_first =
      false;           // glProvokingVertex(GL_FIRST_VERTEX_CONVENTION); GL's default is last
  bool bands = false;  // also evaluate each shaded pixel's band (ShaderModel::*Band)
  // With bands: the GPU's image (width * height * 4 floats). A pixel whose colour it proves inside
  // the band cheaply gets a cleared band (PixelBand::cleared) instead of the computed one; its
  // verdict and flags are those the computed band would give.
  const std::vector<float>* actual = nullptr;
  int band_sample = 0;  // with `actual`: ReferenceImage::band_sample; 0: BandSampleFor the image
};

/// What a draw asks beyond its image: a few of its pixels, their Region bits, or the bands of the
/// arithmetic alone. The defaults ask nothing more. A draw that asks any of these answers a
/// question about the reference; it is not an image to judge a GPU by.
struct DrawQuery {
  // With bands and without DrawState::actual, > 1: only pixels whose x and y are multiples of
  // this are drawn (coverage, depth, colour and band); the others keep what the image held. For
  // questions a sample of bands answers (such as whether a case has a defined pixel at all).
  int grid = 0;
  // Non-null: width * height flags; only the pixels flagged non-zero are drawn (coverage, depth,
  // colour and band), and every other pixel becomes kUncertain, excluded from the comparison.
  // For questions a few pixels answer. Must outlive the draw.
  const std::vector<std::uint8_t>* mask = nullptr;
  // Also record each shaded pixel's Region bits (ReferenceImage::regions), at the cost of a second
  // double evaluation there: for describing where a shader's output is wrong.
  bool regions = false;
  // Varying bands without llvmpipe's interpolation error and without the vertices' position
  // error, so the band is the vertex and fragment stages' arithmetic alone (a share of the band
  // widths, for diagnostics).
  bool exact_interpolation = false;
};

}  // namespace shadecheck::reference
