#pragma once

// A tracked image point between its samples, for the temporal calibrations: the value at time
// `t` by the cubic through the four samples around it (the two on each side; fewer where a
// side has only one), never extrapolated, never across a gap.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace stereotrack {

// One camera's samples of a tracked point: its frames' stamps, the raw rows it was seen in (for
// a rolling shutter's row times) and its ideal (undistorted) pixels, rising in time.
struct TrackSamples {
  std::vector<double> stamp_s;
  std::vector<double> row;
  std::vector<Eigen::Vector2d> ideal;
};

// The polynomial through the n samples (times[i], values[i]) at t (Lagrange's form; times
// distinct).
Eigen::Vector2d PolynomialAt(const double* times, const Eigen::Vector2d* values, int n, double t);

// `times` rising; nullopt outside [times.front(), times.back()) or where the two samples around
// `t`, or the outer ones, are more than `max_gap_s` apart (the outer ones are then left out).
std::optional<Eigen::Vector2d> InterpolateTrack(const std::vector<double>& times,
                                                const std::vector<Eigen::Vector2d>& values,
                                                double t,
                                                double max_gap_s);

}  // namespace stereotrack
