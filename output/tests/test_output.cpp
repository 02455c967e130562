// Tests of the output layer: .vtu content and encoding read back through VTK,
// .pvd text, JSON text, and the all-or-nothing guarantee of atomic writes.
#include <catch2/catch.hpp>

#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkType.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "output/atomic_file.hpp"
#include "output/frame.hpp"
#include "output/output_directory.hpp"
#include "output/pvd_series.hpp"
#include "output/summary_json.hpp"
#include "output/vtu_writer.hpp"

namespace fs = std::filesystem;
using namespace sph::output;

namespace {

// A fresh empty directory, removed with its content at scope exit.
struct TempDir {
  fs::path path;
  TempDir() {
    static int serial = 0;
    path = fs::temp_directory_path() /
           ("sph_output_test_" + std::to_string(::getpid()) + "_" + std::to_string(serial++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  // Names of all entries in the directory (to detect leftover temporaries).
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename().string());
    return names;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const fs::path& file) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  REQUIRE(grid != nullptr);
  return grid;
}

// Every cell is a VTK_VERTEX and cell i holds exactly point i.
void check_vertex_cells(vtkUnstructuredGrid* grid, vtkIdType n) {
  REQUIRE(grid->GetNumberOfCells() == n);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < n; ++c) {
    REQUIRE(grid->GetCellType(c) == VTK_VERTEX);
    grid->GetCellPoints(c, ids);
    REQUIRE(ids->GetNumberOfIds() == 1);
    REQUIRE(ids->GetId(0) == c);
  }
}

// The Float64 array `name` has `comps` components and, component by
// component, the bits of expected(p, c).
template <class F>
void check_real_array(vtkUnstructuredGrid* grid, const char* name, int comps, vtkIdType n,
                      F expected) {
  vtkDataArray* a = grid->GetPointData()->GetArray(name);
  REQUIRE(a != nullptr);
  REQUIRE(a->GetDataType() == VTK_DOUBLE);
  REQUIRE(a->GetNumberOfComponents() == comps);
  REQUIRE(a->GetNumberOfTuples() == n);
  const auto* v = static_cast<const double*>(a->GetVoidPointer(0));
  for (vtkIdType p = 0; p < n; ++p)
    for (int c = 0; c < comps; ++c) REQUIRE(same_bits(v[comps * p + c], expected(p, c)));
}

void check_int_array(vtkUnstructuredGrid* grid, const char* name,
                     const std::vector<std::int64_t>& expected) {
  vtkDataArray* a = grid->GetPointData()->GetArray(name);
  REQUIRE(a != nullptr);
  REQUIRE(a->GetDataType() == VTK_TYPE_INT64);
  REQUIRE(a->GetNumberOfComponents() == 1);
  REQUIRE(a->GetNumberOfTuples() == static_cast<vtkIdType>(expected.size()));
  const auto* v = static_cast<const std::int64_t*>(a->GetVoidPointer(0));
  for (std::size_t p = 0; p < expected.size(); ++p) REQUIRE(v[p] == expected[p]);
}

}  // namespace

TEST_CASE("2D frame round-trips through a binary, LZ4-compressed .vtu", "[vtu]") {
  TempDir dir;
  const std::size_t n = 5;
  std::vector<double> pos, vel, rho;
  std::vector<std::int64_t> id, mat;
  for (std::size_t p = 0; p < n; ++p) {
    pos.push_back(1.0 / 3.0 + p);
    pos.push_back(-0.1 * p + 1e-300);
    vel.push_back(std::sqrt(2.0) * p);
    vel.push_back(-1.0 / 7.0 - p);
    rho.push_back(1000.0 + std::exp(-double(p)));
    id.push_back(std::int64_t(1) << 40 | std::int64_t(p));  // beyond 32 bits on purpose
    mat.push_back(p % 2 ? -3 : 7);
  }
  Frame f;
  f.time = 0.12345678901234567;
  f.step = 42;
  f.n = n;
  f.dim = 2;
  f.positions = pos.data();
  f.real_fields.push_back({"density", 1, rho.data()});
  f.real_fields.push_back({"velocity", 2, vel.data()});
  f.int_fields.push_back({"id", id.data()});
  f.int_fields.push_back({"material", mat.data()});

  const fs::path file = dir.path / "frame_000042.vtu";
  write_vtu(file, f);
  REQUIRE(dir.listing() == std::vector<std::string>{"frame_000042.vtu"});

  auto grid = read_vtu(file);
  REQUIRE(grid->GetNumberOfPoints() == vtkIdType(n));
  REQUIRE(grid->GetPoints()->GetDataType() == VTK_DOUBLE);
  for (vtkIdType p = 0; p < vtkIdType(n); ++p) {
    double x[3];
    grid->GetPoint(p, x);
    REQUIRE(same_bits(x[0], pos[2 * p]));
    REQUIRE(same_bits(x[1], pos[2 * p + 1]));
    REQUIRE(same_bits(x[2], 0.0));
  }
  check_vertex_cells(grid, vtkIdType(n));

  REQUIRE(grid->GetPointData()->GetNumberOfArrays() == 4);
  check_real_array(grid, "density", 1, n, [&](vtkIdType p, int) { return rho[p]; });
  check_real_array(grid, "velocity", 3, n,
                   [&](vtkIdType p, int c) { return c < 2 ? vel[2 * p + c] : 0.0; });
  check_int_array(grid, "id", id);
  check_int_array(grid, "material", mat);

  vtkDataArray* t = grid->GetFieldData()->GetArray("TimeValue");
  REQUIRE(t != nullptr);
  REQUIRE(t->GetDataType() == VTK_DOUBLE);
  REQUIRE(t->GetNumberOfTuples() == 1);
  REQUIRE(same_bits(t->GetTuple1(0), f.time));
  vtkDataArray* cycle = grid->GetFieldData()->GetArray("CYCLE");
  REQUIRE(cycle != nullptr);
  REQUIRE(cycle->GetDataType() == VTK_INT);
  REQUIRE(cycle->GetTuple1(0) == 42.0);

  const std::string text = slurp(file);
  CHECK(text.find("format=\"binary\"") != std::string::npos);
  CHECK(text.find("compressor=\"vtkLZ4DataCompressor\"") != std::string::npos);
  CHECK(text.find("AppendedData") == std::string::npos);
  CHECK(text.find("format=\"appended\"") == std::string::npos);
}

TEST_CASE("1D frame: points and vectors are padded with zeros", "[vtu]") {
  TempDir dir;
  const std::vector<double> x{-1.5, 0.0, 2.25};
  const std::vector<double> u{0.5, -0.25, 1.0 / 3.0};
  const std::vector<double> p{1.0, 0.1, 1e5};
  Frame f;
  f.time = 2.5;
  f.step = 7;
  f.n = x.size();
  f.dim = 1;
  f.positions = x.data();
  RealField vel{"velocity", 1, u.data()};
  vel.vector = true;
  f.real_fields.push_back(vel);
  f.real_fields.push_back({"pressure", 1, p.data()});

  const fs::path file = dir.path / "line.vtu";
  write_vtu(file, f);
  auto grid = read_vtu(file);
  REQUIRE(grid->GetNumberOfPoints() == 3);
  for (vtkIdType i = 0; i < 3; ++i) {
    double q[3];
    grid->GetPoint(i, q);
    REQUIRE(same_bits(q[0], x[i]));
    REQUIRE(same_bits(q[1], 0.0));
    REQUIRE(same_bits(q[2], 0.0));
  }
  check_vertex_cells(grid, 3);
  check_real_array(grid, "velocity", 3, 3, [&](vtkIdType i, int c) { return c == 0 ? u[i] : 0.0; });
  check_real_array(grid, "pressure", 1, 3, [&](vtkIdType i, int) { return p[i]; });
  REQUIRE(same_bits(grid->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 2.5));
}

TEST_CASE("a 9-component field is written as a 3x3 tensor, as given", "[vtu]") {
  TempDir dir;
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0};  // 2 points in 2D
  std::vector<double> t(18);
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = 1.0 / (1.0 + k);
  auto owned = std::make_shared<std::vector<double>>(t);
  Frame f;
  f.n = 2;
  f.dim = 2;
  f.positions = x.data();
  RealField stress;
  stress.name = "stress";
  stress.components = 9;
  stress.data = owned->data();
  stress.owner = owned;
  f.real_fields.push_back(stress);
  owned.reset();  // the frame keeps the values alive
  write_vtu(dir.path / "tensor.vtu", f);
  auto grid = read_vtu(dir.path / "tensor.vtu");
  check_real_array(grid, "stress", 9, 2, [&](vtkIdType p, int c) { return t[9 * p + c]; });

  f.real_fields[0].components = 6;
  REQUIRE_THROWS_AS(write_vtu(dir.path / "six.vtu", f), std::invalid_argument);
}

TEST_CASE("an empty frame is a valid file with no points", "[vtu]") {
  TempDir dir;
  Frame f;
  f.dim = 3;
  const fs::path file = dir.path / "empty.vtu";
  write_vtu(file, f);
  auto grid = read_vtu(file);
  REQUIRE(grid->GetNumberOfPoints() == 0);
  REQUIRE(grid->GetNumberOfCells() == 0);
}

TEST_CASE("write_vtu rejects malformed frames and reports unwritable files", "[vtu]") {
  TempDir dir;
  const std::vector<double> x{0.0, 1.0};
  Frame f;
  f.n = 1;
  f.dim = 2;
  f.positions = x.data();
  f.real_fields.push_back({"a", 1, x.data()});
  f.real_fields.push_back({"a", 1, x.data()});
  REQUIRE_THROWS_AS(write_vtu(dir.path / "dup.vtu", f), std::invalid_argument);
  f.real_fields.pop_back();
  f.dim = 4;
  REQUIRE_THROWS_AS(write_vtu(dir.path / "dim.vtu", f), std::invalid_argument);
  f.dim = 2;
  REQUIRE(dir.listing().empty());

  // A directory that does not exist: the temporary cannot be created, and the message says so in one line.
  const fs::path bad = dir.path / "no_such_dir" / "f.vtu";
  try {
    write_vtu(bad, f);
    FAIL("write_vtu into a missing directory did not throw");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.rfind("cannot write '" + bad.string() + "': " + std::strerror(ENOENT), 0) == 0);
    CHECK(what.find('\n') == std::string::npos);
  }
  REQUIRE(dir.listing().empty());
}

TEST_CASE("PvdSeries rewrites a complete collection after each add", "[pvd]") {
  TempDir dir;
  const fs::path pvd = dir.path / "run.pvd";
  PvdSeries series(pvd);
  REQUIRE_FALSE(fs::exists(pvd));

  series.add(0.0, "run_0000.vtu");
  series.add(0.1, "run_0001.vtu");
  {
    const std::string text = slurp(pvd);
    std::size_t count = 0;
    for (auto at = text.find("<DataSet "); at != std::string::npos; at = text.find("<DataSet ", at + 1))
      ++count;
    REQUIRE(count == 2);
  }
  series.add(1.0 / 3.0, "sub dir/run_0002.vtu");

  const std::string text = slurp(pvd);
  REQUIRE(text.find("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">") !=
          std::string::npos);
  const std::vector<std::string> lines{
      "<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"run_0000.vtu\"/>",
      "<DataSet timestep=\"0.10000000000000001\" group=\"\" part=\"0\" file=\"run_0001.vtu\"/>",
      "<DataSet timestep=\"0.33333333333333331\" group=\"\" part=\"0\" file=\"sub dir/run_0002.vtu\"/>"};
  std::size_t previous = 0;
  for (const std::string& line : lines) {
    const auto at = text.find(line);
    REQUIRE(at != std::string::npos);
    REQUIRE(at >= previous);  // in insertion order
    previous = at;
  }
  std::size_t count = 0;
  for (auto at = text.find("<DataSet "); at != std::string::npos; at = text.find("<DataSet ", at + 1))
    ++count;
  REQUIRE(count == 3);
  REQUIRE(text.find("<Collection>") < text.find("<DataSet "));
  REQUIRE(text.find("</Collection>") > text.rfind("<DataSet "));
  REQUIRE(text.find("</VTKFile>") != std::string::npos);

  REQUIRE(series.entries().size() == 3);
  REQUIRE(series.entries()[1].first == 0.1);
  REQUIRE(series.entries()[2].second == "sub dir/run_0002.vtu");
  REQUIRE(dir.listing() == std::vector<std::string>{"run.pvd"});
  REQUIRE_THROWS_AS(series.add(std::nan(""), "x.vtu"), std::invalid_argument);
  REQUIRE(series.entries().size() == 3);
}

TEST_CASE("PvdSeries::read gives back what add wrote, and names what is wrong", "[pvd]") {
  TempDir dir;
  const fs::path pvd = dir.path / "run.pvd";
  PvdSeries series(pvd);
  series.add(0.0, "run_0000.vtu");
  series.add(1.0 / 3.0, "sub dir/a&b <\"q\"> 'x'.vtu");
  series.add(6.4e-6, "run_0002.vtu");
  const PvdSeries back = PvdSeries::read(pvd);
  REQUIRE(back.entries() == series.entries());  // times bitwise (%.17g), names decoded
  REQUIRE(back.path() == pvd);

  auto refused = [&](const std::string& text) {
    std::ofstream(dir.path / "bad.pvd") << text;
    try {
      PvdSeries::read(dir.path / "bad.pvd");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("read");
  };
  const std::string head = "<VTKFile type=\"Collection\"><Collection>";
  CHECK_THAT(refused("<VTKFile/>"), Catch::Contains("bad.pvd") && Catch::Contains("no <Collection>"));
  CHECK_THAT(refused(head + "<DataSet file=\"a.vtu\"/>"), Catch::Contains("DataSet 1 has no timestep"));
  CHECK_THAT(refused(head + "<DataSet timestep=\"0\" file=\"a.vtu\"/><DataSet timestep=\"1e\" file=\"b.vtu\"/>"),
             Catch::Contains("DataSet 2: timestep '1e' is not a finite number"));
  CHECK_THAT(refused(head + "<DataSet timestep=\"nan\" file=\"a.vtu\"/>"), Catch::Contains("not a finite number"));
  CHECK_THAT(refused(head + "<DataSet timestep='0' group=\"\"/>"), Catch::Contains("DataSet 1 has no file"));
  CHECK_THAT(refused(head + "<DataSet timestep='2' file='c.vtu'/>"), Catch::Equals("read"));  // either quote
  CHECK_THROWS_WITH(PvdSeries::read(dir.path / "none.pvd"), Catch::Contains("none.pvd"));
}

TEST_CASE("JsonObject dumps ordered, escaped, exact text", "[json]") {
  JsonObject inner;
  inner.set("note", "say \"hi\"\nbye\\")
      .set("bad", std::numeric_limits<double>::quiet_NaN())
      .set("empty", JsonObject{});
  JsonObject o;
  o.set("name", "run")
      .set("n", 5)
      .set("big", std::int64_t(1) << 53 | 1)
      .set("ok", true)
      .set("h", 0.1)
      .set("v", std::vector<double>{1.0, 2.5, -std::numeric_limits<double>::infinity()})
      .set("inner", inner)
      .set("tab", std::string("a\tb\x01"));
  o.set("n", std::size_t(6));  // replaces in place, keeps position

  const std::string expected =
      "{\n"
      "  \"name\": \"run\",\n"
      "  \"n\": 6,\n"
      "  \"big\": 9007199254740993,\n"
      "  \"ok\": true,\n"
      "  \"h\": 0.10000000000000001,\n"
      "  \"v\": [1, 2.5, null],\n"
      "  \"inner\": {\n"
      "    \"note\": \"say \\\"hi\\\"\\nbye\\\\\",\n"
      "    \"bad\": null,\n"
      "    \"empty\": {}\n"
      "  },\n"
      "  \"tab\": \"a\\tb\\u0001\"\n"
      "}";
  REQUIRE(o.dump() == expected);
  REQUIRE(inner.dump(0) == "{\"note\":\"say \\\"hi\\\"\\nbye\\\\\",\"bad\":null,\"empty\":{}}");
  REQUIRE(o.size() == 8);
  REQUIRE(JsonObject{}.dump() == "{}");
  REQUIRE_THROWS_AS(JsonObject{}.set("u", std::uint64_t(1) << 63), std::out_of_range);

  TempDir dir;
  write_json_atomically(dir.path / "summary.json", o);
  REQUIRE(slurp(dir.path / "summary.json") == expected + "\n");
}

namespace {

// The writer's system calls replaced for one scope (atomic_file.hpp's seam).
struct InjectedCalls {
  testing::FileCalls before;
  explicit InjectedCalls(testing::FileCalls calls) : before(testing::set_file_calls(calls)) {}
  ~InjectedCalls() { testing::set_file_calls(before); }
};

// A disk that fills after 4 bytes: the first write takes 4, the next fails.
std::size_t bytes_until_full = 0;
ssize_t write_until_full(int fd, const void* data, size_t size) {
  if (bytes_until_full == 0) {
    errno = ENOSPC;
    return -1;
  }
  const ssize_t n = ::write(fd, data, std::min(size, bytes_until_full));
  if (n > 0) bytes_until_full -= static_cast<std::size_t>(n);
  return n;
}

// A slow, interruptible device: every other call is interrupted, the others take 3 bytes at most.
int write_calls = 0;
ssize_t write_in_dribbles(int fd, const void* data, size_t size) {
  if (write_calls++ % 2 == 0) {
    errno = EINTR;
    return -1;
  }
  return ::write(fd, data, std::min<size_t>(size, 3));
}

int fsync_fails(int) {
  errno = EIO;
  return -1;
}

// The failure's message: one line, the target, the OS error, and the temporary it was writing.
void check_failure_message(const std::string& what, const fs::path& target, int error) {
  CHECK(what.rfind("cannot write '" + target.string() + "': " + std::strerror(error) + " (", 0) == 0);
  CHECK(what.find(target.string() + ".tmp.") != std::string::npos);
  CHECK(what.find('\n') == std::string::npos);
}

}  // namespace

TEST_CASE("a disk that fills during an atomic write: the OS error, the old file, no temporary", "[atomic]") {
  TempDir dir;
  const fs::path target = dir.path / "data.txt";
  write_text_atomically(target, "old content");
  REQUIRE(slurp(target) == "old content");

  {
    bytes_until_full = 4;
    InjectedCalls full{{write_until_full, nullptr}};
    try {
      write_text_atomically(target, "the new content, longer than the disk");
      FAIL("a write to a full disk did not throw");
    } catch (const std::runtime_error& e) {
      check_failure_message(e.what(), target, ENOSPC);
    }
  }
  REQUIRE(slurp(target) == "old content");
  REQUIRE(dir.listing() == std::vector<std::string>{"data.txt"});

  {
    InjectedCalls broken{{nullptr, fsync_fails}};
    try {
      write_file_atomically(target, std::string_view("synced? no"));
      FAIL("a failed fsync did not throw");
    } catch (const std::runtime_error& e) {
      check_failure_message(e.what(), target, EIO);
    }
  }
  REQUIRE(slurp(target) == "old content");
  REQUIRE(dir.listing() == std::vector<std::string>{"data.txt"});

  write_text_atomically(target, "new content");
  REQUIRE(slurp(target) == "new content");
  REQUIRE(dir.listing() == std::vector<std::string>{"data.txt"});
}

TEST_CASE("an atomic write goes on through partial and interrupted writes", "[atomic]") {
  TempDir dir;
  const fs::path target = dir.path / "data.bin";
  std::string bytes;
  for (int k = 0; k < 1000; ++k) bytes += static_cast<char>(k * 37);  // every byte value, NULs included
  write_calls = 0;
  {
    InjectedCalls dribble{{write_in_dribbles, nullptr}};
    write_file_atomically(target, bytes);
  }
  REQUIRE(write_calls > 600);  // ~334 partial writes and as many interruptions
  REQUIRE(slurp(target) == bytes);
  REQUIRE(dir.listing() == std::vector<std::string>{"data.bin"});
}

TEST_CASE("an unwritable folder or target is a one-line error with the OS's reason", "[atomic]") {
  TempDir dir;
  write_text_atomically(dir.path / "file", "a regular file");

  // A folder below a regular file: even root cannot create it (ENOTDIR).
  const fs::path below_file = dir.path / "file" / "data.txt";
  try {
    write_text_atomically(below_file, "x");
    FAIL("a write below a regular file did not throw");
  } catch (const std::runtime_error& e) {
    check_failure_message(e.what(), below_file, ENOTDIR);
  }

  // A target that is a folder with content: the temporary is written, the rename refused, the temporary removed.
  fs::create_directories(dir.path / "folder" / "inside");
  try {
    write_text_atomically(dir.path / "folder", "x");
    FAIL("a rename onto a folder did not throw");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.find("renaming its temporary") != std::string::npos);
    CHECK(what.find('\n') == std::string::npos);
  }
  auto names = dir.listing();
  std::sort(names.begin(), names.end());
  REQUIRE(names == std::vector<std::string>{"file", "folder"});
}

TEST_CASE("temporary_owner reads the pid of the writer's temporaries only", "[atomic]") {
  REQUIRE(temporary_owner("sod_000003.vtu.tmp.4242.17") == pid_t(4242));
  REQUIRE(temporary_owner("summary.json.tmp.1.0") == pid_t(1));
  REQUIRE_FALSE(temporary_owner("sod_000003.vtu"));
  REQUIRE_FALSE(temporary_owner(".tmp.4242.17"));  // no name before it
  REQUIRE_FALSE(temporary_owner("notes.tmp.txt"));
  REQUIRE_FALSE(temporary_owner("a.tmp.42."));
  REQUIRE_FALSE(temporary_owner("a.tmp..7"));
  REQUIRE_FALSE(temporary_owner("a.tmp.4x2.7"));
  REQUIRE_FALSE(temporary_owner("a.tmp.0.7"));
  REQUIRE_FALSE(temporary_owner("a.tmp.99999999999999.7"));  // past any pid_t
  REQUIRE_FALSE(temporary_owner("a.temp.42.7"));
}

TEST_CASE("prepare_directory removes stale temporaries and an earlier series, and says which", "[directory]") {
  TempDir dir;
  const std::string dead = "999999999";  // past Linux's PID_MAX_LIMIT (2^22): no such process
  const std::string own = std::to_string(::getpid());
  const std::string alive = std::to_string(::getppid());  // the test runner: a writer that may still be busy
  const std::vector<std::string> files{"sod.pvd",
                                       "sod_000000.vtu",
                                       "sod_000001.vtu",
                                       "sod_000002.vtu",
                                       "sod_000003.vtu.tmp." + dead + ".5",
                                       "summary.json.tmp." + own + ".0",
                                       "resolved.toml.tmp." + alive + ".2",
                                       "sod_hi.pvd",
                                       "sod_hi_000000.vtu",
                                       "sod_0001.vtu",
                                       "sod_000001.vtu.bak",
                                       "notes.tmp.txt",
                                       "resolved.toml"};
  for (const std::string& name : files) std::ofstream(dir.path / name) << name;
  fs::create_directories(dir.path / "sod_000009.vtu");  // a folder by that name is not a snapshot

  // A run without snapshots keeps the earlier series (its .pvd still lists what is there).
  DirectoryCleanup kept = prepare_directory(dir.path, "sod", false);
  REQUIRE(kept.temporaries ==
          std::vector<std::string>{"sod_000003.vtu.tmp." + dead + ".5", "summary.json.tmp." + own + ".0"});
  REQUIRE(kept.snapshots.empty());
  REQUIRE_FALSE(kept.series_index);
  REQUIRE(kept.report() ==
          std::vector<std::string>{"removed 2 temporaries of an interrupted run in " + dir.path.string() +
                                   ": sod_000003.vtu.tmp." + dead + ".5, summary.json.tmp." + own + ".0"});
  REQUIRE(fs::exists(dir.path / "sod_000000.vtu"));

  DirectoryCleanup cleared = prepare_directory(dir.path, "sod", true);
  REQUIRE(cleared.temporaries.empty());
  REQUIRE(cleared.snapshots == std::vector<std::string>{"sod_000000.vtu", "sod_000001.vtu", "sod_000002.vtu"});
  REQUIRE(cleared.series_index);
  REQUIRE(cleared.report() ==
          std::vector<std::string>{"removed 3 snapshots of an earlier run, " + (dir.path / "sod_NNNNNN.vtu").string() +
                                   " (sod_000000.vtu .. sod_000002.vtu), and its index " +
                                   (dir.path / "sod.pvd").string()});
  auto names = dir.listing();
  std::sort(names.begin(), names.end());
  REQUIRE(names == std::vector<std::string>{"notes.tmp.txt", "resolved.toml", "resolved.toml.tmp." + alive + ".2",
                                            "sod_000001.vtu.bak", "sod_000009.vtu", "sod_0001.vtu", "sod_hi.pvd",
                                            "sod_hi_000000.vtu"});

  // Nothing left to remove: nothing said.
  REQUIRE(prepare_directory(dir.path, "sod", true).report().empty());
}

TEST_CASE("prepare_directory creates the folder, or says why it cannot", "[directory]") {
  TempDir dir;
  const fs::path nested = dir.path / "a" / "b";
  REQUIRE(prepare_directory(nested, "run", true).report().empty());
  REQUIRE(fs::is_directory(nested));

  std::ofstream(dir.path / "file") << "x";
  for (const fs::path& bad : {dir.path / "file" / "out", dir.path / "file"}) {
    try {
      prepare_directory(bad, "run", true);
      FAIL("an output folder at or below a regular file was accepted");
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      CHECK(what.find("'" + bad.string() + "'") != std::string::npos);
      CHECK(what.find(std::strerror(ENOTDIR)) != std::string::npos);
    }
  }
}
