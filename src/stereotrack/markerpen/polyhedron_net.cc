#include "stereotrack/markerpen/polyhedron_net.h"

#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <queue>

namespace stereotrack::sim {

using Placement = PolyhedronNet::Placement;

Placement FlattenFace(const Polyhedron& body, int face) {
  const Polyhedron::Face& f = body.faces[face];
  const Eigen::Vector3d a = body.vertices[f.vertex_ids[0]];
  const Eigen::Vector3d u = (body.vertices[f.vertex_ids[1]] - a).normalized();
  const Eigen::Vector3d v = u.cross(f.normal);
  Placement p;
  p.linear.row(0) = u.transpose();
  p.linear.row(1) = v.transpose();
  p.offset = -p.linear * a;
  return p;
}

Placement AttachFace(const Placement& p,
                     const Placement& target,
                     const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b) {
  const Eigen::Vector2d from_a = p.Map(a), from_b = p.Map(b);
  const Eigen::Vector2d to_a = target.Map(a), to_b = target.Map(b);
  const double angle = std::atan2((to_b - to_a).y(), (to_b - to_a).x()) -
                       std::atan2((from_b - from_a).y(), (from_b - from_a).x());
  const Eigen::Matrix2d r = Eigen::Rotation2Dd(angle).toRotationMatrix();
  Placement q;
  q.linear = r * p.linear;
  q.offset = r * (p.offset - from_a) + to_a;
  return q;
}

std::vector<Eigen::Vector2d> FaceOutline(const Polyhedron& body, int face, const Placement& p) {
  std::vector<Eigen::Vector2d> outline;
  for (int v : body.faces[face].vertex_ids) outline.push_back(p.Map(body.vertices[v]));
  return outline;
}

bool ConvexPolygonsOverlap(const std::vector<Eigen::Vector2d>& a,
                           const std::vector<Eigen::Vector2d>& b) {
  // Shrunk a little towards their centres, so faces that merely share an edge do not count.
  auto shrunk = [](const std::vector<Eigen::Vector2d>& polygon) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : polygon) c += p / static_cast<double>(polygon.size());
    std::vector<cv::Point2f> out;
    for (const Eigen::Vector2d& p : polygon) {
      const Eigen::Vector2d s = c + 0.98 * (p - c);
      out.emplace_back(static_cast<float>(s.x()), static_cast<float>(s.y()));
    }
    return out;
  };
  std::vector<cv::Point2f> meet;
  return cv::intersectConvexConvex(shrunk(a), shrunk(b), meet, true) > 1e-3;
}

std::map<std::pair<int, int>, std::vector<int>> FacesByEdge(const Polyhedron& body) {
  std::map<std::pair<int, int>, std::vector<int>> edge_faces;
  for (size_t f = 0; f < body.faces.size(); ++f) {
    const std::vector<int>& ids = body.faces[f].vertex_ids;
    for (size_t k = 0; k < ids.size(); ++k) {
      const int a = ids[k], b = ids[(k + 1) % ids.size()];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
    }
  }
  return edge_faces;
}

namespace {

// Breadth-first unfolding from `root`; empty if two faces overlap.
std::vector<Placement> UnfoldFrom(const Polyhedron& body, int root) {
  const int n = static_cast<int>(body.faces.size());
  std::map<std::pair<int, int>, std::vector<int>> edge_faces = FacesByEdge(body);
  std::vector<Placement> placed(n);
  std::vector<char> done(n, 0);
  std::queue<int> queue;
  placed[root] = FlattenFace(body, root);
  done[root] = 1;
  queue.push(root);
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop();
    const std::vector<int>& ids = body.faces[f].vertex_ids;
    for (size_t k = 0; k < ids.size(); ++k) {
      const int a = ids[k], b = ids[(k + 1) % ids.size()];
      for (int g : edge_faces[{std::min(a, b), std::max(a, b)}]) {
        if (done[g]) continue;
        placed[g] = AttachFace(FlattenFace(body, g), placed[f], body.vertices[a], body.vertices[b]);
        done[g] = 1;
        queue.push(g);
      }
    }
  }
  std::vector<std::vector<Eigen::Vector2d>> outlines;
  for (int f = 0; f < n; ++f) outlines.push_back(FaceOutline(body, f, placed[f]));
  for (int f = 0; f < n; ++f) {
    for (int g = f + 1; g < n; ++g) {
      if (ConvexPolygonsOverlap(outlines[f], outlines[g])) return {};
    }
  }
  return placed;
}

}  // namespace

PolyhedronNet UnfoldPolyhedron(const Polyhedron& body, double margin_mm) {
  PolyhedronNet net;
  const int n = static_cast<int>(body.faces.size());
  for (int root = 0; root < n && net.faces.empty(); ++root) {
    net.faces = UnfoldFrom(body, root);
    net.joined = !net.faces.empty();
  }
  if (net.faces.empty()) {
    // Apart on a grid, each face flat on its own.
    const int cols = static_cast<int>(std::ceil(std::sqrt(n)));
    const double cell = 2 * body.edge_mm * 1.2 + margin_mm;
    for (int f = 0; f < n; ++f) {
      Placement p = FlattenFace(body, f);
      const Eigen::Vector2d centre = p.Map(body.faces[f].centre);
      p.offset += Eigen::Vector2d((f % cols + 0.5) * cell, (f / cols + 0.5) * cell) - centre;
      net.faces.push_back(p);
    }
  }
  Eigen::Vector2d low = Eigen::Vector2d::Constant(INFINITY), high = -low;
  for (int f = 0; f < n; ++f) {
    for (const Eigen::Vector2d& p : FaceOutline(body, f, net.faces[f])) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  const Eigen::Vector2d shift = Eigen::Vector2d::Constant(margin_mm) - low;
  for (Placement& p : net.faces) p.offset += shift;
  for (int f = 0; f < n; ++f) net.outlines.push_back(FaceOutline(body, f, net.faces[f]));
  net.size = high - low + Eigen::Vector2d::Constant(2 * margin_mm);
  return net;
}

}  // namespace stereotrack::sim
