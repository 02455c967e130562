#pragma once
// The paper's shock-tube runs of Fig. 1 (Buruchenko 2002 §1.1): which deck in
// the case folder, with which overrides. Shared by sod_report and its test.
#include <string>
#include <vector>

namespace sph::validation {

/// One of the paper's shock-tube runs (Fig. 1): a deck in the case folder (a link to cases/) and overrides.
struct SodVariant {
  std::string name;   ///< file stem
  std::string label;  ///< legend and table row
  std::string deck;   ///< file name in the case folder (validation/cases/sod_runs/, links to cases/)
  std::vector<std::string> overrides;
  bool in_paper;      ///< one of the paper's four runs (else a sensitivity run)
};

/// The paper's four runs - constant h, Benz, Steinmetz–Müller (400 equally
/// spaced particles) and constant h with 356 + 44 equal masses - and one
/// sensitivity run (equal masses with h = 2 dx per block).
std::vector<SodVariant> paper_sod_variants();

}  // namespace sph::validation
