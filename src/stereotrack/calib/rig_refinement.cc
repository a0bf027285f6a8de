#include "stereotrack/calib/rig_refinement.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <fmt/format.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "stereotrack/calib/rig_refinement_residuals.h"

// glog's CHECK (through Ceres) gives way to ours; nothing here uses glog's.
#undef CHECK
#include "stereotrack/util/error.h"
#include "stereotrack/util/median.h"

namespace stereotrack {
namespace {

using internal::DistanceResidual;
using internal::RightPoint;
using internal::RightPose;
using internal::SampsonResidual;

constexpr double kDeg = 180 / M_PI;

// The rig with the right camera moved by the fit's parameters.
StereoRig Moved(const StereoRig& rig,
                const RightPose& pose,
                const std::array<double, 3>& omega,
                const std::array<double, 2>& turn,
                double scale) {
  Eigen::Matrix3d rotation;
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector3d column = pose.rotation.col(c);
    ceres::AngleAxisRotatePoint(omega.data(), column.data(), rotation.col(c).data());
  }
  const Eigen::Vector3d moved =
      (pose.centre.normalized() + turn[0] * pose.across_u + turn[1] * pose.across_v).normalized() *
      pose.centre.norm();
  const Rigid3d right_from_left(rotation, -(rotation * moved));
  Camera::Params params = rig.right().params();
  params[0] *= scale;
  params[1] *= scale;
  StereoRig moved_rig(rig.left(),
                      Camera(rig.right().width(), rig.right().height(), params),
                      right_from_left.Inverse());
  moved_rig.set_timing(rig.timing());
  return moved_rig;
}

struct Fit {
  std::array<double, 3> omega{};
  std::array<double, 2> turn{};
  double scale = 1;
};

// The fit's six parameters in order: the turn about x, y, z, the baseline's two, the focal
// length's factor; `held` ones stay at the input rig's.
using Held = std::array<bool, 6>;

constexpr std::array<const char*, 6> kParameterNames = {"the rotation about x",
                                                        "the rotation about y",
                                                        "the rotation about z",
                                                        "the baseline's turn down",
                                                        "the baseline's turn forward",
                                                        "the focal length"};

// Holds the components of a `size`-long parameter block that `held` (its first `size` flags)
// names; all of them: the block constant.
void HoldComponents(ceres::Problem* problem, double* block, int size, const bool* held) {
  std::vector<int> constant;
  for (int k = 0; k < size; ++k) {
    if (held[k]) constant.push_back(k);
  }
  if (static_cast<int>(constant.size()) == size) {
    problem->SetParameterBlockConstant(block);
  } else if (!constant.empty()) {
    problem->SetManifold(block, new ceres::SubsetManifold(size, constant));
  }
}

// What a fit sums: the matches' Sampson distances and the known distances' misfits, each
// kind scaled by its weight (1 / its robust sigma, so that both count in units of their noise).
struct Terms {
  const RightPose& pose;
  const std::vector<Eigen::Vector2d>& left;
  const std::vector<RightPoint>& right;
  const std::vector<RigDistance>& distances;
  double focal_px = 1;
  std::vector<int> matches;  // indices into left/right
  std::vector<int> known;    // indices into distances
  double match_weight = 1;
  double distance_weight = 1;

  // Every term's cost function.
  std::vector<ceres::CostFunction*> Costs() const {
    std::vector<ceres::CostFunction*> costs;
    for (int i : matches) {
      costs.push_back(new ceres::AutoDiffCostFunction<SampsonResidual, 1, 3, 2, 1>(
          new SampsonResidual(pose, left[i], right[i], focal_px, match_weight)));
    }
    for (int i : known) {
      const RigDistance& d = distances[i];
      costs.push_back(new ceres::AutoDiffCostFunction<DistanceResidual, 1, 3, 2, 1>(
          new DistanceResidual(pose,
                               {&left[d.first], &left[d.second]},
                               {&right[d.first], &right[d.second]},
                               d.mm,
                               distance_weight)));
    }
    return costs;
  }
};

// Each match's Sampson distance (px, unweighted) at `fit`.
std::vector<double> MatchResiduals(const Terms& terms, const Fit& fit) {
  std::vector<double> residuals(terms.left.size());
  for (size_t i = 0; i < residuals.size(); ++i) {
    SampsonResidual(terms.pose, terms.left[i], terms.right[i], terms.focal_px)(
        fit.omega.data(), fit.turn.data(), &fit.scale, &residuals[i]);
  }
  return residuals;
}

// Each known distance's misfit (mm, unweighted) at `fit`.
std::vector<double> DistanceResiduals(const Terms& terms, const Fit& fit) {
  std::vector<double> residuals(terms.distances.size());
  for (size_t i = 0; i < residuals.size(); ++i) {
    const RigDistance& d = terms.distances[i];
    DistanceResidual(terms.pose,
                     {&terms.left[d.first], &terms.left[d.second]},
                     {&terms.right[d.first], &terms.right[d.second]},
                     d.mm,
                     1)(fit.omega.data(), fit.turn.data(), &fit.scale, &residuals[i]);
  }
  return residuals;
}

// Solves the terms, the `held` parameters kept; `loss` > 0: under a Cauchy loss of that scale
// (in the weighted units).
void Solve(const Terms& terms, const Held& held, double loss, Fit* fit) {
  ceres::Problem problem;
  for (ceres::CostFunction* cost : terms.Costs()) {
    problem.AddResidualBlock(cost,
                             loss > 0 ? new ceres::CauchyLoss(loss) : nullptr,
                             fit->omega.data(),
                             fit->turn.data(),
                             &fit->scale);
  }
  HoldComponents(&problem, fit->omega.data(), 3, &held[0]);
  HoldComponents(&problem, fit->turn.data(), 2, &held[3]);
  HoldComponents(&problem, &fit->scale, 1, &held[5]);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 50;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
}

// The standard deviations of the parameters not `held` at `fit` (those of held ones: 0), from
// the terms' scatter and Jacobian; infinite where the terms leave a direction of them
// unconstrained.
Eigen::Matrix<double, 6, 1> StandardDeviations(const Terms& terms,
                                               const Held& held,
                                               const Fit& fit) {
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  double sum2 = 0;
  int count = 0;
  for (ceres::CostFunction* cost : terms.Costs()) {
    const std::unique_ptr<ceres::CostFunction> owned(cost);
    const double* parameters[] = {fit.omega.data(), fit.turn.data(), &fit.scale};
    double residual = 0;
    Eigen::Matrix<double, 1, 6> row;
    double* jacobians[] = {row.data(), row.data() + 3, row.data() + 5};
    owned->Evaluate(parameters, &residual, jacobians);
    normal += row.transpose() * row;
    sum2 += residual * residual;
    ++count;
  }
  std::vector<int> free;
  for (int k = 0; k < 6; ++k) {
    if (!held[k]) free.push_back(k);
  }
  Eigen::Matrix<double, 6, 1> stddev = Eigen::Matrix<double, 6, 1>::Zero();
  if (free.empty()) return stddev;
  const int n = static_cast<int>(free.size());
  Eigen::MatrixXd sub(n, n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) sub(a, b) = normal(free[a], free[b]);
  }
  const double sigma2 = sum2 / std::max(1, count - n);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(sub);
  const bool singular = svd.singularValues().minCoeff() <= 1e-12 * svd.singularValues().maxCoeff();
  const Eigen::MatrixXd covariance = sigma2 * sub.completeOrthogonalDecomposition().pseudoInverse();
  for (int a = 0; a < n; ++a) {
    stddev(free[a]) = singular ? INFINITY : std::sqrt(covariance(a, a));
  }
  return stddev;
}

// A robust sigma of `values` about their median (1.4826 MAD), at least `floor`, and the
// indices of those within 3 of it.
double RobustSigmaAboutMedian(const std::vector<double>& values,
                              double floor,
                              std::vector<int>* within) {
  const double median = values.empty() ? 0 : Median(values);
  std::vector<double> absolute(values.size());
  for (size_t i = 0; i < values.size(); ++i) absolute[i] = std::abs(values[i] - median);
  const double sigma = std::max(absolute.empty() ? 0 : 1.4826 * Median(absolute), floor);
  within->clear();
  for (size_t i = 0; i < absolute.size(); ++i) {
    if (absolute[i] <= 3 * sigma) within->push_back(static_cast<int>(i));
  }
  return sigma;
}

// How many distinct views: a view whose matched left corners nearly all (80 %) sit within
// half a pixel of the last distinct view's is the same view again (a static scene).
int DistinctViews(const std::vector<RigMatch>& matches) {
  std::vector<std::vector<Eigen::Vector2d>> views;
  for (const RigMatch& m : matches) {
    if (m.view >= static_cast<int>(views.size())) views.resize(m.view + 1);
    views[m.view].push_back(m.left_px);
  }
  int distinct = 0;
  const std::vector<Eigen::Vector2d>* last = nullptr;
  for (const std::vector<Eigen::Vector2d>& view : views) {
    if (view.empty()) continue;
    int same = 0;
    if (last) {
      for (const Eigen::Vector2d& p : view) {
        same += std::any_of(last->begin(), last->end(), [&](const Eigen::Vector2d& q) {
          return (p - q).squaredNorm() <= 0.25;
        });
      }
    }
    if (!last || same < 0.8 * view.size()) {
      ++distinct;
      last = &view;
    }
  }
  return distinct;
}

double EpipolarRms(const StereoRig& rig,
                   const std::vector<RigMatch>& matches,
                   const std::vector<int>& use) {
  double sum2 = 0;
  for (int i : use) {
    sum2 += std::pow(rig.EpipolarDistancePx(matches[i].left_px, matches[i].right_px), 2);
  }
  return use.empty() ? 0 : std::sqrt(sum2 / use.size());
}

}  // namespace

void RigRefinementOptions::Check() const {
  THROW_CHECK(loss_px > 0 && distance_loss_mm > 0 && min_views >= 1 && min_matches >= 10 &&
                  max_rotation_stddev_deg > 0 && max_direction_stddev_deg > 0 &&
                  max_focal_stddev > 0,
              "rig refine: expected a positive loss, at least one view and ten matches, and "
              "positive limits on the standard deviations");
}

RigRefinement RefineRig(const StereoRig& rig,
                        const std::vector<RigMatch>& matches,
                        const RigRefinementOptions& options,
                        const std::vector<RigDistance>& distances) {
  options.Check();
  for (const RigDistance& d : distances) {
    THROW_CHECK(d.first >= 0 && d.second >= 0 && d.first < static_cast<int>(matches.size()) &&
                    d.second < static_cast<int>(matches.size()) && d.first != d.second && d.mm > 0,
                "rig refine: a known distance needs two different matches of the {} and a "
                "positive length (got matches {} and {}, {} mm)",
                matches.size(),
                d.first,
                d.second,
                d.mm);
  }
  RigRefinement result;
  result.rig = rig;
  result.matches = static_cast<int>(matches.size());
  result.views = DistinctViews(matches);
  if (result.views < options.min_views) {
    result.refused = fmt::format(
        "{} distinct view{} of the scene (at least {} needed): the footage shows the same view "
        "in every frame, or too few frames; film the rig's view while something moves or the "
        "rig turns",
        result.views,
        result.views == 1 ? "" : "s",
        options.min_views);
    return result;
  }
  if (result.matches < options.min_matches) {
    result.refused = fmt::format(
        "{} matches between the images (at least {} needed): too little texture, or the rig is "
        "too far off for its epipolar band",
        result.matches,
        options.min_matches);
    return result;
  }
  std::vector<Eigen::Vector2d> left;
  std::vector<RightPoint> right;
  for (const RigMatch& m : matches) {
    left.push_back(rig.left().UndistortPoint(m.left_px));
    right.emplace_back(rig.right(), m.right_px);
  }
  const RightPose pose(rig);
  const double focal_px = 0.5 * (rig.right().fx() + rig.right().fy());
  Terms terms{pose, left, right, distances, focal_px, {}, {}};
  terms.matches.resize(matches.size());
  for (size_t i = 0; i < matches.size(); ++i) terms.matches[i] = static_cast<int>(i);
  terms.known.resize(distances.size());
  for (size_t i = 0; i < distances.size(); ++i) terms.known[i] = static_cast<int>(i);
  // The robust fit in the matches' units: a distance's loss scale `distance_loss_mm` counts as
  // the matches' `loss_px`.
  terms.distance_weight = options.loss_px / options.distance_loss_mm;
  Held held{};
  held[3] = held[4] = !options.direction;
  held[5] = !options.focal;
  Fit fit;
  Solve(terms, held, options.loss_px, &fit);
  const std::vector<double> robust = MatchResiduals(terms, fit);
  std::vector<double> absolute(robust.size());
  for (size_t i = 0; i < robust.size(); ++i) absolute[i] = std::abs(robust[i]);
  const double sigma = std::max(1.4826 * Median(absolute), 0.02);
  std::vector<int> inliers;
  std::vector<bool> inlier(robust.size(), false);
  for (size_t i = 0; i < absolute.size(); ++i) {
    if (absolute[i] > 3 * sigma) continue;
    inliers.push_back(static_cast<int>(i));
    inlier[i] = true;
  }
  // The known distances between inliers, within 3 robust sigmas of their median misfit (which
  // is what the fit removes).
  std::vector<double> misfits;
  std::vector<int> candidates;
  const std::vector<double> all_misfits = DistanceResiduals(terms, fit);
  for (size_t i = 0; i < distances.size(); ++i) {
    if (!inlier[distances[i].first] || !inlier[distances[i].second]) continue;
    candidates.push_back(static_cast<int>(i));
    misfits.push_back(all_misfits[i]);
  }
  std::vector<int> within;
  const double distance_sigma = RobustSigmaAboutMedian(misfits, 0.005, &within);
  terms.known.clear();
  for (int i : within) terms.known.push_back(candidates[i]);
  result.distances = static_cast<int>(terms.known.size());
  terms.matches = inliers;
  terms.match_weight = 1 / sigma;
  terms.distance_weight = 1 / distance_sigma;
  result.inliers = static_cast<int>(inliers.size());
  if (result.inliers < options.min_matches) {
    result.refused =
        fmt::format("only {} of {} matches agree on one epipolar geometry (at least {} needed)",
                    result.inliers,
                    result.matches,
                    options.min_matches);
    return result;
  }
  // Least squares over the inliers; with `only_determined`, the parameter furthest over its
  // limit held at the input rig's and the rest fitted again, until the rest are determined.
  const std::array<double, 6> limits = {options.max_rotation_stddev_deg / kDeg,
                                        options.max_rotation_stddev_deg / kDeg,
                                        options.max_rotation_stddev_deg / kDeg,
                                        options.max_direction_stddev_deg / kDeg,
                                        options.max_direction_stddev_deg / kDeg,
                                        options.max_focal_stddev};
  Eigen::Matrix<double, 6, 1> stddev;
  Eigen::Matrix<double, 6, 1> held_stddev = Eigen::Matrix<double, 6, 1>::Zero();
  int worst = -1;
  while (true) {
    Solve(terms, held, 0, &fit);
    stddev = StandardDeviations(terms, held, fit);
    worst = -1;
    for (int k = 0; k < 6; ++k) {
      if (held[k] || stddev(k) <= limits[k]) continue;
      if (worst < 0 || stddev(k) / limits[k] > stddev(worst) / limits[worst]) worst = k;
    }
    if (worst < 0 || !options.only_determined) break;
    held[worst] = true;
    held_stddev(worst) = stddev(worst);
    result.held.push_back(kParameterNames[worst]);
    if (worst < 3) fit.omega[worst] = 0;
    if (worst == 3 || worst == 4) fit.turn[worst - 3] = 0;
    if (worst == 5) fit.scale = 1;
    if (std::all_of(held.begin(), held.end(), [](bool h) { return h; })) break;
  }
  stddev += held_stddev;
  for (int k = 0; k < 3; ++k) {
    result.rotation_deg(k) = fit.omega[k] * kDeg;
    result.rotation_stddev_deg(k) = stddev(k) * kDeg;
  }
  for (int k = 0; k < 2; ++k) {
    result.direction_deg(k) = fit.turn[k] * kDeg;
    result.direction_stddev_deg(k) = stddev(3 + k) * kDeg;
  }
  result.focal_scale = fit.scale;
  result.focal_scale_stddev = options.focal ? stddev(5) : 0;
  const StereoRig refined = Moved(rig, pose, fit.omega, fit.turn, fit.scale);
  result.epipolar_rms_before_px = EpipolarRms(rig, matches, inliers);
  result.epipolar_rms_after_px = EpipolarRms(refined, matches, inliers);
  auto distance_rms = [&](const Fit& at) {
    const std::vector<double> misfit = DistanceResiduals(terms, at);
    double sum2 = 0;
    for (int i : terms.known) sum2 += misfit[i] * misfit[i];
    return terms.known.empty() ? 0 : std::sqrt(sum2 / terms.known.size());
  };
  result.distance_rms_before_mm = distance_rms(Fit());
  result.distance_rms_after_mm = distance_rms(fit);
  // What the matches cannot determine.
  const bool nothing_left = std::count(held.begin(), held.end(), false) == 0;
  if ((worst >= 0 && !options.only_determined) || nothing_left) {
    const double worst_rotation = result.rotation_stddev_deg.maxCoeff();
    const double worst_direction = result.direction_stddev_deg.maxCoeff();
    result.refused = fmt::format(
        "the matches do not determine the rig: standard deviations {:.4f} deg for the right "
        "camera's rotation, {:.3f} deg for the baseline's direction{} (limits {} and {} deg): "
        "a turn of the camera and a move of the baseline look alike when everything seen lies "
        "at one depth or far away; film a scene with things near and far",
        worst_rotation,
        worst_direction,
        options.focal
            ? fmt::format(", {:.5f} for the focal length's factor", result.focal_scale_stddev)
            : std::string(),
        options.max_rotation_stddev_deg,
        options.max_direction_stddev_deg);
    return result;
  }
  result.rig = refined;
  return result;
}

StereoRig TurnRightCamera(const StereoRig& rig,
                          const Eigen::Vector3d& turn_deg,
                          double focal_scale) {
  const Eigen::Vector3d omega = turn_deg / kDeg;
  return Moved(rig, RightPose(rig), {omega.x(), omega.y(), omega.z()}, {0, 0}, focal_scale);
}

double RightRotationDifferenceDeg(const StereoRig& a, const StereoRig& b) {
  const Eigen::Quaterniond difference =
      a.left_from_right().rotation * b.left_from_right().rotation.inverse();
  return Eigen::AngleAxisd(difference).angle() * kDeg;
}

}  // namespace stereotrack
