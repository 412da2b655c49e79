// Fuzzes the mesh loader for one format (kFuzzMeshExtension, defined per target): our PLY and
// glTF checks, assimp or our OBJ reader, the index, material, degenerate and winding checks.
// Any input must end in a TargetMesh or one std::runtime_error / std::invalid_argument;
// neither hangs nor crashes.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "geometry/mesh_loader.hpp"

extern const char* const kFuzzMeshExtension;  // ".obj", ".stl", ".ply" or ".gltf"

namespace {

class ConstantCoupling final : public despin::physics::CouplingModel {
 public:
  double cm_Ns_J(double phi, const despin::physics::PulseSpec&) const override { return phi > 1.0 ? 2e-5 : 0.0; }
  double threshold_J_cm2() const override { return 1.0; }
};

const despin::physics::MaterialLibrary& library() {
  static const despin::physics::MaterialLibrary lib = [] {
    despin::physics::MaterialLibrary l;
    const auto c = std::make_shared<ConstantCoupling>();
    l.add({"aluminium", true, c, "fuzz"});
    l.add({"solar_cell", false, c, "fuzz"});
    return l;
  }();
  return lib;
}

// One scratch file per process (the loaders read paths, like the real program), removed at exit;
// in /dev/shm (memory) where it exists, since every input is written and opened several times.
struct Scratch {
  std::string path = std::string(::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                     "/despin_fuzz_mesh_" + std::to_string(::getpid()) + kFuzzMeshExtension;
  ~Scratch() { std::remove(path.c_str()); }
};
const std::string& scratch_path() {
  static const Scratch s;
  return s.path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  FILE* f = std::fopen(scratch_path().c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  despin::geometry::MeshLoadOptions opt;
  opt.default_material = "aluminium";
  try {
    (void)despin::geometry::load_target_mesh(scratch_path(), library(), opt);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
