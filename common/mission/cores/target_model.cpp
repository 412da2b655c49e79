#include "mission/cores/target_model.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "geometry/mesh_loader.hpp"

namespace despin::mission {

TargetModel::TargetModel(const scenario::LoadedScenario& scn, trace::TracerConfig tracer_cfg) {
  const auto& target = scn.proto.target();
  geometry::MeshLoadOptions opt;
  opt.scale = target.has_mesh_scale() ? target.mesh_scale() : 1.0;
  opt.default_material = target.default_material();
  for (const auto& m : target.material_map()) opt.material_map[m.mesh_material()] = m.library_material();
  mesh_ = geometry::load_target_mesh(target.mesh_path(), scn.materials, opt);

  try {
    mesh_mp_ = geometry::compute_mass_properties(mesh_, target.mass_kg());
  } catch (const std::exception&) {
    mesh_mp_.reset();  // open mesh: fine for tracing, only inertia_from_mesh needs it
  }
  if (scn.inertia_from_mesh) {
    if (!mesh_mp_) {
      // Re-run to surface the precise reason (which edge is open).
      geometry::compute_mass_properties(mesh_, target.mass_kg());
    }
    mesh_.translate(-mesh_mp_->center_of_mass_m);
    inertia_B_kgm2_ = mesh_mp_->inertia_about_com_kgm2;
  } else {
    mesh_.translate(-scn.center_of_mass_B_m);
    inertia_B_kgm2_ = scn.inertia_B_kgm2;
  }
  scene_ = std::make_unique<geometry::EmbreeScene>(mesh_);
  tracer_ = std::make_unique<trace::AblationTracer>(*scene_, scn.materials, scn.beam, tracer_cfg);
}

void require_laser_outside_target(const scenario::LoadedScenario& scn, const TargetModel& model) {
  const double r = model.scene().bounding_radius_m();
  const double d = scn.laser_position_N_m.norm();
  // The merit maps view the target over asin(r / d) · 1.05 and need that below 90°.
  if (d > r && std::asin(r / d) * 1.05 < M_PI / 2) return;
  char msg[320];
  std::snprintf(msg, sizeof msg,
                "%s: geometry.laser_position_N_m: distance %.6g m is %s the target's bounding sphere "
                "(radius %.6g m about the centre of mass, mesh %s); the laser must see the target "
                "from outside (distance > %.6g m)",
                scn.source_path.c_str(), d, d > r ? "too close to" : "inside", r,
                scn.proto.target().mesh_path().c_str(), r / std::sin(M_PI / 2 / 1.05));
  throw std::invalid_argument(msg);
}

}  // namespace despin::mission
