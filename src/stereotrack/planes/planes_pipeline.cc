#include "stereotrack/planes/planes_pipeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <future>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "stereotrack/core/epipolar_health.h"
#include "stereotrack/planes/planes_baseline.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"
#include "stereotrack/util/task_thread.h"

namespace stereotrack {
namespace {

// One image's corners: the grey image, its ORB corners and descriptors, their pixels and
// (unless the pair is rectified) their undistorted normalised coordinates.
struct Corners {
  cv::Mat grey;
  BinaryFeatures features;
  std::vector<cv::Point2f> pixels;
  std::vector<Eigen::Vector2d> undistorted;
};

Corners FindCorners(const cv::Mat& image,
                    const Camera& camera,
                    bool undistort,
                    const BinaryFeatureOptions& options) {
  Corners corners;
  corners.grey = GreyImage(image);
  corners.features = DetectOrb(corners.grey, options);
  corners.pixels = corners.features.Points();
  if (undistort) corners.undistorted = UndistortAll(camera, corners.pixels);
  return corners;
}

// A pair measured: refined, triangulated where it can be, and the left pixel's undistorted
// normalised coordinates.
struct MeasuredMatch {
  StereoMatch match;
  Eigen::Vector2d left_undistorted;
};

// The depths of the points matched so far, per cell of a grid over the left image: where the
// matches around a corner say its depth lies.
class DepthSupport {
 public:
  DepthSupport(const std::vector<Eigen::Vector2d>& pixels,
               const std::vector<UncertainPoint>& points,
               const cv::Size& image,
               int cell_px)
      : cell_px_(cell_px),
        cols_((image.width + cell_px - 1) / cell_px),
        rows_((image.height + cell_px - 1) / cell_px),
        low_(cols_ * rows_, INFINITY),
        high_(cols_ * rows_, -INFINITY) {
    for (size_t i = 0; i < pixels.size(); ++i) {
      const int k = Cell(pixels[i]);
      low_[k] = std::min(low_[k], points[i].x.z());
      high_[k] = std::max(high_[k], points[i].x.z());
    }
  }

  // The depth range (mm) of the matches in the cells around `pixel`, widened by `factor`;
  // nothing where none is near.
  std::optional<std::pair<double, double>> Around(const Eigen::Vector2d& pixel,
                                                  double factor) const {
    const int cx = std::clamp(static_cast<int>(pixel.x()) / cell_px_, 0, cols_ - 1);
    const int cy = std::clamp(static_cast<int>(pixel.y()) / cell_px_, 0, rows_ - 1);
    double low = INFINITY, high = -INFINITY;
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, rows_ - 1); ++y) {
      for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, cols_ - 1); ++x) {
        low = std::min(low, low_[y * cols_ + x]);
        high = std::max(high, high_[y * cols_ + x]);
      }
    }
    if (!(low <= high)) return std::nullopt;
    return std::make_pair(low / factor, high * factor);
  }

 private:
  int Cell(const Eigen::Vector2d& pixel) const {
    const int x = std::clamp(static_cast<int>(pixel.x()) / cell_px_, 0, cols_ - 1);
    const int y = std::clamp(static_cast<int>(pixel.y()) / cell_px_, 0, rows_ - 1);
    return y * cols_ + x;
  }

  int cell_px_, cols_, rows_;
  std::vector<double> low_, high_;
};

class PlanesTracker final : public PlanesPipeline {
 public:
  PlanesTracker(const StereoRig& rig, const PlanesOptions& options)
      : options_(options), labeller_(options.labels) {
    options_.Check();
    SetRig(rig);
    if (options_.self_calibrate) {
      self_calibration_ = std::make_unique<OnlineRigRefinement>(options_.self_calibration);
    }
  }

  void Prepare(const StereoFrame& next) override {
    // At most two ahead: the one being processed and the one after it.
    while (prepared_.size() >= 2) prepared_.pop_front();
    // The cameras copied: the rig may be refined (SetRig) while the corners are found.
    Prepared ahead{next,
                   left_worker_.Run([this, image = next.left, camera = rig_.left()] {
                     return FindCorners(image, camera, !options_.rectified, options_.features);
                   }),
                   right_worker_.Run([this, image = next.right, camera = rig_.right()] {
                     return FindCorners(image, camera, !options_.rectified, options_.features);
                   })};
    prepared_.push_back(std::move(ahead));
  }

  PlanesResult Process(const StereoFrame& frame) override {
    CheckPairSize(frame, rig_);
    PlanesResult result;
    result.frame = frame.index;
    result.time_s = frame.time_s;
    // Each image's corners on a thread of its own: prepared ones, or found now (this thread
    // takes the left). Those prepared before this pair's are dropped.
    const auto ahead = std::find_if(prepared_.begin(), prepared_.end(), [&](const Prepared& p) {
      return SameImages(p.frame, frame);
    });
    std::future<Corners> left_corners, right_corners;
    if (ahead != prepared_.end()) {
      left_corners = std::move(ahead->left);
      right_corners = std::move(ahead->right);
      prepared_.erase(prepared_.begin(), ahead + 1);
    } else {
      right_corners = right_worker_.Run([&] {
        return FindCorners(frame.right, rig_.right(), !options_.rectified, options_.features);
      });
    }
    const Corners l =
        left_corners.valid()
            ? left_corners.get()
            : FindCorners(frame.left, rig_.left(), !options_.rectified, options_.features);
    const Corners r = right_corners.get();
    const cv::Mat &left = l.grey, &right = r.grey;
    // The rig refined first, so that this pair's band search has it. (The cameras stay as they
    // are: the corners' undistorted coordinates hold.)
    if (self_calibration_) {
      result.rig_update = self_calibration_->Observe(left, right, l.features, r.features, rig_);
      if (result.rig_update) SetRig(result.rig_update->rig);
    }
    const std::vector<cv::Point2f>&lp = l.pixels, &rp = r.pixels;
    result.keypoints_left = static_cast<int>(lp.size());
    result.keypoints_right = static_cast<int>(rp.size());
    const std::vector<std::vector<int>> candidates =
        options_.rectified ? RowBandCandidates(lp,
                                               rp,
                                               options_.band_px,
                                               Disparity(options_.max_depth_mm),
                                               Disparity(options_.min_depth_mm))
                           : EpipolarBandCandidates(l.undistorted,
                                                    r.undistorted,
                                                    rig_,
                                                    options_.band_px,
                                                    options_.min_depth_mm,
                                                    options_.max_depth_mm);
    const std::vector<HammingMatch> matches = MatchHamming(
        l.features.descriptors, r.features.descriptors, &candidates, options_.matching);
    std::vector<UncertainPoint> points;
    std::vector<Eigen::Vector2d> pixels, undistorted;
    std::vector<int> match_of_point;
    // Keeps the pairs measured (on all threads, kept in order: the same on any number).
    auto keep = [&](const std::vector<std::optional<MeasuredMatch>>& measured) {
      for (const std::optional<MeasuredMatch>& m : measured) {
        if (!m) continue;
        if (m->match.triangulated) {
          points.push_back({m->match.point_mm, m->match.sigma_mm});
          pixels.push_back(m->match.left_px);
          undistorted.push_back(m->left_undistorted);
          match_of_point.push_back(static_cast<int>(result.matches.size()));
        }
        result.matches.push_back(m->match);
      }
    };
    std::vector<std::optional<StereoMatch>> refined(matches.size());
    cv::parallel_for_(cv::Range(0, static_cast<int>(matches.size())), [&](const cv::Range& range) {
      for (int k = range.start; k < range.end; ++k) {
        const HammingMatch& m = matches[k];
        refined[k] =
            Refine({{lp[m.query].x, lp[m.query].y}, {rp[m.train].x, rp[m.train].y}, m.distance},
                   left,
                   right);
      }
    });
    if (options_.rectified) result.row_offset = FitRowOffset(refined, left.size());
    const RowOffset* rows =
        result.row_offset && options_.correct_rows ? &result.row_offset->model : nullptr;
    std::vector<std::optional<MeasuredMatch>> measured(matches.size());
    cv::parallel_for_(cv::Range(0, static_cast<int>(matches.size())), [&](const cv::Range& range) {
      for (int k = range.start; k < range.end; ++k) {
        if (!refined[k]) continue;
        measured[k] = Triangulated(
            *refined[k], l.undistorted.empty() ? nullptr : &l.undistorted[matches[k].query], rows);
      }
    });
    keep(measured);
    // The other left corners, searched by correlation along their epipolar lines within the
    // depths of the matches around them.
    if (options_.subpixel && options_.epipolar_search) {
      std::vector<bool> matched(lp.size(), false);
      for (const HammingMatch& m : matches) matched[m.query] = true;
      std::vector<int> unmatched;
      for (size_t q = 0; q < lp.size(); ++q) {
        if (!matched[q]) unmatched.push_back(static_cast<int>(q));
      }
      const DepthSupport support(pixels, points, left.size(), options_.support_cell_px);
      measured.assign(unmatched.size(), std::nullopt);
      cv::parallel_for_(
          cv::Range(0, static_cast<int>(unmatched.size())), [&](const cv::Range& range) {
            for (int k = range.start; k < range.end; ++k) {
              const int q = unmatched[k];
              const Eigen::Vector2d at(lp[q].x, lp[q].y);
              const auto depths = support.Around(at, 1.15);
              if (!depths) continue;
              const std::optional<Eigen::Vector2d> found =
                  SearchEpipolarLine(left,
                                     right,
                                     rig_,
                                     at,
                                     std::max(depths->first, options_.min_depth_mm),
                                     std::min(depths->second, options_.max_depth_mm),
                                     options_.epipolar_search_options);
              if (!found) continue;
              const std::optional<StereoMatch> match = Refine({at, *found, -1}, left, right);
              if (match) {
                measured[k] =
                    Triangulated(*match, l.undistorted.empty() ? nullptr : &l.undistorted[q], rows);
              }
            }
          });
      for (const std::optional<MeasuredMatch>& m : measured)
        result.searched_matches += m.has_value();
      keep(measured);
    }
    result.matching_sigma_px =
        options_.subpixel ? options_.subpixel_sigma_px : options_.whole_pixel_sigma_px;
    if (options_.subpixel && options_.estimate_sigma) {
      ScaleToMeasuredSigma(&points, &result);
    }
    PlaneLinkTest link_test;
    if (options_.photometric_links) {
      link_test = PhotometricLinkTest(
          left, right, rig_, pixels, undistorted, options_.photometric, OptionalOf(rows));
    }
    labeller_.Label(
        ExtractPlanes(points, options_.planes, &pixels, link_test), match_of_point, &result);
    if (!result.found) {
      result.message = fmt::format("no plane among {} points ({} and {} corners, {} matches)",
                                   points.size(),
                                   lp.size(),
                                   rp.size(),
                                   matches.size());
      if (static_cast<int>(matches.size()) < options_.epipolar_check_below) {
        const std::string misfit = EpipolarMisfit(l.features, r.features, lp, rp);
        if (!misfit.empty()) result.message = misfit;
      }
    }
    return result;
  }

  void Reset() override {
    labeller_.Reset();
    prepared_.clear();
    if (self_calibration_) self_calibration_->Reset();
  }

 private:
  // A pair whose corners are being found ahead of its Process call.
  struct Prepared {
    StereoFrame frame;
    std::future<Corners> left, right;
  };

  void SetRig(const StereoRig& rig) {
    rig_ = rig;
    focal_px_ = rig_.left().fx();
    baseline_mm_ = rig_.BaselineMm();
    right_from_left_ = rig_.right_from_left();
    essential_ = rig_.EssentialMatrix();
  }

  static bool SameImages(const StereoFrame& a, const StereoFrame& b) {
    return a.left.data == b.left.data && a.right.data == b.right.data &&
           a.left.size() == b.left.size() && a.right.size() == b.right.size();
  }

  // A pair refined to a fraction of a pixel (unchanged without the subpixel step); nothing
  // where the refinement refuses it (off by whole pixels or on a flat patch: not a reliable
  // match).
  std::optional<StereoMatch> Refine(StereoMatch match,
                                    const cv::Mat& left,
                                    const cv::Mat& right) const {
    if (!options_.subpixel) return match;
    const std::optional<Eigen::Vector2d> refined =
        RefineMatch(left, right, match.left_px, match.right_px, options_.subpixel_options);
    if (!refined) return std::nullopt;
    match.right_px = *refined;
    return match;
  }

  // A refined pair (`left_undistorted`: its left pixel's undistorted coordinates where known)
  // triangulated, its right row first corrected by `rows` where given (the match keeps the
  // pixel it was found at).
  MeasuredMatch Triangulated(StereoMatch match,
                             const Eigen::Vector2d* left_undistorted,
                             const RowOffset* rows) const {
    Eigen::Vector2d right_px = match.right_px;
    if (rows) right_px.y() -= rows->At(match.left_px, match.left_px.x() - right_px.x());
    const Eigen::Vector2d l =
        left_undistorted ? *left_undistorted : rig_.left().UndistortPoint(match.left_px);
    const Eigen::Vector2d r = rig_.right().UndistortPoint(right_px);
    match.epipolar_px = SignedEpipolarResidualPx(
        rig_, essential_, l, rows ? rig_.right().UndistortPoint(match.right_px) : r);
    const std::optional<Eigen::Vector3d> x =
        Triangulate(options_.triangulation, l, r, right_from_left_);
    if (x && x->z() >= options_.min_depth_mm && x->z() <= options_.max_depth_mm) {
      match.triangulated = true;
      match.point_mm = *x;
      match.sigma_mm = StereoPointSigmaMm(
          x->z(),
          focal_px_,
          baseline_mm_,
          options_.subpixel ? options_.subpixel_sigma_px : options_.whole_pixel_sigma_px);
    }
    return MeasuredMatch{match, l};
  }

  // The rows' model of the refined matches (RowOffset), where they determine it.
  std::optional<RowOffsetFit> FitRowOffset(const std::vector<std::optional<StereoMatch>>& refined,
                                           const cv::Size& size) const {
    std::vector<Eigen::Vector2d> left_px, right_px;
    for (const std::optional<StereoMatch>& m : refined) {
      if (!m) continue;
      left_px.push_back(m->left_px);
      right_px.push_back(m->right_px);
    }
    return stereotrack::FitRowOffset(
        left_px, right_px, size.width, size.height, options_.row_offset);
  }

  static std::optional<RowOffset> OptionalOf(const RowOffset* rows) {
    return rows ? std::optional<RowOffset>(*rows) : std::nullopt;
  }

  // xl - xr of a point at `depth_mm` on the left camera's axis, for a rectified rig.
  double Disparity(double depth_mm) const {
    return focal_px_ * baseline_mm_ / depth_mm + rig_.left().cx() - rig_.right().cx();
  }

  // The matching error of this pair, measured on its dominant plane: the points' sigmas are
  // rescaled so that their spread about that plane is the one they claim (the prior sigma is
  // generous, so the plane is found; the scale is the median absolute residual in sigmas over
  // 0.6745, as for a normal distribution), within [0.25, 1] times the prior. The dominant
  // plane here is plain RANSAC's: cheap, and only its residuals' spread is used.
  void ScaleToMeasuredSigma(std::vector<UncertainPoint>* points, PlanesResult* result) const {
    PlaneSetOptions first = options_.planes;
    first.max_planes = 1;
    const std::vector<ExtractedPlane> dominant = ExtractPlanes(*points, first);
    if (dominant.empty() || dominant[0].inliers.size() < 20) return;
    std::vector<double> residuals;
    for (int i : dominant[0].inliers) {
      residuals.push_back(std::abs(dominant[0].plane.SignedDistance((*points)[i].x)) /
                          (*points)[i].sigma_mm);
    }
    const double scale = std::clamp(Median(residuals) / 0.6745, 0.25, 1.0);
    for (UncertainPoint& p : *points) p.sigma_mm *= scale;
    for (StereoMatch& m : result->matches) m.sigma_mm *= scale;
    result->matching_sigma_px = scale * options_.subpixel_sigma_px;
  }

  // When the images match well without the band but those matches lie far off the rig's
  // epipolar lines, a message that says so; else empty.
  std::string EpipolarMisfit(const BinaryFeatures& left,
                             const BinaryFeatures& right,
                             const std::vector<cv::Point2f>& lp,
                             const std::vector<cv::Point2f>& rp) const {
    if (lp.size() < 100 || rp.size() < 100) return {};
    const std::vector<HammingMatch> free =
        MatchHamming(left.descriptors, right.descriptors, nullptr, options_.matching);
    if (free.size() < 30) return {};
    std::vector<double> off;
    for (const HammingMatch& m : free) {
      off.push_back(
          rig_.EpipolarDistancePx({lp[m.query].x, lp[m.query].y}, {rp[m.train].x, rp[m.train].y}));
    }
    const double median = Median(off);
    if (median <= 5 * options_.band_px) return {};
    return fmt::format(
        "the images do not fit the rig's epipolar geometry: {} matches found over the whole "
        "images lie a median {:.1f} px off their epipolar lines (the search band is {:.1f} px); "
        "the calibration is probably wrong, or for other cameras",
        free.size(),
        median,
        options_.band_px);
  }

  StereoRig rig_;
  PlanesOptions options_;
  PlaneLabeller labeller_;
  double focal_px_ = 0;
  double baseline_mm_ = 0;
  Rigid3d right_from_left_;
  Eigen::Matrix3d essential_;
  std::deque<Prepared> prepared_;
  std::unique_ptr<OnlineRigRefinement> self_calibration_;
  // Each camera's corners beside the caller (a thread per frame let memory creep up over a long
  // run: util/task_thread.h). Last, so that they finish their tasks, which use the members
  // above, before those go.
  TaskThread left_worker_;
  TaskThread right_worker_;
};

}  // namespace

void PlanesOptions::Check() const {
  THROW_CHECK(features.max_features > 0 && band_px > 0 && min_depth_mm > 0 &&
                  max_depth_mm > min_depth_mm && subpixel_sigma_px > 0 && whole_pixel_sigma_px > 0,
              "planes: expected max features > 0, band > 0, 0 < min depth < max depth and "
              "positive matching sigmas");
  subpixel_options.Check();
  row_offset.Check();
  if (self_calibrate) self_calibration.Check();
  planes.Check();
  photometric.Check();
  labels.Check();
}

double StereoPointSigmaMm(double depth_mm, double focal_px, double baseline_mm, double sigma_px) {
  const double along = depth_mm * depth_mm / (focal_px * baseline_mm) * sigma_px;
  const double across = depth_mm / focal_px * sigma_px;
  return std::sqrt(along * along + across * across);
}

void CheckPairSize(const StereoFrame& frame, const StereoRig& rig) {
  const cv::Size size = rig.image_size();
  THROW_CHECK(frame.left.size() == size && frame.right.size() == size,
              "frame {}: images of {}x{} and {}x{}, but the rig is for {}x{}",
              frame.index,
              frame.left.cols,
              frame.left.rows,
              frame.right.cols,
              frame.right.rows,
              size.width,
              size.height);
}

std::unique_ptr<PlanesPipeline> CreatePlanesPipeline(const std::string& method,
                                                     const StereoRig& rig,
                                                     const PlanesOptions& options) {
  if (method == "default") return std::make_unique<PlanesTracker>(rig, options);
  if (method == "baseline") return std::make_unique<PlanesBaseline>(rig, options);
  throw Error(fmt::format("planes: unknown method '{}' (expected default or baseline)", method));
}

}  // namespace stereotrack
