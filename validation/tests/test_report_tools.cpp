// The reports' tools: the Markdown table and number formats, the reference
// files (schema checks, every case's file loads), and plot scripts started
// with an argument vector and no shell.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "validation/figures.hpp"
#include "validation/plot.hpp"
#include "validation/reference.hpp"
#include "validation/table.hpp"

using namespace sph::validation;
namespace fs = std::filesystem;

namespace {

/// A scratch folder of this test process, removed at its end.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("sph_test_report_tools_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kMinimal = "schema = 1\n[case]\nname = \"x\"\ntitle = \"X\"\n";

}  // namespace

// ------------------------------------------------------------------ table ----

TEST_CASE("number formats are printf's, with an optional placeholder for no value", "[validation][report]") {
  CHECK(fixed(0.01454, 4) == "0.0145");
  CHECK(scientific(9.8327e-3, 3) == "9.833e-03");
  CHECK(general(0.000202, 4) == "0.000202");
  CHECK(general(1.4e-3 * 1e3, 4) == "1.4");
  CHECK(fixed(std::nan(""), 2) == "nan");
  CHECK(fixed(std::nan(""), 2, "-") == "-");
  CHECK(general(HUGE_VAL, 3, "-") == "-");
  CHECK(percent_change(1234.0, 1000.0) == "+23.4 %");
  CHECK(percent_change(966.0, 1000.0) == "-3.4 %");
  CHECK(percent_change(std::nan(""), 1.0).empty());
  CHECK(range_text(3, 5) == "3-5");
  CHECK(range_text(0.5, 12) == "0.5-12");
  CHECK(format("%s: %ld cycles", "jet", 852L) == "jet: 852 cycles");
  const std::string long_title(5000, 'x');  // longer than any of the old fixed buffers
  CHECK(format("# %s\n", long_title.c_str()).size() == 5003);
}

TEST_CASE("a table renders as Markdown, one cell per column, and keeps its cells whole", "[validation][report]") {
  Table t({"run", "L1 rho", "note"});
  t.row({"Benz", scientific(7.737e-3, 3), ""});
  t.row({"a|b", "1\n2", "max |v|"});
  CHECK(t.rows() == 2);
  CHECK(t.markdown() ==
        "| run | L1 rho | note |\n"
        "|---|---|---|\n"
        "| Benz | 7.737e-03 | |\n"
        "| a\\|b | 1 2 | max \\|v\\| |\n");
  CHECK(t.markdown_header() + t.markdown_row(0) + t.markdown_row(1) == t.markdown());
  CHECK_THROWS_AS(t.row({"too", "few"}), std::invalid_argument);
  CHECK_THROWS_AS(Table({}), std::invalid_argument);
}

// ------------------------------------------------------------- reference ----

TEST_CASE("a reference file gives each number in the unit it states, with its source", "[validation][reference]") {
  const auto r = Reference::parse(kMinimal + R"(decks = ["x.toml"]
[speed]
description = "a speed"
paper = { value = 1234, unit = "m/s", source = "somewhere, p. 3" }
tolerance = { value = 0.08, unit = "1", source = "why", note = "n" }
[group.width]
paper = { range = [6, 8], unit = "particles", source = "s" }
[group.series]
experiment = { values = [nan, 2.5, 7.25], unit = "km/s", source = "Table 9" }
)",
                                  "inline.toml");
  CHECK(r.case_name() == "x");
  CHECK(r.title() == "X");
  CHECK(r.decks() == std::vector<std::string>{"x.toml"});
  CHECK(r.quantities() == std::vector<std::string>{"speed", "group.width", "group.series"});
  CHECK(r.value("speed", "paper", "m/s") == 1234.0);
  CHECK(r.source("speed", "paper") == "somewhere, p. 3");
  CHECK(r.entry("speed", "tolerance").note == "n");
  CHECK(r.range("group.width", "paper", "particles") == std::pair<double, double>(6, 8));
  const auto& v = r.series("group.series", "experiment", "km/s");
  REQUIRE(v.size() == 3);
  CHECK(std::isnan(v[0]));
  CHECK(v[2] == 7.25);
  CHECK(r.has("speed", "paper"));
  CHECK_FALSE(r.has("speed", "experiment"));
  // no conversion: the unit asked for must be the one written
  CHECK_THROWS_AS(r.value("speed", "paper", "km/s"), ReferenceError);
  CHECK_THROWS_AS(r.range("speed", "paper", "m/s"), ReferenceError);  // a value, not a range
  CHECK_THROWS_AS(r.value("speed", "experiment", "m/s"), ReferenceError);
  CHECK_THROWS_AS(r.value("nothing", "paper", "m/s"), ReferenceError);
}

TEST_CASE("numbers read from a reference file are the doubles the same text gives in C++", "[validation][reference]") {
  // the reports advance runs to times read from the files: they must be the
  // doubles the literals they replaced were, bit for bit
  for (const char* text : {"0.303e-3", "2.718e-3", "0.7e-3", "1.1e-3", "3.141592653589793", "12.345", "98.765", "0.1",
                           "1e-14", "6.02214076e23"}) {
    INFO(text);
    const auto r = Reference::parse(kMinimal + "[q]\na = { value = " + text + ", unit = \"1\", source = \"s\" }\n",
                                    "t");
    CHECK(r.value("q", "a", "1") == std::strtod(text, nullptr));
  }
}

TEST_CASE("a malformed reference file is refused with the file, line and key", "[validation][reference]") {
  auto refused = [](const std::string& body) {
    try {
      Reference::parse(kMinimal + body, "bad.toml");
    } catch (const ReferenceError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  using Catch::Matchers::Contains;
  CHECK_THAT(refused("[q]\npaper = { value = 1, unit = \"m\" }\n"), Contains("bad.toml:6") && Contains("source"));
  CHECK_THAT(refused("[q]\npaper = { value = 1, unit = \"m\", source = \"\" }\n"), Contains("must not be empty"));
  CHECK_THAT(refused("[q]\npaper = { vaule = 1, unit = \"m\", source = \"s\" }\n"), Contains("unknown key"));
  CHECK_THAT(refused("[q]\npaper = { source = \"s\", unit = \"m\" }\n"), Contains("exactly one of"));
  CHECK_THAT(refused("[q]\npaper = { value = 1, range = [1, 2], unit = \"m\", source = \"s\" }\n"),
             Contains("exactly one of"));
  CHECK_THAT(refused("[q]\npaper = { range = [2, 1], unit = \"m\", source = \"s\" }\n"), Contains("lo > hi"));
  CHECK_THAT(refused("[q]\npaper = { value = nan, unit = \"m\", source = \"s\" }\n"), Contains("finite"));
  CHECK_THAT(refused("[q]\npaper = { value = \"5\", unit = \"m\", source = \"s\" }\n"), Contains("number"));
  CHECK_THAT(refused("[q]\npaper = { value = 1, source = \"s\" }\n"), Contains("unit"));
  CHECK_THAT(refused("[q]\npaper = { value = 1, unit = \"m\", source = \"s\" }\nstray = 3\n"), Contains("q.stray"));
  CHECK_THAT(refused("[q]\nx = 1\n"), Contains("q.x"));
  CHECK_THAT(refused("loose = 1\n"), Contains("loose"));
  CHECK_THAT(refused("[q = \n"), Contains("bad.toml:5"));  // TOML syntax
  CHECK_THAT(refused(""), Contains("accepted"));
  CHECK_THAT(
      [] {
        try {
          Reference::parse("[case]\nname = \"x\"\ntitle = \"X\"\n", "old.toml");
        } catch (const ReferenceError& e) {
          return std::string(e.what());
        }
        return std::string("accepted");
      }(),
      Contains("schema = 1"));
  CHECK_THROWS_AS(Reference::load("/nonexistent/reference.toml"), ReferenceError);
}

TEST_CASE("every validation case's reference file loads, names its folder and its decks", "[validation][reference]") {
  int cases = 0;
  for (const auto& dir : fs::directory_iterator(SPH_SOURCE_DIR "/validation/cases")) {
    if (!dir.is_directory()) continue;
    INFO(dir.path());
    ++cases;
    const auto r = Reference::load(dir.path() / "reference.toml");
    CHECK(r.case_name() == dir.path().filename().string());
    CHECK_FALSE(r.quantities().empty());
    REQUIRE_FALSE(r.decks().empty());
    for (const auto& deck : r.decks()) {
      INFO(deck);
      CHECK(fs::is_regular_file(dir.path() / deck));  // the link into cases/ resolves
      CHECK(fs::equivalent(dir.path() / deck, fs::path(SPH_SOURCE_DIR "/cases") / deck));
    }
  }
  CHECK(cases >= 6);
}

// ------------------------------------------------------------------- plot ----

TEST_CASE("a program gets its arguments as written, without a shell", "[validation][plot]") {
  Scratch scratch;
  const fs::path echo = scratch.dir / "argv.py", out = scratch.dir / "argv.txt";
  std::ofstream(echo) << "import sys\nopen(sys.argv[1], 'w').write('\\n'.join(sys.argv[2:]))\n";
  const fs::path pwned = scratch.dir / "pwned";
  const std::vector<std::string> hostile{
      "Zn \"rod\" on 'plate', $HOME $(touch " + pwned.string() + ") `id` \\ * ; | & > <", "", "  spaces  ", "--title"};
  std::vector<std::string> argv{plot_python(), echo.string(), out.string()};
  argv.insert(argv.end(), hostile.begin(), hostile.end());
  REQUIRE(run_program(argv) == 0);
  std::string expected;
  for (std::size_t k = 0; k < hostile.size(); ++k) expected += (k ? "\n" : "") + hostile[k];
  CHECK(read(out) == expected);
  CHECK_FALSE(fs::exists(pwned));  // no shell ran $(...)
  CHECK(run_program({plot_python(), "-c", "import sys; sys.exit(3)"}) == 3);
  CHECK_THROWS_AS(run_program({"/nonexistent/program"}), std::runtime_error);
}

TEST_CASE("a report's figures are written as figures.json with targets, pass/fail and provenance",
          "[validation][report]") {
  Scratch scratch;
  const auto ref = Reference::parse(
      "schema = 1\n[case]\nname = \"demo\"\ntitle = \"A \\\"quoted\\\" case\"\ndecks = []\n", "demo.toml");
  Figures figures(ref, "demo.png", "Fig. 9");
  const auto within = Figure::against("density", 16.8, "1", 16.0, "exact").within_percent(10);
  CHECK(within.error == Approx(5.0));
  CHECK(within.pass == true);
  figures.add(within);
  const auto outside = Figure::against("radius", 0.21, "1", 0.2, "exact").within_percent(3);
  CHECK(outside.pass == false);
  figures.add(outside);
  const auto width = Figure::in_range("width", 7, "particles", 6, 8, "paper");
  CHECK_FALSE(width.pass.has_value());  // a range beside the figure is no target unless asked
  CHECK(Figure::in_range("width", 7, "particles", 6, 8, "paper").within_range().pass == true);
  CHECK(Figure::in_range("width", 9, "particles", 6, 8, "paper").within_range().pass == false);
  figures.add(width);
  figures.set_headline("radius");
  CHECK(Figure::measurement("order", 0.95, "1").at_least(0.9, "issue 15").pass == true);
  CHECK(Figure::measurement("L1", 0.005, "1").at_most(0.004, "issue 15").pass == false);
  // no fit: the measured value is none, so the figure cannot pass its target
  CHECK(Figure::against("rate", Figure::none, "1/s", 6.6, "theory").within_percent(20).pass == false);
  figures.add(Figure::against("shock", 0.7, "1", 0.69, "exact").error_as(-0.5, "% of travel"));
  figures.write(scratch.dir, {"/some/where/demo.toml"}, 400, 2);
  const std::string json = read(scratch.dir / "figures.json");
  CHECK(json.find("\"case\": \"demo\"") != std::string::npos);
  CHECK(json.find("\"title\": \"A \\\"quoted\\\" case\"") != std::string::npos);
  CHECK(json.find("\"picture\": \"demo.png\"") != std::string::npos);
  CHECK(json.find("\"paper_figure\": \"Fig. 9\"") != std::string::npos);
  CHECK(json.find("\"decks\": \"demo.toml\"") != std::string::npos);
  CHECK(json.find("\"particles\": 400") != std::string::npos);
  CHECK(json.find("\"wall_seconds\": ") != std::string::npos);
  CHECK(json.find("\"source\": ") != std::string::npos);
  CHECK(json.find("\"pass\": true") != std::string::npos);
  CHECK(json.find("\"pass\": false") != std::string::npos);
  CHECK(json.find("\"reference_range\": [6, 8]") != std::string::npos);
  CHECK(json.find("\"error_unit\": \"% of travel\"") != std::string::npos);
  CHECK(json.find("\"headline\": \"radius\"") != std::string::npos);
  CHECK(json.find("\"target\": \"|error| <= 10 %\"") != std::string::npos);
  figures.set_headline("no such figure");  // e.g. its scheme not run: the first figure instead
  figures.write(scratch.dir, {}, 0, 1);
  CHECK(read(scratch.dir / "figures.json").find("\"headline\": \"density\"") != std::string::npos);
  // a name twice would lose a figure in the object keyed by names
  figures.add(Figure::measurement("density", 1, "1"));
  CHECK_THROWS_AS(figures.write(scratch.dir, {}, 0, 1), std::invalid_argument);
}

TEST_CASE("a plot script draws a title with quotes, $ and spaces", "[validation][plot]") {
  // A deck title goes into plot titles as it is: quotes and spaces must not
  // split it (no shell), and '$' must not start matplotlib's mathtext ("$^$"
  // alone would stop the plot with a parse error).
  Scratch scratch;
  const fs::path csv = scratch.dir / "particles.csv", png = scratch.dir / "a \"quoted\" $name.png";
  std::ofstream(csv) << "x,y,material\n0,0,0\n1,0,1\n0,1,0\n";
  plot_particles({csv.string(), png.string(), "--color", "material", "--categorical", "--title",
                  "Zn \"rod\" on 'plate' at $5 and $HOME, $^$, t = 10.5 us"});
  CHECK(fs::file_size(png) > 1000);
  CHECK_THROWS_AS(run_plot("no_such_plot.py", {}), std::runtime_error);
}
