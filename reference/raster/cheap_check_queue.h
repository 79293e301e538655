// Internal to the rasteriser (reference/rasterizer.cc): the cheap check, a queue of the pixels a
// draw's winning triangles shade, whose colours and bands it computes in runs, clearing a pixel
// without its band where the GPU's colour is proven inside it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reference/draw_state.h"
#include "reference/image.h"
#include "reference/interval.h"
#include "reference/raster/fragment_stage.h"

namespace shadecheck::reference::raster {

/// Runs the fragment stage for the pixels a draw's winning triangles shade, and their bands. With
/// the GPU's image (DrawState::actual) a pixel's band is first tried cheaply: the band holds the
/// floats either side of the pixel's value, and of its value at two corners of its varying boxes
/// (each corner is an input the band covers), and where the GPU's colour lies among those the
/// pixel passes without its band being computed. Only pixels whose flags are proven by a band over
/// a box holding theirs are eligible: their triangle's (TriangleDecided), or else their run's of
/// up to kRun pixels, settled by halves (Settle). If no comparison in that band is undecided and
/// nothing in it undefined, the same holds for each pixel's smaller boxes (interval evaluation is
/// inclusion-isotone), so the cleared pixels' ambiguous and undefined flags are exact too.
class CheapCheckQueue {
 public:
  /// `grid`: DrawQuery::grid of the draw.
  CheapCheckQueue(FragmentStage& fragments, ReferenceImage& image, const DrawState& state,
                  int grid)
      : fragments_(fragments),
        image_(image),
        actual_(state.actual != nullptr && state.actual->size() == image.rgba.size() * 4 &&
                        !image.bands.empty()
                    ? state.actual->data()
                    : nullptr),
        sample_(state.band_sample > 0 ? state.band_sample
                                      : BandSampleFor(image.width, image.height)),
        grid_(grid) {}

  /// ReferenceImage::band_sample of the draw.
  int sample() const { return sample_; }

  /// Queues pixel (x, y), shaded by triangle `t`.
  void Add(int x, int y, std::size_t t) {
    jobs_.push_back({static_cast<std::size_t>(y) * static_cast<std::size_t>(image_.width) +
                         static_cast<std::size_t>(x),
                     t, x, y});
    if (jobs_.size() == kRun) Flush();
  }

  /// Shades the queued pixels.
  void Flush();

 private:
  // Pixels whose boxes are joined for the flags; a compromise between the joined band's cost
  // per pixel and how much of the image a straddled decision sends to the full band.
  static constexpr std::size_t kRun = 32;
  // The fewest jobs Settle splits further.
  static constexpr std::size_t kMinRun = 4;

  struct Job {
    std::size_t pixel;  // y * width + x
    std::size_t triangle;
    int x;
    int y;
  };

  // The helpers below are described where cheap_check_queue.cc defines them.
  void FlushChecked();
  void Settle(std::size_t first, std::size_t last, std::size_t count);
  void MarkCleared(std::size_t j);
  void ComputeBand(std::size_t j);
  void StoreBand(std::size_t pixel);
  bool OnGrid(const Job& job) const;
  void StoreRegions(std::size_t pixel, const double* varyings);
  bool Sampled(const Job& job) const;
  void Directions(std::size_t j, std::size_t count);
  bool CornersClear(std::size_t j, std::size_t count);
  void ClearCorners(std::size_t count);
  void CornerPoint(std::size_t j, std::size_t count, bool high, double* out) const;
  void FindDirections(std::size_t j, std::size_t count);
  bool CornersHold(std::size_t j, std::size_t count, const float* gpu, const glm::dvec4& value);

  FragmentStage& fragments_;
  ReferenceImage& image_;
  const float* actual_;  // the GPU's image, or null: every band computed
  int sample_;
  int grid_;  // DrawQuery::grid
  std::vector<Job> jobs_;
  std::vector<FragmentStage::Location> locations_;  // per job, FlushChecked's
  std::vector<double> box_lo_, box_hi_;        // the unrounded boxes, kRun x varyings
  std::vector<double> centres_;                // the interpolated varyings, kRun x varyings
  std::vector<glm::dvec4> values_;             // the values there, per job
  std::vector<int> xs_, ys_;                   // a triangle's jobs' pixels, for LocateAll
  std::vector<double> joined_lo_, joined_hi_;  // the run's boxes joined
  std::vector<std::size_t> pending_;           // the jobs Settle takes
  std::vector<Interval> joined_;               // and rounded
  std::vector<int> direction_;
  bool directions_ready_ = false;  // direction_ was found in the current run
  bool directions_found_ = false;  // direction_ was found in this draw
  std::vector<double> corner_, high_, low_;
  std::vector<std::size_t> corner_jobs_;  // jobs in decided triangles for ClearCorners, in order
  std::vector<double> corner_points_;     // ClearCorners' corners, per job in the batch
  std::vector<std::uint8_t> toward_;      // per job in the batch: its first corner is the high one
  std::vector<glm::dvec4> firsts_, seconds_;  // the values there
  std::vector<std::size_t> seconds_of_;       // the jobs in the batch given a second corner
  std::vector<BranchBand> branches_;  // StoreBand's, reused
};

}  // namespace shadecheck::reference::raster
