#include "stereotrack/ball/ball_detector.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereotrack/imgproc/background_model.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

// One least-squares fit of r . w = 1 over the rays with `use` set (and its normal matrix).
bool FitOnce(const std::vector<Eigen::Vector3d>& rays,
             const std::vector<bool>& use,
             Eigen::Vector3d* w,
             Eigen::Matrix3d* normal_out) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int n = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    if (!use[i]) continue;
    normal += rays[i] * rays[i].transpose();
    rhs += rays[i];
    ++n;
  }
  if (n < 5) return false;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
  if (ldlt.info() != Eigen::Success) return false;
  *w = ldlt.solve(rhs);
  *normal_out = normal;
  return w->allFinite() && w->norm() > 1;
}

// True where the background itself changes across q by more than the foreground threshold:
// there the outline may be the background's edge (a crossbar in front of the ball, or one the
// ball's colour matches) rather than the ball's.
bool OnBackgroundEdge(const cv::Mat& background, const cv::Point& q, int threshold) {
  const int x0 = std::max(q.x - 1, 0), x1 = std::min(q.x + 1, background.cols - 1);
  const int y0 = std::max(q.y - 1, 0), y1 = std::min(q.y + 1, background.rows - 1);
  int low[3] = {255, 255, 255}, high[3] = {0, 0, 0};
  for (int y = y0; y <= y1; ++y) {
    const uchar* row = background.ptr<uchar>(y);
    for (int x = 3 * x0; x <= 3 * x1 + 2; x += 3) {
      for (int c = 0; c < 3; ++c) {
        low[c] = std::min<int>(low[c], row[x + c]);
        high[c] = std::max<int>(high[c], row[x + c]);
      }
    }
  }
  return high[0] - low[0] > threshold || high[1] - low[1] > threshold ||
         high[2] - low[2] > threshold;
}

// Measures the blob of `mask` (full resolution, covering `box` of the image) that contains the
// most foreground pixels.
bool MeasureBlob(const cv::Mat& mask,
                 const cv::Mat& background,
                 const cv::Rect& box,
                 const cv::Rect& search,
                 const Camera& camera,
                 const BallDetectorOptions& options,
                 BallBlob* blob) {
  // The largest outer outline is the blob (the search's mask holds one component; a
  // re-measured box may hold a neighbour's corner too).
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return false;
  const std::vector<cv::Point>& contour =
      *std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
        return cv::contourArea(a) < cv::contourArea(b);
      });
  const cv::Rect outline_box = cv::boundingRect(contour);
  const int best_area = cv::countNonZero(mask(outline_box));
  std::vector<cv::Point> hull;
  cv::convexHull(contour, hull);
  const cv::Rect image(0, 0, camera.width(), camera.height());
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(contour.size());
  // A large ball's outline has hundreds of points; an even subset fits as well and keeps the
  // cost (an undistortion each) bounded.
  const size_t stride = std::max<size_t>(1, contour.size() / options.max_edge_points);
  for (size_t k = 0; k < contour.size(); k += stride) {
    const cv::Point& p = contour[k];
    const cv::Point q = p + box.tl();
    // Cut by the image or the search window: not the ball's outline.
    if (q.x <= image.x || q.y <= image.y || q.x >= image.br().x - 1 || q.y >= image.br().y - 1)
      continue;
    if (q.x <= search.x || q.y <= search.y || q.x >= search.br().x - 1 || q.y >= search.br().y - 1)
      continue;
    const cv::Point2f pf(static_cast<float>(p.x), static_cast<float>(p.y));
    if (std::abs(cv::pointPolygonTest(hull, pf, true)) > options.hull_tolerance_px) continue;
    if (options.skip_background_edges && OnBackgroundEdge(background, q, options.threshold))
      continue;
    rays.push_back(camera.Unproject(Eigen::Vector2d(q.x, q.y)));
  }
  double half_angle = 0, rms = 0, axis_sigma = 0;
  Eigen::Vector3d axis;
  if (!FitSilhouetteCone(rays, &axis, &half_angle, &rms, &axis_sigma)) return false;
  const double focal = 0.5 * (camera.fx() + camera.fy());
  // Edge pixels lie half a pixel inside the outline.
  blob->radius_px = focal * std::tan(half_angle) + 0.5;
  blob->half_angle_rad = std::atan((blob->radius_px) / focal);
  if (blob->radius_px < options.min_radius_px || blob->radius_px > options.max_radius_px)
    return false;
  if (axis.z() <= 0) return false;
  blob->ray = axis;
  blob->centre_px = camera.Project(axis);
  blob->area_px = best_area;
  blob->edge_points = static_cast<int>(rays.size());
  blob->fit_rms_px = focal * rms;
  blob->centre_sigma_px = focal * axis_sigma;
  blob->box = outline_box + box.tl();
  const double disc = M_PI * blob->radius_px * blob->radius_px;
  // A ball cut by the border covers less of its disc; judge only whole ones.
  const bool whole = (blob->box & image) == blob->box && blob->box.x > image.x &&
                     blob->box.y > image.y && blob->box.br().x < image.br().x &&
                     blob->box.br().y < image.br().y;
  if (!whole) {
    return options.accept_cut &&
           blob->edge_points >= options.min_cut_arc * 2 * M_PI * blob->radius_px;
  }
  return best_area >= options.min_fill * disc;
}

}  // namespace

void BallDetectorOptions::Check() const {
  THROW_CHECK(threshold > 0 && threshold < 255, "ball detector: threshold must be within 1..254");
  THROW_CHECK(min_radius_px > 0 && max_radius_px > min_radius_px,
              "ball detector: need 0 < min_radius_px < max_radius_px");
  THROW_CHECK(min_fill >= 0 && min_fill <= 1, "ball detector: min_fill must be within 0..1");
  THROW_CHECK(max_blobs >= 1 && max_edge_points >= 8,
              "ball detector: max_blobs must be >= 1 and max_edge_points >= 8");
}

bool FitSilhouetteCone(const std::vector<Eigen::Vector3d>& rays,
                       Eigen::Vector3d* axis,
                       double* half_angle_rad,
                       double* rms_rad,
                       double* axis_sigma_rad) {
  std::vector<bool> use(rays.size(), true);
  Eigen::Vector3d w;
  Eigen::Matrix3d normal;
  for (int pass = 0; pass < 2; ++pass) {
    if (!FitOnce(rays, use, &w, &normal)) return false;
    const Eigen::Vector3d a = w.normalized();
    const double cos_alpha = 1 / w.norm();
    double sum = 0;
    int n = 0;
    std::vector<double> residuals(rays.size());
    for (size_t i = 0; i < rays.size(); ++i) {
      // Angular distance from the cone (first order).
      residuals[i] = (rays[i].dot(a) - cos_alpha) / std::sqrt(1 - cos_alpha * cos_alpha);
      if (!use[i]) continue;
      sum += residuals[i] * residuals[i];
      ++n;
    }
    *rms_rad = std::sqrt(sum / n);
    *axis = a;
    *half_angle_rad = std::acos(cos_alpha);
    if (pass == 1) {
      if (axis_sigma_rad) {
        // cov(w) = s^2 N^-1 for the fit's residuals r . w - 1; the axis w / |w| moves by the
        // part of dw across it, over |w|.
        double sum_e2 = 0;
        for (size_t i = 0; i < rays.size(); ++i) {
          if (use[i]) sum_e2 += std::pow(rays[i].dot(w) - 1, 2);
        }
        const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - a * a.transpose();
        const Eigen::Matrix3d covariance = across * normal.inverse() * across.transpose() *
                                           (sum_e2 / std::max(1, n - 3)) / w.squaredNorm();
        *axis_sigma_rad = std::sqrt(std::max(
            0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues()(2)));
      }
      break;
    }
    for (size_t i = 0; i < rays.size(); ++i) use[i] = std::abs(residuals[i]) <= 3 * *rms_rad;
  }
  return true;
}

std::vector<BallBlob> FindBalls(const cv::Mat& bgr,
                                const cv::Mat& background,
                                const Camera& camera,
                                const cv::Rect& roi,
                                const BallDetectorOptions& options,
                                int step) {
  std::vector<BallBlob> balls;
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  const cv::Rect search = roi & image;
  if (search.width < 3 || search.height < 3) return balls;
  const cv::Mat coarse = ForegroundMask(bgr, background, search, options.threshold, step);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(coarse, labels, stats, centroids, 8, CV_32S);
  std::vector<int> order;
  const double min_area =
      std::max(1.0, 0.5 * options.min_fill * M_PI * std::pow(options.min_radius_px / step, 2));
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= min_area) order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return stats.at<int>(a, cv::CC_STAT_AREA) > stats.at<int>(b, cv::CC_STAT_AREA);
  });
  for (int i : order) {
    if (static_cast<int>(balls.size()) >= options.max_blobs) break;
    cv::Rect box(search.x + step * stats.at<int>(i, cv::CC_STAT_LEFT) - step,
                 search.y + step * stats.at<int>(i, cv::CC_STAT_TOP) - step,
                 step * stats.at<int>(i, cv::CC_STAT_WIDTH) + 2 * step + 1,
                 step * stats.at<int>(i, cv::CC_STAT_HEIGHT) + 2 * step + 1);
    const int extent = std::max(box.width, box.height);
    if (extent > 2.5 * options.max_radius_px) continue;
    box &= search;
    const cv::Mat mask = step == 1 ? (labels(box - search.tl()) == i)
                                   : ForegroundMask(bgr, background, box, options.threshold);
    BallBlob blob;
    if (MeasureBlob(mask, background, box, search, camera, options, &blob)) balls.push_back(blob);
  }
  return balls;
}

}  // namespace stereotrack
