#pragma once

// The `markerpen` scene: a pen whose back end is a truncated icosahedron (25 mm edges) with
// ArUco DICT_4X4_50 markers 1..31 on 31 faces and the shaft on the 32nd, seen by one 1920x1200
// camera. Each marker is glued slightly off its nominal place (so geometry calibration has
// something to find); the pen moves freely, pivots about its tip, or stays still.
//
// Pen frame: origin at the polyhedron's centre; the shaft leaves along shaft_axis.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "stereotrack/core/camera.h"
#include "stereotrack/core/rigid3.h"
#include "stereotrack/markerpen/marker_pen_model.h"
#include "stereotrack/sim/hand.h"
#include "stereotrack/sim/polyhedra.h"
#include "stereotrack/sim/scene.h"

namespace stereotrack::sim {

// Where the markers sit on the body: what markerpen.yaml holds.
struct MarkerLayout {
  std::string dictionary = "DICT_4X4_50";
  double marker_length_mm = 0;
  std::vector<int> ids;
  /// Per marker: the polyhedron face it sits on.
  std::vector<int> faces;
  /// Per marker: its corners in the pen frame, in the order OpenCV's detector reports them
  /// (top-left, top-right, bottom-right, bottom-left of the marker image).
  std::vector<std::array<Eigen::Vector3d, 4>> corners;
  /// The face that holds the shaft, and the tip in the pen frame.
  int shaft_face = 0;
  Eigen::Vector3d tip_mm = Eigen::Vector3d::Zero();

  // The layout as the tracker's model (markerpen.yaml's content).
  MarkerPenModel Model() const;
};

struct MarkerPenSceneOptions {
  double edge_mm = 25;
  /// Side of each marker (fits inside a pentagon's inscribed circle: 17.2 mm at 25 mm edges).
  double marker_length_mm = 22;
  /// From the shaft face to the tip, and the shaft's diameter.
  double shaft_length_mm = 120;
  double shaft_diameter_mm = 10;
  /// Glue errors: in-plane offset (uniform in +-mm per axis) and rotation (+-degrees).
  double glue_offset_mm = 0.3;
  double glue_angle_deg = 0.5;
  /// "free", "pivot" or "static".
  std::string motion = "free";
  /// Camera to pen centre (mm).
  double distance_mm = 600;
  /// Light level (1 = default, 0.4 = dim).
  double light = 1.0;
  /// Objects of random shape and colour (half black or white, like the markers) between the
  /// pen and the wall, clear of the pen wherever it moves.
  int clutter = 0;
  /// A hand holding the shaft just below the body (sim/hand.h, one per seed): its fingers
  /// round the shaft, the palm beside it covering part of the body, the forearm beyond; the
  /// grip slides along the shaft and turns about it over time.
  bool hand = false;
  /// With the hand: its palm this much further up the shaft over the body (mm, 0-60): a heavier
  /// occlusion (at 60 mm, seed 1: 1.15 markers partly hidden per frame against 0.10, 6.9 of
  /// 8.7 whole against 8.6; 0: the palm beside the shaft).
  double palm_over_body_mm = 0;
  uint64_t seed = 1;

  void Check() const;
};

// The nominal layout (markers centred on their faces) and the glued one (with the errors).
MarkerLayout NominalLayout(const Polyhedron& body, const MarkerPenSceneOptions& options);
MarkerLayout GluedLayout(const MarkerLayout& nominal,
                         const Polyhedron& body,
                         const MarkerPenSceneOptions& options);

// Where a second camera of the scene sits (`simulate markerpen --stereo-baseline-mm`,
// `bench markerpen --rig`): `baseline_mm` to the first camera's right, turned in to look at the
// pen's centre `distance_mm` ahead. Returns left_from_right.
Rigid3d SecondCameraLeftFromRight(double baseline_mm, double distance_mm);

class MarkerPenScene {
 public:
  MarkerPenScene(const Camera& camera, const MarkerPenSceneOptions& options);

  const MarkerLayout& nominal() const { return nominal_; }
  const MarkerLayout& glued() const { return glued_; }
  const Polyhedron& body() const { return body_; }
  // The pen's pose at time t.
  Rigid3d CamFromPen(double time_s) const;
  // Markers facing the camera closer than 70 degrees.
  int VisibleMarkers(const Rigid3d& cam_from_pen) const;
  // True if the whole body and the tip are inside the image.
  bool InView(const Rigid3d& cam_from_pen) const;
  Scene SceneAt(double time_s) const;
  // Per marker (the layout's order) at time t: the share of it the camera sees, from 5 x 5
  // points over its square (0 where it faces away or more than 70 degrees off the line of
  // sight; a hand or the shaft in front lowers it).
  std::vector<double> MarkerVisibility(double time_s) const;

 private:
  Camera camera_;
  MarkerPenSceneOptions options_;
  Polyhedron body_;
  MarkerLayout nominal_;
  MarkerLayout glued_;
  Rigid3d base_;
  Texture faces_;
  Texture wall_;
  HandOptions hand_;
};

}  // namespace stereotrack::sim
