// A target, its Embree scene and a tracer, owned together in the order they depend on.
#pragma once

#include <memory>

#include "geometry/embree_scene.hpp"
#include "optimise_targets.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::optimise::test {

struct Rig {
  Rig(geometry::TargetMesh m, const physics::BeamConfig& b = beam())
      : materials(library()), mesh(std::move(m)) {
    scene = std::make_unique<geometry::EmbreeScene>(mesh);
    tracer = std::make_unique<trace::AblationTracer>(*scene, materials, b);
  }
  physics::MaterialLibrary materials;
  geometry::TargetMesh mesh;  // the scene keeps a reference: declared before it
  std::unique_ptr<geometry::EmbreeScene> scene;
  std::unique_ptr<trace::AblationTracer> tracer;

  double pulse_energy_J() const {
    return tracer->bundle().energy_fired_J() - tracer->bundle().energy_clipped_J();
  }
};

}  // namespace despin::optimise::test
