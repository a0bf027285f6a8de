#include "stereotrack/markerpen/marker_layout_adjustment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "stereotrack/core/opencv_camera_model.h"

namespace stereotrack {
namespace {

// A marker is glued flat on its face: it can only turn about the face's normal and shift within
// the face. Its correction (theta, u, v) moves corner c to R(n, theta) (c - centre) + centre +
// u e1 + v e2, with e1 along its top edge and e2 = n x e1.
struct FacePlane {
  Eigen::Vector3d centre, normal, e1, e2;
  explicit FacePlane(const std::array<Eigen::Vector3d, 4>& c) {
    centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    e1 = (c[1] - c[0]).normalized();
    normal = (c[1] - c[0]).cross(c[3] - c[0]).normalized();
    e2 = normal.cross(e1);
  }
  template <typename T>
  void Apply(const T* correction, const Eigen::Vector3d& corner, T* out) const {
    const T axis[3] = {
        correction[0] * normal.x(), correction[0] * normal.y(), correction[0] * normal.z()};
    const Eigen::Vector3d offset = corner - centre;
    const T p[3] = {T(offset.x()), T(offset.y()), T(offset.z())};
    T rotated[3];
    ceres::AngleAxisRotatePoint(axis, p, rotated);
    for (int k = 0; k < 3; ++k) {
      out[k] = rotated[k] + T(centre[k]) + correction[1] * e1[k] + correction[2] * e2[k];
    }
  }
};

// One corner: the pixel of cam_from_ref * ref_from_pen (corrected corner).
struct CornerResidual {
  CornerResidual(const Camera::Params& params,
                 const Rigid3d& cam_from_ref,
                 const FacePlane& face,
                 const Eigen::Vector3d& corner,
                 const Eigen::Vector2d& observed)
      : params_(params),
        rotation_(cam_from_ref.rotation.toRotationMatrix()),
        translation_(cam_from_ref.translation),
        face_(face),
        corner_(corner),
        observed_(observed) {}

  template <typename T>
  bool operator()(const T* pen, const T* marker, T* residual) const {
    T in_pen[3];
    face_.Apply(marker, corner_, in_pen);
    T in_ref[3];
    ceres::AngleAxisRotatePoint(pen, in_pen, in_ref);
    for (int k = 0; k < 3; ++k) in_ref[k] += pen[3 + k];
    T in_cam[3];
    for (int r = 0; r < 3; ++r) {
      in_cam[r] = T(translation_[r]);
      for (int c = 0; c < 3; ++c) in_cam[r] += T(rotation_(r, c)) * in_ref[c];
    }
    T params[Camera::Params().size()];
    for (size_t k = 0; k < params_.size(); ++k) params[k] = T(params_[k]);
    T pixel[2];
    OpenCvCameraModel::ImgFromCam(params, in_cam, pixel);
    residual[0] = pixel[0] - T(observed_.x());
    residual[1] = pixel[1] - T(observed_.y());
    return true;
  }

  Camera::Params params_;
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d translation_;
  FacePlane face_;
  Eigen::Vector3d corner_;
  Eigen::Vector2d observed_;
};

double RmsPx(const std::vector<Camera>& cameras,
             const std::vector<Rigid3d>& cam_from_ref,
             const MarkerPenModel& model,
             const std::vector<Rigid3d>& poses,
             const std::vector<LayoutObservation>& observations) {
  double sum = 0;
  int n = 0;
  for (const LayoutObservation& o : observations) {
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d x =
          cam_from_ref[o.camera] * (poses[o.frame] * model.corners[o.marker][c]);
      if (x.z() <= 0) continue;
      sum += (cameras[o.camera].Project(x) - o.corners_px[c]).squaredNorm();
      ++n;
    }
  }
  return n ? std::sqrt(sum / n) : 0;
}

}  // namespace

LayoutAdjustmentResult AdjustMarkerLayout(const Camera& camera,
                                          const MarkerPenModel& nominal,
                                          const std::vector<Rigid3d>& initial_poses,
                                          const std::vector<LayoutObservation>& observations,
                                          const LayoutAdjustmentOptions& options) {
  return AdjustMarkerLayout(
      std::vector<Camera>{camera}, {Rigid3d()}, nominal, initial_poses, observations, options);
}

LayoutAdjustmentResult AdjustMarkerLayout(const std::vector<Camera>& cameras,
                                          const std::vector<Rigid3d>& cam_from_ref,
                                          const MarkerPenModel& nominal,
                                          const std::vector<Rigid3d>& initial_poses,
                                          const std::vector<LayoutObservation>& observations,
                                          const LayoutAdjustmentOptions& options) {
  LayoutAdjustmentResult result;
  bool cameras_known = cameras.size() == cam_from_ref.size();
  for (const LayoutObservation& o : observations) {
    cameras_known = cameras_known && o.camera >= 0 && o.camera < static_cast<int>(cameras.size());
  }
  if (!cameras_known) {
    result.message = "an observation names a camera without a calibration";
    return result;
  }
  // Views of a marker nearly edge-on give corners that lie (the foreshortened border blurs
  // into the face): only those within max_view_angle_deg of the marker's normal, at the
  // starting pose, take part.
  std::vector<LayoutObservation> used;
  const double min_cosine = std::cos(options.max_view_angle_deg * M_PI / 180);
  for (const LayoutObservation& o : observations) {
    const std::array<Eigen::Vector3d, 4>& c = nominal.corners[o.marker];
    const Rigid3d cam_from_pen = cam_from_ref[o.camera] * initial_poses[o.frame];
    const Eigen::Vector3d centre = cam_from_pen * (0.25 * (c[0] + c[1] + c[2] + c[3]));
    // Corners run clockwise seen from outside (the image's y points down): this is outward.
    const Eigen::Vector3d outward =
        cam_from_pen.rotation * (c[3] - c[0]).cross(c[1] - c[0]).normalized();
    if (-outward.dot(centre.normalized()) >= min_cosine) used.push_back(o);
  }
  result.oblique_views = static_cast<int>(observations.size() - used.size());
  result.model = nominal;
  result.observations = static_cast<int>(used.size());
  const int markers = static_cast<int>(nominal.ids.size());
  result.frames_per_marker.assign(markers, 0);
  // Frames, not views: a marker in both views of one frame counts once.
  std::set<std::pair<int, int>> marker_frames;
  for (const LayoutObservation& o : used) {
    if (marker_frames.insert({o.marker, o.frame}).second) ++result.frames_per_marker[o.marker];
  }
  const int most_seen =
      *std::max_element(result.frames_per_marker.begin(), result.frames_per_marker.end());
  if (used.size() < 10 || most_seen < 3) {
    result.message = fmt::format(
        "{} marker views; a geometry calibration needs the pen seen from all sides in many frames",
        used.size());
    return result;
  }
  result.rms_px_before = RmsPx(cameras, cam_from_ref, nominal, initial_poses, used);
  std::vector<std::array<double, 6>> poses;
  for (const Rigid3d& p : initial_poses) poses.push_back(ToAngleAxisTranslation(p));
  std::vector<std::array<double, 3>> corrections(markers, std::array<double, 3>{});
  std::vector<FacePlane> faces;
  for (const auto& c : nominal.corners) faces.emplace_back(c);
  ceres::Problem problem;
  for (const LayoutObservation& o : used) {
    for (int c = 0; c < 4; ++c) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CornerResidual, 2, 6, 3>(
                                   new CornerResidual(cameras[o.camera].params(),
                                                      cam_from_ref[o.camera],
                                                      faces[o.marker],
                                                      nominal.corners[o.marker][c],
                                                      o.corners_px[c])),
                               new ceres::HuberLoss(options.huber_px),
                               poses[o.frame].data(),
                               corrections[o.marker].data());
    }
  }
  for (int m = 0; m < markers; ++m) {
    if (result.frames_per_marker[m] == 0) continue;
    if (result.frames_per_marker[m] < options.min_frames_per_marker) {
      problem.SetParameterBlockConstant(corrections[m].data());
    }
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_SCHUR;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    result.message = "the adjustment did not converge: " + summary.BriefReport();
    return result;
  }
  // The corrected layout, then moved as a whole onto the nominal one (the gauge).
  MarkerPenModel adjusted = nominal;
  std::vector<Eigen::Vector3d> from, to;
  for (int m = 0; m < markers; ++m) {
    for (int c = 0; c < 4; ++c) {
      faces[m].Apply(corrections[m].data(), nominal.corners[m][c], adjusted.corners[m][c].data());
      from.push_back(adjusted.corners[m][c]);
      to.push_back(nominal.corners[m][c]);
    }
  }
  Eigen::Matrix3Xd a(3, from.size()), b(3, to.size());
  for (size_t i = 0; i < from.size(); ++i) a.col(i) = from[i], b.col(i) = to[i];
  const Eigen::Matrix4d gauge = Eigen::umeyama(a, b, false);
  const Rigid3d nominal_from_adjusted(Eigen::Matrix3d(gauge.topLeftCorner<3, 3>()),
                                      Eigen::Vector3d(gauge.topRightCorner<3, 1>()));
  for (auto& marker : adjusted.corners) {
    for (Eigen::Vector3d& x : marker) x = nominal_from_adjusted * x;
  }
  std::vector<Rigid3d> solved;
  for (const auto& p : poses)
    solved.push_back(FromAngleAxisTranslation(p) * nominal_from_adjusted.Inverse());
  result.model = adjusted;
  result.rms_px_after = RmsPx(cameras, cam_from_ref, adjusted, solved, used);
  result.success = true;
  return result;
}

}  // namespace stereotrack
