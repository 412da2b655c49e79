#include "mission/cores/target_model.hpp"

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

}  // namespace despin::mission
