#pragma once
// The junctions of a generated town.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/map/odr_model.hpp"
#include "core/map/town_build_parts.hpp"
#include "core/map/town_spec.hpp"

namespace e2e::map {

// Adds junction `id` at `centre` to `document`, joining the street ends `arms`:
// - a connecting road with one driving lane for every movement from each arm to every other
//   (right, straight, left; no U-turn), its reference line running from one street's centre line
//   to the other's, so that the lane begins and ends exactly on the street lanes, heading included;
// - between each arm and the next one counterclockwise, a corner road carrying the shoulder, curb
//   and sidewalk around the junction;
// - a traffic light (CARLA's Signal_3Light_Post01, type 1000001) on each arm's road, on the right
//   sidewalk at the stop line, valid for the lane that enters the junction;
// - one controller per arm, so that the arms take turns (each arm its own phase, as in CARLA's
//   towns), listed in the junction with their order as the sequence.
void build_junction(const std::string& id, const Eigen::Vector2d& centre,
                    std::vector<JunctionArm> arms, const TownSpec& spec, IdSource& ids,
                    odr::Document& document);

}  // namespace e2e::map
