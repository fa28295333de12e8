// What a scan shows of its ladder, from its truth file (docs/simulation.md),
// for eval's breakdowns: how far, from which side, and with what noise.
#pragma once

#include <nlohmann/json.hpp>

namespace ladderflow::cli {

// {distance_m, view_angle_deg, noise_m} of a truth file's first ladder:
// - distance_m: along the floor from below the sensor to the ladder's
//   foot (the truth's ladders[0].distance_m; computed from T_sensor_model
//   in the level frame for a truth file without it);
// - view_angle_deg: between the ladder's face normal (model y) and the
//   line of sight to its middle (half its model height up the rails), both
//   horizontal, folded to 0..90 (0: the face or its back toward the
//   sensor, 90: edge on), as scripts/results_breakdown.py takes it;
// - noise_m: the sensor's range noise, sensor.noise_sigma_m (a standard
//   deviation), given whether there is a ladder or not.
// A key is left out when the truth cannot give it: distance_m and
// view_angle_deg without a ladder (or without a readable pose), noise_m
// when the sensor does not record it. Never throws on a truth's content.
nlohmann::json scene_facts(const nlohmann::json& truth);

}  // namespace ladderflow::cli
