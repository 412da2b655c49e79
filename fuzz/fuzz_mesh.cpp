// Fuzzes the mesh loader for one format (kFuzzMeshExtension, defined per target): our PLY
// check, assimp, the index, material, degenerate and winding checks. Any input must end in a
// TargetMesh or one std::runtime_error / std::invalid_argument; assimp must not hang or crash.
#include <sanitizer/allocator_interface.h>
#include <sys/mman.h>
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

// assimp 5.2's OBJ reader allocates and fills a 16 MiB line buffer (IOStreamBuffer's default
// cache) for every file, even a 20-byte one. Under ASan a block that large is a fresh mmap
// each time, so every import took 4096 page faults, which cost more than everything else in
// this VM. The allocation hook below asks the kernel to back such blocks with 2 MiB pages
// (madvise MADV_HUGEPAGE, honoured with transparent_hugepage=madvise): 8 faults instead of
// 4096. It changes only the kernel's page size under blocks of 8 MiB or more: ASan's shadow,
// redzones, quarantine and every check stay as they are.
void advise_huge_pages(const volatile void* p, size_t size) {
  constexpr uintptr_t kHuge = uintptr_t{2} << 20;
  if (size < (size_t{8} << 20)) return;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(p) + size) & ~(kHuge - 1);
  if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}
void ignore_free(const volatile void*) {}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)__sanitizer_install_malloc_and_free_hooks(advise_huge_pages, ignore_free);
  return 0;
}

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
