#include "src/deck.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "src/deck_schema.hpp"
#include "src/initial_fields.hpp"

namespace sph::driver {

namespace {

int line_of(const toml::node* n) { return n ? static_cast<int>(n->source().begin.line) : 0; }

/// The deck file, the paths --set replaced and, for a resolved record, its
/// lines (whose comments carry the origins).
struct Source {
  std::string file;
  std::set<std::string> overridden;
  std::vector<std::string> lines;
  bool record = false;  ///< the file is a resolved record (resolved_toml)

  /// The path, or a table or entry holding it, was replaced by --set.
  bool is_overridden(std::string path) const {
    for (;;) {
      if (overridden.count(path)) return true;
      const auto dot = path.find_last_of(".[");  // block.0.velocity[1]: block.0.velocity
      if (dot == std::string::npos) return false;
      path.resize(dot);
    }
  }
  /// A --set below `path` (--set body_force.gravity.0=1 made gravity a table):
  /// the argument as written, or "".
  std::string override_below(const std::string& path) const {
    const auto it = overridden.lower_bound(path + ".");
    return it != overridden.end() && it->rfind(path + ".", 0) == 0 ? *it : std::string();
  }
  std::string where(const std::string& path, int line) const {
    if (is_overridden(path)) return file + ": --set " + path;
    if (const std::string below = override_below(path); !below.empty()) return file + ": --set " + below;
    if (line > 0) return file + ":" + std::to_string(line) + ": " + path;
    return file + ": " + path;
  }
  [[noreturn]] void fail(const std::string& path, int line, const std::string& what) const {
    throw DeckError(where(path, line) + ": " + what);
  }
  /// Where a value given in the file came from: "--set", "deck line N", or
  /// in a resolved record the origin its comment names.
  std::string origin(const std::string& path, const toml::node& n) const {
    if (is_overridden(path)) return "--set";
    if (record) {
      const auto end = n.source().end;
      if (end.line >= 1 && end.line <= lines.size() && end.column >= 1) {
        const std::string& text = lines[end.line - 1];
        static const std::regex comment(R"(^\s*#\s*\[[^\]]*\]\s*(default|deck line \d+|--set|derived: .*\S)\s*$)");
        std::smatch m;
        // toml++ counts columns in code points: find the byte after the value.
        std::size_t byte = 0;
        for (std::size_t points = 1; byte < text.size() && points < end.column; ++points) do
            ++byte;
          while (byte < text.size() && (static_cast<unsigned char>(text[byte]) & 0xC0u) == 0x80u);
        const std::string rest = text.substr(byte);
        if (std::regex_match(rest, m, comment)) return m[1];
      }
    }
    return "deck line " + std::to_string(line_of(&n));
  }
};

const char* const kRecordHeader =
    "# sph resolved deck: every key after defaults and --set, values in SI; comments: [unit] origin";

// ---------------------------------------------------------------------------
// Values

/// 2^53: a double holds every integer up to it in size exactly, and not 2^53 + 1.
constexpr std::int64_t kExactIntegers = std::int64_t{1} << 53;

/// An integer in a number key beyond 2^53: a double does not hold every such
/// integer (2^53 + 1 is read as 2^53), so the deck may not get what it wrote.
[[noreturn]] void fail_inexact(const std::string& text, const std::string& path, int line, const Source& src) {
  char held[64];
  std::snprintf(held, sizeof held, "%.0f", std::strtod(text.c_str(), nullptr));
  src.fail(path, line,
           "an integer must be at most 2^53 = 9007199254740992 in size, the integers a double holds exactly (got " +
               text + ", held as " + held + "); write " + text + ".0 if an approximate value is meant");
}

/// The whole number a string value starts with ("123 s": "123"), or "" when it
/// starts with no number or with one that has a fraction or an exponent.
std::string leading_integer(const std::string& text) {
  const auto at = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0; };
  std::size_t k = 0;
  while (at(k) && std::isspace(at(k))) ++k;  // as strtod
  const std::size_t start = k;
  if (at(k) == '+' || at(k) == '-') ++k;
  const std::size_t first = k;
  while (at(k) && std::isdigit(at(k))) ++k;
  if (k == first || (k < text.size() && std::string_view(".eExX").find(text[k]) != std::string_view::npos))
    return "";  // no digits, a fraction, an exponent or hexadecimal
  return text.substr(start, k - start);
}

/// A whole number's text (leading_integer) is larger than 2^53 in size; in
/// digits, since strtod would round 2^53 + 1 to 2^53.
bool beyond_2_53(const std::string& whole) {
  std::size_t k = whole.find_first_not_of("+-");
  if (k == std::string::npos) return false;
  k = whole.find_first_not_of('0', k);
  if (k == std::string::npos) return false;
  const std::string digits = whole.substr(k), limit = std::to_string(kExactIntegers);
  return digits.size() != limit.size() ? digits.size() > limit.size() : digits > limit;
}

double to_number(const toml::node& n, Quantity q, const std::string& path, const Source& src) {
  double v = 0.0;
  if (const auto* i = n.as_integer()) {
    // (never value<double>(): it is empty for an integer a double cannot hold
    // exactly, past 2^53, and .value() threw bad_optional_access; found by
    // fuzz/fuzz_deck.cpp. Such an integer is refused instead.)
    const std::int64_t x = i->get();
    if (x > kExactIntegers || x < -kExactIntegers) fail_inexact(std::to_string(x), path, line_of(&n), src);
    v = static_cast<double>(x);
  } else if (const auto* f = n.as_floating_point()) {
    v = f->get();
  } else if (n.is_string()) {
    // "9007199254740993 s", or an integer --set could not take as TOML (beyond 64 bits)
    const std::string& text = n.as_string()->get();
    if (const std::string whole = leading_integer(text); beyond_2_53(whole))
      fail_inexact(whole, path, line_of(&n), src);
    try {
      v = parse_with_unit(text, q);
    } catch (const std::invalid_argument& e) {
      src.fail(path, line_of(&n), e.what());
    }
  } else {
    src.fail(path, line_of(&n),
             std::string("must be a number (SI, ") + si_unit(q) + ") or a string with a " + quantity_name(q) + " unit");
  }
  if (!std::isfinite(v)) src.fail(path, line_of(&n), "must be finite");
  return v;
}

const toml::array& array_of(const toml::node& n, std::size_t size, const std::string& path, const Source& src) {
  const toml::array* a = n.as_array();
  if (!a) src.fail(path, line_of(&n), "must be an array of " + std::to_string(size) + " values");
  if (a->size() != size)
    src.fail(
        path, line_of(&n),
        "must have " + std::to_string(size) + " values, one per dimension (got " + std::to_string(a->size()) + ")");
  return *a;
}

/// " in [-2^63, 2^63 - 1] (got ...)" for a whole number --set could not read
/// as a TOML integer (it holds 64 bits), else "".
std::string beyond_64_bits(const toml::node& n) {
  const auto* s = n.as_string();
  if (!s) return "";
  const std::string& text = s->get();
  const std::size_t digits = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (text.size() == digits || text.find_first_not_of("0123456789", digits) != std::string::npos) return "";
  return " in [-9223372036854775808, 9223372036854775807], what a 64-bit integer holds (got " + text + ")";
}

/// A node as the key's type says, in SI: the type and unit checks.
DeckValue read_value(const toml::node& n, const KeySpec& k, const std::string& path, int dim, const Source& src) {
  const int line = line_of(&n);
  switch (k.type) {
    case KeyType::number: return to_number(n, k.quantity, path, src);
    case KeyType::integer:
      if (!n.is_integer()) src.fail(path, line, "must be an integer" + beyond_64_bits(n));
      return static_cast<long>(n.as_integer()->get());
    case KeyType::boolean:
      if (!n.is_boolean()) src.fail(path, line, "must be true or false");
      return n.as_boolean()->get();
    case KeyType::string:
    case KeyType::choice:
      if (!n.is_string()) src.fail(path, line, "must be a string");
      return n.as_string()->get();
    case KeyType::vector: {
      std::vector<double> out;
      for (const toml::node& e : array_of(n, static_cast<std::size_t>(dim), path, src))
        out.push_back(to_number(e, k.quantity, path, src));
      return out;
    }
    case KeyType::integers: {
      std::vector<long> out;
      for (const toml::node& e : array_of(n, static_cast<std::size_t>(dim), path, src)) {
        if (!e.is_integer()) src.fail(path, line_of(&e), "must be an array of integers" + beyond_64_bits(e));
        out.push_back(static_cast<long>(e.as_integer()->get()));
      }
      return out;
    }
    case KeyType::list: {
      const toml::array* a = n.as_array();
      if (!a) src.fail(path, line, "must be an array");
      std::vector<double> out;
      for (const toml::node& e : *a) out.push_back(to_number(e, k.quantity, path, src));
      return out;
    }
  }
  throw std::logic_error("deck: key type not handled");
}

/// One value of a field key (KeySpec::of_position): a number, or a string the
/// unit parser reads as a number with a unit ("5 km/s"), is that number (SI);
/// any other string is an expression of the position, checked here (muParser)
/// with the deck's [constants]. `shown` names it in messages ("block.0.velocity[1]").
std::variant<double, std::string> field_component(const toml::node& n, const KeySpec& k, const std::string& shown,
                                                  const Source& src, const Deck& deck) {
  if (!n.is_string()) return to_number(n, k.quantity, shown, src);
  const std::string& text = n.as_string()->get();
  std::string not_a_number;
  try {
    const double v = parse_with_unit(text, k.quantity);
    if (const std::string whole = leading_integer(text); beyond_2_53(whole))
      fail_inexact(whole, shown, line_of(&n), src);
    if (!std::isfinite(v)) src.fail(shown, line_of(&n), "must be finite");
    return v;
  } catch (const std::invalid_argument& e) {
    not_a_number = e.what();
  }
  try {
    PositionExpression check(text, deck.constants);
  } catch (const ExpressionError& e) {
    src.fail(
        shown, line_of(&n),
        "not an expression of the position (x, y, z, r and the [constants]): " + describe_expression_error(text, e) +
            "\n(nor a " + quantity_name(k.quantity) + " with a unit: " + not_a_number + ")");
  }
  return text;
}

/// A field key's value: a number or an expression (std::string); a vector of
/// numbers, or FieldComponents when any component is an expression.
DeckValue read_field(const toml::node& n, const KeySpec& k, const std::string& path, int dim, const Source& src,
                     const Deck& deck) {
  if (k.type != KeyType::vector) {
    auto v = field_component(n, k, path, src, deck);
    if (const double* x = std::get_if<double>(&v)) return *x;
    return std::get<std::string>(v);
  }
  FieldComponents parts;
  bool numbers = true;
  std::size_t a = 0;
  for (const toml::node& e : array_of(n, static_cast<std::size_t>(dim), path, src)) {
    parts.push_back(field_component(e, k, path + "[" + std::to_string(a++) + "]", src, deck));
    numbers &= std::holds_alternative<double>(parts.back());
  }
  if (!numbers) return parts;
  std::vector<double> out;
  for (const auto& p : parts) out.push_back(std::get<double>(p));
  return out;
}

/// "cubic_spline (wendland_c2, wendland_c4 are 2D/3D)": the names allowed in
/// `dim` dimensions, and those that are not, by their dimensions.
std::string choice_rule(const ChoiceFamily& f, int dim) {
  std::string out = f.allowed(dim);
  std::vector<std::pair<unsigned, std::string>> excluded;  // dims -> names
  for (const physics::Choice& c : f.entries) {
    if (c.supports(dim)) continue;
    auto it = std::find_if(excluded.begin(), excluded.end(), [&](const auto& x) { return x.first == c.dims; });
    if (it == excluded.end()) excluded.push_back({c.dims, std::string(c.name)});
    else it->second += ", " + std::string(c.name);
  }
  std::string why;
  for (const auto& [dims, names] : excluded)
    why += (why.empty() ? "" : "; ") + names + (names.find(',') == std::string::npos ? " is " : " are ") +
           dimensions_text(dims);
  if (out.empty()) return "absent in a " + std::to_string(dim) + "D deck (" + why + ")";
  return why.empty() ? out : out + " (" + why + ")";
}

/// The range and allowed-set checks; nothing if the value is allowed, else
/// "must be <rule> (got <value>)".
std::optional<std::string> check_value(const DeckValue& v, const KeySpec& k, int dim, const Deck& deck) {
  auto must = [](const std::string& rule, const std::string& got) { return "must be " + rule + " (got " + got + ")"; };
  if (k.type == KeyType::choice) {
    const std::string& name = std::get<std::string>(v);
    if (k.family) {
      const physics::Choice* c = k.family->find(name);
      if (c && c->supports(dim)) return std::nullopt;
      return must(choice_rule(*k.family, dim), "'" + name + "'");
    }
    const std::vector<std::string> names = k.names(deck);
    if (std::find(names.begin(), names.end(), name) != names.end()) return std::nullopt;
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return must(std::string(k.names_text) + " (" + list + ")", "'" + name + "'");
  }
  const std::string note = *k.limits.note ? std::string(" ") + k.limits.note : "";
  auto check = [&](double x, const char* along) -> std::optional<std::string> {
    if (k.limits.contains(x, dim)) return std::nullopt;
    return must(k.limits.text() + along + note, show_number(x));
  };
  if (const double* x = std::get_if<double>(&v)) return check(*x, "");
  if (const long* x = std::get_if<long>(&v)) return check(static_cast<double>(*x), "");
  const char* along = k.type == KeyType::list ? " for every entry" : " along every axis";
  if (const auto* xs = std::get_if<std::vector<double>>(&v))
    for (double x : *xs)
      if (auto bad = check(x, along)) return bad;
  if (const auto* xs = std::get_if<std::vector<long>>(&v))
    for (long x : *xs)
      if (auto bad = check(static_cast<double>(x), along)) return bad;
  if (const auto* xs = std::get_if<FieldComponents>(&v))  // the numbers; expressions at set-up
    for (const auto& x : *xs)
      if (const double* number = std::get_if<double>(&x))
        if (auto bad = check(*number, along)) return bad;
  return std::nullopt;
}

/// A plain default (value or the family's first entry), as the key's type says.
DeckValue default_value(const KeySpec& k, const std::string& path, int dim, const Source& src) {
  if (k.fallback.kind == Default::Kind::first_choice) return std::string(k.family->entries.front().name);
  const toml::table parsed = toml::parse("v = " + k.fallback.text);
  const toml::node& n = *parsed.get("v");
  if (k.type == KeyType::vector && !n.is_array())  // a scalar default: every component
    return std::vector<double>(static_cast<std::size_t>(dim), to_number(n, k.quantity, path, src));
  return read_value(n, k, path, dim, src);
}

// ---------------------------------------------------------------------------
// The generic reader: one table against its section's declarations

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

class TableReader {
 public:
  TableReader(const toml::table* table, const SectionSpec& section, std::size_t index, const Deck& deck,
              const Source& src)
      : table_(table), deck_(deck), src_(src) {
    e_.section = section.name;
    e_.array = section.array;
    e_.index = index;
    e_.path = section.array ? std::string(section.name) + "." + std::to_string(index) : section.name;
    e_.dimension = deck.dimension;
    for (const KeySpec& k : deck_keys())
      if (e_.section == k.section) specs_.push_back(&k);
  }

  Entry read() {
    reject_undeclared();
    // The selectors first: they decide which keys apply. A selector may itself apply only with
    // an earlier one (material.damage with material.strength): in declaration order.
    for (const KeySpec* k : specs_)
      if (is_selector(*k) && applies(*k)) take(*k);
    reject_inapplicable();
    for (const KeySpec* k : specs_)
      if (!is_selector(*k) && applies(*k)) take(*k);
    for (const TableRule& r : deck_table_rules())
      if (e_.section == r.section && selected(r.variant_key, r.variant_value))
        if (auto got = r.check(e_, deck_))
          src_.fail(path(r.key), line(r.key), std::string("must be ") + r.text + " (got " + *got + ")");
    for (const KeySpec* k : specs_)
      if (applies(*k) && k->fallback.kind == Default::Kind::derived && !e_.has(k->key)) derive(*k);
    std::sort(e_.items.begin(), e_.items.end(), [](const EntryItem& a, const EntryItem& b) { return a.spec < b.spec; });
    if (src_.record) confirm_record_origins();
    return e_;
  }

 private:
  std::string path(const std::string& key) const { return e_.path + "." + key; }
  const toml::node* node(const std::string& key) const { return table_ ? table_->get(key) : nullptr; }
  int line(const std::string& key) const { return line_of(node(key)); }

  bool is_selector(const KeySpec& k) const {
    return std::any_of(specs_.begin(), specs_.end(),
                       [&](const KeySpec* o) { return o->variant_key && std::string_view(o->variant_key) == k.key; });
  }
  bool selected(const char* selector, const char* value) const {
    if (!selector) return true;
    const EntryItem* s = e_.find(selector);
    return s && std::get<std::string>(s->value) == value;
  }
  bool applies(const KeySpec& k) const {
    if (!k.variant_key) return true;
    const EntryItem* s = e_.find(k.variant_key);
    return s && k.applies_with(std::get<std::string>(s->value));
  }

  /// Every key of the table must be declared for the section.
  void reject_undeclared() const {
    if (!table_) return;
    for (const auto& [name, n] : *table_) {
      const std::string key(name.str());
      if (std::none_of(specs_.begin(), specs_.end(), [&](const KeySpec* k) { return key == k->key; }))
        src_.fail(path(key), line_of(&n), "unknown key (known: " + join(names_of(specs_)) + ")");
    }
  }
  /// ... and declared for the variant the selector chose.
  void reject_inapplicable() const {
    if (!table_) return;
    for (const auto& [name, n] : *table_) {
      const std::string key(name.str());
      std::vector<std::string> variants;
      const char* selector = nullptr;
      bool ok = false;
      for (const KeySpec* k : specs_) {
        if (key != k->key) continue;
        ok |= applies(*k);
        selector = k->variant_key;
        const std::string allowed = k->allowed_text();
        variants.push_back(k->variant_text() + (allowed.empty() ? "" : " (" + allowed + ")"));
      }
      if (ok) continue;
      const EntryItem* s = e_.find(selector);
      std::vector<const KeySpec*> here;
      for (const KeySpec* k : specs_)
        if (applies(*k)) here.push_back(k);
      const std::string sel(selector);
      const std::string chosen = s ? sel + " = \"" + std::get<std::string>(s->value) + "\"" : "";
      src_.fail(path(key), line_of(&n),
                (s ? "unknown key for " + chosen : "unknown key (" + sel + " is not set)") + ": " + key +
                    " applies only with " + join(variants, " or ") + "; the keys " +
                    (s ? "with " + chosen : "without " + sel) + ": " + join(names_of(here)));
    }
  }
  static std::vector<std::string> names_of(const std::vector<const KeySpec*>& specs) {
    std::vector<std::string> out;
    for (const KeySpec* k : specs)
      if (std::find(out.begin(), out.end(), k->key) == out.end()) out.push_back(k->key);
    return out;
  }

  /// "type = \"wall\": a point of the wall": what a key is, for messages.
  static std::string about(const KeySpec& k) {
    return k.variant_key ? k.variant_text() + ": " + k.description : std::string(k.description);
  }

  /// A key's value from the table, or its plain default; derived ones wait.
  void take(const KeySpec& k) {
    take_value(k);
    // the [case] table's later keys (geometry) are allowed by the dimension it gives
    if (std::string_view(e_.section) == "case" && std::string_view(k.key) == "dimension")
      e_.dimension = static_cast<int>(e_.integer("dimension"));
  }
  void take_value(const KeySpec& k) {
    const std::string p = path(k.key);
    if (const toml::node* n = node(k.key)) {
      DeckValue v = k.of_position ? read_field(*n, k, p, e_.dimension, src_, deck_)
                                  : read_value(*n, k, p, e_.dimension, src_);
      if (k.relative_to_deck) v = from_deck_folder(std::get<std::string>(v), p, line_of(n));
      if (auto bad = check_value(v, k, e_.dimension, deck_)) src_.fail(p, line_of(n), *bad);
      std::string given = given_with_unit(*n, k);
      if (given == toml_text(v)) given.clear();  // only expressions: the value says it
      e_.items.push_back({&k, std::move(v), src_.origin(p, *n), line_of(n), std::move(given)});
      return;
    }
    switch (k.fallback.kind) {
      case Default::Kind::required:  // at the line of the table that lacks it
        src_.fail(p, line_of(table_), "required key is missing (" + about(k) + ")");
      case Default::Kind::none:
      case Default::Kind::derived: return;
      case Default::Kind::value:
      case Default::Kind::first_choice:
        e_.items.push_back({&k, default_value(k, p, e_.dimension, src_), "default", 0, ""});
    }
  }

  /// A dimensional value as written when it has a string ("8.93 g/cm3"), for
  /// `sph explain` beside the SI value; "" for SI numbers and text keys.
  static std::string given_with_unit(const toml::node& n, const KeySpec& k) {
    if (k.quantity == Quantity::dimensionless) return "";
    const auto written = [](const toml::node& x) -> std::string {
      if (const auto* s = x.as_string()) return toml_text(s->get());
      if (const auto* i = x.as_integer()) return std::to_string(i->get());
      if (const auto* f = x.as_floating_point()) return toml_text(DeckValue(f->get()));
      return "?";
    };
    if (n.is_string()) return written(n);
    const toml::array* a = n.as_array();
    if (!a || std::none_of(a->begin(), a->end(), [](const toml::node& x) { return x.is_string(); })) return "";
    std::string out;
    for (const toml::node& x : *a) out += (out.empty() ? "" : ", ") + written(x);
    return "[" + out + "]";
  }

  /// A path given relative to the deck's folder, made absolute.
  std::string from_deck_folder(const std::string& given, const std::string& p, int at) const {
    if (given.empty()) src_.fail(p, at, "must name a file");
    std::error_code status;
    const std::filesystem::path whole = std::filesystem::absolute(deck_.file.parent_path() / given, status);
    if (status) src_.fail(p, at, "cannot make '" + given + "' an absolute path: " + status.message());
    return whole.lexically_normal().string();
  }

  void derive(const KeySpec& k) {
    const std::string p = path(k.key);
    Derived d = k.fallback.rule(e_, deck_);
    if (!d.value && d.missing.empty()) return;  // the rule leaves the key absent
    if (!d.value) src_.fail(p, 0, "required key is missing: " + d.missing + " (" + about(k) + ")");
    if (auto bad = check_value(*d.value, k, e_.dimension, deck_))
      src_.fail(p, 0, *bad + " (derived: " + k.fallback.text + ")");
    e_.items.push_back({&k, std::move(*d.value), "derived: " + k.fallback.text, 0, ""});
  }

  /// A resolved record's comments say "default" or "derived: <rule>"; keep
  /// that only where the value still is the default or the rule's value (an
  /// edited record says "deck line N").
  void confirm_record_origins() {
    for (EntryItem& it : e_.items) {
      if (it.line == 0) continue;
      const KeySpec& k = *it.spec;
      bool same = false;
      if (it.origin == "default") {
        same = (k.fallback.kind == Default::Kind::value || k.fallback.kind == Default::Kind::first_choice) &&
               default_value(k, path(k.key), e_.dimension, src_) == it.value;
      } else if (it.origin.rfind("derived: ", 0) == 0) {
        if (k.fallback.kind == Default::Kind::derived && it.origin == "derived: " + k.fallback.text) {
          const Derived d = k.fallback.from_file_name ? Derived{it.value, ""} : k.fallback.rule(e_, deck_);
          same = d.value && *d.value == it.value;
        }
      } else {
        continue;
      }
      if (!same) it.origin = "deck line " + std::to_string(it.line);
    }
  }

  const toml::table* table_;
  const Deck& deck_;
  const Source& src_;
  std::vector<const KeySpec*> specs_;
  Entry e_;
};

// ---------------------------------------------------------------------------
// Binding: the values read into the Deck's members (no checks, no defaults)

void bind_case(const Entry& e, Deck& d) {
  e.assign("title", d.title);
  e.assign("dimension", d.dimension);
  e.assign("geometry", d.geometry);
  e.assign("axis_factor_difference", d.axis_factor_difference);
}

void bind_numerics(const Entry& e, Deck& d) {
  e.assign("scheme", d.scheme);
  e.assign("kernel", d.kernel);
  e.assign("smoothing_length_rule", d.smoothing_length_rule);
  e.assign("max_smoothing_length_factor", d.max_smoothing_length_factor);
  e.assign("density", d.density);
  e.assign("velocity_gradient", d.velocity_gradient);
  e.assign("kernel_symmetrisation", d.kernel_symmetrisation);
  e.assign("target_neighbours", d.target_neighbours);
  e.assign("background_pressure", d.pressure_terms.background_pressure);
  e.assign("formulation", d.formulation);
  e.assign("courant", d.courant);
  e.assign("end_time", d.end_time);
  e.assign("max_steps", d.max_steps);
  e.assign("neighbour_skin", d.neighbour_skin);
}

void bind_viscosity(const Entry& e, Deck& d) {
  e.assign("alpha", d.viscosity.alpha);
  e.assign("beta", d.viscosity.beta);
  e.assign("epsilon", d.viscosity.epsilon);
}

void bind_gradh(const Entry& e, Deck& d) {
  e.assign("alpha", d.gradh.alpha_max);
  e.assign("switch", d.gradh.switch_on);
  e.assign("alpha_min", d.gradh.alpha_min);
  e.assign("decay", d.gradh.decay);
  e.assign("balsara", d.gradh.balsara);
  e.assign("beta", d.gradh.beta);
  e.assign("conductivity", d.gradh.conductivity);
  e.assign("eta", d.gradh.eta);
  e.assign("tolerance", d.gradh.tolerance);
}

void bind_artificial_stress(const Entry& e, Deck& d) {
  d.pressure_terms.artificial_stress.form = static_cast<physics::ArtificialStress::Form>(
      artificial_stress_forms().index(e.text("form")));
  e.assign("epsilon", d.pressure_terms.artificial_stress.epsilon);
  e.assign("exponent", d.pressure_terms.artificial_stress.exponent);
  e.assign("spacing_over_h", d.pressure_terms.artificial_stress.spacing_over_h);
}

void bind_output(const Entry& e, Deck& d) {
  e.assign("enabled", d.output_enabled);
  e.assign("directory", d.output_directory);
  e.assign("interval", d.output_interval);
  e.assign("times", d.output_times);
  e.assign("history_every", d.history_every);
  e.assign("history_observables", d.history_observables);
  e.assign("history_observables_every", d.history_observables_every);
}

void bind_body_force(const Entry& e, Deck& d) { e.assign("gravity", d.gravity); }

void bind_perturbation(const Entry& e, Deck& d) {
  e.assign("kind", d.perturbation.kind);
  e.assign("u0", d.perturbation.u0);
  e.assign("v0", d.perturbation.v0);
  e.assign("wavelength", d.perturbation.wavelength);
  e.assign("interface", d.perturbation.interface);
}

/// A direction key's vector scaled to unit length (the schema's rules refused a zero vector).
void normalise(std::vector<double>& v) {
  double len = 0.0;
  for (double c : v) len += c * c;
  if (len > 0.0)
    for (double& c : v) c /= std::sqrt(len);
}

void bind_boundary(const Entry& e, Deck& d) {
  BoundarySpec b;
  e.assign("type", b.type);
  e.assign("point", b.point);
  e.assign("normal", b.normal);
  normalise(b.normal);
  e.assign("centre", b.centre);
  e.assign("radius", b.radius);
  e.assign("axis", b.axis);
  e.assign("lower", b.lower);
  e.assign("upper", b.upper);
  d.boundaries.push_back(std::move(b));
}

// The EOS of a material from its keys, by the type its `eos` name selects.
physics::EquationOfState make_eos(const Entry& e, physics::IdealGas*) {
  physics::IdealGas g;
  e.assign("gamma", g.gamma);
  return g;
}
physics::EquationOfState make_eos(const Entry& e, physics::IsothermalGas*) {
  physics::IsothermalGas g;
  e.assign("sound_speed", g.sound_speed);
  e.assign("reference_density", g.reference_density);
  e.assign("reference_pressure", g.reference_pressure);
  return g;
}
physics::EquationOfState make_eos(const Entry& e, physics::MieGruneisen*) {
  physics::MieGruneisen mg;
  e.assign("k1", mg.k1);
  e.assign("k2", mg.k2);
  e.assign("k3", mg.k3);
  e.assign("gruneisen", mg.gamma0);
  e.assign("reference_density", mg.rho0);
  mg.form = static_cast<physics::MieGruneisen::Form>(mie_gruneisen_forms().index(e.text("form")));
  return mg;
}

void bind_material(const Entry& e, Deck& d) {
  MaterialSpec m;
  e.assign("name", m.name);
  physics::dispatch_choice<physics::EquationOfState>(e.text("eos"), [&](auto* tag) { m.eos = make_eos(e, tag); });
  e.assign("minimum_pressure", m.spall.minimum_pressure);
  m.spall.model = static_cast<physics::SpallCutoff::Model>(spall_models().index(e.text("spall_model")));
  e.assign("spall_delay", m.spall.delay);
  m.strength.model = static_cast<physics::Strength::Model>(strength_models().index(e.text("strength")));
  e.assign("shear_modulus", m.strength.shear_modulus);
  e.assign("yield_stress", m.strength.yield_stress);
  e.assign("hardening_modulus", m.strength.hardening_modulus);
  e.assign("hardening_exponent", m.strength.hardening_exponent);
  e.assign("strain_rate_coefficient", m.strength.strain_rate_coefficient);
  e.assign("thermal_softening_exponent", m.strength.thermal_softening_exponent);
  e.assign("reference_strain_rate", m.strength.reference_strain_rate);
  if (e.has("strain_rate_measure"))
    m.strength.rate_measure = static_cast<physics::Strength::RateMeasure>(
        strain_rate_measures().index(e.text("strain_rate_measure")));
  e.assign("room_temperature", m.strength.room_temperature);
  e.assign("melting_temperature", m.strength.melting_temperature);
  e.assign("specific_heat", m.strength.specific_heat);
  if (e.has("damage"))
    m.strength.damage.model = static_cast<physics::Damage::Model>(damage_models().index(e.text("damage")));
  e.assign("fracture_d1", m.strength.damage.d1);
  e.assign("fracture_d2", m.strength.damage.d2);
  e.assign("fracture_d3", m.strength.damage.d3);
  e.assign("fracture_d4", m.strength.damage.d4);
  e.assign("fracture_d5", m.strength.damage.d5);
  e.assign("energy_floor", m.floor.energy);
  e.assign("density_floor", m.floor.density);
  e.assign("reference_density", m.reference_density);  // the EOS's rho0 (isothermal, Mie-Gruneisen)
  d.materials.push_back(std::move(m));
}

/// A field key's number, or its expression (the number then stays 0).
void assign_field(const Entry& e, std::string_view key, double& number, std::string& expression) {
  const EntryItem* it = e.find(key);
  if (!it) return;
  if (const auto* text = std::get_if<std::string>(&it->value)) expression = *text;
  else number = std::get<double>(it->value);
}

void bind_block(const Entry& e, Deck& d) {
  BlockSpec b;
  e.assign("shape", b.shape);
  const std::string& material = e.text("material");
  for (std::size_t k = 0; k < d.materials.size(); ++k)
    if (d.materials[k].name == material) b.material = k;
  e.assign("lower", b.lower);
  e.assign("count", b.count);
  if (b.shape != "file") b.spacing = block_mean_spacing(e);
  if (b.shape != "lattice") {
    e.assign("size", b.size);
  } else if (e.has("size")) {  // count[a] cells across size[a]
    const std::vector<double>& size = e.numbers("size");
    for (std::size_t a = 0; a < size.size(); ++a) b.cell.push_back(size[a] / static_cast<double>(b.count[a]));
  } else if (e.has("spacing")) {
    b.cell.assign(static_cast<std::size_t>(d.dimension), b.spacing);
  }
  e.assign("rotation", b.rotation);
  e.assign("centre", b.centre);
  e.assign("inner_radius", b.inner_radius);
  e.assign("outer_radius", b.outer_radius);
  e.assign("ring_spacing", b.ring_spacing);
  e.assign("arc_spacing", b.arc_spacing);
  e.assign("lattice", b.lattice);
  e.assign("base", b.base);
  e.assign("axis", b.axis);
  normalise(b.axis);
  e.assign("length", b.length);
  e.assign("radius", b.radius);
  e.assign("clip_lower", b.clip_lower);
  e.assign("clip_upper", b.clip_upper);
  assign_field(e, "smoothing_length", b.smoothing_length, b.smoothing_length_expression);
  assign_field(e, "density", b.density, b.density_expression);
  assign_field(e, "specific_internal_energy", b.specific_internal_energy, b.specific_internal_energy_expression);
  if (const EntryItem* v = e.find("velocity")) {
    if (const auto* parts = std::get_if<FieldComponents>(&v->value)) {
      for (const auto& part : *parts) {
        const double* number = std::get_if<double>(&part);
        b.velocity.push_back(number ? *number : 0.0);
        b.velocity_expression.push_back(number ? std::string() : std::get<std::string>(part));
      }
    } else {
      e.assign("velocity", b.velocity);
    }
  }
  e.assign("file", b.file);
  e.assign("format", b.format);
  e.assign("hydrostatic", b.hydrostatic);
  e.assign("fixed", b.fixed);
  e.assign("reference_point", b.reference_point);
  d.blocks.push_back(std::move(b));
}

using Binder = void (*)(const Entry&, Deck&);
Binder binder_of(const std::string& section) {
  static const std::pair<const char*, Binder> all[] = {{"case", bind_case},
                                                       {"numerics", bind_numerics},
                                                       {"viscosity", bind_viscosity},
                                                       {"gradh", bind_gradh},
                                                       {"artificial_stress", bind_artificial_stress},
                                                       {"output", bind_output},
                                                       {"body_force", bind_body_force},
                                                       {"perturbation", bind_perturbation},
                                                       {"boundary", bind_boundary},
                                                       {"material", bind_material},
                                                       {"block", bind_block}};
  for (const auto& [name, bind] : all)
    if (section == name) return bind;
  throw std::logic_error("deck: section " + section + " has no binding");
}

// ---------------------------------------------------------------------------
// The document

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
      // (k > 0: the root is a table) "block" for block.0.density
      const std::string name = join(std::vector<std::string>(parts.begin(), parts.begin() + static_cast<long>(k)), ".");
      if (!array->empty() && !array->is_array_of_tables())  // block.0.lower.0: a value array
        throw DeckError(src.file + ": --set " + path + ": cannot set one element of " + name +
                        "; give the whole array, as in --set " + name + "=[...]");
      const std::string entries = array->empty() ? "it has none"
                                                 : "its entries are 0 .. " + std::to_string(array->size() - 1);
      const bool digits = !part.empty() &&
                          std::all_of(part.begin(), part.end(), [](unsigned char ch) { return std::isdigit(ch); });
      if (!digits)
        throw DeckError(src.file + ": --set " + path + ": '" + part + "' is not an index into " + name + " (" +
                        entries + "); write the entry's number, as in --set " + name + ".0.key=value");
      // more than 9 digits is past the end of any deck's array (and past what stoul takes)
      if (part.size() > 9 || std::stoul(part) >= array->size())
        throw DeckError(src.file + ": --set " + path + ": index " + part + " is past the end of " + name + " (" +
                        entries + "); give the number of an entry the deck has");
      const std::size_t index = std::stoul(part);
      if (last)
        throw DeckError(src.file + ": --set " + path + ": cannot replace a whole " + name +
                        " entry; set its keys one at a time, as in --set " + path + ".key=value");
      here = array->get(index);
    } else {
      throw DeckError(src.file + ": --set " + path + ": '" + parts[k - 1] + "' is not a table");
    }
  }
  // Record the path as written in messages (block.1.density).
  src.overridden.insert(path);
}

const toml::table* subtable(const toml::table& root, const char* name, const Source& src) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (!n->is_table()) src.fail(name, line_of(n), "must be a table [" + std::string(name) + "]");
  return n->as_table();
}

/// The entries of an array of tables [[name]].
std::vector<const toml::table*> entries(const toml::table& root, const char* name, const Source& src) {
  std::vector<const toml::table*> out;
  const toml::node* n = root.get(name);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) src.fail(name, line_of(n), "must be an array of tables [[" + std::string(name) + "]]");
  for (const toml::node& e : *a) {
    if (!e.is_table()) src.fail(name, line_of(&e), "every entry must be a table [[" + std::string(name) + "]]");
    out.push_back(e.as_table());
  }
  return out;
}

/// [constants]: named numbers (SI) for the expressions, read before the
/// sections that use them; in the resolved record first.
void read_constants(const toml::table& root, const Source& src, Deck& deck) {
  const toml::table* table = subtable(root, "constants", src);
  if (!table) return;
  for (const auto& [name, n] : *table) {
    const std::string key(name.str()), path = "constants." + key;
    if (const std::string bad = constant_name_error(key); !bad.empty()) src.fail(path, line_of(&n), bad);
    const double value = to_number(n, Quantity::dimensionless, path, src);
    deck.constants.push_back({key, value});
    const int line = src.is_overridden(path) ? 0 : line_of(&n);
    deck.resolved.push_back({"constants", false, 0, key, value, Quantity::dimensionless, src.origin(path, n),
                             src.where(path, line), line, nullptr, ""});
  }
}

std::string section_title(const SectionSpec& s) {
  return s.array ? "[[" + std::string(s.name) + "]]" : std::string(s.name);
}

// ---------------------------------------------------------------------------
// The resolved record's text

/// A double that TOML reads back as the same double: the shortest text that
/// round-trips (std::to_chars: 0.3, not 0.29999999999999999), with ".0" where
/// that would look like an integer (so -0.0 stays negative zero).
std::string toml_number(double v) {
  char buf[40];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string toml_text(const DeckValue& v) {
  struct Visit {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long x) const { return std::to_string(x); }
    std::string operator()(double x) const { return toml_number(x); }
    std::string operator()(const std::string& s) const {
      std::ostringstream out;  // one line: a basic string, escaped by toml++ itself (UTF-8 kept readable)
      out << toml::toml_formatter{toml::value<std::string>{s}, toml::format_flags::allow_unicode_strings};
      return out.str();
    }
    std::string operator()(const std::vector<long>& xs) const {
      std::string out;
      for (long x : xs) out += (out.empty() ? "" : ", ") + std::to_string(x);
      return "[" + out + "]";
    }
    std::string operator()(const std::vector<double>& xs) const {
      std::string out;
      for (double x : xs) out += (out.empty() ? "" : ", ") + toml_number(x);
      return "[" + out + "]";
    }
    std::string operator()(const FieldComponents& xs) const {
      std::string out;
      for (const auto& x : xs) {
        const double* number = std::get_if<double>(&x);
        out += (out.empty() ? "" : ", ") + (number ? toml_number(*number) : (*this)(std::get<std::string>(x)));
      }
      return "[" + out + "]";
    }
  };
  return std::visit(Visit{}, v);
}

std::string ResolvedKey::path() const {
  return array ? section + "." + std::to_string(index) + "." + key : section + "." + key;
}

Deck load_deck(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const std::string name = file.string();
  std::error_code status;
  if (std::filesystem::exists(file, status) && !std::filesystem::is_regular_file(file, status))
    throw DeckError(name + ": not a regular file (a folder or a device cannot be a deck): give the deck's .toml file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DeckError(name + ": cannot read the deck (no such file, or not readable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DeckError(name + ": cannot read the deck (read error)");
  return load_deck_text(file, text.str(), overrides);
}

Deck load_deck_text(const std::filesystem::path& file, const std::string& text,
                    const std::vector<std::string>& overrides) {
  Source src{file.string(), {}, {}, false};
  {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) src.lines.push_back(line);
  }
  src.record = !src.lines.empty() && src.lines.front() == kRecordHeader;
  toml::table root;
  try {
    root = toml::parse(text, src.file);
  } catch (const toml::parse_error& e) {
    throw DeckError(src.file + ":" + std::to_string(e.source().begin.line) +
                    ": not valid TOML: " + std::string(e.description()));
  } catch (const std::exception& e) {
    throw DeckError(src.file + ": cannot read: " + e.what());
  }
  for (const std::string& o : overrides) apply_override(root, o, src);

  for (const auto& [name, n] : root) {
    const std::string section(name.str());
    const auto& all = deck_sections();
    if (section != "constants" &&
        std::none_of(all.begin(), all.end(), [&](const SectionSpec& s) { return section == s.name; })) {
      std::vector<std::string> known{"constants"};
      for (const SectionSpec& s : all) known.push_back(section_title(s));
      src.fail(section, line_of(&n), "unknown section (known: " + join(known) + ")");
    }
  }

  Deck deck;
  deck.file = file;
  read_constants(root, src, deck);
  for (const SectionSpec& s : deck_sections()) {
    std::vector<const toml::table*> tables;
    if (s.array) tables = entries(root, s.name, src);
    else tables.push_back(subtable(root, s.name, src));
    if (s.at_least_one && tables.empty()) src.fail(s.name, 0, std::string("the deck defines no ") + s.what);
    for (std::size_t k = 0; k < tables.size(); ++k) {
      const Entry e = TableReader(tables[k], s, k, deck, src).read();
      binder_of(s.name)(e, deck);
      for (const EntryItem& it : e.items) {
        const std::string path = e.path + "." + it.spec->key;
        const int line = src.is_overridden(path) ? 0 : it.line;
        deck.resolved.push_back({e.section, e.array, e.index, it.spec->key, it.value, it.spec->quantity, it.origin,
                                 src.where(path, line), line, it.spec, it.given});
      }
    }
  }
  return deck;
}

const ResolvedKey* find_resolved(const Deck& deck, const std::string& path) {
  for (const ResolvedKey& r : deck.resolved)
    if (r.path() == path) return &r;
  return nullptr;
}

std::string resolved_toml(const Deck& deck) {
  std::ostringstream out;
  out << kRecordHeader << "\n";
  const ResolvedKey* previous = nullptr;
  for (const ResolvedKey& r : deck.resolved) {
    if (!previous || previous->section != r.section || previous->index != r.index)
      out << "\n" << (r.array ? "[[" : "[") << r.section << (r.array ? "]]" : "]") << "\n";
    previous = &r;
    out << r.key << " = " << toml_text(r.value) << "  # [" << si_unit(r.quantity) << "] " << r.origin << "\n";
  }
  return out.str();
}

output::JsonObject resolved_json(const Deck& deck) {
  output::JsonObject all;
  for (const ResolvedKey& r : deck.resolved) {
    output::JsonObject o;
    std::visit(
        [&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, std::vector<long>>) o.set("value", std::vector<double>(v.begin(), v.end()));
          else if constexpr (std::is_same_v<V, FieldComponents>) o.set("value", toml_text(v));  // as in the deck
          else o.set("value", v);
        },
        r.value);
    o.set("unit", si_unit(r.quantity));
    o.set("origin", r.origin);
    all.set(r.path(), std::move(o));
  }
  return all;
}

}  // namespace sph::driver
