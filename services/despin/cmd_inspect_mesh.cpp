// despin inspect-mesh MESH: triangles, materials and areas, bounding box, mass properties.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "geometry/mesh_loader.hpp"
#include "geometry/mesh_report.hpp"
#include "paths/share_dir.hpp"

namespace despin::cli {

namespace {
struct InspectArgs {
  std::string mesh;
  std::string materials = paths::share_file("materials.pbtxt");  // the installed library
  double mass_kg = 0.0;
  double scale = 1.0;
  std::string default_material;
  bool json = false;
};
}  // namespace

void add_inspect_mesh_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<InspectArgs>();
  auto* cmd = app.add_subcommand("inspect-mesh", "summarise a target mesh: materials, areas, mass properties");
  cmd->add_option("MESH", a->mesh, "mesh file (OBJ+MTL, STL, PLY, glTF 2.0)")->required();
  cmd->add_option("--materials", a->materials, "material library (.pbtxt)")->capture_default_str();
  cmd->add_option("--mass-kg", a->mass_kg, "mass for the mass properties (homogeneous density)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--scale", a->scale, "file units to metres")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--default-material", a->default_material, "material of faces that have none (STL, PLY)");
  cmd->add_flag("--json", a->json, "print a JSON object");
  cmd->callback([a, cmd, &run] {
    run = [a, cmd] {
      return guarded("inspect-mesh", [&] {
        const auto library = scenario::load_material_library(a->materials);
        geometry::MeshLoadOptions opt;
        opt.scale = a->scale;
        opt.default_material = a->default_material;
        const auto mesh = geometry::load_target_mesh(a->mesh, library, opt);
        std::optional<double> mass;
        if (cmd->count("--mass-kg")) mass = a->mass_kg;
        const auto report = geometry::make_mesh_report(mesh, library, mass);
        if (a->json) {
          std::cout << geometry::mesh_report_json(report).dump(2) << std::endl;
        } else {
          std::cout << geometry::format_mesh_report_text(report);
        }
        return 0;
      });
    };
  });
}

}  // namespace despin::cli
