// output/frame.hpp -- one snapshot of named point arrays, as seen by the writers.
//
// The output layer knows no physics: a Frame is a set of n points in 1, 2 or 3
// dimensions carrying named real and integer arrays.  The pointers are views;
// they must stay valid for the duration of a write call (an array made for
// the frame alone is kept alive by its RealField::owner).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sph::output {

// A real-valued point array of n * components values, interleaved per point
// (x0 y0 x1 y1 ... for a 2-component field).
//
// Writing rule: 9 components are a 3x3 tensor (row-major), written as they
// are (ParaView shows a 9-component array as a tensor).  Otherwise a field is
// a vector if components > 1 or vector == true; a vector is always written
// with 3 components, the missing ones set to 0 (so a 2D velocity gets z = 0
// and a 1D velocity, components == 1 with vector == true, gets y = z = 0).
// Otherwise it is written as a scalar.
struct RealField {
  std::string name;
  int components = 1;           // 1 .. 3, or 9
  const double* data = nullptr;
  bool vector = false;          // mark a 1-component field as a vector (1D runs)
  std::shared_ptr<const std::vector<double>> owner = nullptr;  // holds data when the frame made it
};

// A 64-bit integer point array of n values (ids, material tags, ...).
struct IntField {
  std::string name;
  const std::int64_t* data = nullptr;
};

// A snapshot: simulation time and step, n points with dim coordinates each
// (interleaved), and the named arrays.  Points are written as 3D with the
// missing coordinates set to 0.
struct Frame {
  double time = 0;
  long step = 0;
  std::size_t n = 0;
  int dim = 2;
  const double* positions = nullptr;  // n * dim values
  std::vector<RealField> real_fields;
  std::vector<IntField> int_fields;
  // Text records of the whole snapshot (name, value): written as one-value
  // string arrays of the field data (the run's provenance), beside TimeValue
  // and CYCLE.
  std::vector<std::pair<std::string, std::string>> text_fields;
};

}  // namespace sph::output
