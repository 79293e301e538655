#include "reference/raster/cheap_check_queue.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/gtc/type_ptr.hpp>

namespace shadecheck::reference::raster {

// The helpers used only in this file are defined `inline`, as they were when the class
// body held them, so that the compiler weighs inlining them into their callers as it did
// then (the cheap check's cost depends on it: docs/performance.md measures it).

namespace {

// The double evaluation's own error, relative: far below a float's 2^-24 (the corner values
// approximate the exact values the band contains).
constexpr double kDoubleSlack = 0x1p-30;

// The smallest float above finite `g` (-0 counts as +0; above the largest float, +inf).
inline double FloatAfter(float g) {
  const auto bits = std::bit_cast<std::int32_t>(g + 0.0f);
  return std::bit_cast<float>(bits >= 0 ? bits + 1 : bits - 1);
}

// Whether every channel of the GPU's colour `gpu` lies in the floats the band must hold given
// that it holds the exact values approximated by [low, high] (each to kDoubleSlack): the band's
// ends are floats, so below the exact low end it reaches at least the float under it.
inline bool WithinHull(const float* gpu, const glm::dvec4& low, const glm::dvec4& high) {
  const double* lows = glm::value_ptr(low);  // glm's [] is a switch
  const double* highs = glm::value_ptr(high);
  for (int c = 0; c < 4; ++c) {
    const float g = gpu[c];
    const double l = lows[c];
    const double h = highs[c];
    if (!std::isfinite(g) || !std::isfinite(l) || !std::isfinite(h)) return false;
    const double slack = kDoubleSlack * std::max(std::abs(l), std::abs(h));
    // g >= FloatDown(x) exactly when the float after g exceeds x (no float lies between g and
    // it), and g <= FloatUp(y) when the float before g is below y.
    if (!(FloatAfter(g) > l + slack && -FloatAfter(-g) < h - slack)) return false;
  }
  return true;
}

// Whether a pixel's corners are tried the higher one first: where the GPU's colour (the sum of
// R, G and B) is not below the value's (Directions ranks the corners by that sum).
inline bool HighCornerFirst(const float* gpu, const glm::dvec4& value) {
  return !((gpu[0] - value.r) + (gpu[1] - value.g) + (gpu[2] - value.b) < 0);
}

}  // namespace

void CheapCheckQueue::Flush() {
  if (jobs_.empty()) return;
  if (image_.bands.empty()) {
    for (const Job& job : jobs_) {
      image_.rgba[job.pixel] = fragments_.Shade(job.triangle, job.x, job.y);
      StoreRegions(job.pixel, fragments_.varyings().data());
    }
  } else if (actual_ == nullptr) {
    for (const Job& job : jobs_) {
      if (!OnGrid(job)) continue;
      image_.rgba[job.pixel] = fragments_.Shade(job.triangle, job.x, job.y);
      StoreRegions(job.pixel, fragments_.varyings().data());
      StoreBand(job.pixel);
    }
  } else {
    FlushChecked();
  }
  jobs_.clear();
}

// The run's pixels, a triangle's at a time: located, interpolated and valued several at once
// (FragmentStage::LocateAll, ValuesAt); a pixel of a triangle whose whole band decides
// everything (TriangleDecided) is cleared from its value if it can be, without its boxes; the
// other pixels get their boxes, and those in such triangles go to the corners (ClearCorners,
// after the whole run), the rest to Settle.
inline void CheapCheckQueue::FlushChecked() {
  const std::size_t count = fragments_.varying_count();
  const std::size_t n = jobs_.size();
  box_lo_.resize(n * count);
  box_hi_.resize(n * count);
  centres_.resize(n * count);
  values_.resize(n);
  xs_.resize(n);
  ys_.resize(n);
  pending_.clear();
  corner_jobs_.clear();
  directions_ready_ = false;
  bool ordinary = true;  // every box of the pending jobs bounded, defined and free of NaN
  locations_.resize(n);
  // A triangle's jobs located and interpolated, and their values computed, several at once,
  // then each one judged.
  for (std::size_t first = 0; first < n;) {
    const std::size_t triangle = jobs_[first].triangle;
    std::size_t last = first;
    do {
      xs_[last - first] = jobs_[last].x;
      ys_[last - first] = jobs_[last].y;
      ++last;
    } while (last < n && jobs_[last].triangle == triangle);
    fragments_.LocateAll(triangle, xs_.data(), ys_.data(), last - first, locations_.data() + first,
                         centres_.data() + first * count);
    fragments_.ValuesAt(centres_.data() + first * count, last - first, values_.data() + first);
    const bool decided = fragments_.TriangleDecided();
    for (std::size_t j = first; j < last; ++j) {
      const Job& job = jobs_[j];
      const std::size_t pixel = job.pixel;
      const glm::dvec4& value = values_[j];
      image_.rgba[pixel] = value;
      StoreRegions(pixel, centres_.data() + j * count);
      const bool sampled = Sampled(job);
      const bool in_decided = !sampled && decided;
      if (in_decided && WithinHull(actual_ + pixel * 4, value, value)) {
        MarkCleared(j);
        continue;
      }
      fragments_.Use(locations_[j]);
      if (sampled) {
        StoreBand(pixel);
        continue;
      }
      const bool boxes_ordinary =
          fragments_.ShadeRawBoxes(box_lo_.data() + j * count, box_hi_.data() + j * count);
      if (in_decided) {
        corner_jobs_.push_back(j);
        continue;
      }
      ordinary = ordinary && boxes_ordinary;
      pending_.push_back(j);
    }
    first = last;
  }
  ClearCorners(count);
  if (pending_.empty()) return;
  if (ordinary) {
    Settle(0, pending_.size(), count);
  } else {
    for (const std::size_t j : pending_) ComputeBand(j);
  }
}

// Pending jobs [first, last) (indices into pending_): if the band of their joined boxes decides
// every comparison and holds nothing undefined, each one that the cheap check clears is
// cleared and the others get their bands; if not, each half is settled alike down to kMinRun
// jobs (a straddled decision, such as the spot cone's edge, is usually a pixel or two of the
// run), and below that every job gets its band.
inline void CheapCheckQueue::Settle(std::size_t first, std::size_t last, std::size_t count) {
  joined_lo_.assign(count, INFINITY);
  joined_hi_.assign(count, -INFINITY);
  for (std::size_t p = first; p < last; ++p) {
    const double* lo = box_lo_.data() + pending_[p] * count;
    const double* hi = box_hi_.data() + pending_[p] * count;
    for (std::size_t k = 0; k < count; ++k) {
      joined_lo_[k] = std::min(joined_lo_[k], lo[k]);
      joined_hi_[k] = std::max(joined_hi_[k], hi[k]);
    }
  }
  // Rounding outward is monotone: the joined box rounded is the join of the rounded boxes.
  joined_.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    joined_[k] = Interval::Bounds(joined_lo_[k], joined_hi_[k]);
  }
  const PixelBand band = fragments_.BandOf(joined_.data());
  if (!band.ambiguous && !band.undefined && !band.may_be_nan) {
    for (std::size_t p = first; p < last; ++p) {
      const std::size_t j = pending_[p];
      const std::size_t pixel = jobs_[j].pixel;
      if (WithinHull(actual_ + pixel * 4, image_.rgba[pixel], image_.rgba[pixel])) {
        MarkCleared(j);
      } else if (!CornersClear(j, count)) {
        ComputeBand(j);
      }
    }
  } else if (last - first > kMinRun) {
    const std::size_t middle = first + (last - first) / 2;
    Settle(first, middle, count);
    Settle(middle, last, count);
  } else {
    for (std::size_t p = first; p < last; ++p) ComputeBand(pending_[p]);
  }
}

// Job j's band as the GPU's colour, marked cleared.
inline void CheapCheckQueue::MarkCleared(std::size_t j) {
  const std::size_t pixel = jobs_[j].pixel;
  const float* gpu = actual_ + pixel * 4;
  PixelBand band;
  for (std::size_t c = 0; c < 4; ++c) band.lo[c] = band.hi[c] = gpu[c];
  band.cleared = true;
  image_.bands[pixel] = band;
}

// Job j's full band (its value is in the image already).
inline void CheapCheckQueue::ComputeBand(std::size_t j) {
  fragments_.Locate(jobs_[j].triangle, jobs_[j].x, jobs_[j].y);
  StoreBand(jobs_[j].pixel);
}

// The band of `pixel`, just shaded, into the image, its branch bands (if any) beside it.
inline void CheapCheckQueue::StoreBand(std::size_t pixel) {
  PixelBand band = fragments_.ShadeBand(branches_);
  if (!branches_.empty()) {
    image_.branch_bands.push_back(branches_);
    band.branches = static_cast<std::uint32_t>(image_.branch_bands.size());
  }
  image_.bands[pixel] = band;
}

// The Region bits of `pixel`, shaded at `varyings`, when the draw records them.
inline void CheapCheckQueue::StoreRegions(std::size_t pixel, const double* varyings) {
  if (!image_.regions.empty()) image_.regions[pixel] = fragments_.RegionsAt(varyings);
}

// Whether job's pixel is shaded at all (DrawQuery::grid).
inline bool CheapCheckQueue::OnGrid(const Job& job) const {
  return grid_ <= 1 || (job.x % grid_ == 0 && job.y % grid_ == 0);
}

// Pixels whose full band is always computed, for the band statistics (every band_sample-th
// pixel in x and y).
inline bool CheapCheckQueue::Sampled(const Job& job) const {
  if (sample_ <= 1) return sample_ == 1;
  return job.x % sample_ == 0 && job.y % sample_ == 0;
}

// For each varying, which end of its box raises the colour (the sum of R, G and B) at job j,
// against its value: +1 the upper end, -1 the lower, 0 neither.
inline void CheapCheckQueue::Directions(std::size_t j, std::size_t count) {
  direction_.assign(count, 0);
  const double* centre = centres_.data() + j * count;
  const double* lo = box_lo_.data() + j * count;
  const double* hi = box_hi_.data() + j * count;
  corner_.assign(centre, centre + count);
  const glm::dvec4 value = image_.rgba[jobs_[j].pixel];
  const double level = value.r + value.g + value.b;
  for (std::size_t k = 0; k < count; ++k) {
    if (!(hi[k] > lo[k])) continue;
    corner_[k] = hi[k];
    const glm::dvec4 up = fragments_.ValueAt(corner_.data());
    double rise = (up.r + up.g + up.b) - level;
    if (rise == 0) {
      corner_[k] = lo[k];
      const glm::dvec4 down = fragments_.ValueAt(corner_.data());
      rise = level - (down.r + down.g + down.b);
    }
    corner_[k] = centre[k];
    direction_[k] = rise > 0 ? 1 : rise < 0 ? -1 : 0;
  }
}

// Whether the GPU's colour at job j (with its boxes set) lies in the floats around its value and
// two corner values of its boxes; if so, marks it cleared. The corners' directions are kept
// from pixel to pixel (the colour's slopes change slowly across a draw), and found afresh at a
// pixel whose corners do not clear it.
inline bool CheapCheckQueue::CornersClear(std::size_t j, std::size_t count) {
  const std::size_t pixel = jobs_[j].pixel;
  const float* gpu = actual_ + pixel * 4;
  const glm::dvec4 value = image_.rgba[pixel];
  const bool fresh = directions_ready_ || !directions_found_;
  if (fresh && !directions_ready_) FindDirections(j, count);
  bool inside = CornersHold(j, count, gpu, value);
  if (!inside && !fresh) {
    FindDirections(j, count);
    inside = CornersHold(j, count, gpu, value);
  }
  if (inside) MarkCleared(j);
  return inside;
}

inline void CheapCheckQueue::FindDirections(std::size_t j, std::size_t count) {
  Directions(j, count);
  directions_ready_ = true;
  directions_found_ = true;
}

// CornersClear for each of corner_jobs_, in order, the corners of several jobs computed at once
// (FragmentStage::ValuesAt): each job's first corner with the directions the jobs before it
// leave, and the second where the first does not clear it. A job whose corners fail with
// directions kept from an earlier run finds them afresh (CornersClear), which the jobs after it
// then use: their corners are computed again. Jobs not cleared get their bands.
inline void CheapCheckQueue::ClearCorners(std::size_t count) {
  std::size_t next = 0;
  while (next < corner_jobs_.size()) {
    if (!directions_found_) FindDirections(corner_jobs_[next], count);
    const bool fresh = directions_ready_;  // else kept from an earlier run
    const std::size_t batch = corner_jobs_.size() - next;
    const std::size_t* jobs = corner_jobs_.data() + next;
    // Each job's first corner: toward the GPU's colour.
    corner_points_.resize(batch * count);
    toward_.resize(batch);
    for (std::size_t b = 0; b < batch; ++b) {
      const std::size_t pixel = jobs_[jobs[b]].pixel;
      toward_[b] = HighCornerFirst(actual_ + pixel * 4, image_.rgba[pixel]);
      CornerPoint(jobs[b], count, toward_[b], corner_points_.data() + b * count);
    }
    firsts_.resize(batch);
    fragments_.ValuesAt(corner_points_.data(), batch, firsts_.data());
    // The second corners of the jobs the first does not clear.
    seconds_of_.clear();
    for (std::size_t b = 0; b < batch; ++b) {
      const std::size_t pixel = jobs_[jobs[b]].pixel;
      const glm::dvec4& value = image_.rgba[pixel];
      if (WithinHull(actual_ + pixel * 4, glm::min(value, firsts_[b]),
                     glm::max(value, firsts_[b]))) {
        continue;
      }
      CornerPoint(jobs[b], count, !toward_[b], corner_points_.data() + seconds_of_.size() * count);
      seconds_of_.push_back(b);
    }
    seconds_.resize(seconds_of_.size());
    fragments_.ValuesAt(corner_points_.data(), seconds_of_.size(), seconds_.data());
    std::size_t second = 0;
    for (std::size_t b = 0; b < batch; ++b) {
      const std::size_t j = jobs[b];
      ++next;
      if (second < seconds_of_.size() && seconds_of_[second] == b) {
        const std::size_t pixel = jobs_[j].pixel;
        const glm::dvec4& value = image_.rgba[pixel];
        const glm::dvec4& first = firsts_[b];
        const glm::dvec4& other = seconds_[second++];
        if (!WithinHull(actual_ + pixel * 4, glm::min(glm::min(value, first), other),
                        glm::max(glm::max(value, first), other))) {
          if (fresh) {
            ComputeBand(j);
            continue;
          }
          // Stale directions: found afresh at this job, and the later jobs' corners with them.
          FindDirections(j, count);
          if (!CornersHold(j, count, actual_ + pixel * 4, value)) {
            ComputeBand(j);
          } else {
            MarkCleared(j);
          }
          break;
        }
      }
      MarkCleared(j);
    }
  }
}

// Job j's corner toward the higher colour along direction_ (`high`), or the lower, into `out`.
inline void CheapCheckQueue::CornerPoint(std::size_t j, std::size_t count, bool high,
                                         double* out) const {
  const double* lo = box_lo_.data() + j * count;
  const double* hi = box_hi_.data() + j * count;
  for (std::size_t k = 0; k < count; ++k) {
    const bool up = direction_[k] >= 0;
    out[k] = up == high ? hi[k] : lo[k];
  }
}

// Whether the GPU's colour `gpu` at job j, of value `value`, lies in the floats around the value
// and the corners of its boxes that direction_ gives, the one toward the GPU's colour first.
inline bool CheapCheckQueue::CornersHold(std::size_t j, std::size_t count, const float* gpu,
                                         const glm::dvec4& value) {
  high_.resize(count);
  low_.resize(count);
  CornerPoint(j, count, true, high_.data());
  CornerPoint(j, count, false, low_.data());
  // Often the corner toward the GPU's colour alone holds every channel.
  const bool below = !HighCornerFirst(gpu, value);
  const glm::dvec4 first = fragments_.ValueAt(below ? low_.data() : high_.data());
  if (WithinHull(gpu, glm::min(value, first), glm::max(value, first))) return true;
  const glm::dvec4 second = fragments_.ValueAt(below ? high_.data() : low_.data());
  return WithinHull(gpu, glm::min(glm::min(value, first), second),
                    glm::max(glm::max(value, first), second));
}

}  // namespace shadecheck::reference::raster
