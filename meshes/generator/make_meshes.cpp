// Generates despin's target models (OBJ + MTL) from documented dimensions:
//   dmsp-5d2/dmsp-5d2.obj   simplified DMSP Block 5D-2 (see dmsp-5d2/README.md)
//   cubesat-3u/cubesat-3u.obj
//   analytic/{plate,box,sphere}.obj
// Usage: make_meshes --out DIR     write the models under DIR (normally meshes/)
//        make_meshes --check DIR   exit 1 if the files under DIR differ from what would be written
// Every model is closed and outward-wound; its mass properties are printed for the READMEs.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/mass_properties.hpp"
#include "geometry/mesh_writer.hpp"
#include "geometry/primitives.hpp"

namespace geo = despin::geometry;
using despin::Vec3;
using Poly = std::vector<Eigen::Vector2d>;

namespace {

// Material indices of every generated model (names as in deploy/materials.pbtxt).
enum Material { kAluminium = 0, kSolarCell = 1, kThruster = 2, kEdge = 3 };
const std::vector<std::string> kMaterialNames = {"aluminium", "solar_cell", "thruster", "edge"};

geo::TargetMesh new_mesh(const std::string& name) {
  geo::TargetMesh m;
  m.source_path = name;
  m.material_names = kMaterialNames;
  return m;
}

Poly rectangle(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Regular polygon with `n` sides whose flats face ±x and ±y (for n = 8), inradius r.
Poly regular_polygon(int n, double inradius) {
  const double pi = 3.14159265358979323846;
  const double R = inradius / std::cos(pi / n);
  Poly p;
  for (int k = 0; k < n; ++k) {
    const double a = pi / n + 2.0 * pi * k / n;  // vertices between the flats
    p.emplace_back(R * std::cos(a), R * std::sin(a));
  }
  return p;
}

void prism(geo::TargetMesh& m, Poly poly, double z0, double z1, double strip, Material side,
           Material strip_material, Material cap) {
  geo::PrismSpec s;
  s.side_material.assign(poly.size(), side);
  s.polygon_m = std::move(poly);
  s.z0_m = z0;
  s.z1_m = z1;
  s.strip_width_m = strip;
  s.strip_material = strip_material;
  s.cap_material = cap;
  geo::append_prism(m, s);
}

// ---- DMSP Block 5D-2 (dimensions and reasons: meshes/dmsp-5d2/README.md) ----------------
struct DmspDims {
  double bus_rcess_inradius_m = 0.70;     // octagonal aft section, 1.40 m across flats
  double bus_rcess_length_m = 1.20;
  double bus_esm_width_m = 1.20;          // equipment support module, square 1.2 m
  double bus_esm_length_m = 1.80;
  double bus_pmp_width_m = 1.00;          // precision mounting platform (sensor end)
  double bus_pmp_length_m = 0.60;
  double edge_strip_m = 0.02;             // non-irradiable strip along every bus edge
  double boom_width_m = 0.15;
  double boom_length_m = 0.30;
  double array_area_m2 = 9.29;            // 100 ft²
  double array_length_m = 2.50;           // along z; width = area / length
  double array_thickness_m = 0.025;
  double thruster_radial_m = 0.10, thruster_tangential_m = 0.12, thruster_axial_m = 0.16;
  double thruster_z0_m = 0.06;            // above the aft face of the bus
};

geo::TargetMesh make_dmsp() {
  const DmspDims d;
  geo::TargetMesh m = new_mesh("dmsp-5d2");
  // Construction frame: z = long axis, z = 0 at the aft face of the bus, +z toward the sensors.
  const double z_esm = d.bus_rcess_length_m;
  const double z_pmp = z_esm + d.bus_esm_length_m;
  const double z_top = z_pmp + d.bus_pmp_length_m;
  prism(m, regular_polygon(8, d.bus_rcess_inradius_m), 0.0, z_esm, d.edge_strip_m, kAluminium,
        kEdge, kAluminium);
  const double he = 0.5 * d.bus_esm_width_m, hp = 0.5 * d.bus_pmp_width_m;
  prism(m, rectangle(-he, he, -he, he), z_esm, z_pmp, d.edge_strip_m, kAluminium, kEdge, kAluminium);
  prism(m, rectangle(-hp, hp, -hp, hp), z_pmp, z_top, d.edge_strip_m, kAluminium, kEdge, kAluminium);
  // Thrusters on the four octagon flats facing ±x, ±y, near the aft end.
  const double r0 = d.bus_rcess_inradius_m, r1 = r0 + d.thruster_radial_m;
  const double ht = 0.5 * d.thruster_tangential_m;
  const double tz0 = d.thruster_z0_m, tz1 = tz0 + d.thruster_axial_m;
  prism(m, rectangle(r0, r1, -ht, ht), tz0, tz1, 0.0, kThruster, kThruster, kThruster);
  prism(m, rectangle(-r1, -r0, -ht, ht), tz0, tz1, 0.0, kThruster, kThruster, kThruster);
  prism(m, rectangle(-ht, ht, r0, r1), tz0, tz1, 0.0, kThruster, kThruster, kThruster);
  prism(m, rectangle(-ht, ht, -r1, -r0), tz0, tz1, 0.0, kThruster, kThruster, kThruster);
  // Boom from the aft face, then the single-wing array in the x–z plane (rotates about z).
  const double hb = 0.5 * d.boom_width_m;
  prism(m, rectangle(-hb, hb, -hb, hb), -d.boom_length_m, 0.0, 0.0, kAluminium, kAluminium,
        kAluminium);
  const double hw = 0.5 * d.array_area_m2 / d.array_length_m, hth = 0.5 * d.array_thickness_m;
  geo::PrismSpec a;
  a.polygon_m = rectangle(-hw, hw, -hth, hth);          // sides: −y, +x, +y, −x
  a.side_material = {kSolarCell, kEdge, kSolarCell, kEdge};  // cells on both faces, rims edge
  a.z0_m = -d.boom_length_m - d.array_length_m;
  a.z1_m = -d.boom_length_m;
  a.cap_material = kEdge;
  geo::append_prism(m, a);
  return m;
}

// ---- CubeSat 3U: 100 × 100 × 340.5 mm, cells on the long faces inside 8.5 mm rails ----------
geo::TargetMesh make_cubesat() {
  geo::TargetMesh m = new_mesh("cubesat-3u");
  const double h = 0.05, hz = 0.5 * 0.3405, rail = 0.0085;
  prism(m, rectangle(-h, h, -h, h), -hz, hz, rail, kSolarCell, kAluminium, kAluminium);
  return m;
}

geo::TargetMesh make_plate() {  // 1 m × 1 m, 2 mm thick, faces normal to ±x
  geo::TargetMesh m = new_mesh("plate");
  prism(m, rectangle(-0.001, 0.001, -0.5, 0.5), -0.5, 0.5, 0.0, kAluminium, kAluminium, kAluminium);
  return m;
}

geo::TargetMesh make_box() {
  geo::TargetMesh m = geo::make_box_mesh(Vec3(1.0, 2.0, 3.0), kAluminium);
  m.source_path = "box";
  m.material_names = kMaterialNames;
  return m;
}

geo::TargetMesh make_sphere() {
  geo::TargetMesh m = geo::make_icosphere_mesh(4, 1.0, kAluminium);
  m.source_path = "sphere";
  m.material_names = kMaterialNames;
  return m;
}

struct Model {
  std::string relative_path;
  geo::TargetMesh mesh;
  double mass_kg;
  std::string comment;
};

std::string describe(const geo::MassProperties& mp) {
  std::ostringstream s;
  s.precision(6);
  const auto& I = mp.inertia_about_com_kgm2;
  s << "mass " << mp.mass_kg << " kg, volume " << mp.volume_m3 << " m^3, inertia diag("
    << I(0, 0) << ", " << I(1, 1) << ", " << I(2, 2) << ") kg m^2";
  return s.str();
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || (std::strcmp(argv[1], "--out") != 0 && std::strcmp(argv[1], "--check") != 0)) {
    std::cerr << "usage: make_meshes --out DIR | --check DIR\n";
    return 2;
  }
  const bool check = std::strcmp(argv[1], "--check") == 0;
  const std::filesystem::path root = argv[2];
  try {
    geo::TargetMesh dmsp = make_dmsp();
    // Homogeneous density, then the principal frame with z = smallest moment (DESIGN §3).
    const geo::MassProperties dmsp_built = geo::compute_mass_properties(dmsp, 800.0);
    if (!check)
      std::cout << "dmsp-5d2 construction frame (z = 0 at the bus aft face): centre of mass ("
                << dmsp_built.center_of_mass_m.transpose() << ") m, principal moments ("
                << dmsp_built.principal_moments_kgm2.transpose() << ") kg m^2\n";
    move_to_principal_frame(dmsp, dmsp_built, true);
    std::vector<Model> models = {
        {"dmsp-5d2/dmsp-5d2.obj", dmsp, 800.0,
         "Simplified DMSP Block 5D-2 (meshes/dmsp-5d2/README.md). Metres, body frame B:\n"
         "origin at the homogeneous-density centre of mass, axes principal, z = smallest."},
        {"cubesat-3u/cubesat-3u.obj", make_cubesat(), 4.0,
         "CubeSat 3U, 100 x 100 x 340.5 mm, metres, centred; cells inside 8.5 mm rails."},
        {"analytic/plate.obj", make_plate(), 1.0,
         "Plate 1 m x 1 m x 2 mm, faces normal to +-x, centred (laser on -x hits it face on)."},
        {"analytic/box.obj", make_box(), 1.0, "Box 1 x 2 x 3 m (x, y, z), centred."},
        {"analytic/sphere.obj", make_sphere(), 1.0,
         "Icosphere, 4 subdivisions (5120 faces), vertices on radius 1 m, centred."},
    };
    int differences = 0;
    for (const Model& m : models) {
      const geo::MassProperties mp = geo::compute_mass_properties(m.mesh, m.mass_kg);  // closed?
      const std::filesystem::path obj = root / m.relative_path;
      const std::filesystem::path mtl = std::filesystem::path(obj).replace_extension(".mtl");
      const std::string comment = m.comment + "\nGenerated by meshes/generator/make_meshes.cpp: do not edit.";
      const geo::ObjText text = geo::format_obj_with_mtl(m.mesh, mtl.filename().string(), comment);
      if (check) {
        for (const auto& [p, content] : {std::pair{obj, text.obj}, std::pair{mtl, text.mtl}})
          if (read_file(p) != content) {
            std::cerr << "out of date: " << p.string() << "\n";
            ++differences;
          }
      } else {
        std::filesystem::create_directories(obj.parent_path());
        geo::write_obj_with_mtl(m.mesh, obj.string(), comment);
        std::cout << m.relative_path << ": " << m.mesh.triangles.size() << " triangles, "
                  << describe(mp) << "\n";
      }
    }
    if (check) {
      std::cout << (differences == 0 ? "meshes are up to date\n" : "meshes are out of date\n");
      return differences == 0 ? 0 : 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "make_meshes: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
