#include "stereotrack/pen/pen_rig_matches.h"

namespace stereotrack {

void AppendPenRigMatches(const PenResult& result,
                         const PenDescription& pen,
                         std::vector<RigMatch>* matches,
                         std::vector<RigDistance>* distances) {
  if (!result.measured_in_both) return;
  const std::array<double, 4> edges_mm = pen.Edges();
  for (size_t k = 0; k < result.edge_px_by_view.size(); ++k) {
    const PenEdgePixels& edge = result.edge_px_by_view[k];
    if (k > 0) {
      const int before = result.edge_px_by_view[k - 1].edge;
      distances->push_back({static_cast<int>(matches->size()) - 1,
                            static_cast<int>(matches->size()),
                            edges_mm[edge.edge] - edges_mm[before]});
    }
    matches->push_back(RigMatch{edge.left_px, edge.right_px, result.frame});
  }
}

}  // namespace stereotrack
