// Ladders fixed to a wall: where they stand on a round wall, and the
// solids that hold them (brackets from each rail to the wall, and the flat
// wall built behind a ladder fixed to a flat one).
#pragma once

#include <vector>

#include "scene.hpp"

namespace ladderflow::sim {

// Half the distance between the rails' outer faces: the rear edges nearest
// a curved wall behind the ladder.
double rail_outer_x(const LadderSpec& spec);

// Puts `ladder` on the inside of the vertical round wall (axis through
// cx, cy; radius r) on the bearing of its position from the axis, facing
// the axis, its rails' rear outer edges `standoff_m` from the wall. Returns
// false when the ladder does not fit (the wall is too tight, or the
// position is on the axis, so gives no bearing).
bool mount_on_round_wall(LadderPlacement& ladder, double cx, double cy, double r);

// The model y of the wall behind the ladder at model x (the wall is at
// negative y, behind the rails' rear faces at -rail_depth_m / 2).
double wall_model_y(const LadderPlacement& ladder, double model_x);

// Brackets (kind "bracket") and, on a flat wall, the wall (kind "wall"),
// in the floor frame; nothing for a free-standing ladder.
std::vector<SceneObject> mounting_solids(const LadderPlacement& ladder);

}  // namespace ladderflow::sim
