// output/vtu_writer.cpp -- see vtu_writer.hpp.
#include "output/vtu_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "output/atomic_file.hpp"
#include "output/vtk_message.hpp"

namespace sph::output {

namespace {

// Reject frames the writer cannot represent faithfully, before touching disk.
void validate(const Frame& f) {
  if (f.dim < 1 || f.dim > 3)
    throw std::invalid_argument("write_vtu: dim must be 1, 2 or 3, got " + std::to_string(f.dim));
  if (f.n > 0 && f.positions == nullptr)
    throw std::invalid_argument("write_vtu: positions is null");
  if (f.step < std::numeric_limits<int>::min() || f.step > std::numeric_limits<int>::max())
    throw std::invalid_argument("write_vtu: step " + std::to_string(f.step) +
                                " does not fit the int CYCLE array");
  std::set<std::string> names;
  auto check_name = [&names](const std::string& name) {
    if (name.empty()) throw std::invalid_argument("write_vtu: array with an empty name");
    if (!names.insert(name).second)
      throw std::invalid_argument("write_vtu: array name '" + name + "' used twice");
  };
  for (const RealField& r : f.real_fields) {
    check_name(r.name);
    if ((r.components < 1 || r.components > 3) && r.components != 9)
      throw std::invalid_argument("write_vtu: field '" + r.name + "' has " +
                                  std::to_string(r.components) + " components (1..3 or 9 allowed)");
    if (f.n > 0 && r.data == nullptr)
      throw std::invalid_argument("write_vtu: field '" + r.name + "' has null data");
  }
  for (const IntField& i : f.int_fields) {
    check_name(i.name);
    if (f.n > 0 && i.data == nullptr)
      throw std::invalid_argument("write_vtu: field '" + i.name + "' has null data");
  }
  std::set<std::string> records{"TimeValue", "CYCLE"};
  for (const auto& [name, value] : f.text_fields)
    if (name.empty() || !records.insert(name).second)
      throw std::invalid_argument("write_vtu: field-data record '" + name + "' is empty or used twice");
}

// Copy n tuples of `have` interleaved values into a 3-component array,
// filling components have..2 with 0.
void pad_to_3(const double* src, int have, vtkIdType n, double* dst) {
  for (vtkIdType p = 0; p < n; ++p) {
    for (int c = 0; c < 3; ++c) dst[3 * p + c] = c < have ? src[have * p + c] : 0.0;
  }
}

// Build the unstructured grid (points, vertex cells, point and field data).
// The grid owns copies of all data, so the frame's arrays are only read.
vtkSmartPointer<vtkUnstructuredGrid> build_grid(const Frame& f) {
  const auto n = static_cast<vtkIdType>(f.n);
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();

  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(n);
  pad_to_3(f.positions, f.dim, n, coords->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coords);
  grid->SetPoints(points);

  // Cell i is the single point i.
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(n);
  for (vtkIdType p = 0; p < n; ++p) connectivity->SetValue(p, p);
  vtkNew<vtkCellArray> cells;
  if (!cells->SetData(1, connectivity))
    throw std::runtime_error("write_vtu: cannot build the vertex cell array");
  grid->SetCells(VTK_VERTEX, cells);

  vtkPointData* pd = grid->GetPointData();
  for (const RealField& r : f.real_fields) {
    const bool is_tensor = r.components == 9;
    const bool is_vector = !is_tensor && (r.vector || r.components > 1);
    vtkNew<vtkDoubleArray> a;
    a->SetName(r.name.c_str());
    a->SetNumberOfComponents(is_tensor ? 9 : is_vector ? 3 : 1);
    a->SetNumberOfTuples(n);
    if (is_tensor)
      std::copy(r.data, r.data + 9 * n, a->GetPointer(0));
    else if (is_vector)
      pad_to_3(r.data, r.components, n, a->GetPointer(0));
    else
      std::copy(r.data, r.data + n, a->GetPointer(0));
    pd->AddArray(a);
  }
  for (const IntField& i : f.int_fields) {
    vtkNew<vtkTypeInt64Array> a;
    a->SetName(i.name.c_str());
    a->SetNumberOfComponents(1);
    a->SetNumberOfTuples(n);
    std::copy(i.data, i.data + n, a->GetPointer(0));
    pd->AddArray(a);
  }

  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->SetNumberOfTuples(1);
  time->SetValue(0, f.time);
  vtkNew<vtkIntArray> cycle;
  cycle->SetName("CYCLE");
  cycle->SetNumberOfTuples(1);
  cycle->SetValue(0, static_cast<int>(f.step));
  grid->GetFieldData()->AddArray(time);
  grid->GetFieldData()->AddArray(cycle);
  for (const auto& [name, value] : f.text_fields) {
    vtkNew<vtkStringArray> record;
    record->SetName(name.c_str());
    record->InsertNextValue(value);
    grid->GetFieldData()->AddArray(record);
  }
  return grid;
}

// The .vtu's bytes, serialised in memory: VTK's own file output is not trusted with a full disk (its
// out-of-space path prints a multi-line error and reports only "OutOfDiskSpaceError", and has been
// reported to crash in VTK 9.1), so write_file_atomically writes them. Same bytes as VTK's file output.
std::string serialise(vtkUnstructuredGrid* grid, const std::filesystem::path& file) {
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToBinary();     // inline: ParaView 5.11 refuses VTK 9.1's appended files
  writer->SetCompressorTypeToLZ4();  // see vtu_writer.hpp: the cheaper compressor
  // The writer and its executive are the objects that report in Write(); their errors go into the exception.
  vtkNew<KeepMessage> keep;
  writer->AddObserver(vtkCommand::ErrorEvent, keep);
  writer->AddObserver(vtkCommand::WarningEvent, keep);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, keep);
  writer->GetExecutive()->AddObserver(vtkCommand::WarningEvent, keep);
  const int ok = writer->Write();
  const unsigned long code = writer->GetErrorCode();
  if (ok == 0 || code != vtkErrorCode::NoError) {
    const char* what = vtkErrorCode::GetStringFromErrorCode(code);
    throw std::runtime_error("cannot write '" + file.string() + "': VTK could not serialise the grid (" +
                             (keep->message.empty() ? std::string(what ? what : "unknown error") : keep->message) +
                             ")");
  }
  return writer->GetOutputString();
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const Frame& frame) {
  validate(frame);
  const vtkSmartPointer<vtkUnstructuredGrid> grid = build_grid(frame);
  write_file_atomically(file, serialise(grid, file));
}

}  // namespace sph::output
