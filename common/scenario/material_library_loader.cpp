// Material library loading and validation.
#include "scenario/material_library_loader.hpp"

#include <google/protobuf/descriptor.h>

#include <cmath>
#include <memory>
#include <set>

#include "physics/coupling.hpp"
#include "scenario/finite_check.hpp"
#include "scenario/text_file.hpp"

namespace despin::scenario {
namespace {

// Physically sensible bounds; values outside are almost certainly unit mistakes.
const Interval kThreshold = open_closed(0.0, 1e4);         // J/cm²
const Interval kFluence = open_closed(0.0, 1e6);           // J/cm²
const Interval kCouplingC = closed(0.0, 1.0);              // plasma-shielding exponent
const Interval kAtomicMass = open_closed(0.0, 300.0);      // u
const Interval kCmPeak = open_closed(0.0, 1e-2);           // N s/J (1e-2 is 100× any measured)
const Interval kWavelength = closed(100.0, 20000.0);       // nm
const Interval kPulseLength = open_closed(0.0, 1e6);       // ns

std::string provenance_text(const MaterialEntry& e) {
  std::string s;
  for (const auto& p : e.provenance()) {
    if (!s.empty()) s += "; ";
    s += p.field() + ": " + p.source();
    if (p.estimate()) s += " (estimate)";
  }
  return s;
}

std::shared_ptr<const physics::CouplingModel> build_paper_fit(const PaperFitCoupling& c,
                                                              const std::string& at,
                                                              Problems& problems) {
  const size_t before = problems.size();
  problems.check_range(at + ".threshold_J_cm2", c.threshold_j_cm2(), kThreshold);
  problems.check_range(at + ".atomic_mass_u", c.atomic_mass_u(), kAtomicMass);
  problems.check_range(at + ".c", c.c(), kCouplingC);
  switch (c.a_case()) {
    case PaperFitCoupling::kAJCm2:
      problems.check_range(at + ".a_J_cm2", c.a_j_cm2(), kFluence);
      break;
    case PaperFitCoupling::kPeakFluenceJCm2:
      if (problems.check_range(at + ".peak_fluence_J_cm2", c.peak_fluence_j_cm2(), kFluence) &&
          !(c.peak_fluence_j_cm2() > c.threshold_j_cm2()))
        problems.add_value(at + ".peak_fluence_J_cm2", c.peak_fluence_j_cm2(),
                           "must exceed threshold_J_cm2 = " + format_number(c.threshold_j_cm2()) +
                               " J/cm^2");
      if (!(c.c() > 0.0)) problems.add_value(at + ".c", c.c(), "must be > 0 to derive a from a peak");
      break;
    case PaperFitCoupling::A_NOT_SET:
      problems.add(at + ": set a_J_cm2 or peak_fluence_J_cm2");
      break;
  }
  switch (c.scale_case()) {
    case PaperFitCoupling::kB:
      problems.check_range(at + ".b", c.b(), positive());
      break;
    case PaperFitCoupling::kPeak: {
      const auto& pk = c.peak();
      if (problems.check_range(at + ".peak.fluence_J_cm2", pk.fluence_j_cm2(), kFluence) &&
          !(pk.fluence_j_cm2() > c.threshold_j_cm2()))
        problems.add_value(at + ".peak.fluence_J_cm2", pk.fluence_j_cm2(),
                           "must exceed threshold_J_cm2 = " + format_number(c.threshold_j_cm2()) +
                               " J/cm^2");
      problems.check_range(at + ".peak.cm_Ns_J", pk.cm_ns_j(), kCmPeak);
      problems.check_range(at + ".peak.wavelength_nm", pk.wavelength_nm(), kWavelength);
      problems.check_range(at + ".peak.pulse_length_ns", pk.pulse_length_ns(), kPulseLength);
      break;
    }
    case PaperFitCoupling::SCALE_NOT_SET:
      problems.add(at + ": set b or peak");
      break;
  }
  if (problems.size() != before) return nullptr;

  try {
    physics::PaperFitParams p;
    p.threshold_J_cm2 = c.threshold_j_cm2();
    p.c = c.c();
    p.atomic_mass_u = c.atomic_mass_u();
    p.a_J_cm2 = c.a_case() == PaperFitCoupling::kAJCm2
                    ? c.a_j_cm2()
                    : physics::PaperFitCoupling::a_for_peak(c.peak_fluence_j_cm2(),
                                                            c.threshold_j_cm2(), c.c());
    if (c.scale_case() == PaperFitCoupling::kB) {
      p.b = c.b();
    } else {
      physics::PulseSpec pulse;
      pulse.wavelength_m = c.peak().wavelength_nm() / 1e9;
      pulse.pulse_length_s = c.peak().pulse_length_ns() / 1e9;
      p.b = physics::PaperFitCoupling::b_for_peak_value(p, c.peak().fluence_j_cm2(),
                                                        c.peak().cm_ns_j(), pulse);
    }
    return std::make_shared<physics::PaperFitCoupling>(p);
  } catch (const std::exception& e) {
    problems.add(at + ": " + e.what());
    return nullptr;
  }
}

std::shared_ptr<const physics::CouplingModel> build_tabulated(const TabulatedCoupling& c,
                                                              const std::string& at,
                                                              Problems& problems) {
  const size_t before = problems.size();
  problems.check_range(at + ".threshold_J_cm2", c.threshold_j_cm2(), kThreshold);
  if (c.point_size() < 2)
    problems.add(at + ".point: " + std::to_string(c.point_size()) +
                 " point(s) given, at least 2 needed");
  for (int i = 0; i < c.point_size(); ++i) {
    const std::string pt = at + ".point[" + std::to_string(i) + "]";
    const double phi = c.point(i).fluence_j_cm2();
    problems.check_range(pt + ".cm_Ns_J", c.point(i).cm_ns_j(), closed(0.0, 1e-2));
    if (i == 0 && std::isfinite(phi) && phi < c.threshold_j_cm2())
      problems.add_value(pt + ".fluence_J_cm2", phi,
                         "lies below threshold_J_cm2 = " + format_number(c.threshold_j_cm2()) +
                             " J/cm^2");
    if (i > 0 && std::isfinite(phi) && !(phi > c.point(i - 1).fluence_j_cm2()))
      problems.add_value(pt + ".fluence_J_cm2", phi,
                         "fluence must be strictly increasing (previous point " +
                             format_number(c.point(i - 1).fluence_j_cm2()) + " J/cm^2)");
  }
  if (problems.size() != before) return nullptr;
  std::vector<std::pair<double, double>> table;
  for (const auto& p : c.point()) table.emplace_back(p.fluence_j_cm2(), p.cm_ns_j());
  try {
    return std::make_shared<physics::TabulatedCoupling>(c.threshold_j_cm2(), std::move(table));
  } catch (const std::exception& e) {
    problems.add(at + ": " + e.what());
    return nullptr;
  }
}

}  // namespace

bool build_material_library(const MaterialLibrary& proto, Problems& problems,
                            physics::MaterialLibrary& out) {
  const size_t before = problems.size();
  if (proto.material_size() == 0) problems.add("material: the library defines no material");
  std::set<std::string> seen;
  std::vector<physics::Material> built;
  for (int i = 0; i < proto.material_size(); ++i) {
    const MaterialEntry& e = proto.material(i);
    const std::string at =
        "material[" + (e.name().empty() ? std::to_string(i) : e.name()) + "]";
    if (e.name().empty()) problems.add(at + ".name: empty; every material needs a name");
    if (!e.name().empty() && !seen.insert(e.name()).second)
      problems.add(at + ".name: duplicate material name '" + e.name() + "'");
    const int non_finite = check_finite(e, at, problems);
    problems.check_range(at + ".density_kg_m3", e.density_kg_m3(), closed(0.0, 1e5));
    if (non_finite > 0) continue;

    std::shared_ptr<const physics::CouplingModel> coupling;
    switch (e.coupling_case()) {
      case MaterialEntry::kPaperFit:
        coupling = build_paper_fit(e.paper_fit(), at + ".paper_fit", problems);
        break;
      case MaterialEntry::kTabulated:
        coupling = build_tabulated(e.tabulated(), at + ".tabulated", problems);
        break;
      case MaterialEntry::COUPLING_NOT_SET:
        problems.add(at + ": no coupling model; set paper_fit or tabulated (energy landing on "
                          "a non-irradiable surface still ablates, so every material needs one)");
        break;
    }
    if (!coupling) continue;
    physics::Material m;
    m.name = e.name();
    m.irradiable = e.has_irradiable() ? e.irradiable() : true;
    m.coupling = std::move(coupling);
    m.provenance = provenance_text(e);
    built.push_back(std::move(m));
  }
  if (problems.size() != before) return false;

  physics::MaterialLibrary lib;
  try {
    for (auto& m : built) lib.add(std::move(m));
  } catch (const std::exception& ex) {
    problems.add(ex.what());
    return false;
  }
  out = std::move(lib);
  return true;
}

bool load_material_library(const std::string& path, Problems& problems,
                           physics::MaterialLibrary& out) {
  Problems local(absolute_path(path));
  std::string text;
  MaterialLibrary proto;
  bool ok = read_text_file(local.file(), text, local) && parse_text_format(text, proto, local) &&
            build_material_library(proto, local, out);
  problems.append(local);
  return ok;
}

physics::MaterialLibrary load_material_library(const std::string& path) {
  Problems problems(absolute_path(path));
  physics::MaterialLibrary lib;
  if (!load_material_library(path, problems, lib)) problems.raise();
  return lib;
}

std::vector<std::string> fields_without_provenance(const MaterialEntry& entry) {
  std::set<std::string> sourced;
  for (const auto& p : entry.provenance()) sourced.insert(p.field());
  std::vector<std::string> missing;
  auto need = [&](const std::string& field) {
    if (sourced.count(field) == 0) missing.push_back(field);
  };
  if (entry.density_kg_m3() != 0.0) need("density_kg_m3");
  const google::protobuf::Message* coupling = nullptr;
  if (entry.has_paper_fit()) coupling = &entry.paper_fit();
  if (entry.has_tabulated()) coupling = &entry.tabulated();
  if (coupling == nullptr) return missing;
  // Every set numeric leaf of the coupling message; repeated points count as one field.
  std::vector<std::pair<const google::protobuf::Message*, std::string>> stack{{coupling, ""}};
  while (!stack.empty()) {
    auto [m, prefix] = stack.back();
    stack.pop_back();
    std::vector<const google::protobuf::FieldDescriptor*> fields;
    m->GetReflection()->ListFields(*m, &fields);
    for (const auto* f : fields) {
      const std::string name = prefix.empty() ? f->name() : prefix + "." + f->name();
      if (f->is_repeated() ||
          f->cpp_type() != google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE) {
        need(name);
      } else {
        stack.emplace_back(&m->GetReflection()->GetMessage(*m, f), name);
      }
    }
  }
  return missing;
}

}  // namespace despin::scenario
