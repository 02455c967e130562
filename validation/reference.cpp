#include "validation/reference.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

namespace sph::validation {

namespace {

const char* kind_name(ReferenceEntry::Kind k) {
  switch (k) {
    case ReferenceEntry::Kind::value: return "value";
    case ReferenceEntry::Kind::range: return "range";
    case ReferenceEntry::Kind::series: return "values";
  }
  return "?";
}

class Reader {
 public:
  explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& what) const {
    std::string where = file_.string();
    if (node && node->source().begin.line) where += ":" + std::to_string(node->source().begin.line);
    throw ReferenceError(where + ": " + (key.empty() ? "" : key + ": ") + what);
  }

  std::string text(const toml::table& t, const std::string& key, const std::string& path, bool required) const {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) fail(&t, path, "needs `" + key + "` (text)");
      return {};
    }
    const auto* s = n->as_string();
    if (!s) fail(n, path + "." + key, "must be text");
    return s->get();
  }

  double number(const toml::node& n, const std::string& path, bool allow_nan) const {
    double v = 0;
    if (const auto* f = n.as_floating_point()) v = f->get();
    else if (const auto* i = n.as_integer()) v = static_cast<double>(i->get());
    else fail(&n, path, "must be a number");
    if (std::isnan(v) ? !allow_nan : !std::isfinite(v))
      fail(&n, path, allow_nan ? "must not be infinite" : "must be a finite number");
    return v;
  }

  ReferenceEntry entry(const toml::table& t, const std::string& path) const {
    ReferenceEntry e;
    e.line = static_cast<long>(t.source().begin.line);
    int forms = 0;
    for (const auto& [k, node] : t) {
      const std::string key(k.str());
      if (key == "value") {
        ++forms;
        e.kind = ReferenceEntry::Kind::value;
        e.numbers = {number(node, path + ".value", false)};
      } else if (key == "range") {
        ++forms;
        e.kind = ReferenceEntry::Kind::range;
        const auto* a = node.as_array();
        if (!a || a->size() != 2) fail(&node, path + ".range", "must be [lo, hi]");
        e.numbers = {number(*a->get(0), path + ".range", false), number(*a->get(1), path + ".range", false)};
        if (e.numbers[0] > e.numbers[1]) fail(&node, path + ".range", "lo > hi");
      } else if (key == "values") {
        ++forms;
        e.kind = ReferenceEntry::Kind::series;
        const auto* a = node.as_array();
        if (!a || a->empty()) fail(&node, path + ".values", "must be a non-empty array of numbers");
        for (const toml::node& x : *a) e.numbers.push_back(number(x, path + ".values", true));
      } else if (key != "unit" && key != "source" && key != "note") {
        fail(&node, path + "." + key, "unknown key (an entry has value | range | values, unit, source, note)");
      }
    }
    if (forms != 1) fail(&t, path, "needs exactly one of `value`, `range`, `values`");
    e.unit = text(t, "unit", path, true);
    e.source = text(t, "source", path, true);
    e.note = text(t, "note", path, false);
    if (e.unit.empty()) fail(&t, path + ".unit", "must not be empty (\"1\" for a pure number)");
    if (e.source.empty()) fail(&t, path + ".source", "must not be empty");
    return e;
  }

  /// A table is a quantity when one of its members is an entry (a table
  /// with `source`), else a group of quantities.
  void walk(const toml::table& t, const std::string& path, std::vector<std::pair<long, std::string>>& order,
            std::map<std::string, std::map<std::string, ReferenceEntry>>& out) const {
    bool quantity = false;
    for (const auto& [k, node] : t)
      if (const auto* sub = node.as_table(); sub && sub->contains("source")) quantity = true;
    if (t.empty()) fail(&t, path, "an empty table");
    for (const auto& [k, node] : t) {
      const std::string key(k.str()), sub_path = path + "." + key;
      const auto* sub = node.as_table();
      if (quantity) {
        if (key == "description") {
          if (!node.is_string()) fail(&node, sub_path, "must be text");
          continue;
        }
        if (!sub || !sub->contains("source"))
          fail(&node, sub_path, "a quantity's members are entries { value | range | values, unit, source }");
        out[path][key] = entry(*sub, path + " " + key);
      } else {
        if (!sub) fail(&node, sub_path, "expected a quantity (a table of entries with `source`) or a group of them");
        walk(*sub, sub_path, order, out);
      }
    }
    if (quantity) order.emplace_back(static_cast<long>(t.source().begin.line), path);
  }

 private:
  std::filesystem::path file_;
};

}  // namespace

Reference Reference::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ReferenceError(file.string() + ": cannot read the reference file");
  std::stringstream s;
  s << in.rdbuf();
  return parse(s.str(), file);
}

Reference Reference::parse(const std::string& text, const std::filesystem::path& file) {
  Reader r(file);
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw ReferenceError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                         std::string(e.description()));
  }
  Reference ref;
  ref.file_ = file;
  const toml::node* schema = root.get("schema");
  if (!schema || !schema->as_integer() || schema->as_integer()->get() != 1)
    r.fail(schema ? schema : &root, "schema", "needs `schema = 1`");
  const toml::table* c = root.get_as<toml::table>("case");
  if (!c) r.fail(&root, "case", "needs a [case] table (name, title, decks)");
  ref.case_name_ = r.text(*c, "name", "case", true);
  ref.title_ = r.text(*c, "title", "case", true);
  if (const toml::node* d = c->get("decks")) {
    const auto* a = d->as_array();
    if (!a) r.fail(d, "case.decks", "must be an array of file names");
    for (const toml::node& n : *a) {
      if (!n.is_string()) r.fail(&n, "case.decks", "must be an array of file names");
      ref.decks_.push_back(n.as_string()->get());
    }
  }
  for (const auto& [k, node] : *c) {
    const std::string key(k.str());
    if (key != "name" && key != "title" && key != "decks" && key != "description")
      r.fail(&node, "case." + key, "unknown key (name, title, decks, description)");
  }
  std::vector<std::pair<long, std::string>> order;
  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    if (key == "schema" || key == "case") continue;
    const auto* t = node.as_table();
    if (!t) r.fail(&node, key, "expected a quantity or a group of quantities");
    r.walk(*t, key, order, ref.quantities_);
  }
  std::sort(order.begin(), order.end());
  for (const auto& o : order) ref.order_.push_back(o.second);
  return ref;
}

bool Reference::has(const std::string& quantity, const std::string& entry) const {
  const auto q = quantities_.find(quantity);
  return q != quantities_.end() && q->second.count(entry);
}

const ReferenceEntry& Reference::entry(const std::string& quantity, const std::string& entry) const {
  const auto q = quantities_.find(quantity);
  if (q == quantities_.end()) throw ReferenceError(file_.string() + ": no quantity [" + quantity + "]");
  const auto e = q->second.find(entry);
  if (e == q->second.end()) throw ReferenceError(file_.string() + ": [" + quantity + "] has no entry `" + entry + "`");
  return e->second;
}

std::vector<std::string> Reference::quantities() const { return order_; }

const ReferenceEntry& Reference::typed(const std::string& quantity, const std::string& name, const std::string& unit,
                                       ReferenceEntry::Kind kind) const {
  const ReferenceEntry& e = entry(quantity, name);
  const std::string where = file_.string() + ":" + std::to_string(e.line) + ": [" + quantity + "] " + name;
  if (e.kind != kind)
    throw ReferenceError(where + " is a `" + kind_name(e.kind) + "`, asked for a `" + kind_name(kind) + "`");
  if (e.unit != unit) throw ReferenceError(where + " is in \"" + e.unit + "\", asked for \"" + unit + "\"");
  return e;
}

double Reference::value(const std::string& quantity, const std::string& entry, const std::string& unit) const {
  return typed(quantity, entry, unit, ReferenceEntry::Kind::value).numbers[0];
}

std::pair<double, double> Reference::range(const std::string& quantity, const std::string& entry,
                                           const std::string& unit) const {
  const auto& n = typed(quantity, entry, unit, ReferenceEntry::Kind::range).numbers;
  return {n[0], n[1]};
}

const std::vector<double>& Reference::series(const std::string& quantity, const std::string& entry,
                                             const std::string& unit) const {
  return typed(quantity, entry, unit, ReferenceEntry::Kind::series).numbers;
}

const std::string& Reference::source(const std::string& quantity, const std::string& entry) const {
  return this->entry(quantity, entry).source;
}

}  // namespace sph::validation
