// Generates despin's target models (OBJ + MTL) from documented dimensions:
//   dmsp-5d2/dmsp-5d2.obj   simplified DMSP Block 5D-2 (see dmsp-5d2/README.md)
//   cubesat-3u/cubesat-3u.obj
//   envisat/envisat.obj, topex-poseidon/topex-poseidon.obj, zenit-2-stage/zenit-2-stage.obj
//                           simplified catalogue targets (sources: docs/targets.md)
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
using despin::Mat3;
using despin::Vec3;
using Poly = std::vector<Eigen::Vector2d>;

namespace {

// Material indices of every generated model (names as in deploy/materials.pbtxt).
enum Material { kAluminium = 0, kSolarCell = 1, kThruster = 2, kEdge = 3, kMli = 4 };
const std::vector<std::string> kMaterialNames = {"aluminium", "solar_cell", "thruster", "edge",
                                                 "mli_kapton"};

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

// ---- Catalogue targets (docs/targets.md; every figure and its source: docs/targets.md) -----------

// Appends `part` rotated by R then shifted by t (both solids stay closed on their own).
void append_moved(geo::TargetMesh& m, geo::TargetMesh part, const Mat3& R, const Vec3& t) {
  part.rotate(R);
  part.translate(t);
  const int base = static_cast<int>(m.vertices_m.size());
  m.vertices_m.insert(m.vertices_m.end(), part.vertices_m.begin(), part.vertices_m.end());
  for (const auto& tri : part.triangles) m.triangles.push_back(tri + Eigen::Vector3i::Constant(base));
  m.face_material.insert(m.face_material.end(), part.face_material.begin(), part.face_material.end());
}

// A flat panel of length `length_m` along x, width `width_m` along z, thickness along y:
// front face (+y) `front`, back face (−y) `back`, rims `rim`; centred at the origin.
geo::TargetMesh panel(double length_m, double width_m, double thickness_m, Material front,
                      Material back, Material rim) {
  geo::TargetMesh p = new_mesh("panel");
  geo::PrismSpec s;
  const double hl = 0.5 * length_m, ht = 0.5 * thickness_m;
  s.polygon_m = rectangle(-hl, hl, -ht, ht);  // sides: −y, +x, +y, −x
  s.side_material = {back, rim, front, rim};
  s.z0_m = -0.5 * width_m;
  s.z1_m = 0.5 * width_m;
  s.cap_material = rim;
  geo::append_prism(p, s);
  return p;
}

// Envisat: construction frame x = long axis (+x toward the ASAR/instrument end), the solar
// array on a boom beyond the −x end, tilted about x.
struct EnvisatDims {
  double body_x_m = 10.0, body_y_m = 2.6, body_z_m = 2.8;  // ≈ 10 × 2.6 × 2.8 m
  double mli_border_m = 0.10;      // MLI border around the aluminium ±z panels
  double asar_length_m = 10.0, asar_width_m = 1.3, asar_thickness_m = 0.10;
  double asar_standoff_m = 0.05;   // gap to the +y face (the real mount is a frame)
  double boom_length_m = 1.5, boom_width_m = 0.3;
  double array_length_m = 14.0, array_width_m = 5.0, array_thickness_m = 0.05;
  double array_tilt_deg = 22.0;    // about x
};

geo::TargetMesh make_envisat() {
  const EnvisatDims d;
  geo::TargetMesh m = new_mesh("envisat");
  const double hx = 0.5 * d.body_x_m, hy = 0.5 * d.body_y_m, hz = 0.5 * d.body_z_m;
  geo::PrismSpec body;  // sides ±y/±x wrapped in MLI; ±z (radiator) panels aluminium
  body.polygon_m = rectangle(-hx, hx, -hy, hy);
  body.side_material = {kMli, kMli, kMli, kMli};
  body.z0_m = -hz;
  body.z1_m = hz;
  body.strip_width_m = d.mli_border_m;
  body.strip_material = kMli;
  body.cap_material = kAluminium;
  geo::append_prism(m, body);
  // ASAR antenna beside the +y face, aluminium both sides (simplification).
  const geo::TargetMesh asar = panel(d.asar_length_m, d.asar_width_m, d.asar_thickness_m,
                                     kAluminium, kAluminium, kEdge);
  append_moved(m, asar, Mat3::Identity(),
               Vec3(0.0, hy + d.asar_standoff_m + 0.5 * d.asar_thickness_m, 0.0));
  const double hb = 0.5 * d.boom_width_m;
  geo::TargetMesh boom = new_mesh("boom");  // built along +z, turned onto −x
  prism(boom, rectangle(-hb, hb, -hb, hb), 0.0, d.boom_length_m, 0.0, kAluminium, kAluminium,
        kAluminium);
  const Mat3 z_to_minus_x =
      Eigen::AngleAxisd(-0.5 * 3.14159265358979323846, Vec3::UnitY()).toRotationMatrix();
  append_moved(m, boom, z_to_minus_x, Vec3(-hx, 0.0, 0.0));
  // Solar array: cells on the +y (sun) side, Kapton back, tilted about x.
  const geo::TargetMesh array = panel(d.array_length_m, d.array_width_m, d.array_thickness_m,
                                      kSolarCell, kMli, kEdge);
  const Mat3 tilt = Eigen::AngleAxisd(d.array_tilt_deg * 3.14159265358979323846 / 180.0,
                                      Vec3::UnitX()).toRotationMatrix();
  append_moved(m, array, tilt, Vec3(-hx - d.boom_length_m - 0.5 * d.array_length_m, 0.0, 0.0));
  return m;
}

// TOPEX/Poseidon: construction frame z = bus long axis, +z toward the instrument module.
struct TopexDims {
  double bus_x_m = 2.8, bus_y_m = 2.8, bus_z_m = 5.5;  // MMS bus + instrument module
  double edge_strip_m = 0.05;
  double dish_diameter_m = 1.5, dish_thickness_m = 0.3, dish_standoff_m = 0.05;  // altimeter
  double boom_length_m = 1.0, boom_width_m = 0.2;
  double array_length_m = 8.9, array_width_m = 3.3, array_thickness_m = 0.05;
  double array_z_m = 1.0;  // array root height above the bus centre
};

geo::TargetMesh make_topex() {
  const TopexDims d;
  geo::TargetMesh m = new_mesh("topex-poseidon");
  const double hx = 0.5 * d.bus_x_m, hy = 0.5 * d.bus_y_m, hz = 0.5 * d.bus_z_m;
  geo::PrismSpec bus;  // ±x radiator panels aluminium, ±y MLI, end caps MLI; edge strips
  bus.polygon_m = rectangle(-hx, hx, -hy, hy);  // sides: −y, +x, +y, −x
  bus.side_material = {kMli, kAluminium, kMli, kAluminium};
  bus.z0_m = -hz;
  bus.z1_m = hz;
  bus.strip_width_m = d.edge_strip_m;
  bus.strip_material = kEdge;
  bus.cap_material = kMli;
  geo::append_prism(m, bus);
  // Altimeter dish below the −z end (nadir), as a 16-sided disc, aluminium.
  const double z_dish = -hz - d.dish_standoff_m;
  prism(m, regular_polygon(16, 0.5 * d.dish_diameter_m), z_dish - d.dish_thickness_m, z_dish,
        0.0, kAluminium, kAluminium, kAluminium);
  // Boom along +y from the +y face, then the single wing in the y–z plane, cells on +x.
  const double hb = 0.5 * d.boom_width_m;
  prism(m, rectangle(-hb, hb, hy, hy + d.boom_length_m), d.array_z_m - hb, d.array_z_m + hb,
        0.0, kAluminium, kAluminium, kAluminium);
  const geo::TargetMesh array = panel(d.array_length_m, d.array_width_m, d.array_thickness_m,
                                      kSolarCell, kMli, kEdge);
  // panel: length on x, thickness on y, width on z → length on +y, thickness on x (front +x)
  const Mat3 R = Eigen::AngleAxisd(-0.5 * 3.14159265358979323846, Vec3::UnitZ()).toRotationMatrix();
  append_moved(m, array, R, Vec3(0.0, hy + d.boom_length_m + 0.5 * d.array_length_m, d.array_z_m));
  return m;
}

// Zenit-2 second stage (SL-16 class), construction frame z = long axis, +z forward.
struct ZenitDims {
  double diameter_m = 3.9;            // ≈ 3.9 m
  double tank_length_m = 9.5;         // tank section; with the engine bay ≈ 11 m overall
  double engine_bay_diameter_m = 2.0, engine_bay_length_m = 1.5;  // RD-120 + vernier (estimate)
  double edge_strip_m = 0.05;
  int sides = 24;
};

geo::TargetMesh make_zenit() {
  const ZenitDims d;
  geo::TargetMesh m = new_mesh("zenit-2-stage");
  prism(m, regular_polygon(d.sides, 0.5 * d.diameter_m), 0.0, d.tank_length_m, d.edge_strip_m,
        kAluminium, kEdge, kAluminium);
  prism(m, regular_polygon(d.sides / 2, 0.5 * d.engine_bay_diameter_m), -d.engine_bay_length_m,
        0.0, 0.0, kThruster, kThruster, kThruster);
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
    // Homogeneous density, then the principal frame with z = smallest moment (docs/physics.md).
    const geo::MassProperties dmsp_built = geo::compute_mass_properties(dmsp, 800.0);
    if (!check)
      std::cout << "dmsp-5d2 construction frame (z = 0 at the bus aft face): centre of mass ("
                << dmsp_built.center_of_mass_m.transpose() << ") m, principal moments ("
                << dmsp_built.principal_moments_kgm2.transpose() << ") kg m^2\n";
    move_to_principal_frame(dmsp, dmsp_built, true);
    // Envisat keeps its construction axes (the published tensor is not diagonal in them);
    // origin at the homogeneous-density centre of mass.
    geo::TargetMesh envisat = make_envisat();
    envisat.translate(-geo::compute_mass_properties(envisat, 7827.9).center_of_mass_m);
    // TOPEX/Poseidon: no published tensor, so principal axes of the mesh, z = largest moment
    // (the spin axis of the scenario).
    geo::TargetMesh topex = make_topex();
    move_to_principal_frame(topex, geo::compute_mass_properties(topex, 2419.0), false);
    // Zenit-2 stage: axisymmetric, principal axes with z = the long (smallest-moment) axis.
    geo::TargetMesh zenit = make_zenit();
    move_to_principal_frame(zenit, geo::compute_mass_properties(zenit, 9000.0), true);
    std::vector<Model> models = {
        {"dmsp-5d2/dmsp-5d2.obj", dmsp, 800.0,
         "Simplified DMSP Block 5D-2 (meshes/dmsp-5d2/README.md). Metres, body frame B:\n"
         "origin at the homogeneous-density centre of mass, axes principal, z = smallest."},
        {"cubesat-3u/cubesat-3u.obj", make_cubesat(), 4.0,
         "CubeSat 3U, 100 x 100 x 340.5 mm, metres, centred; cells inside 8.5 mm rails."},
        {"envisat/envisat.obj", envisat, 7827.9,
         "Simplified Envisat (docs/targets.md). Metres; x = long axis, origin at the\n"
         "homogeneous-density centre of mass; axes are the construction axes, not principal."},
        {"topex-poseidon/topex-poseidon.obj", topex, 2419.0,
         "Simplified TOPEX/Poseidon (docs/targets.md). Metres; origin at the homogeneous-\n"
         "density centre of mass, principal axes, z = largest moment."},
        {"zenit-2-stage/zenit-2-stage.obj", zenit, 9000.0,
         "Simplified Zenit-2 second stage (docs/targets.md; dimensions are estimates). Metres;\n"
         "origin at the homogeneous-density centre of mass, z = long axis."},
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
