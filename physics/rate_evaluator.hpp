#pragma once
// The rate evaluators: the one part of a cycle compiled per combination of
// kernel x pressure-term form x kernel symmetrisation (the template policies
// of the pair loop). The run loop (src/simulation.hpp) is compiled once per
// dimension and holds one RateEvaluator<Dim>, chosen at set-up by
// make_rate_evaluator from the deck's names; its virtual functions are called
// a few times per cycle, never per particle or pair. Every combination that
// the lists of physics/kernel.hpp and physics/pair_terms.hpp allow in Dim is
// instantiated by that one function (physics/rate_evaluator.cpp), from the
// same lists that give the deck its allowed values.
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "neighbour/pair_list.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/choice.hpp"
#include "physics/particles.hpp"
#include "physics/strength.hpp"
#include "physics/viscosity.hpp"

namespace sph::physics {

template <int Dim>
class RateEvaluator {
 public:
  virtual ~RateEvaluator() = default;
  /// Eqs. (3)-(5): p.dv_dt, p.drho_dt, p.de_dt (physics/equations.hpp).
  virtual void pair_rates(Particles<Dim>& p, const neighbour::HalfPairList& pairs, const MonaghanViscosity& viscosity,
                          const PressureTerms& terms) = 0;
  /// rho_i = sum_j m_j W_ij over the real particles (physics/density.hpp).
  virtual void summation_density(Particles<Dim>& p, const neighbour::HalfPairList& pairs) = 0;
  /// out_i = sum_j weight_j grad_i W_ij over the real particles (physics/gradient_sum.hpp).
  virtual void kernel_gradient_sum(const Particles<Dim>& p, const neighbour::HalfPairList& pairs,
                                   const std::vector<double>& weight,
                                   std::vector<typename Particles<Dim>::Vec>& out) = 0;
  /// out_i = sum_j weight_j (field_j - field_i) grad_i W_ij over the real particles (physics/gradient_sum.hpp).
  virtual void kernel_gradient_difference(const Particles<Dim>& p, const neighbour::HalfPairList& pairs,
                                          const std::vector<double>& weight, const std::vector<double>& field,
                                          std::vector<typename Particles<Dim>::Vec>& out) = 0;
  /// Material strength, eqs. (S2)-(S5) of physics/strength.hpp: adds the
  /// deviatoric stress's terms to p.dv_dt and p.de_dt (after pair_rates),
  /// sets p.dS_dt and strain_rate; shear_modulus per real particle
  /// (physics/strength_rates.hpp). std::invalid_argument for a pressure form
  /// without a pair stress (the deck refuses it). The tensor artificial
  /// stress of `terms` (T1)-(T5) is summed here too; `hoop` active in RZ (the
  /// scaled S~ and (A9)-(A12) of physics/axisymmetric.hpp, on its planar state).
  virtual void strength_rates(Particles<Dim>& p, const neighbour::HalfPairList& pairs,
                              const std::vector<double>& shear_modulus, std::vector<double>& strain_rate,
                              const PressureTerms& terms, const HoopStrength& hoop) = 0;
  /// The kernel W(r, h) itself (physics/kernel.hpp), for set-up tables, not pair loops.
  virtual double kernel_value(double r, double h) const = 0;
  /// The kernel's support in units of h (W = 0 for r >= support h).
  virtual double support() const = 0;
  /// Whether the pair rates take 8 partners per step; set_vectorised(false) forces the scalar rows.
  virtual bool vectorised() const = 0;
  virtual void set_vectorised(bool on) = 0;
  /// The continuity form of the pair rates: the paper's (3) (false) or the standard (3') (true).
  virtual void set_standard_continuity(bool on) = 0;
  /// The strength pass's velocity gradient: (S3) (false) or normalised (S3n) (true).
  virtual void set_normalised_velocity_gradient(bool on) = 0;
};

/// The names of one combination, as the deck gives them (resolved by the registry).
struct RateChoice {
  std::string kernel, formulation, symmetrisation;
};

/// The evaluator for the combination `choice` names; std::invalid_argument
/// for a name no list has or a kernel without this dimension (the deck has
/// refused both before this is called).
template <int Dim>
std::unique_ptr<RateEvaluator<Dim>> make_rate_evaluator(const RateChoice& choice);

}  // namespace sph::physics
