// Provenance in every file a run writes (src/provenance.hpp): each .vtu's field
// data, summary.json and each checkpoint; a restart's summary names both.
#include <catch2/catch.hpp>

#include <omp.h>
#include <vtkFieldData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <regex>

#include "output/checkpoint_file.hpp"
#include "output/digest.hpp"
#include "src/build_info.hpp"
#include "src/provenance.hpp"
#include "src/run.hpp"
#include "src/tests/scratch.hpp"

using namespace sph;
namespace fs = std::filesystem;

namespace {

/// The one value of string array `name` in a .vtu's field data ("" if it has none).
std::string field_record(const fs::path& vtu, const std::string& name) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(vtu.c_str());
  reader->Update();
  auto* a = vtkStringArray::SafeDownCast(reader->GetOutput()->GetFieldData()->GetAbstractArray(name.c_str()));
  return a && a->GetNumberOfValues() == 1 ? a->GetValue(0) : std::string();
}

/// The string value of `"key": "..."` in a JSON text, after `from` ("" if absent).
std::string json_string(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::string quoted = "\"" + key + "\": \"";
  const auto at = json.find(quoted, from);
  if (at == std::string::npos) return "";
  const auto begin = at + quoted.size();
  return json.substr(begin, json.find('"', begin) - begin);
}

}  // namespace

TEST_CASE("provenance: the MD5 digest is md5sum's", "[provenance]") {
  CHECK(output::md5_hex("") == "d41d8cd98f00b204e9800998ecf8427e");  // RFC 1321's test suite
  CHECK(output::md5_hex("abc") == "900150983cd24fb0d6963f7d28e17f72");
}

TEST_CASE("provenance: every snapshot, summary.json and checkpoint record the code, build, host and deck",
          "[provenance][run]") {
  const driver::BuildInfo& b = driver::build_info();
  CHECK(std::string(b.version).size() > 0);
  CHECK(std::regex_match(std::string(b.commit), std::regex("[0-9a-f]{40}|unknown")));
  CHECK((std::string(b.version).find("-dirty") != std::string::npos) == b.dirty);
  CHECK(std::string(b.compiler).size() > 0);

  const fs::path deck_file = fs::path(SPH_SOURCE_DIR) / "cases" / "sod.toml";
  const driver::Deck deck = driver::load_deck(deck_file);
  driver::RunOptions options;
  options.quiet = true;
  options.threads = 2;
  options.max_steps = 20;
  options.checkpoint_every = 20;
  options.out = test::scratch("provenance");
  const auto report = driver::run_deck(deck, options);
  const fs::path dir = *options.out;

  const std::string summary = test::file_bytes(dir / "summary.json");
  const auto at = summary.find("\"provenance\"");
  REQUIRE(at != std::string::npos);
  CHECK(json_string(summary, "code_version", at) == b.version);
  CHECK(json_string(summary, "code_commit", at) == b.commit);
  CHECK(json_string(summary, "compiler", at) == b.compiler);
  CHECK(json_string(summary, "build_type", at) == b.build_type);
  CHECK(json_string(summary, "pair_rows", at) == (report.vector_rows ? "8-lane (AVX-512)" : "scalar"));
  CHECK(summary.find("\"threads\": 2", at) != std::string::npos);
  CHECK(json_string(summary, "host_cpu", at) == driver::host_cpu());
  CHECK(std::regex_match(json_string(summary, "start_time", at),
                         std::regex("20[0-9]{2}-[01][0-9]-[0-3][0-9]T[0-2][0-9]:[0-5][0-9]:[0-6][0-9]Z")));
  CHECK(json_string(summary, "deck", at) == deck_file.string());
  // the digest of the record beside the output, as `md5sum DIR/resolved.toml` prints it
  const std::string md5 = output::md5_hex(test::file_bytes(dir / "resolved.toml"));
  CHECK(json_string(summary, "resolved_deck_md5", at) == md5);

  // each snapshot, as field data (ParaView: Information panel, Data Arrays)
  std::size_t snapshots = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".vtu") continue;
    INFO(entry.path());
    CHECK(field_record(entry.path(), "code_version") == b.version);
    CHECK(field_record(entry.path(), "code_dirty") == (b.dirty ? "true" : "false"));
    CHECK(field_record(entry.path(), "threads") == "2");
    CHECK(field_record(entry.path(), "resolved_deck_md5") == md5);
    CHECK(field_record(entry.path(), "start_time") == json_string(summary, "start_time", at));
    ++snapshots;
  }
  CHECK(snapshots >= 2);

  // the checkpoint, and a restart's summary names the process that wrote it and its own
  const output::CheckpointRecords c = output::read_checkpoint(report.checkpoint);
  CHECK(c.text("provenance/code_version") == b.version);
  CHECK(c.text("provenance/resolved_deck_md5") == md5);
  CHECK(c.text("provenance/threads") == "2");
  driver::RunOptions again;
  again.quiet = true;
  again.threads = 1;
  again.max_steps = 30;
  driver::restart_run(dir, again);
  const std::string restarted = test::file_bytes(dir / "summary.json");
  const auto first = restarted.find("\"provenance_of_checkpoint\"");
  REQUIRE(first != std::string::npos);
  CHECK(restarted.find("\"threads\": 1", restarted.find("\"provenance\"")) < first);
  CHECK(restarted.find("\"threads\": 2", first) != std::string::npos);
  CHECK(json_string(restarted, "resolved_deck_md5", first) == md5);
}
