// A response model whose cells are empty grids on the run's 0.001° unit lattice (the default
// ResponseModelOptions), for tests of which cells and which lattice a source reads: it records
// every (k, j) it was asked to make.
#pragma once

#include <set>
#include <utility>
#include <vector>

#include "forecast/response_builder.hpp"
#include "forecast/roll_model.hpp"
#include "mission/runs/response_model.hpp"

namespace despin::testing {

struct EmptyCellModel {
  std::set<std::pair<int, int>> made;
  forecast::RollModel model(const std::vector<forecast::Lattice>& lattices) {
    const mission::ResponseModelOptions o;
    return forecast::RollModel(o.roll_step_rad, o.elevation_step_rad, {-80.0, 0.0, 0.0},
                               [this](int k, int j, double, double) {
                                 made.insert({k, j});
                                 return forecast::ResponseGrid({8, 1, 0.0, 0.0});
                               },
                               lattices);
  }
};

}  // namespace despin::testing
