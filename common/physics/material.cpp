// Material library: named materials with their coupling model.
#include "physics/material.hpp"

#include <stdexcept>

namespace despin::physics {
namespace {

std::string known_names(const std::vector<Material>& ms) {
  if (ms.empty()) return "(library is empty)";
  std::string s;
  for (const auto& m : ms) {
    if (!s.empty()) s += ", ";
    s += m.name;
  }
  return s;
}

}  // namespace

void MaterialLibrary::add(Material m) {
  if (m.name.empty()) throw std::invalid_argument("physics/material: material name is empty");
  if (!m.coupling)
    throw std::invalid_argument("physics/material: material '" + m.name +
                                "' has no coupling model");
  if (index_.count(m.name) != 0)
    throw std::invalid_argument("physics/material: duplicate material name '" + m.name + "'");
  index_.emplace(m.name, static_cast<int>(materials_.size()));
  materials_.push_back(std::move(m));
}

int MaterialLibrary::index_of(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end())
    throw std::out_of_range("physics/material: unknown material '" + name +
                            "'; known materials: " + known_names(materials_));
  return it->second;
}

const Material& MaterialLibrary::at(const std::string& name) const {
  return materials_[static_cast<size_t>(index_of(name))];
}

bool MaterialLibrary::contains(const std::string& name) const {
  return index_.count(name) != 0;
}

std::vector<std::string> MaterialLibrary::names() const {
  std::vector<std::string> out;
  out.reserve(materials_.size());
  for (const auto& m : materials_) out.push_back(m.name);
  return out;
}

}  // namespace despin::physics
