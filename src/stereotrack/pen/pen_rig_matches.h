#pragma once

// The pen's band edges as matches for RefineRig: points on the axis off the writing surface,
// where each image's pixels of an edge put it, and the known distances between them. A desk's
// own corners lie on one plane, which leaves a turn of the right camera and a move of the
// baseline alike (RefineRig refuses them); the band edges, 10-60 mm above the paper and at every
// depth the pen goes, tell them apart, and their known spacing gives the turn about the axis
// across the baseline (y for a side-by-side rig), which moves them in depth and hardly off
// their epipolar lines.

#include <vector>

#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/pen/pen_description.h"
#include "stereotrack/pen/pen_result.h"

namespace stereotrack {

// Appends the band edges that both images of `result` measured (PenResult::edge_px_by_view),
// found or not (a knocked rig makes the images disagree beyond what the tracker reports as
// found), their view the frame's index; and the distance along `pen` between each two of them
// next to each other.
void AppendPenRigMatches(const PenResult& result,
                         const PenDescription& pen,
                         std::vector<RigMatch>* matches,
                         std::vector<RigDistance>* distances);

}  // namespace stereotrack
