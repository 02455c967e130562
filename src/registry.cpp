#include "src/registry.hpp"

#include <sstream>

#include "physics/artificial_stress.hpp"
#include "physics/axisymmetric.hpp"
#include "physics/boundaries.hpp"
#include "physics/density.hpp"
#include "physics/eos.hpp"
#include "physics/gradh.hpp"
#include "physics/kernel.hpp"
#include "physics/pair_terms.hpp"
#include "physics/smoothing_length.hpp"
#include "physics/spall.hpp"
#include "physics/strength.hpp"
#include "physics/strength_rates.hpp"
#include "src/setup.hpp"

namespace sph::driver {

std::string dimensions_text(unsigned dims) {
  std::string out;
  for (int d = 1; d <= 3; ++d)
    if ((dims >> (d - 1)) & 1u) out += (out.empty() ? "" : "/") + std::to_string(d) + "D";
  return out;
}

const physics::Choice* ChoiceFamily::find(std::string_view name) const {
  for (const physics::Choice& c : entries)
    if (c.name == name) return &c;
  return nullptr;
}

std::size_t ChoiceFamily::index(std::string_view name) const {
  for (std::size_t k = 0; k < entries.size(); ++k)
    if (entries[k].name == name) return k;
  return entries.size();
}

std::string ChoiceFamily::allowed(int dim) const {
  std::vector<std::string_view> names;
  for (const physics::Choice& c : entries)
    if (dim == 0 || c.supports(dim)) names.push_back(c.name);
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += std::string(k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + std::string(names[k]);
  return out;
}

std::string ChoiceFamily::describe(const std::string& indent) const {
  std::ostringstream out;
  for (const physics::Choice& c : entries) {
    out << indent << c.name;
    if (c.dims != physics::all_dimensions) out << " (" << dimensions_text(c.dims) << ")";
    out << ": " << c.description << "\n";
  }
  return out.str();
}

const ChoiceFamily& kernels() {
  static const ChoiceFamily f{"numerics.kernel", choices_of<physics::Kernels>()};
  return f;
}
const ChoiceFamily& pressure_forms() {
  static const ChoiceFamily f{"numerics.formulation", choices_of<physics::PressureForms>()};
  return f;
}
const ChoiceFamily& symmetrisations() {
  static const ChoiceFamily f{"numerics.kernel_symmetrisation", choices_of<physics::Symmetrisations>()};
  return f;
}
const ChoiceFamily& equations_of_state() {
  static const ChoiceFamily f{"material.eos", choices_of<physics::EquationOfState>()};
  return f;
}
const ChoiceFamily& smoothing_length_rules() {
  static const ChoiceFamily f{"numerics.smoothing_length_rule", choices_of<physics::SmoothingLengthRule>()};
  return f;
}
const ChoiceFamily& density_modes() {
  static const ChoiceFamily f{"numerics.density", choices_of<physics::DensityModes>()};
  return f;
}
const ChoiceFamily& geometries() {
  static const ChoiceFamily f{"case.geometry", choices_of<physics::Geometries>()};
  return f;
}
const ChoiceFamily& schemes() {
  static const ChoiceFamily f{"numerics.scheme", choices_of<physics::Schemes>()};
  return f;
}
const ChoiceFamily& boundary_types() {
  static const ChoiceFamily f{"boundary.type", [] {
                                // the walls, then symmetry, then periodic
                                auto walls = choices_of<physics::Boundaries<3>::Wall>();
                                walls.push_back(physics::SymmetryPlane<3>::choice);
                                walls.push_back(physics::Periodic::choice);
                                return walls;
                              }()};
  return f;
}
const ChoiceFamily& block_shapes() {
  static const ChoiceFamily f{"block.shape", choices_of<BlockShapes>()};
  return f;
}
const ChoiceFamily& block_lattices() {
  static const ChoiceFamily f{"block.lattice", choices_of<BlockLattices>()};
  return f;
}
const ChoiceFamily& perturbations() {
  static const ChoiceFamily f{"perturbation.kind", choices_of<Perturbations>()};
  return f;
}

const ChoiceFamily& spall_models() {
  static const ChoiceFamily f{"material.spall_model", choices_of<physics::SpallModels>()};
  return f;
}

const ChoiceFamily& strength_models() {
  static const ChoiceFamily f{"material.strength", choices_of<physics::StrengthModels>()};
  return f;
}

const ChoiceFamily& velocity_gradients() {
  static const ChoiceFamily f{"numerics.velocity_gradient", choices_of<physics::VelocityGradients>()};
  return f;
}

const ChoiceFamily& damage_models() {
  static const ChoiceFamily f{"material.damage", choices_of<physics::DamageModels>()};
  return f;
}

const ChoiceFamily& artificial_stress_forms() {
  static const ChoiceFamily f{"artificial_stress.form", choices_of<physics::ArtificialStressForms>()};
  return f;
}

const std::vector<const ChoiceFamily*>& families() {
  static const std::vector<const ChoiceFamily*> all{&kernels(),
                                                    &pressure_forms(),
                                                    &symmetrisations(),
                                                    &smoothing_length_rules(),
                                                    &density_modes(),
                                                    &equations_of_state(),
                                                    &boundary_types(),
                                                    &block_shapes(),
                                                    &block_lattices(),
                                                    &perturbations(),
                                                    &schemes(),
                                                    &spall_models(),
                                                    &strength_models(),
                                                    &damage_models(),
                                                    &velocity_gradients(),
                                                    &artificial_stress_forms()};
  return all;
}

}  // namespace sph::driver
