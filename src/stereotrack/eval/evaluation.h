#pragma once

// Scores a pipeline's trajectory CSV against a simulated scene's truth.csv (same column names,
// DESIGN.md): rows matched by frame; 3D position error, angle errors for every *_deg column
// both files have, rotation error where both carry a quaternion (qw qx qy qz), tip error
// where both carry tip_x_mm.. (the marker pen), and detection
// rate and false detections from the `found` columns; precision and recall of event columns
// (pen_down). Empty cells in the estimate (a value it could not give) are left out.

#include <map>
#include <string>
#include <vector>

#include "stereotrack/io/csv.h"

namespace stereotrack {

// Summary statistics of one error (mm or degrees).
struct ErrorStats {
  int count = 0;
  double rms = 0;
  double median = 0;
  double p95 = 0;
  double max = 0;
};

// Statistics of `errors` (empty: all zero, count 0).
ErrorStats Summarise(std::vector<double> errors);

constexpr double kMaxAzimuthAltitudeDeg = 85.0;

// Agreement of a 0/1 event column (pen_down) over the frames both files have, the truth's
// value as reference.
struct BinaryStats {
  int true_positives = 0;
  int false_positives = 0;
  int false_negatives = 0;
  int true_negatives = 0;

  double Precision() const {
    return true_positives + false_positives
               ? double(true_positives) / (true_positives + false_positives)
               : 0.0;
  }
  double Recall() const {
    return true_positives + false_negatives
               ? double(true_positives) / (true_positives + false_negatives)
               : 0.0;
  }
  double F1() const {
    const double p = Precision(), r = Recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
  }
};

struct Evaluation {
  /// Truth rows with found = 1 (all rows where the truth has no found column).
  int truth_frames = 0;
  /// Of those, the frames the estimate found.
  int detected = 0;
  /// Estimate rows with found = 1 whose truth row is missing or says found = 0.
  int false_detections = 0;
  /// 3D distance between estimate and truth over detected frames (mm); count 0 if the files
  /// have no x_mm,y_mm,z_mm.
  ErrorStats position_mm;
  /// Per *_deg column: absolute difference wrapped to [0, 180]. azimuth_deg leaves out frames
  /// whose true altitude_deg is above kMaxAzimuthAltitudeDeg (a nearly upright pen has no
  /// defined azimuth: at 89 degrees, a 0.1 degree tilt of the axis turns it by 6).
  std::map<std::string, ErrorStats> angles_deg;
  int azimuth_frames_upright = 0;
  /// Where both files have altitude_deg and azimuth_deg: the angle between the two axes they
  /// describe (degrees), defined at every altitude.
  ErrorStats axis_deg;
  /// Per 0/1 event column both files have (pen_down), over truth frames with found = 1
  /// (a frame the estimate missed counts as 0 there).
  std::map<std::string, BinaryStats> events;
  /// Angle of the rotation between estimate and truth quaternions (degrees).
  ErrorStats rotation_deg;
  /// Distance between the tips (tip_x_mm, tip_y_mm, tip_z_mm: the marker pen) where both
  /// files have them (mm).
  ErrorStats tip_mm;
  /// Per detected frame, for plots: frame, time, truth and estimate positions.
  struct Match {
    int frame;
    double time_s;
    double truth[3];
    double estimate[3];
  };
  std::vector<Match> matches;
  /// Per pen-down stroke of the truth (where both files have positions and pen_down): its
  /// length and that of the estimate's stroke that shares most frames with it, each the extent
  /// of the stroke's points along their principal direction (the ruler test's straight lines).
  struct StrokeLength {
    int first_frame;
    int last_frame;
    double truth_mm;
    /// NaN when the estimate has no stroke over these frames.
    double estimate_mm;
  };
  std::vector<StrokeLength> strokes;

  /// Detected frames whose 3D position is more than 1 mm off: a wrong measurement reported as
  /// found, which a user cannot tell from a right one.
  int position_over_1mm = 0;
  /// Where the truth says how many of the pen's four band edges each camera saw past a hand
  /// (edges_visible_left, edges_visible_right): the truth frames (found = 1) of each class and
  /// how many of them the estimate found. Classes: "4 in each view", "2+ in each view",
  /// "<2 in a view" (the first lies within the second).
  struct VisibilityClass {
    std::string name;
    /// The fewer of the two cameras' visible edges lies in fewest..most.
    int fewest = 0;
    int most = 4;
    int frames = 0;
    int detected = 0;
  };
  std::vector<VisibilityClass> visibility;

  double DetectionRate() const { return truth_frames ? double(detected) / truth_frames : 0.0; }
};

// Throws Error if either file lacks a frame column, a cell is not a number, the two are of
// different kinds (a ball track against a pen trace), or the estimate has none of the truth's
// measures (positions, orientations, tips).
Evaluation Evaluate(const CsvTable& truth, const CsvTable& estimate);

}  // namespace stereotrack
