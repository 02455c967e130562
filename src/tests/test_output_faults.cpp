// Output faults seen from the command line (issue 14, item 3): the sph binary run in a child process under a
// full "disk" (a file-size limit), into unwritable folders, and into a folder an earlier run left files in.
// Each must end in exit code 1 and one line on stderr naming the file and the OS error, never a crash, with
// no temporary left and what was written before (the .pvd and every .vtu it lists) readable.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "src/tests/scratch.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Finished {
  int code = -1;    // exit code, if it exited
  int signal = 0;   // the signal that ended it, if one did
  std::string out;  // stdout
  std::string err;  // stderr
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Run `sph args...` with stdout and stderr into files of folder; with file_size_limit, under RLIMIT_FSIZE with
// SIGXFSZ ignored, so a write past the limit fails with EFBIG as a write to a full disk fails with ENOSPC.
Finished run_sph(const std::vector<std::string>& args, const fs::path& folder,
                 std::optional<rlim_t> file_size_limit = std::nullopt) {
  const std::string out_file = (folder / "stdout.txt").string(), err_file = (folder / "stderr.txt").string();
  // Everything the child needs is made before fork: after it, only async-signal-safe calls.
  std::vector<std::string> words{SPH_BINARY};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::string passive = "OMP_WAIT_POLICY=passive";
  std::vector<char*> envp{passive.data()};
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "OMP_WAIT_POLICY=", 16) != 0) envp.push_back(*e);
  envp.push_back(nullptr);

  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int out = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0) ::_exit(126);
    if (file_size_limit) {
      struct sigaction ignore {};
      ignore.sa_handler = SIG_IGN;
      const rlimit limit{*file_size_limit, *file_size_limit};
      if (::sigaction(SIGXFSZ, &ignore, nullptr) != 0 || ::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(126);
    }
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) REQUIRE(errno == EINTR);
  Finished f;
  if (WIFEXITED(status)) f.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) f.signal = WTERMSIG(status);
  f.out = slurp(out_file);
  f.err = slurp(err_file);
  return f;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The file="..." entries of a .pvd, in order.
std::vector<std::string> pvd_entries(const fs::path& pvd) {
  const std::string text = slurp(pvd);
  std::vector<std::string> files;
  for (std::size_t at = text.find("file=\""); at != std::string::npos; at = text.find("file=\"", at + 1)) {
    const std::size_t from = at + 6;
    files.push_back(text.substr(from, text.find('"', from) - from));
  }
  return files;
}

// VTK reads the .vtu whole: no error and `points` points.
void check_readable(const fs::path& vtu, vtkIdType points) {
  INFO(vtu.string());
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(vtu.c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  REQUIRE(reader->GetOutput()->GetNumberOfPoints() == points);
}

const std::string sod = SPH_SOURCE_DIR "/cases/sod.toml";
const vtkIdType sod_particles = 720;

// A message of exactly one line.
bool one_line(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

}  // namespace

TEST_CASE("a disk that fills after the first snapshot: exit 1, one line, the series before it intact", "[faults]") {
  const fs::path folder = sph::test::scratch("full_disk");
  const fs::path out = folder / "out";
  // The first Sod snapshot is ~22 kB, the second ~45 kB: a 32 KiB file-size limit lets the first through only.
  const Finished f = run_sph({"run", sod, "--out", out.string(), "--quiet", "--threads", "1"}, folder, 32768);
  INFO("stderr: " << f.err);
  REQUIRE(f.signal == 0);
  REQUIRE(f.code == 1);
  REQUIRE(one_line(f.err));
  const fs::path failed = out / "sod_000001.vtu";
  CHECK(f.err.rfind("sph: error: cannot write '" + failed.string() + "': " + std::strerror(EFBIG) + " (", 0) == 0);

  const std::vector<std::string> listed = pvd_entries(out / "sod.pvd");
  REQUIRE(listed == std::vector<std::string>{"sod_000000.vtu"});
  for (const std::string& vtu : listed) check_readable(out / vtu, sod_particles);
  // Nothing half written: no temporary, no snapshot the .pvd does not list.
  REQUIRE(listing(out) ==
          std::vector<std::string>{"history.csv", "resolved.toml", "sod.pvd", "sod_000000.vtu", "view.py"});
}

TEST_CASE("an output folder that cannot be made or written: exit 1, one line with the OS error", "[faults]") {
  const fs::path folder = sph::test::scratch("unwritable");
  std::ofstream(folder / "file") << "a regular file";

  // Below a regular file: no user, root included, can make the folder.
  const fs::path below_file = folder / "file" / "out";
  const Finished f = run_sph({"run", sod, "--out", below_file.string(), "--quiet", "--max-steps", "2"}, folder);
  INFO("stderr: " << f.err);
  REQUIRE(f.signal == 0);
  REQUIRE(f.code == 1);
  CHECK(f.err ==
        "sph: error: cannot create output folder '" + below_file.string() + "': " + std::strerror(ENOTDIR) + "\n");

  // /proc is a folder no file can be created in; the OS's reason (ENOENT as root) is asked of it first.
  const char* probe = "/proc/sph_output_faults_probe";
  const int fd = ::open(probe, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int why = errno;
  if (fd >= 0) {
    ::close(fd);
    ::unlink(probe);
    WARN("files can be created in /proc here: that case is skipped");
    return;
  }
  const Finished p = run_sph({"run", sod, "--out", "/proc", "--quiet", "--max-steps", "2"}, folder);
  INFO("stderr: " << p.err);
  REQUIRE(p.signal == 0);
  REQUIRE(p.code == 1);
  REQUIRE(one_line(p.err));
  CHECK(p.err.rfind(std::string("sph: error: cannot write '/proc/resolved.toml': ") + std::strerror(why) + " (", 0) ==
        0);
}

TEST_CASE("a run into an earlier run's folder removes its stale temporaries and snapshots, and says so", "[faults]") {
  const fs::path folder = sph::test::scratch("stale_files");
  const fs::path out = folder / "out";
  fs::create_directories(out);
  // A run killed while writing (pid past Linux's PID_MAX_LIMIT: not alive) after 12 snapshots, and a note.
  std::ofstream(out / "sod_000012.vtu.tmp.999999999.25") << "half a snapshot";
  for (int k = 0; k < 12; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "sod_%06d.vtu", k);
    std::ofstream(out / name) << "an old snapshot";
  }
  std::ofstream(out / "sod.pvd") << "an old index";
  std::ofstream(out / "notes.txt") << "mine";

  const Finished f = run_sph({"run", sod, "--out", out.string(), "--quiet", "--max-steps", "2"}, folder);
  INFO("stdout: " << f.out << "stderr: " << f.err);
  REQUIRE(f.code == 0);
  CHECK(f.out.find("removed 1 temporary of an interrupted run in " + out.string() +
                   ": sod_000012.vtu.tmp.999999999.25\n") != std::string::npos);
  CHECK(f.out.find("removed 12 snapshots of an earlier run, " + (out / "sod_NNNNNN.vtu").string() +
                   " (sod_000000.vtu .. sod_000011.vtu), and its index " + (out / "sod.pvd").string() + "\n") !=
        std::string::npos);
  // The new series (the start and step 2) and nothing of the old one.
  REQUIRE(pvd_entries(out / "sod.pvd") == std::vector<std::string>{"sod_000000.vtu", "sod_000001.vtu"});
  for (const std::string& vtu : pvd_entries(out / "sod.pvd")) check_readable(out / vtu, sod_particles);
  REQUIRE(listing(out) == std::vector<std::string>{"history.csv", "notes.txt", "resolved.toml", "sod.pvd",
                                                   "sod_000000.vtu", "sod_000001.vtu", "summary.json", "view.py"});
}
