#include "geometry_test_support.hpp"

#include <memory>

#include "geometry/primitives.hpp"
#include "physics/coupling.hpp"

namespace despin::geometry::test {

namespace {
// A coupling model the geometry tests never evaluate; only materials' names and flags matter.
class ConstantCoupling final : public physics::CouplingModel {
 public:
  double cm_Ns_J(double phi, const physics::PulseSpec&) const override {
    return phi > 1.0 ? 2e-5 : 0.0;
  }
  double threshold_J_cm2() const override { return 1.0; }
};
}  // namespace

physics::MaterialLibrary make_test_library() {
  physics::MaterialLibrary lib;
  auto c = std::make_shared<ConstantCoupling>();
  lib.add({"aluminium", true, c, "test"});
  lib.add({"solar_cell", false, c, "test"});
  lib.add({"thruster", false, c, "test"});
  lib.add({"edge", false, c, "test"});
  lib.add({"mli_kapton", false, c, "test"});
  lib.add({"aluminium_tabulated", true, c, "test"});
  return lib;
}

TargetMesh make_box(double a, double b, double c, int material) {
  TargetMesh m = make_box_mesh(Vec3(a, b, c), material);
  m.material_names = {"aluminium"};
  return m;
}

TargetMesh make_icosphere(int subdivisions, double r, int material) {
  TargetMesh m = make_icosphere_mesh(subdivisions, r, material);
  m.material_names = {"aluminium"};
  return m;
}

std::string source_path(const std::string& relative) {
  return std::string(DESPIN_SOURCE_DIR) + "/" + relative;
}

}  // namespace despin::geometry::test
