#include "src/deck.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <cmath>
#include <set>
#include <sstream>

#include <toml++/toml.h>

namespace sph::driver {

namespace {

using K = KeyKind;
using Q = Quantity;

// The one declaration of every deck key.
const std::vector<KeySpec> kKeys = {
    {"case", "title", K::string, Q::dimensionless, "''", "free-text title of the case"},
    {"case", "dimension", K::integer, Q::dimensionless, "2", "spatial dimension: 1, 2 (planar, per unit depth) or 3"},
    {"numerics", "kernel", K::string, Q::dimensionless, "'cubic_spline'", "kernel: cubic_spline (Monaghan & Lattanzio 1985, the paper's) or wendland_c2 (2D/3D, no pairing instability; with kernel_symmetrisation mean_h)"},
    {"numerics", "smoothing_length_rule", K::string, Q::dimensionless, "'constant'", "smoothing-length rule: constant, benz (dh/dt = (h/d) div v), steinmetz_muller (neighbour-number control) or density (h rho^(1/d) kept at its initial value, set each cycle)"},
    {"numerics", "max_smoothing_length_factor", K::number, Q::dimensionless, "0", "density rule: h_i grows at most to this factor times its initial value (0: no limit); bounds the neighbour-list cutoff 2 h_max"},
    {"numerics", "density", K::string, Q::dimensionless, "'continuity'", "density: continuity (integrate eq. 3) or summation (rho_i = sum_j m_j W_ij each cycle)"},
    {"numerics", "kernel_symmetrisation", K::string, Q::dimensionless, "", "pair kernel for unequal h: mean_h, W(r, (h_i+h_j)/2), or mean_kernel, (W(r,h_i)+W(r,h_j))/2 (default mean_kernel for steinmetz_muller, else mean_h)"},
    {"numerics", "target_neighbours", K::number, Q::dimensionless, "0", "steinmetz_muller: target neighbour count N_s (0: the median count of the initial state)"},
    {"numerics", "background_pressure", K::number, Q::pressure, "0", "uniform pressure subtracted from P in the pair terms of eqs. (4)-(5) (no force or net work in a closed domain; keeps lattices stable where P >> rho c^2)"},
    {"numerics", "formulation", K::string, Q::dimensionless, "'paper'", "pressure terms: paper (eqs. 4-5 as printed, P_i/rho_i^2 + P_j/rho_j^2), volume ((P_i + P_j)/(rho_i rho_j), consistent with eq. 3 at material interfaces) or interface (Hu & Adams multi-phase: (V_i^2 + V_j^2) times the density-weighted pair pressure; hydrostatic rest across density jumps, but its energy term is not the p dV of eq. 3 across a jump: prefer volume for shocked solids)"},
    {"numerics", "courant", K::number, Q::dimensionless, "0.3", "C in the time step dt = C h/(c + v_max)"},
    {"numerics", "end_time", K::number, Q::time, "", "simulated time at which the run ends (required)"},
    {"numerics", "max_steps", K::integer, Q::dimensionless, "1000000000", "stop after this many cycles"},
    {"numerics", "neighbour_skin", K::number, Q::dimensionless, "0.2", "Verlet-list skin, as a fraction of the interaction radius 2 h_max"},
    {"viscosity", "alpha", K::number, Q::dimensionless, "1.0", "alpha of the Monaghan viscosity, eq. (6)"},
    {"viscosity", "beta", K::number, Q::dimensionless, "0.5", "beta of the Monaghan viscosity, eq. (6)"},
    {"viscosity", "epsilon", K::number, Q::dimensionless, "0.01", "epsilon of eq. (7)"},
    {"artificial_stress", "epsilon", K::number, Q::dimensionless, "0", "Monaghan (2000) artificial stress against the tensile instability: R_i = epsilon |P_i|/rho_i^2 for P_i < 0 (0 = off, the paper's method; 0.2 for fluids, 0.3 for solids)"},
    {"artificial_stress", "exponent", K::integer, Q::dimensionless, "4", "n of the pair repulsion (R_i + R_j) f^n, f = W(r)/W(dp)"},
    {"artificial_stress", "spacing_over_h", K::number, Q::dimensionless, "0.5", "dp/h, the mean particle spacing in smoothing lengths used in f = W(r)/W(dp)"},
    {"output", "enabled", K::boolean, Q::dimensionless, "true", "write .vtu snapshots and the .pvd series"},
    {"output", "directory", K::string, Q::dimensionless, "", "output folder (default out/<deck file name>)"},
    {"output", "interval", K::number, Q::time, "", "simulated time between snapshots (default end_time/20)"},
    {"output", "times", K::numbers, Q::time, "[]", "extra snapshot times (e.g. the paper's figure times)"},
    {"body_force", "gravity", K::numbers, Q::acceleration, "", "constant body force per unit mass, one value per dimension (default 0)"},
    {"perturbation", "kind", K::string, Q::dimensionless, "", "initial velocity perturbation: rayleigh_taylor (the paper's divergence-free mode, §1.2)"},
    {"perturbation", "u0", K::number, Q::velocity, "", "rayleigh_taylor: U0 (required)"},
    {"perturbation", "v0", K::number, Q::velocity, "", "rayleigh_taylor: V0 (required; U0 = V0 makes the field divergence-free)"},
    {"perturbation", "wavelength", K::number, Q::length, "", "rayleigh_taylor: lambda, k = 2 pi / lambda (required)"},
    {"perturbation", "interface", K::number, Q::length, "0", "rayleigh_taylor: height y0 of the contact"},
    {"boundary", "type", K::string, Q::dimensionless, "", "wall (straight, any orientation), circle_wall (fluid inside) or periodic (required)"},
    {"boundary", "point", K::numbers, Q::length, "", "wall: a point of the wall"},
    {"boundary", "normal", K::numbers, Q::dimensionless, "", "wall: normal pointing into the fluid (normalised on input)"},
    {"boundary", "centre", K::numbers, Q::length, "", "circle_wall: centre"},
    {"boundary", "radius", K::number, Q::length, "", "circle_wall: radius"},
    {"boundary", "axis", K::integer, Q::dimensionless, "", "periodic: axis (0 = x, 1 = y, 2 = z)"},
    {"boundary", "lower", K::number, Q::length, "", "periodic: lower end of the period"},
    {"boundary", "upper", K::number, Q::length, "", "periodic: upper end of the period"},
    {"material", "name", K::string, Q::dimensionless, "", "name the blocks refer to (required)"},
    {"material", "eos", K::string, Q::dimensionless, "", "ideal_gas | isothermal | mie_gruneisen (required)"},
    {"material", "minimum_pressure", K::number, Q::pressure, "", "spall cut-off P_min < 0 (minus the spall strength): a particle whose pressure falls below it fails and carries no tension from then on (physics/spall.hpp); none by default, the paper's hydro-only method"},
    {"material", "gamma", K::number, Q::dimensionless, "1.4", "ideal_gas: adiabatic index in P = (gamma - 1) rho e"},
    {"material", "sound_speed", K::number, Q::velocity, "", "isothermal: c in P = P0 + c^2 (rho - rho0) (required)"},
    {"material", "reference_density", K::number, Q::density, "", "isothermal: rho0 (default 0); mie_gruneisen: rho0 (default from library)"},
    {"material", "reference_pressure", K::number, Q::pressure, "0", "isothermal: P0"},
    {"material", "library", K::string, Q::dimensionless, "", "mie_gruneisen: Table 1 material (copper, aluminium, zinc) giving k1, k2, k3, gruneisen, reference_density"},
    {"material", "k1", K::number, Q::pressure, "", "mie_gruneisen: k1 of eq. (9) (default from library)"},
    {"material", "k2", K::number, Q::pressure, "", "mie_gruneisen: k2 of eq. (9) (default from library)"},
    {"material", "k3", K::number, Q::pressure, "", "mie_gruneisen: k3 of eq. (9) (default from library)"},
    {"material", "gruneisen", K::number, Q::dimensionless, "", "mie_gruneisen: Gamma of eq. (9) (default from library)"},
    {"material", "form", K::string, Q::dimensionless, "'consistent'", "mie_gruneisen: consistent (Gamma rho = Gamma0 rho0, PUFF) or literal (Gamma constant)"},
    {"block", "material", K::string, Q::dimensionless, "", "name of the block's material (required)"},
    {"block", "shape", K::string, Q::dimensionless, "'lattice'", "lattice (rectangular, optionally rotated) or rings (concentric, 2D)"},
    {"block", "rotation", K::number, Q::angle, "0", "lattice: rotation of the lattice about `lower` (2D), e.g. \"72 deg\""},
    {"block", "centre", K::numbers, Q::length, "", "rings: centre (required)"},
    {"block", "inner_radius", K::number, Q::length, "0", "rings: inner radius of the first ring's cell"},
    {"block", "outer_radius", K::number, Q::length, "", "rings: outer radius of the last ring's cell (required)"},
    {"block", "ring_spacing", K::number, Q::length, "", "rings: radial distance between rings (required)"},
    {"block", "arc_spacing", K::number, Q::length, "", "rings: distance between particles along a ring (required)"},
    {"block", "hydrostatic", K::boolean, Q::dimensionless, "false", "stratify the density for rest under [body_force] gravity (isothermal EOS: rho = density exp(g.(x - reference_point)/c^2))"},
    {"block", "reference_point", K::numbers, Q::length, "", "hydrostatic: where the density is `density` (default the origin)"},
    {"block", "lower", K::numbers, Q::length, "", "lower corner of the lattice, one value per dimension (required)"},
    {"block", "count", K::integers, Q::dimensionless, "", "particles along each axis (required)"},
    {"block", "spacing", K::number, Q::length, "", "lattice: spacing (this or size required); mass = density * spacing^dimension"},
    {"block", "size", K::numbers, Q::length, "", "lattice: extent along each axis instead of spacing; count[a] cells across size[a], spacing size[a]/count[a] per axis (mean spacing = geometric mean)"},
    {"block", "smoothing_length", K::number, Q::length, "", "initial smoothing length h (default 2 * spacing; rings: 2 sqrt(ring_spacing arc_spacing))"},
    {"block", "density", K::number, Q::density, "", "initial density (default the material's reference density)"},
    {"block", "specific_internal_energy", K::number, Q::specific_energy, "0", "initial specific internal energy e"},
    {"block", "velocity", K::numbers, Q::velocity, "", "initial velocity, one value per dimension (default 0)"},
};

const KeySpec& spec_of(const std::string& section, const std::string& key) {
  for (const KeySpec& s : kKeys)
    if (section == s.section && key == s.key) return s;
  throw std::logic_error("deck key " + section + "." + key + " is not declared");
}

/// Where a value came from, for messages.
struct Source {
  std::string file;
  std::set<std::string> overridden;

  std::string where(const std::string& path, const toml::node* node) const {
    if (overridden.count(path)) return file + ": --set " + path;
    if (node && node->source().begin.line > 0)
      return file + ":" + std::to_string(node->source().begin.line) + ": " + path;
    return file + ": " + path;
  }
  [[noreturn]] void fail(const std::string& path, const toml::node* node, const std::string& what) const {
    throw DeckError(where(path, node) + ": " + what);
  }
};

std::string show(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

/// Reads the keys of one table, each looked up in the declaration, and rejects
/// keys the declaration does not list for it.
class Section {
 public:
  Section(const toml::table* table, std::string section, std::string path, const Source& src)
      : table_(table), section_(std::move(section)), path_(std::move(path)), src_(src) {}

  bool has(const std::string& key) const { return table_ && table_->contains(key); }

  double number(const std::string& key) { return to_number(value_node(key), key); }
  long integer(const std::string& key) {
    const toml::node* n = value_node(key);
    if (!n->is_integer()) src_.fail(path(key), n, "must be an integer");
    return static_cast<long>(n->as_integer()->get());
  }
  std::string string(const std::string& key) {
    const toml::node* n = value_node(key);
    if (!n->is_string()) src_.fail(path(key), n, "must be a string");
    return n->as_string()->get();
  }
  bool boolean(const std::string& key) {
    const toml::node* n = value_node(key);
    if (!n->is_boolean()) src_.fail(path(key), n, "must be true or false");
    return n->as_boolean()->get();
  }
  std::vector<double> numbers(const std::string& key, std::size_t size) {
    const toml::array* a = array(key, size);
    std::vector<double> out;
    for (const toml::node& n : *a) out.push_back(to_number(&n, key));
    return out;
  }
  /// An array of any length.
  std::vector<double> numbers_any(const std::string& key) {
    const toml::node* n = value_node(key);
    const toml::array* a = n->as_array();
    if (!a) src_.fail(path(key), n, "must be an array");
    std::vector<double> out;
    for (const toml::node& e : *a) out.push_back(to_number(&e, key));
    return out;
  }
  std::vector<long> integers(const std::string& key, std::size_t size) {
    const toml::array* a = array(key, size);
    std::vector<long> out;
    for (const toml::node& n : *a) {
      if (!n.is_integer()) src_.fail(path(key), &n, "must be an array of integers");
      out.push_back(static_cast<long>(n.as_integer()->get()));
    }
    return out;
  }

  /// Check a value read from `key`; `ok` false raises "must be <rule> (got v)".
  void require(bool ok, const std::string& key, const std::string& rule, const std::string& got) const {
    if (!ok) src_.fail(path(key), table_ ? table_->get(key) : nullptr, "must be " + rule + " (got " + got + ")");
  }
  void require(bool ok, const std::string& key, const std::string& rule, double got) const {
    require(ok, key, rule, show(got));
  }

  /// Reject every key of the table not in `allowed` (all declared keys of the
  /// section when empty).
  void reject_unknown(const std::vector<std::string>& allowed = {}, const std::string& context = "") const {
    if (!table_) return;
    for (const auto& [k, node] : *table_) {
      const std::string key(k.str());
      bool known = false;
      if (allowed.empty()) {
        for (const KeySpec& s : kKeys) known |= section_ == s.section && key == s.key;
      } else {
        known = std::find(allowed.begin(), allowed.end(), key) != allowed.end();
      }
      if (!known) {
        std::string list;
        for (const KeySpec& s : kKeys)
          if (section_ == s.section && (allowed.empty() || std::count(allowed.begin(), allowed.end(), s.key)))
            list += list.empty() ? s.key : std::string(", ") + s.key;
        src_.fail(path(key), &node, "unknown key" + context + " (known: " + list + ")");
      }
    }
  }

  std::string path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  /// The key's node, or its declared default, or a "required" error.
  const toml::node* value_node(const std::string& key) {
    const KeySpec& spec = spec_of(section_, key);
    if (const toml::node* n = table_ ? table_->get(key) : nullptr) return n;
    if (*spec.default_text == '\0') src_.fail(path(key), nullptr, "required key is missing (" + std::string(spec.description) + ")");
    defaults_.push_back(toml::parse(std::string("v = ") + spec.default_text));
    return defaults_.back().get("v");
  }
  const toml::array* array(const std::string& key, std::size_t size) {
    const toml::node* n = value_node(key);
    const toml::array* a = n->as_array();
    if (!a) src_.fail(path(key), n, "must be an array of " + std::to_string(size) + " values");
    if (a->size() != size)
      src_.fail(path(key), n, "must have " + std::to_string(size) + " values, one per dimension (got " +
                                  std::to_string(a->size()) + ")");
    return a;
  }
  double to_number(const toml::node* n, const std::string& key) const {
    const Quantity q = spec_of(section_, key).quantity;
    double v = 0.0;
    if (n->is_number()) {
      v = n->value<double>().value();
    } else if (n->is_string()) {
      try {
        v = parse_with_unit(n->as_string()->get(), q);
      } catch (const std::invalid_argument& e) {
        src_.fail(path(key), n, e.what());
      }
    } else {
      src_.fail(path(key), n, std::string("must be a number (SI, ") + si_unit(q) + ") or a string with a " +
                                  quantity_name(q) + " unit");
    }
    if (!std::isfinite(v)) src_.fail(path(key), n, "must be finite");
    return v;
  }

  const toml::table* table_;
  std::string section_, path_;
  const Source& src_;
  std::vector<toml::table> defaults_;
};

/// Apply one "a.b.c=value" override to the document.
void apply_override(toml::table& root, const std::string& text, Source& src) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw DeckError(src.file + ": --set '" + text + "': expected section.key=value");
  const std::string path = text.substr(0, eq), value_text = text.substr(eq + 1);
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // The value as TOML ("0.5", "[1, 2]", "'x'"); anything else is a string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value_text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", value_text);
  }
  toml::node* here = &root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const bool last = k + 1 == parts.size();
    if (auto* table = here->as_table()) {
      if (last) {
        table->insert_or_assign(part, *parsed.get("v"));
      } else {
        if (!table->contains(part)) table->insert(part, toml::table{});
        here = table->get(part);
      }
    } else if (auto* array = here->as_array()) {
      if (part.empty() || !std::all_of(part.begin(), part.end(), [](unsigned char ch) { return std::isdigit(ch); }))
        throw DeckError(src.file + ": --set " + path + ": '" + part + "' must be an index into the array");
      const std::size_t index = std::stoul(part);
      if (index >= array->size())
        throw DeckError(src.file + ": --set " + path + ": index " + part + " is past the end (the deck has " +
                        std::to_string(array->size()) + ")");
      if (last) throw DeckError(src.file + ": --set " + path + ": cannot replace a whole array entry");
      here = array->get(index);
    } else {
      throw DeckError(src.file + ": --set " + path + ": '" + parts[k - 1] + "' is not a table");
    }
  }
  // Record the path as written in messages (block.1.density).
  src.overridden.insert(path);
}

physics::EquationOfState read_eos(Section& s, const std::string& eos, double& reference_density) {
  if (eos == "ideal_gas") {
    s.reject_unknown({"name", "eos", "minimum_pressure", "gamma"}, " for eos 'ideal_gas'");
    const double gamma = s.number("gamma");
    s.require(gamma > 1.0, "gamma", "> 1 (gamma = 1 gives zero pressure)", gamma);
    return physics::IdealGas{gamma};
  }
  if (eos == "isothermal") {
    s.reject_unknown({"name", "eos", "minimum_pressure", "sound_speed", "reference_density", "reference_pressure"}, " for eos 'isothermal'");
    physics::IsothermalGas g;
    g.sound_speed = s.number("sound_speed");
    s.require(g.sound_speed > 0.0, "sound_speed", "> 0", g.sound_speed);
    g.reference_density = s.has("reference_density") ? s.number("reference_density") : 0.0;
    s.require(g.reference_density >= 0.0, "reference_density", ">= 0", g.reference_density);
    g.reference_pressure = s.number("reference_pressure");
    reference_density = g.reference_density;
    return g;
  }
  if (eos == "mie_gruneisen") {
    s.reject_unknown({"name", "eos", "minimum_pressure", "library", "k1", "k2", "k3", "gruneisen", "reference_density", "form"},
                     " for eos 'mie_gruneisen'");
    physics::MieGruneisen mg;
    const bool from_library = s.has("library");
    if (from_library) {
      const std::string lib = s.string("library");
      s.require(physics::table1_material(lib, mg), "library", "one of copper, aluminium, zinc", "'" + lib + "'");
    }
    auto take = [&](const char* key, double& target) {
      if (s.has(key) || !from_library) target = s.number(key);
    };
    take("k1", mg.k1);
    take("k2", mg.k2);
    take("k3", mg.k3);
    take("gruneisen", mg.gamma0);
    take("reference_density", mg.rho0);
    s.require(mg.k1 > 0.0, "k1", "> 0", mg.k1);
    s.require(mg.rho0 > 0.0, "reference_density", "> 0", mg.rho0);
    s.require(mg.gamma0 >= 0.0, "gruneisen", ">= 0", mg.gamma0);
    const std::string form = s.string("form");
    s.require(form == "consistent" || form == "literal", "form", "consistent or literal", "'" + form + "'");
    mg.form = form == "literal" ? physics::MieGruneisen::Form::literal : physics::MieGruneisen::Form::consistent;
    reference_density = mg.rho0;
    return mg;
  }
  s.require(false, "eos", "ideal_gas, isothermal or mie_gruneisen", "'" + eos + "'");
  return {};
}

const toml::table* subtable(const toml::table& root, const char* name, const Source& src) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (!n->is_table()) src.fail(name, n, "must be a table [" + std::string(name) + "]");
  return n->as_table();
}

/// The entries of an array of tables [[name]].
std::vector<const toml::table*> entries(const toml::table& root, const char* name, const Source& src) {
  std::vector<const toml::table*> out;
  const toml::node* n = root.get(name);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) src.fail(name, n, "must be an array of tables [[" + std::string(name) + "]]");
  for (const toml::node& e : *a) {
    if (!e.is_table()) src.fail(name, &e, "every entry must be a table [[" + std::string(name) + "]]");
    out.push_back(e.as_table());
  }
  return out;
}

}  // namespace

const std::vector<KeySpec>& deck_keys() { return kKeys; }

std::string describe_deck_keys() {
  std::ostringstream out;
  std::string section;
  for (const KeySpec& s : kKeys) {
    if (section != s.section) {
      section = s.section;
      const bool list = section == "material" || section == "block";
      out << (out.tellp() > 0 ? "\n" : "") << (list ? "[[" : "[") << section << (list ? "]]" : "]") << "\n";
    }
    out << "  " << s.key;
    if (s.quantity != Quantity::dimensionless) out << " [" << si_unit(s.quantity) << "]";
    if (*s.default_text) out << " = " << s.default_text;
    out << "\n      " << s.description << "\n";
  }
  return out.str();
}

Deck load_deck(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  Source src{file.string(), {}};
  if (!std::ifstream(file)) throw DeckError(src.file + ": cannot read the deck (no such file, or not readable)");
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw DeckError(src.file + ":" + std::to_string(e.source().begin.line) + ": not valid TOML: " +
                    std::string(e.description()));
  } catch (const std::exception& e) {
    throw DeckError(src.file + ": cannot read: " + e.what());
  }
  for (const std::string& o : overrides) apply_override(root, o, src);

  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    static const char* sections[] = {"case", "numerics", "viscosity", "output", "material", "block", "boundary", "body_force", "perturbation", "artificial_stress"};
    if (std::none_of(std::begin(sections), std::end(sections), [&](const char* s) { return key == s; }))
      src.fail(key, &node, "unknown section (known: case, numerics, viscosity, artificial_stress, output, body_force, perturbation, [[material]], [[block]], [[boundary]])");
  }

  Deck deck;
  deck.file = file;

  Section c(subtable(root, "case", src), "case", "case", src);
  c.reject_unknown();
  deck.title = c.string("title");
  const long dimension = c.integer("dimension");
  c.require(dimension >= 1 && dimension <= 3, "dimension", "1, 2 or 3", static_cast<double>(dimension));
  deck.dimension = static_cast<int>(dimension);
  const std::size_t dim = static_cast<std::size_t>(deck.dimension);

  Section n(subtable(root, "numerics", src), "numerics", "numerics", src);
  n.reject_unknown();
  deck.kernel = n.string("kernel");
  n.require(deck.kernel == "cubic_spline" || (deck.kernel == "wendland_c2" && dim >= 2), "kernel",
            dim >= 2 ? "cubic_spline or wendland_c2" : "cubic_spline (wendland_c2 is 2D/3D)", "'" + deck.kernel + "'");
  deck.smoothing_length_rule = n.string("smoothing_length_rule");
  const std::string& rule = deck.smoothing_length_rule;
  n.require(rule == "constant" || rule == "benz" || rule == "steinmetz_muller" || rule == "density",
            "smoothing_length_rule", "constant, benz, steinmetz_muller or density", "'" + rule + "'");
  deck.max_smoothing_length_factor = n.number("max_smoothing_length_factor");
  n.require(deck.max_smoothing_length_factor == 0.0 || deck.max_smoothing_length_factor >= 1.0,
            "max_smoothing_length_factor", "0 or >= 1", deck.max_smoothing_length_factor);
  n.require(deck.max_smoothing_length_factor == 0.0 || deck.smoothing_length_rule == "density",
            "max_smoothing_length_factor", "used only with smoothing_length_rule = density",
            deck.max_smoothing_length_factor);
  deck.density = n.string("density");
  n.require(deck.density == "continuity" || deck.density == "summation", "density", "continuity or summation",
            "'" + deck.density + "'");
  deck.kernel_symmetrisation = n.has("kernel_symmetrisation") ? n.string("kernel_symmetrisation")
                               : rule == "steinmetz_muller" ? "mean_kernel"
                                                            : "mean_h";
  n.require(deck.kernel_symmetrisation == "mean_h" || deck.kernel_symmetrisation == "mean_kernel",
            "kernel_symmetrisation", "mean_h or mean_kernel", "'" + deck.kernel_symmetrisation + "'");
  n.require(deck.kernel != "wendland_c2" || deck.kernel_symmetrisation == "mean_h", "kernel_symmetrisation",
            "mean_h with kernel wendland_c2", "'" + deck.kernel_symmetrisation + "'");
  deck.target_neighbours = n.number("target_neighbours");
  n.require(deck.target_neighbours >= 0.0, "target_neighbours", ">= 0", deck.target_neighbours);
  deck.pressure_terms.background_pressure = n.number("background_pressure");
  n.require(std::isfinite(deck.pressure_terms.background_pressure), "background_pressure", "finite",
            deck.pressure_terms.background_pressure);
  deck.formulation = n.string("formulation");
  n.require(deck.formulation == "paper" || deck.formulation == "volume" || deck.formulation == "interface",
            "formulation", "paper, volume or interface",
            "'" + deck.formulation + "'");
  deck.courant = n.number("courant");
  n.require(deck.courant > 0.0 && deck.courant <= 1.0, "courant", "in (0, 1]", deck.courant);
  deck.end_time = n.number("end_time");
  n.require(deck.end_time > 0.0, "end_time", "> 0", deck.end_time);
  deck.max_steps = n.integer("max_steps");
  n.require(deck.max_steps >= 1, "max_steps", ">= 1", static_cast<double>(deck.max_steps));
  deck.neighbour_skin = n.number("neighbour_skin");
  n.require(deck.neighbour_skin >= 0.0 && deck.neighbour_skin <= 2.0, "neighbour_skin", "in [0, 2]", deck.neighbour_skin);

  Section v(subtable(root, "viscosity", src), "viscosity", "viscosity", src);
  v.reject_unknown();
  deck.viscosity.alpha = v.number("alpha");
  v.require(deck.viscosity.alpha >= 0.0, "alpha", ">= 0", deck.viscosity.alpha);
  deck.viscosity.beta = v.number("beta");
  v.require(deck.viscosity.beta >= 0.0, "beta", ">= 0", deck.viscosity.beta);
  deck.viscosity.epsilon = v.number("epsilon");
  v.require(deck.viscosity.epsilon > 0.0, "epsilon", "> 0 (it keeps mu_ij finite for close pairs)", deck.viscosity.epsilon);

  Section as(subtable(root, "artificial_stress", src), "artificial_stress", "artificial_stress", src);
  as.reject_unknown();
  auto& stress = deck.pressure_terms.artificial_stress;
  stress.epsilon = as.number("epsilon");
  as.require(stress.epsilon >= 0.0, "epsilon", ">= 0", stress.epsilon);
  const long exponent = as.integer("exponent");
  as.require(exponent >= 1 && exponent <= 8, "exponent", "an integer in [1, 8]", static_cast<double>(exponent));
  stress.exponent = static_cast<int>(exponent);
  stress.spacing_over_h = as.number("spacing_over_h");
  as.require(stress.spacing_over_h > 0.0 && stress.spacing_over_h < 2.0, "spacing_over_h", "in (0, 2)",
             stress.spacing_over_h);

  Section o(subtable(root, "output", src), "output", "output", src);
  o.reject_unknown();
  deck.output_enabled = o.boolean("enabled");
  deck.output_directory = o.has("directory") ? std::filesystem::path(o.string("directory"))
                                             : std::filesystem::path("out") / file.stem();
  deck.output_interval = o.has("interval") ? o.number("interval") : deck.end_time / 20.0;
  o.require(deck.output_interval > 0.0, "interval", "> 0", deck.output_interval);
  deck.output_times = o.numbers_any("times");
  for (double t : deck.output_times) o.require(t > 0.0, "times", "> 0", t);

  Section bf(subtable(root, "body_force", src), "body_force", "body_force", src);
  bf.reject_unknown();
  deck.gravity = bf.has("gravity") ? bf.numbers("gravity", dim) : std::vector<double>(dim, 0.0);

  Section pt(subtable(root, "perturbation", src), "perturbation", "perturbation", src);
  pt.reject_unknown();
  if (pt.has("kind")) {
    deck.perturbation.kind = pt.string("kind");
    pt.require(deck.perturbation.kind == "rayleigh_taylor", "kind", "rayleigh_taylor", "'" + deck.perturbation.kind + "'");
    pt.require(dim == 2, "kind", "used in a 2D deck", static_cast<double>(dim));
    deck.perturbation.u0 = pt.number("u0");
    deck.perturbation.v0 = pt.number("v0");
    deck.perturbation.wavelength = pt.number("wavelength");
    pt.require(deck.perturbation.wavelength > 0.0, "wavelength", "> 0", deck.perturbation.wavelength);
    deck.perturbation.interface = pt.number("interface");
  }

  const auto boundaries = entries(root, "boundary", src);
  for (std::size_t k = 0; k < boundaries.size(); ++k) {
    Section s(boundaries[k], "boundary", "boundary." + std::to_string(k), src);
    BoundarySpec b;
    b.type = s.string("type");
    if (b.type == "wall") {
      s.reject_unknown({"type", "point", "normal"}, " for a wall");
      b.point = s.numbers("point", dim);
      b.normal = s.numbers("normal", dim);
      double len = 0.0;
      for (double c : b.normal) len += c * c;
      s.require(len > 0.0, "normal", "a non-zero vector", std::sqrt(len));
      for (double& c : b.normal) c /= std::sqrt(len);
    } else if (b.type == "circle_wall") {
      s.reject_unknown({"type", "centre", "radius"}, " for a circle_wall");
      s.require(dim == 2, "type", "circle_wall in a 2D deck", static_cast<double>(dim));
      b.centre = s.numbers("centre", dim);
      b.radius = s.number("radius");
      s.require(b.radius > 0.0, "radius", "> 0", b.radius);
    } else if (b.type == "periodic") {
      s.reject_unknown({"type", "axis", "lower", "upper"}, " for a periodic boundary");
      b.axis = static_cast<int>(s.integer("axis"));
      s.require(b.axis >= 0 && b.axis < static_cast<int>(dim), "axis", "0 .. dimension - 1", b.axis);
      b.lower = s.number("lower");
      b.upper = s.number("upper");
      s.require(b.upper > b.lower, "upper", "> lower", b.upper);
    } else {
      s.require(false, "type", "wall, circle_wall or periodic", "'" + b.type + "'");
    }
    deck.boundaries.push_back(std::move(b));
  }

  const auto materials = entries(root, "material", src);
  if (materials.empty()) src.fail("material", nullptr, "the deck defines no [[material]]");
  for (std::size_t k = 0; k < materials.size(); ++k) {
    Section s(materials[k], "material", "material." + std::to_string(k), src);
    MaterialSpec m;
    m.name = s.string("name");
    for (const MaterialSpec& other : deck.materials)
      s.require(other.name != m.name, "name", "unique", "'" + m.name + "' twice");
    m.eos = read_eos(s, s.string("eos"), m.reference_density);
    if (s.has("minimum_pressure")) {
      m.spall.minimum_pressure = s.number("minimum_pressure");
      s.require(m.spall.minimum_pressure < 0.0, "minimum_pressure", "< 0 (a tension)", m.spall.minimum_pressure);
    }
    deck.materials.push_back(std::move(m));
  }

  const auto blocks = entries(root, "block", src);
  if (blocks.empty()) src.fail("block", nullptr, "the deck defines no [[block]] of particles");
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    Section s(blocks[k], "block", "block." + std::to_string(k), src);
    s.reject_unknown();
    BlockSpec b;
    b.shape = s.string("shape");
    s.require(b.shape == "lattice" || b.shape == "rings", "shape", "lattice or rings", "'" + b.shape + "'");
    const std::string material = s.string("material");
    const auto it = std::find_if(deck.materials.begin(), deck.materials.end(),
                                 [&](const MaterialSpec& m) { return m.name == material; });
    std::string names;
    for (const MaterialSpec& m : deck.materials) names += (names.empty() ? "" : ", ") + m.name;
    s.require(it != deck.materials.end(), "material", "a [[material]] name (" + names + ")", "'" + material + "'");
    b.material = static_cast<std::size_t>(it - deck.materials.begin());
    if (b.shape == "lattice") {
      s.reject_unknown({"material", "shape", "lower", "count", "spacing", "size", "rotation", "smoothing_length", "density",
                        "specific_internal_energy", "velocity", "hydrostatic", "reference_point"},
                       " for shape 'lattice'");
      b.lower = s.numbers("lower", dim);
      b.count = s.integers("count", dim);
      for (long c : b.count) s.require(c >= 1, "count", ">= 1 along every axis", static_cast<double>(c));
      s.require(s.has("spacing") != s.has("size"), s.has("size") ? "size" : "spacing", "one of spacing or size",
                "both or neither");
      if (s.has("size")) {  // count[a] cells across size[a]: spacing size[a]/count[a] along each axis
        const std::vector<double> size = s.numbers("size", dim);
        double volume = 1.0;
        for (std::size_t a = 0; a < dim; ++a) {
          s.require(size[a] > 0.0, "size", "> 0 along every axis", size[a]);
          b.cell.push_back(size[a] / static_cast<double>(b.count[a]));
          volume *= b.cell.back();
        }
        b.spacing = std::pow(volume, 1.0 / dim);  // the mean spacing (default h = 2 spacing)
      } else {
        b.spacing = s.number("spacing");
        s.require(b.spacing > 0.0, "spacing", "> 0", b.spacing);
        b.cell.assign(static_cast<std::size_t>(dim), b.spacing);
      }
      b.rotation = s.number("rotation");
      s.require(b.rotation == 0.0 || dim == 2, "rotation", "0 outside 2D", b.rotation);
    } else {
      s.reject_unknown({"material", "shape", "centre", "inner_radius", "outer_radius", "ring_spacing", "arc_spacing",
                        "smoothing_length", "density", "specific_internal_energy", "velocity"},
                       " for shape 'rings'");
      s.require(dim == 2, "shape", "rings in a 2D deck", static_cast<double>(dim));
      b.centre = s.numbers("centre", dim);
      b.inner_radius = s.number("inner_radius");
      b.outer_radius = s.number("outer_radius");
      b.ring_spacing = s.number("ring_spacing");
      b.arc_spacing = s.number("arc_spacing");
      s.require(b.inner_radius >= 0.0, "inner_radius", ">= 0", b.inner_radius);
      s.require(b.ring_spacing > 0.0, "ring_spacing", "> 0", b.ring_spacing);
      s.require(b.arc_spacing > 0.0, "arc_spacing", "> 0", b.arc_spacing);
      s.require(b.outer_radius >= b.inner_radius + b.ring_spacing, "outer_radius", ">= inner_radius + ring_spacing",
                b.outer_radius);
      b.spacing = std::sqrt(b.ring_spacing * b.arc_spacing);
    }
    b.smoothing_length = s.has("smoothing_length") ? s.number("smoothing_length") : 2.0 * b.spacing;
    s.require(b.smoothing_length > 0.0, "smoothing_length", "> 0", b.smoothing_length);
    if (s.has("density")) {
      b.density = s.number("density");
    } else {
      s.require(it->reference_density > 0.0, "density", "given (material '" + material + "' has no reference density)",
                "nothing");
      b.density = it->reference_density;
    }
    s.require(b.density > 0.0, "density", "> 0", b.density);
    b.specific_internal_energy = s.number("specific_internal_energy");
    b.velocity = s.has("velocity") ? s.numbers("velocity", dim) : std::vector<double>(dim, 0.0);
    if (b.shape == "lattice") {
      b.hydrostatic = s.boolean("hydrostatic");
      b.reference_point = s.has("reference_point") ? s.numbers("reference_point", dim) : std::vector<double>(dim, 0.0);
      if (b.hydrostatic)
        s.require(std::holds_alternative<physics::IsothermalGas>(it->eos), "hydrostatic",
                  "used with an isothermal material", "material '" + material + "'");
    }
    deck.blocks.push_back(std::move(b));
  }
  return deck;
}

}  // namespace sph::driver
