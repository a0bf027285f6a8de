#include "stereotrack/estimate/two_view_triangulation.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

#include "stereotrack/estimate/triangulation.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

using Matrix34d = Eigen::Matrix<double, 3, 4>;

Matrix34d Projection(const Rigid3d& camera_from_left) {
  Matrix34d p;
  p.leftCols<3>() = camera_from_left.rotation.toRotationMatrix();
  p.col(3) = camera_from_left.translation;
  return p;
}

// The homogeneous point minimising the weighted linear equations x (p3 X) - p1 X = 0,
// y (p3 X) - p2 X = 0 of both views; weights 1 / w per view.
Eigen::Vector4d SolveLinear(const Matrix34d& p0,
                            const Matrix34d& p1,
                            const Eigen::Vector2d& x0,
                            const Eigen::Vector2d& x1,
                            double w0,
                            double w1) {
  Eigen::Matrix4d a;
  a.row(0) = (x0.x() * p0.row(2) - p0.row(0)) / w0;
  a.row(1) = (x0.y() * p0.row(2) - p0.row(1)) / w0;
  a.row(2) = (x1.x() * p1.row(2) - p1.row(0)) / w1;
  a.row(3) = (x1.y() * p1.row(2) - p1.row(1)) / w1;
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(a, Eigen::ComputeFullV);
  return svd.matrixV().col(3);
}

std::optional<Eigen::Vector3d> InFront(const Eigen::Vector4d& h, const Rigid3d& right_from_left) {
  if (std::abs(h(3)) < 1e-12) return std::nullopt;
  const Eigen::Vector3d x = h.head<3>() / h(3);
  if (x.z() <= 0 || (right_from_left * x).z() <= 0) return std::nullopt;
  return x;
}

std::optional<Eigen::Vector3d> Midpoint(const Eigen::Vector2d& left,
                                        const Eigen::Vector2d& right,
                                        const Rigid3d& right_from_left) {
  const auto m = TriangulateMidpoint(
      left.homogeneous().normalized(), right.homogeneous().normalized(), right_from_left.Inverse());
  if (!m) return std::nullopt;
  return m->point;
}

// Lindstrom's niter2: the smallest moves of both points (in the normalised planes) that make
// them satisfy x_r^T E x_l = 0.
void CorrectToEpipolar(const Eigen::Matrix3d& essential,
                       Eigen::Vector2d* left,
                       Eigen::Vector2d* right) {
  // In Lindstrom's notation x^T E x' = 0 with x the left point: E there is our E transposed.
  const Eigen::Matrix3d e = essential.transpose();
  const Eigen::Vector3d x = left->homogeneous();
  const Eigen::Vector3d xp = right->homogeneous();
  const Eigen::Matrix2d e2 = e.topLeftCorner<2, 2>();
  Eigen::Vector2d n = (e * xp).head<2>();
  Eigen::Vector2d np = (e.transpose() * x).head<2>();
  const double a = n.dot(e2 * np);
  const double b = 0.5 * (n.squaredNorm() + np.squaredNorm());
  const double c = x.dot(e * xp);
  const double d = std::sqrt(std::max(0.0, b * b - a * c));
  double lambda = c / (b + d);
  Eigen::Vector2d dx = lambda * n;
  Eigen::Vector2d dxp = lambda * np;
  n -= e2 * dxp;
  np -= e2.transpose() * dx;
  const double norms = n.squaredNorm() + np.squaredNorm();
  if (norms > 0) lambda *= 2 * d / norms;
  dx = lambda * n;
  dxp = lambda * np;
  *left -= dx;
  *right -= dxp;
}

}  // namespace

const char* Name(TriangulationMethod method) {
  switch (method) {
    case TriangulationMethod::kMidpoint:
      return "midpoint";
    case TriangulationMethod::kDlt:
      return "dlt";
    case TriangulationMethod::kIterativeDlt:
      return "iterative-dlt";
    case TriangulationMethod::kOptimal:
      return "optimal";
  }
  return "?";
}

TriangulationMethod ParseTriangulationMethod(const std::string& name) {
  for (TriangulationMethod m : {TriangulationMethod::kMidpoint,
                                TriangulationMethod::kDlt,
                                TriangulationMethod::kIterativeDlt,
                                TriangulationMethod::kOptimal}) {
    if (name == Name(m)) return m;
  }
  throw UsageError(
      fmt::format("triangulation '{}': expected midpoint, dlt, iterative-dlt or optimal", name));
}

std::optional<Eigen::Vector3d> Triangulate(TriangulationMethod method,
                                           const Eigen::Vector2d& left,
                                           const Eigen::Vector2d& right,
                                           const Rigid3d& right_from_left) {
  const Matrix34d p0 = Projection(Rigid3d());
  const Matrix34d p1 = Projection(right_from_left);
  switch (method) {
    case TriangulationMethod::kMidpoint:
      return Midpoint(left, right, right_from_left);
    case TriangulationMethod::kDlt:
      return InFront(SolveLinear(p0, p1, left, right, 1, 1), right_from_left);
    case TriangulationMethod::kIterativeDlt: {
      double w0 = 1, w1 = 1;
      Eigen::Vector4d h = SolveLinear(p0, p1, left, right, w0, w1);
      for (int iteration = 0; iteration < 10; ++iteration) {
        const double n0 = p0.row(2).dot(h), n1 = p1.row(2).dot(h);
        if (std::abs(n0 - w0) <= 1e-9 * std::abs(w0) && std::abs(n1 - w1) <= 1e-9 * std::abs(w1))
          break;
        w0 = n0;
        w1 = n1;
        if (std::abs(w0) < 1e-12 || std::abs(w1) < 1e-12) return std::nullopt;
        h = SolveLinear(p0, p1, left, right, w0, w1);
      }
      return InFront(h, right_from_left);
    }
    case TriangulationMethod::kOptimal: {
      Eigen::Vector2d l = left, r = right;
      CorrectToEpipolar(EssentialMatrix(right_from_left), &l, &r);
      return Midpoint(l, r, right_from_left);
    }
  }
  return std::nullopt;
}

}  // namespace stereotrack
