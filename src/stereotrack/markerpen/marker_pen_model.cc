#include "stereotrack/markerpen/marker_pen_model.h"

#include <set>

#include "stereotrack/util/error.h"

namespace stereotrack {

std::optional<int> MarkerPenModel::IndexOf(int id) const {
  for (size_t k = 0; k < ids.size(); ++k) {
    if (ids[k] == id) return static_cast<int>(k);
  }
  return std::nullopt;
}

void MarkerPenModel::Check(const std::string& source) const {
  THROW_CHECK(!ids.empty(), "{}: the pen carries no markers (marker_ids is empty)", source);
  THROW_CHECK(ids.size() == corners.size(),
              "{}: {} marker ids but {} rows of marker_corners_mm",
              source,
              ids.size(),
              corners.size());
  THROW_CHECK(marker_length_mm > 0, "{}: marker_length_mm must be positive", source);
  std::set<int> seen;
  for (int id : ids) {
    THROW_CHECK(id >= 0, "{}: marker id {} is negative", source, id);
    THROW_CHECK(seen.insert(id).second,
                "{}: marker id {} appears twice in marker_ids; each marker must be unique",
                source,
                id);
  }
}

}  // namespace stereotrack
