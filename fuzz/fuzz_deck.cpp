// fuzz_deck: a libFuzzer target for the deck reader and its --set overrides
// (sph::driver::load_deck, src/deck.cpp). The input is a deck's text, then
// any number of overrides, each after a NUL byte:
//   <deck text> \0 <section.key=value> \0 <section.key=value> ...
// The deck is written to a file in memory (/dev/shm where it exists) and
// read. A DeckError is the expected answer to bad input (exit code 2 in
// `sph run`); any other exception is a finding (the reader let a case through
// that it should name), and so is a crash, a sanitizer report, a leak or a
// hang. The deck is only read: no particles are built.
//   build-asan/bin/fuzz_deck CORPUS_DIR cases/ fuzz/seeds/ -dict=fuzz/deck.dict
// SPH_FUZZ_VERBOSE=1 build-asan/bin/fuzz_deck FILE... prints each input's outcome.
// (README.md, "Testing").
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <typeinfo>
#include <vector>

#include "src/deck.hpp"

namespace {

std::filesystem::path deck_file() {
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm", ec)
                                        ? std::filesystem::path("/dev/shm")
                                        : std::filesystem::temp_directory_path();
  return dir / ("sph_fuzz_deck_" + std::to_string(::getpid()) + ".toml");
}

const std::filesystem::path& the_file() {
  static const std::filesystem::path file = deck_file();
  static const bool cleanup = (std::atexit([] {
                                 std::error_code ec;
                                 std::filesystem::remove(the_file(), ec);
                               }),
                               true);
  (void)cleanup;
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string deck;
  std::vector<std::string> overrides;
  std::size_t start = 0;
  for (std::size_t part = 0;; ++part) {
    const std::size_t nul = input.find('\0', start);
    std::string piece = input.substr(start, nul == std::string::npos ? std::string::npos : nul - start);
    if (part == 0) deck = std::move(piece);
    else overrides.push_back(std::move(piece));
    if (nul == std::string::npos) break;
    start = nul + 1;
  }
  const std::filesystem::path& file = the_file();
  if (std::FILE* f = std::fopen(file.c_str(), "wb")) {
    const bool written = std::fwrite(deck.data(), 1, deck.size(), f) == deck.size();
    if (std::fclose(f) != 0 || !written) std::abort();  // (the harness's own failure, not the reader's)
  } else {
    std::perror(file.c_str());
    std::abort();
  }
  static const bool verbose = std::getenv("SPH_FUZZ_VERBOSE") != nullptr;  // say what became of each input
  try {
    (void)sph::driver::load_deck(file, overrides);
    if (verbose) std::fprintf(stderr, "fuzz_deck: accepted\n");
  } catch (const sph::driver::DeckError& e) {
    // the expected outcome of bad input
    if (verbose) std::fprintf(stderr, "fuzz_deck: DeckError: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_deck: load_deck let a %s escape (not a DeckError): %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz_deck: load_deck let a non-std exception escape\n");
    std::abort();
  }
  return 0;
}
