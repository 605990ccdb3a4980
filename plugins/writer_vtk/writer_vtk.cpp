// vtk: one VTK XML PolyData file (.vtp: binary, LZ4- or zlib-compressed, appended) per output step
// and a ParaView collection (.pvd) listing them with their times. Every file is written to
// a temporary name and renamed into place, so ParaView never reads half a file.
// Point data holds every exported column (position is the points); field data holds
// TimeValue and the units ("name: unit" strings). A block of its own (bubbles: OutputBlocks
// in solvo/host_snapshot.hpp) is a series of its own, NAME_<block>_000000.vtp, listed as part
// 1, 2, ... of each time step in the .pvd (ParaView opens them as one multiblock).
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkLZ4DataCompressor.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkZLibDataCompressor.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <vector>

#include "solvo/atomic_file.hpp"
#include "solvo/host_snapshot.hpp"
#include "solvo/registry.hpp"
#include "solvo/simulation.hpp"
#include "solvo/state.hpp"

namespace solvo::writer_vtk {

namespace {

template <class VtkArray, class T>
vtkSmartPointer<vtkDataArray> make_array(const HostColumn& c, Index n) {
  auto a = vtkSmartPointer<VtkArray>::New();
  a->SetName(c.info.name.c_str());
  a->SetNumberOfComponents(c.components());
  a->SetNumberOfTuples(n);
  const T* src = c.as<T>();
  std::copy(src, src + std::size_t(n) * std::size_t(c.components()), a->GetPointer(0));
  return a;
}

vtkSmartPointer<vtkDataArray> to_vtk(const HostColumn& c, Index n) {
  switch (c.info.type) {
    case FieldType::scalar:
    case FieldType::vec3:
      if constexpr (sizeof(Real) == 4)
        return make_array<vtkFloatArray, float>(c, n);
      else
        return make_array<vtkDoubleArray, double>(c, n);
    case FieldType::integer:
      return make_array<vtkIntArray, std::int32_t>(c, n);
    case FieldType::real64:
      return make_array<vtkDoubleArray, double>(c, n);
  }
  return nullptr;
}

}  // namespace

class VtkWriter final : public Plugin {
 public:
  static constexpr const char* doc =
      "VTK XML PolyData (.vtp) per output step plus a .pvd collection for ParaView";

  static void declare(Schema& s) {
    s.string("file", "particles", "base name: writes NAME.pvd and NAME_000000.vtp, ...");
    s.choice("compression", {"lz4", "zlib", "none"}, "lz4",
             "compression of the binary data: lz4 (fast), zlib (smaller, over 10x slower), none");
    FieldSelection::declare(s);
  }

  explicit VtkWriter(const Parameters& p)
      : name_(plain_file_name(p, "file")), compression_(p.string("compression")), fields_(p) {}

  void setup(Simulation& sim) override {
    folder_ = sim.run_info().output_folder;
    sim.schedule(Stage::output, "vtk", [this](Simulation& s) { write_step(s); },
                 {{"every exported column"}, {}});
  }

  /// The steps written so far: their times and, a line a step, their files (one per part,
  /// tab-separated).
  void save_state(const Simulation&, State& state) const override {
    std::vector<double> times;
    std::string files;
    for (const auto& [t, parts] : times_) {
      times.push_back(t);
      for (std::size_t k = 0; k < parts.size(); ++k) files += (k ? "\t" : "") + parts[k];
      files += "\n";
    }
    state.put("times", times);
    state.put_text("files", files);
  }

  /// A restart keeps the steps written up to the checkpoint and removes later ones.
  void restore_state(Simulation&, const State& state) override {
    const auto times = state.get<double>("times");
    std::istringstream lines(state.get_text("files"));
    times_.clear();
    std::set<std::string> bases{name_};  // NAME and NAME_<block>: each a numbered series
    for (double t : times) {
      std::string line;
      if (!std::getline(lines, line)) throw Error("vtk writer: checkpoint lists too few files");
      std::vector<std::string> parts;
      std::istringstream cells(line);
      for (std::string f; std::getline(cells, f, '\t');) {
        parts.push_back(f);
        if (f.size() > 11) bases.insert(f.substr(0, f.size() - 11));  // less "_000000.vtp"
      }
      times_.emplace_back(t, std::move(parts));
    }
    for (const auto& base : bases)
      remove_numbered_files(folder_, base + "_", ".vtp", times_.size());
    write_collection();
  }

 private:
  void write_step(Simulation& sim) {
    // The particles, then each block of its own (bubbles: OutputBlocks) as a series of its
    // own: NAME_000000.vtp, NAME_bubbles_000000.vtp, ..., parts 0, 1, ... of the .pvd.
    std::vector<std::string> files;
    for (const auto& [block, snap] :
         fields_.snapshot_blocks(sim.particles(), sim.shared<OutputBlocks>())) {
      char file[256];
      const std::string base = files.empty() ? name_ : name_ + "_" + block;
      std::snprintf(file, sizeof file, "%s_%06zu.vtp", base.c_str(), times_.size());
      write_poly(snap, sim.time(), (std::filesystem::path(folder_) / file).string());
      files.emplace_back(file);
    }
    times_.emplace_back(sim.time(), std::move(files));
    write_collection();
  }

  void write_poly(const HostSnapshot& snap, double t, const std::string& path) const {
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkPoints> points;
    points->SetDataType(sizeof(Real) == 4 ? VTK_FLOAT : VTK_DOUBLE);
    points->SetNumberOfPoints(snap.size);
    const HostColumn& x = snap.column("position");
    std::copy(x.as<Real>(), x.as<Real>() + 3 * std::size_t(snap.size),
              static_cast<Real*>(points->GetVoidPointer(0)));
    poly->SetPoints(points);
    vtkNew<vtkCellArray> verts;
    for (vtkIdType i = 0; i < snap.size; ++i) verts->InsertNextCell(1, &i);
    poly->SetVerts(verts);
    vtkNew<vtkStringArray> units;
    units->SetName("units");
    for (const HostColumn& c : snap.columns) {
      units->InsertNextValue(c.info.name + ": " + c.info.unit);
      if (c.info.name == "position") continue;
      poly->GetPointData()->AddArray(to_vtk(c, snap.size));
    }
    vtkNew<vtkDoubleArray> time;
    time->SetName("TimeValue");
    time->InsertNextValue(t);
    poly->GetFieldData()->AddArray(time);
    poly->GetFieldData()->AddArray(units);

    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName((path + ".tmp").c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    if (compression_ == "lz4") {
      writer->SetCompressor(vtkNew<vtkLZ4DataCompressor>());
    } else if (compression_ == "zlib") {
      writer->SetCompressor(vtkNew<vtkZLibDataCompressor>());
    } else {
      writer->SetCompressorTypeToNone();
    }
    if (writer->Write() != 1) {
      std::error_code ec;
      std::filesystem::remove(path + ".tmp", ec);
      throw Error("vtk writer: cannot write '" + path + ".tmp' (" +
                  vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")");
    }
    replace_file(path + ".tmp", path);
  }

  void write_collection() {
    std::ostringstream pvd;
    pvd.precision(17);
    pvd << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& [t, files] : times_)
      for (std::size_t part = 0; part < files.size(); ++part)
        pvd << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"" << part << "\" file=\""
            << files[part] << "\"/>\n";
    pvd << "  </Collection>\n</VTKFile>\n";
    write_file_atomically((std::filesystem::path(folder_) / (name_ + ".pvd")).string(), pvd.str());
  }

  std::string name_;
  std::string compression_;
  FieldSelection fields_;
  std::string folder_;
  std::vector<std::pair<double, std::vector<std::string>>> times_;  ///< files by part
};

}  // namespace solvo::writer_vtk

SOLVO_REGISTER_PLUGIN(writer, vtk, solvo::writer_vtk::VtkWriter)
