#include "stereotrack/markerpen/markerpen_scene.h"

#include <cmath>
#include <memory>

#include "stereotrack/detect/aruco.h"
#include "stereotrack/sim/clutter.h"
#include "stereotrack/sim/textures.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
const Colour kPrintWhite(0.88f, 0.88f, 0.88f);
const Colour kShaft(0.12f, 0.12f, 0.14f);

// Unit axes of a marker on a face: u along the marker image's rows (right), v down its
// columns, so that u x v points into the body (a camera outside sees the marker unmirrored).
std::pair<Eigen::Vector3d, Eigen::Vector3d> MarkerAxes(const Polyhedron& body,
                                                       int face,
                                                       double angle_rad) {
  const Polyhedron::Face& f = body.faces[face];
  Eigen::Vector3d u = (body.vertices[f.vertex_ids[0]] - f.centre).normalized();
  u = Eigen::AngleAxisd(angle_rad, f.normal) * u;
  return {u, u.cross(f.normal)};
}

std::array<Eigen::Vector3d, 4> Square(const Eigen::Vector3d& centre,
                                      const Eigen::Vector3d& u,
                                      const Eigen::Vector3d& v,
                                      double side) {
  const double h = 0.5 * side;
  return {centre - h * u - h * v,
          centre + h * u - h * v,
          centre + h * u + h * v,
          centre - h * u + h * v};
}

}  // namespace

void MarkerPenSceneOptions::Check() const {
  THROW_CHECK(motion == "free" || motion == "pivot" || motion == "static",
              "marker pen scene: motion must be free, pivot or static, got '{}'",
              motion);
  THROW_CHECK(edge_mm > 0 && marker_length_mm > 0 && shaft_length_mm > 0,
              "marker pen scene: sizes must be positive");
  THROW_CHECK(
      distance_mm > 100, "marker pen scene: distance must be > 100 mm, got {}", distance_mm);
  THROW_CHECK(light > 0 && light <= 2, "marker pen scene: light must be 0..2, got {}", light);
  THROW_CHECK(palm_over_body_mm >= 0 && palm_over_body_mm <= 60,
              "marker pen scene: the palm over the body must be 0..60 mm, got {}",
              palm_over_body_mm);
  THROW_CHECK(palm_over_body_mm == 0 || hand,
              "marker pen scene: the palm over the body ({} mm) needs the hand (--hand)",
              palm_over_body_mm);
}

MarkerPenModel MarkerLayout::Model() const {
  MarkerPenModel model;
  model.dictionary = dictionary;
  model.marker_length_mm = marker_length_mm;
  model.ids = ids;
  model.corners = corners;
  model.tip_mm = tip_mm;
  return model;
}

Rigid3d SecondCameraLeftFromRight(double baseline_mm, double distance_mm) {
  return Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(-std::atan(baseline_mm / distance_mm),
                                                      Eigen::Vector3d::UnitY())),
                 Eigen::Vector3d(baseline_mm, 0, 0));
}

MarkerLayout NominalLayout(const Polyhedron& body, const MarkerPenSceneOptions& options) {
  MarkerLayout layout;
  layout.marker_length_mm = options.marker_length_mm;
  layout.shaft_face = 0;  // a pentagon
  for (int face = 0, id = 1; face < static_cast<int>(body.faces.size()); ++face) {
    if (face == layout.shaft_face) continue;
    const double half_diagonal = options.marker_length_mm / std::sqrt(2.0);
    THROW_CHECK(half_diagonal <= body.Inradius(face) + 1e-9,
                "marker pen: a {} mm marker does not fit on face {} (inscribed radius {:.2f} mm)",
                options.marker_length_mm,
                face,
                body.Inradius(face));
    const auto [u, v] = MarkerAxes(body, face, 0.0);
    layout.ids.push_back(id++);
    layout.faces.push_back(face);
    layout.corners.push_back(Square(body.faces[face].centre, u, v, options.marker_length_mm));
  }
  const Polyhedron::Face& shaft = body.faces[layout.shaft_face];
  layout.tip_mm = shaft.centre + options.shaft_length_mm * shaft.normal;
  return layout;
}

MarkerLayout GluedLayout(const MarkerLayout& nominal,
                         const Polyhedron& body,
                         const MarkerPenSceneOptions& options) {
  MarkerLayout glued = nominal;
  Random random(Random::Mix(options.seed, 77));
  for (size_t m = 0; m < glued.ids.size(); ++m) {
    const int face = glued.faces[m];
    const double angle = random.Uniform(-1, 1) * options.glue_angle_deg * kDegToRad;
    const auto [u0, v0] = MarkerAxes(body, face, 0.0);
    // One draw per statement, last coordinate first: the order gcc evaluated the arguments in,
    // so that a seed gives the scenes it gave before, whichever compiler builds this.
    const double along_v = random.Uniform(-1, 1);
    const double along_u = random.Uniform(-1, 1);
    const Eigen::Vector3d centre = body.faces[face].centre + along_u * options.glue_offset_mm * u0 +
                                   along_v * options.glue_offset_mm * v0;
    const auto [u, v] = MarkerAxes(body, face, angle);
    glued.corners[m] = Square(centre, u, v, options.marker_length_mm);
  }
  return glued;
}

MarkerPenScene::MarkerPenScene(const Camera& camera, const MarkerPenSceneOptions& options)
    : camera_(camera), options_(options), body_(TruncatedIcosahedron(options.edge_mm)) {
  options_.Check();
  nominal_ = NominalLayout(body_, options_);
  glued_ = GluedLayout(nominal_, body_, options_);
  // The palm cups the body's side next to the shaft (its ball overlaps the body's, as a palm
  // pressed on it would).
  hand_ = RandomHand(options_.seed, 0.5 * options_.shaft_diameter_mm);
  hand_.palm_centre_mm.z() -= options_.palm_over_body_mm;
  // The shaft points down and away from the camera, so most markers face it.
  const Eigen::Vector3d shaft_axis = body_.faces[glued_.shaft_face].normal;
  base_ = Rigid3d(
      Eigen::Quaterniond::FromTwoVectors(shaft_axis, Eigen::Vector3d(0, 0.75, 0.66).normalized()),
      Eigen::Vector3d(0, -40, options_.distance_mm));
  // Per face: the marker's bits in its own frame (uv origin at its top-left corner), or none.
  const ArucoDetector dictionary(glued_.dictionary);
  auto bits = std::make_shared<std::vector<cv::Mat>>(body_.faces.size());
  for (size_t m = 0; m < glued_.ids.size(); ++m) {
    (*bits)[glued_.faces[m]] = dictionary.MarkerBits(glued_.ids[m]);
  }
  const double length = glued_.marker_length_mm;
  const int shaft_face = glued_.shaft_face;
  faces_ = [bits, length, shaft_face](const LocalHit& hit) {
    if (hit.face == shaft_face) return kShaft;
    const cv::Mat& b = (*bits)[hit.face];
    if (b.empty() || hit.uv.x() < 0 || hit.uv.y() < 0 || hit.uv.x() >= length ||
        hit.uv.y() >= length) {
      return kPrintWhite;
    }
    const int col = static_cast<int>(hit.uv.x() / length * b.cols);
    const int row = static_cast<int>(hit.uv.y() / length * b.rows);
    return b.at<uchar>(row, col) ? kPrintWhite : Colour(0.04f, 0.04f, 0.04f);
  };
  wall_ = NoiseTexture(Colour(0.30f, 0.33f, 0.36f), 25.0, 0.3f, options_.seed);
}

Rigid3d MarkerPenScene::CamFromPen(double t) const {
  if (options_.motion == "static") return base_;
  if (options_.motion == "free") {
    const Eigen::Quaterniond turn(
        Eigen::AngleAxisd(0.5 * std::sin(0.8 * t), Eigen::Vector3d::UnitX()) *
        Eigen::AngleAxisd(0.6 * std::sin(0.6 * t + 1), Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(0.4 * std::sin(1.1 * t + 2), Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d shift(
        90 * std::sin(0.9 * t), 60 * std::sin(1.3 * t + 1), 100 * std::sin(0.7 * t + 2));
    return Rigid3d(turn * base_.rotation, base_.translation + shift);
  }
  // Pivot: the tip stays put while the pen circles about it.
  const Eigen::Vector3d tip = base_ * glued_.tip_mm;
  const Eigen::Quaterniond turn(
      Eigen::AngleAxisd(0.35 * std::sin(1.2 * t), Eigen::Vector3d::UnitX()) *
      Eigen::AngleAxisd(0.35 * std::cos(1.2 * t), Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond rotation = turn * base_.rotation;
  return Rigid3d(rotation, tip - rotation * glued_.tip_mm);
}

std::vector<double> MarkerPenScene::MarkerVisibility(double time_s) const {
  const Rigid3d cam_from_pen = CamFromPen(time_s);
  const Scene scene = SceneAt(time_s);
  const SceneView view(scene, Rigid3d());
  constexpr int kSamples = 5;
  std::vector<double> visible(glued_.ids.size(), 0);
  for (size_t m = 0; m < glued_.ids.size(); ++m) {
    const int face = glued_.faces[m];
    const Eigen::Vector3d centre = cam_from_pen * body_.faces[face].centre;
    const Eigen::Vector3d normal = cam_from_pen.rotation * body_.faces[face].normal;
    if (normal.dot(-centre.normalized()) <= std::cos(70 * kDegToRad)) continue;
    const auto& c = glued_.corners[m];
    int seen = 0;
    for (int i = 0; i < kSamples; ++i) {
      for (int j = 0; j < kSamples; ++j) {
        const Eigen::Vector3d point = cam_from_pen * (c[0] + (i + 0.5) / kSamples * (c[1] - c[0]) +
                                                      (j + 0.5) / kSamples * (c[3] - c[0]));
        double t = 0;
        // The body is the scene's first object.
        seen += view.FirstHit(point.normalized(), &t) == 0 && std::abs(t - point.norm()) < 0.5;
      }
    }
    visible[m] = static_cast<double>(seen) / (kSamples * kSamples);
  }
  return visible;
}

int MarkerPenScene::VisibleMarkers(const Rigid3d& cam_from_pen) const {
  int visible = 0;
  for (int face : glued_.faces) {
    const Eigen::Vector3d centre = cam_from_pen * body_.faces[face].centre;
    const Eigen::Vector3d normal = cam_from_pen.rotation * body_.faces[face].normal;
    visible += normal.dot(-centre.normalized()) > std::cos(70 * kDegToRad) ? 1 : 0;
  }
  return visible;
}

bool MarkerPenScene::InView(const Rigid3d& cam_from_pen) const {
  std::vector<Eigen::Vector3d> points = body_.vertices;
  points.push_back(glued_.tip_mm);
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d c = cam_from_pen * p;
    if (c.z() <= 10) return false;
    const Eigen::Vector2d px = camera_.Project(c);
    if (px.x() < 0 || px.y() < 0 || px.x() > camera_.width() - 1 || px.y() > camera_.height() - 1) {
      return false;
    }
  }
  return true;
}

Scene MarkerPenScene::SceneAt(double time_s) const {
  const Rigid3d cam_from_pen = CamFromPen(time_s);
  Scene scene;
  scene.lighting.ambient = static_cast<float>(0.35 * options_.light);
  scene.lighting.diffuse = static_cast<float>(0.65 * options_.light);
  scene.lighting.to_light = Eigen::Vector3d(-0.3, -0.6, -1.0).normalized();
  scene.background = Colour(0.2f, 0.2f, 0.2f) * static_cast<float>(options_.light);
  // The body: its faces carry the glued markers' frames as texture coordinates.
  ConvexPolyhedron shape;
  shape.bounding_radius_mm = body_.Circumradius();
  for (int face = 0; face < static_cast<int>(body_.faces.size()); ++face) {
    const Polyhedron::Face& f = body_.faces[face];
    ConvexPolyhedron::Face out{
        f.normal, f.offset, f.centre, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    const auto [u, v] = MarkerAxes(body_, face, 0.0);
    out.u_axis = u;
    out.v_axis = v;
    shape.faces.push_back(out);
  }
  for (size_t m = 0; m < glued_.ids.size(); ++m) {
    ConvexPolyhedron::Face& out = shape.faces[glued_.faces[m]];
    const auto& c = glued_.corners[m];
    out.origin = c[0];
    out.u_axis = (c[1] - c[0]).normalized();
    out.v_axis = (c[3] - c[0]).normalized();
  }
  scene.Add({"marker body", shape, cam_from_pen, faces_});
  // The shaft and its conical tip.
  const Polyhedron::Face& base = body_.faces[glued_.shaft_face];
  const Rigid3d pen_from_shaft(
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), base.normal),
      base.centre - 2.0 * base.normal);  // sunk into the face
  const double r = 0.5 * options_.shaft_diameter_mm;
  const double cone = 15;
  scene.Add({"shaft",
             Frustum{r, r, options_.shaft_length_mm + 2.0 - cone},
             cam_from_pen * pen_from_shaft,
             Uniform(kShaft)});
  scene.Add({"tip",
             Frustum{r, 0.2, cone},
             cam_from_pen * pen_from_shaft *
                 Rigid3d(Eigen::Quaterniond::Identity(),
                         Eigen::Vector3d(0, 0, options_.shaft_length_mm + 2.0 - cone)),
             Uniform(Colour(0.4f, 0.4f, 0.42f))});
  if (options_.hand) {
    // The grip slides 4-22 mm below the shaft face and turns about the shaft (once in 8 s), so
    // the palm comes round to every side of the body.
    const double slide_mm = 13 + 9 * std::sin(0.6 * time_s + 1.0);
    const double turn = 2 * M_PI * time_s / 8;
    AddHand(hand_,
            cam_from_pen * pen_from_shaft *
                Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ())),
                        Eigen::Vector3d(0, 0, 2.0 + slide_mm)),
            &scene);
  }
  ClutterOptions clutter;
  clutter.count = options_.clutter;
  clutter.seed = options_.seed;
  clutter.distractor_colours = {Colour(0.04f, 0.04f, 0.04f), kPrintWhite};
  AddClutter(clutter,
             Rigid3d(Eigen::Quaterniond::Identity(),
                     Eigen::Vector3d(-500, -350, options_.distance_mm + 350)),
             Eigen::Vector3d(1000, 700, 100),
             &scene);
  // A workbench wall behind.
  scene.Add({"wall",
             Rectangle{Eigen::Vector2d(4000, 4000)},
             Rigid3d(Eigen::Quaterniond::Identity(),
                     Eigen::Vector3d(-2000, -2000, options_.distance_mm + 500)),
             wall_});
  return scene;
}

}  // namespace stereotrack::sim
