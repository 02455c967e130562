// output/vtu_writer.hpp -- one Frame as a VTK XML unstructured grid (.vtu).
#pragma once

#include <filesystem>

#include "output/frame.hpp"

namespace sph::output {

// Write frame to file as a .vtu that ParaView opens with no filter:
//  * points: Float64, 3 coordinates each (missing ones 0);
//  * cells: one VTK_VERTEX per point, cell i = point i;
//  * point data: each RealField as a Float64 array (vectors padded to 3
//    components, 3x3 tensors as 9, see frame.hpp), each IntField as an
//    Int64 array;
//  * field data: "TimeValue" (1 Float64, frame.time) and "CYCLE" (1 Int32,
//    frame.step), which ParaView uses as the time of the data set.
// Encoding: inline binary, LZ4-compressed (no appended section: ParaView 5.11
// on Debian 12 rejects VTK 9.1's appended files). LZ4 rather than zlib: faster
// to write, for larger files (perf/README.md). VTK serialises the grid in
// memory; the bytes are written atomically (atomic_file.hpp), not by VTK.
// Throws std::invalid_argument for a malformed frame (dim not 1..3, null data,
// components not 1..3 or 9, empty or repeated array names, step not an int) and
// std::runtime_error of one line naming file and the OS error if it cannot be
// written (VTK prints nothing: its messages go into the exception).
void write_vtu(const std::filesystem::path& file, const Frame& frame);

}  // namespace sph::output
