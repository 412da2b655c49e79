// The target as the cores see it, built once from a loaded scenario: the mesh in B (origin at
// the centre of mass), its inertia, the Embree scene and the tracer. Owned in one place so the
// in-process run, `despin pulse` and the services build it identically.
#pragma once

#include <memory>
#include <optional>

#include "geometry/embree_scene.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/target_mesh.hpp"
#include "scenario/scenario_loader.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::mission {

class TargetModel {
 public:
  // Keeps a reference to `scn` (its material library): scn must outlive the model.
  explicit TargetModel(const scenario::LoadedScenario& scn, trace::TracerConfig tracer_cfg = {});

  const geometry::TargetMesh& mesh() const { return mesh_; }
  const Mat3& inertia_B_kgm2() const { return inertia_B_kgm2_; }
  const geometry::EmbreeScene& scene() const { return *scene_; }
  const trace::AblationTracer& tracer() const { return *tracer_; }
  // Mass properties of the mesh at the scenario mass, when the mesh is closed.
  const std::optional<geometry::MassProperties>& mesh_mass_properties() const { return mesh_mp_; }

 private:
  geometry::TargetMesh mesh_;
  Mat3 inertia_B_kgm2_;
  std::optional<geometry::MassProperties> mesh_mp_;
  std::unique_ptr<geometry::EmbreeScene> scene_;   // references mesh_
  std::unique_ptr<trace::AblationTracer> tracer_;  // references *scene_
};

// Throws std::invalid_argument "<scenario>: geometry.laser_position_N_m: distance ... m is
// inside the target's bounding sphere ..." when the laser sits inside the target's bounding
// sphere or so close that the optimiser's view of it reaches 90° (the merit maps would refuse
// it mid-run). `despin check`, the in-process run and the supervisor call it before any pulse.
void require_laser_outside_target(const scenario::LoadedScenario& scn, const TargetModel& model);

}  // namespace despin::mission
