#include "stereotrack/ball/ball_scene.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "stereotrack/sim/clutter.h"
#include "stereotrack/sim/textures.h"
#include "stereotrack/util/error.h"
#include "stereotrack/util/random.h"

namespace stereotrack::sim {
namespace {

constexpr double kGravity = 9810.0;  // mm/s^2
constexpr double kAirDensity = 1.2;  // kg/m^3
// The white paper round a board lying on the grass (mm), and its print's resolution (px/mm: a
// board of 100 mm squares needs no finer).
constexpr double kGroundBoardMarginMm = 40;
constexpr double kGroundBoardPxPerMm = 2;
constexpr double kStep = 0.0005;  // s

// Acceleration with gravity, quadratic drag and the Magnus lift, a = g - k |v| v + m x v (k in
// 1/mm; m = c omega, zero without lift).
Eigen::Vector3d Acceleration(const Eigen::Vector3d& velocity,
                             double k,
                             const Eigen::Vector3d& magnus) {
  return Eigen::Vector3d(0, 0, -kGravity) - k * velocity.norm() * velocity + magnus.cross(velocity);
}

// The 12 directions of a football's pentagons (an icosahedron's vertices).
std::array<Eigen::Vector3d, 12> PentagonDirections() {
  const double phi = 0.5 * (1 + std::sqrt(5.0));
  std::array<Eigen::Vector3d, 12> d;
  int i = 0;
  for (double a : {-1.0, 1.0}) {
    for (double b : {-phi, phi}) {
      d[i++] = Eigen::Vector3d(0, a, b).normalized();
      d[i++] = Eigen::Vector3d(a, b, 0).normalized();
      d[i++] = Eigen::Vector3d(b, 0, a).normalized();
    }
  }
  return d;
}

}  // namespace

double MagnusCoefficient(const BallSceneOptions& options) {
  const double radius_m = 0.5 * options.ball_diameter_mm / 1000;
  return 0.5 * kAirDensity * M_PI * radius_m * radius_m * radius_m / options.ball_mass_kg;
}

void BallSceneOptions::Check() const {
  if (!ground_board.empty()) ParseBoardSpec(ground_board);
  THROW_CHECK(shots >= 1, "ball scene: shots must be >= 1, got {}", shots);
  THROW_CHECK(min_speed_m_s > 0 && max_speed_m_s >= min_speed_m_s,
              "ball scene: speeds must satisfy 0 < min <= max");
  THROW_CHECK(min_distance_mm > 1000 && max_distance_mm >= min_distance_mm,
              "ball scene: kick distances must satisfy 1000 < min <= max mm");
  THROW_CHECK(rest_s >= 0 && gap_s >= 0, "ball scene: rest and gap times must be >= 0 s");
  THROW_CHECK(ball_diameter_mm > 0 && ball_mass_kg > 0 && drag_coefficient >= 0,
              "ball scene: the ball needs a positive size and mass");
  THROW_CHECK(max_spin_rad_s >= 0 && max_spin_rad_s <= 200,
              "ball scene: the largest spin must be 0..200 rad/s, got {}",
              max_spin_rad_s);
}

BallScene::BallScene(const BallSceneOptions& options, const StereoRig& rig)
    : options_(options), rig_(rig) {
  options_.Check();
  // The left camera: looking into the field (+x), pitched down, image right = goal -y.
  const double pitch = options_.rig_pitch_deg * M_PI / 180;
  const Eigen::Vector3d z_cam(std::cos(pitch), 0, -std::sin(pitch));
  const Eigen::Vector3d x_cam(0, -1, 0);
  Eigen::Matrix3d goal_from_cam;
  goal_from_cam << x_cam, z_cam.cross(x_cam), z_cam;
  goal_from_rig_ =
      Rigid3d(goal_from_cam, options_.rig_position_mm - 0.5 * rig_.BaselineMm() * x_cam);

  const double radius = 0.5 * options_.ball_diameter_mm;
  const double area_m2 = M_PI * std::pow(radius / 1000, 2);
  const double k = 0.5 * kAirDensity * options_.drag_coefficient * area_m2 / options_.ball_mass_kg /
                   1000.0;  // per mm
  Random random(options_.seed);
  double start = 0;
  for (int s = 0; s < options_.shots; ++s) {
    Shot shot;
    shot.kick_time_s = start + options_.rest_s;
    // One draw per statement, last coordinate first: the order gcc evaluated the arguments in,
    // so that a seed gives the scenes it gave before, whichever compiler builds this.
    const double spot_y = random.Uniform(-3000, 3000);
    const double spot_x = random.Uniform(options_.min_distance_mm, options_.max_distance_mm);
    shot.spot = Eigen::Vector3d(spot_x, spot_y, radius);
    const double target_z = random.Uniform(200, 1.15 * options_.goal_height_mm);
    const double target_y = random.Uniform(-0.6, 0.6) * options_.goal_width_mm;
    const Eigen::Vector3d target(0, target_y, target_z);
    const double speed = 1000 * random.Uniform(options_.min_speed_m_s, options_.max_speed_m_s);
    const double spin_z = random.Uniform(-1, 1);
    const double spin_y = random.Uniform(-1, 1);
    const double spin_x = random.Uniform(-1, 1);
    shot.spin_axis = Eigen::Vector3d(spin_x, spin_y, spin_z).normalized();
    shot.spin_rad_s = random.Uniform(0, 1) * options_.max_spin_rad_s;
    const Eigen::Vector3d magnus =
        options_.magnus
            ? Eigen::Vector3d(MagnusCoefficient(options_) * shot.spin_rad_s * shot.spin_axis)
            : Eigen::Vector3d::Zero();
    // Aim: choose the launch elevation so that the flight with drag crosses at the target
    // height (secant on the elevation, from the drag-free aim).
    const Eigen::Vector3d horizontal(target.x() - shot.spot.x(), target.y() - shot.spot.y(), 0);
    const Eigen::Vector3d heading = horizontal.normalized();
    auto fly = [&](double elevation, Shot* out) {
      out->times.clear();
      out->positions.clear();
      out->velocities.clear();
      Eigen::Vector3d p = shot.spot;
      Eigen::Vector3d v =
          speed * (std::cos(elevation) * heading + std::sin(elevation) * Eigen::Vector3d::UnitZ());
      double t = 0;
      bool crossed = false;
      while (t < 3.0 && p.x() > -1000) {
        out->times.push_back(t);
        out->positions.push_back(p);
        out->velocities.push_back(v);
        // RK4 on (p, v).
        const Eigen::Vector3d a1 = Acceleration(v, k, magnus);
        const Eigen::Vector3d v2 = v + 0.5 * kStep * a1;
        const Eigen::Vector3d a2 = Acceleration(v2, k, magnus);
        const Eigen::Vector3d v3 = v + 0.5 * kStep * a2;
        const Eigen::Vector3d a3 = Acceleration(v3, k, magnus);
        const Eigen::Vector3d v4 = v + kStep * a3;
        const Eigen::Vector3d a4 = Acceleration(v4, k, magnus);
        const Eigen::Vector3d p_next = p + kStep / 6 * (v + 2 * v2 + 2 * v3 + v4);
        Eigen::Vector3d v_next = v + kStep / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        if (!crossed && p.x() > 0 && p_next.x() <= 0) {
          const double w = p.x() / (p.x() - p_next.x());
          out->cross = p + w * (p_next - p);
          out->cross_time_s = t + w * kStep;
          crossed = true;
        }
        p = p_next;
        if (p.z() < radius && v_next.z() < 0) {  // on the grass: a bounce, or rolling
          p.z() = radius;
          if (v_next.z() > -kBallRollingSpeed) {
            v_next.z() = 0;
          } else {
            v_next.z() = -kBallRestitution * v_next.z();
            v_next.x() *= kBallBounceFriction;
            v_next.y() *= kBallBounceFriction;
          }
        }
        v = v_next;
        t += kStep;
      }
      return crossed;
    };
    double low = 0.0;
    double high = 0.6;              // radians
    for (int i = 0; i < 40; ++i) {  // bisection on the crossing height
      const double mid = 0.5 * (low + high);
      Shot trial = shot;
      const bool crossed = fly(mid, &trial);
      if (crossed && trial.cross.z() > target.z()) {
        high = mid;
      } else {
        low = mid;
      }
    }
    THROW_CHECK(fly(0.5 * (low + high), &shot), "ball scene: shot {} never reaches the goal", s);
    shot.end_time_s =
        shot.kick_time_s + std::min(shot.times.back(), shot.cross_time_s + options_.gap_s);
    start = shot.end_time_s;
    shots_.push_back(std::move(shot));
  }
  grass_ = NoiseTexture(Colour(0.14f, 0.42f, 0.18f), 400.0, 0.25f, options_.seed + 3);
  if (!options_.ground_board.empty()) {
    ground_board_spec_ = ParseBoardSpec(options_.ground_board);
    ground_board_ = BoardTexture(ground_board_spec_, kGroundBoardMarginMm, kGroundBoardPxPerMm);
  }
  stand_ = NoiseTexture(Colour(0.35f, 0.30f, 0.28f), 900.0, 0.35f, options_.seed + 4);
  const auto pentagons = PentagonDirections();
  const double cos_patch = std::cos(21.0 * M_PI / 180);
  ball_ = [pentagons, cos_patch](const LocalHit& hit) {
    for (const Eigen::Vector3d& d : pentagons) {
      if (hit.normal.dot(d) > cos_patch) return Colour(0.05f, 0.05f, 0.05f);
    }
    return Colour(0.85f, 0.85f, 0.85f);
  };
}

BallState BallScene::StateAt(double time_s) const {
  BallState state;
  for (size_t s = 0; s < shots_.size(); ++s) {
    const Shot& shot = shots_[s];
    const double start = s == 0 ? 0.0 : shots_[s - 1].end_time_s;
    if (time_s < start || time_s >= shot.end_time_s) continue;
    state.shot = static_cast<int>(s);
    if (time_s < shot.kick_time_s) {
      state.position = shot.spot;
      state.velocity = Eigen::Vector3d::Zero();
      return state;
    }
    const double t = time_s - shot.kick_time_s;
    const size_t i = std::min(static_cast<size_t>(t / kStep), shot.times.size() - 2);
    // Cubic Hermite between the samples, with their velocities.
    const double h = shot.times[i + 1] - shot.times[i];
    const double u = std::clamp((t - shot.times[i]) / h, 0.0, 1.0);
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
    const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    state.position = h00 * shot.positions[i] + h10 * h * shot.velocities[i] +
                     h01 * shot.positions[i + 1] + h11 * h * shot.velocities[i + 1];
    state.velocity = (1 - u) * shot.velocities[i] + u * shot.velocities[i + 1];
    state.in_flight = state.position.x() > 0;
    state.spin_rotation =
        Eigen::Quaterniond(Eigen::AngleAxisd(shot.spin_rad_s * t, shot.spin_axis));
    return state;
  }
  return state;
}

bool BallScene::BallInView(const BallState& state) const {
  if (state.shot < 0) return false;
  const Eigen::Vector3d centre = goal_from_rig_.Inverse() * state.position;
  const double r = 0.5 * options_.ball_diameter_mm;
  for (int side = 0; side < 2; ++side) {
    const Camera& camera = side == 0 ? rig_.left() : rig_.right();
    const Eigen::Vector3d c = side == 0 ? centre : rig_.right_from_left() * centre;
    for (const Eigen::Vector3d& offset : {Eigen::Vector3d(r, 0, 0),
                                          Eigen::Vector3d(-r, 0, 0),
                                          Eigen::Vector3d(0, r, 0),
                                          Eigen::Vector3d(0, -r, 0)}) {
      const Eigen::Vector3d p = c + offset;
      if (p.z() <= r) return false;
      const Eigen::Vector2d px = camera.Project(p);
      if (px.x() < 0 || px.y() < 0 || px.x() > camera.width() - 1 || px.y() > camera.height() - 1) {
        return false;
      }
    }
  }
  return true;
}

bool BallScene::BallHidden(double time_s) const {
  const BallState state = StateAt(time_s);
  if (state.shot < 0) return false;
  const Scene scene = SceneAt(time_s);
  const Eigen::Vector3d centre = goal_from_rig_.Inverse() * state.position;
  const double r = 0.5 * options_.ball_diameter_mm;
  for (int side = 0; side < 2; ++side) {
    const Rigid3d world_from_camera = side == 0 ? Rigid3d() : rig_.left_from_right();
    const SceneView view(scene, world_from_camera);
    const Eigen::Vector3d c = world_from_camera.Inverse() * centre;
    int blocked = 0;
    for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0, 0, 0),
                                          Eigen::Vector3d(0.7 * r, 0, 0),
                                          Eigen::Vector3d(-0.7 * r, 0, 0),
                                          Eigen::Vector3d(0, 0.7 * r, 0),
                                          Eigen::Vector3d(0, -0.7 * r, 0)}) {
      const Eigen::Vector3d ray = (c + offset).normalized();
      // Where the ray enters the ball, and what it meets first.
      const double along = ray.dot(c);
      const double discriminant = along * along - (c.squaredNorm() - r * r);
      if (discriminant < 0) continue;
      const double entry = along - std::sqrt(discriminant);
      double t = 0;
      if (view.FirstHit(ray, &t) >= 0 && t < entry - 1.0) ++blocked;
    }
    if (blocked > 1) return true;
  }
  return false;
}

Scene BallScene::SceneAt(double time_s) const {
  const Rigid3d rig_from_goal = goal_from_rig_.Inverse();
  Scene scene;
  scene.background = Colour(0.75f, 0.6f, 0.5f);  // sky
  scene.lighting.to_light = rig_from_goal.rotation * Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  scene.Add({"grass",
             Rectangle{Eigen::Vector2d(50000, 60000)},
             rig_from_goal * Rigid3d(identity, Eigen::Vector3d(-8000, -30000, 0)),
             grass_});
  if (!options_.ground_board.empty()) {
    // Board x along goal +y, board y along goal +x, board z down (into the ground); the sheet
    // 1 mm above the grass.
    const cv::Size2d pattern = ground_board_spec_.SizeMm();
    const cv::Point2d origin = ground_board_spec_.OriginInPatternMm();
    Eigen::Matrix3d rotation;
    rotation << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    const Rigid3d goal_from_board(rotation,
                                  options_.ground_board_origin_mm + Eigen::Vector3d(0, 0, 1));
    const Rigid3d board_from_sheet(
        identity,
        Eigen::Vector3d(-origin.x - kGroundBoardMarginMm, -origin.y - kGroundBoardMarginMm, 0));
    scene.Add({"ground board",
               Rectangle{Eigen::Vector2d(pattern.width + 2 * kGroundBoardMarginMm,
                                         pattern.height + 2 * kGroundBoardMarginMm)},
               rig_from_goal * goal_from_board * board_from_sheet,
               ground_board_});
  }
  // The stand behind the field, a vertical plane at x = 40 m.
  const Eigen::Quaterniond upright(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()));
  scene.Add({"stand",
             Rectangle{Eigen::Vector2d(12000, 80000)},
             rig_from_goal * Rigid3d(upright, Eigen::Vector3d(40000, -40000, 0)),
             stand_});
  // Posts and crossbar (white, 12 cm thick).
  const double post_r = 60;
  const Colour white(0.9f, 0.9f, 0.9f);
  for (double side : {-1.0, 1.0}) {
    scene.Add({"post",
               Frustum{post_r, post_r, options_.goal_height_mm + 2 * post_r},
               rig_from_goal *
                   Rigid3d(identity,
                           Eigen::Vector3d(0, side * (0.5 * options_.goal_width_mm + post_r), 0)),
               Uniform(white)});
  }
  const Eigen::Quaterniond along_y(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
  scene.Add({"crossbar",
             Frustum{post_r, post_r, options_.goal_width_mm + 4 * post_r},
             rig_from_goal * Rigid3d(along_y,
                                     Eigen::Vector3d(0,
                                                     -0.5 * options_.goal_width_mm - 2 * post_r,
                                                     options_.goal_height_mm + post_r)),
             Uniform(white)});
  ClutterOptions clutter;
  clutter.count = options_.clutter;
  clutter.seed = options_.seed;
  clutter.min_size_mm = 200;
  clutter.max_size_mm = 900;
  clutter.distractor_colours = {Colour(0.85f, 0.85f, 0.85f)};
  AddClutter(clutter,
             rig_from_goal * Rigid3d(identity, Eigen::Vector3d(16000, -15000, 0)),
             Eigen::Vector3d(20000, 30000, 2000),
             &scene);
  if (options_.second_ball) {
    scene.Add({"second ball",
               Sphere{0.5 * options_.ball_diameter_mm},
               rig_from_goal *
                   Rigid3d(identity, Eigen::Vector3d(4500, -1800, 0.5 * options_.ball_diameter_mm)),
               ball_});
  }
  if (options_.walker) {
    // 1.8 m tall, walking across at 1.4 m/s, 14 m out.
    const double y = 8000 - std::fmod(1400 * time_s, 16000);
    const Colour shirt(0.55f, 0.2f, 0.15f);
    scene.Add({"walker body",
               Frustum{220, 180, 1500},
               rig_from_goal * Rigid3d(identity, Eigen::Vector3d(14000, y, 0)),
               Uniform(shirt)});
    scene.Add({"walker head",
               Sphere{110},
               rig_from_goal * Rigid3d(identity, Eigen::Vector3d(14000, y, 1650)),
               Uniform(Colour(0.45f, 0.55f, 0.75f))});
  }
  const BallState state = StateAt(time_s);
  if (state.shot >= 0) {
    scene.Add({"ball",
               Sphere{0.5 * options_.ball_diameter_mm},
               rig_from_goal * Rigid3d(state.spin_rotation, state.position),
               ball_});
  }
  return scene;
}

}  // namespace stereotrack::sim
