// Materials and the material library (filled from deploy/materials.pbtxt by common/scenario).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "physics/coupling.hpp"

namespace despin::physics {

struct Material {
  std::string name;
  bool irradiable = true;        // false: never aimed at; energy landing there is reported
  std::shared_ptr<const CouplingModel> coupling;  // never null
  std::string provenance;
};

class MaterialLibrary {
 public:
  void add(Material m);  // throws on a duplicate name or a null coupling
  // Throws std::out_of_range naming the material and listing the known names.
  const Material& at(const std::string& name) const;
  int index_of(const std::string& name) const;  // same error as at()
  const Material& by_index(int i) const { return materials_.at(static_cast<size_t>(i)); }
  bool contains(const std::string& name) const;
  std::vector<std::string> names() const;
  int size() const { return static_cast<int>(materials_.size()); }

 private:
  std::vector<Material> materials_;
  std::map<std::string, int> index_;
};

}  // namespace despin::physics
