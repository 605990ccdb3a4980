#include "xdmf.hpp"

#include <cstdio>
#include <sstream>

namespace solvo::writer_hdf5 {

namespace {
/// "file:/group/name", or "file:/name" at the root.
std::string path_of(const XdmfStep& s, const std::string& name) {
  return s.file + ":" + (s.group == "/" ? "" : s.group) + "/" + name;
}

void data_item(std::ostringstream& x, const XdmfStep& s, const FieldInfo& c) {
  const bool vec = c.type == FieldType::vec3;
  const bool integer = c.type == FieldType::integer;
  const std::size_t precision =
      c.type == FieldType::vec3 ? element_size(c.type) / 3 : element_size(c.type);
  x << "<DataItem Dimensions=\"" << s.particles << (vec ? " 3" : "") << "\" NumberType=\""
    << (integer ? "Int" : "Float") << "\" Precision=\"" << precision << "\" Format=\"HDF\">"
    << path_of(s, c.name) << "</DataItem>";
}

// Polyvertex cells, one per point: the Xdmf3 reader of ParaView makes cells only from a
// connectivity DataItem (without one a grid opens with N points, 0 cells and draws nothing),
// so each step's group holds /polyvertex = 0, 1, ..., N - 1.
void topology(std::ostringstream& x, const XdmfStep& s) {
  x << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << s.particles
    << "\" NodesPerElement=\"1\"";
  if (s.particles == 0) {
    x << "/>\n";
    return;
  }
  x << ">\n     <DataItem Dimensions=\"" << s.particles
    << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << path_of(s, "polyvertex")
    << "</DataItem>\n    </Topology>\n";
}
}  // namespace

std::string xdmf_document(
    const std::vector<std::pair<std::string, std::vector<XdmfStep>>>& collections) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
  for (const auto& [name, steps] : collections) {
    x << "  <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const XdmfStep& s = steps[i];
      char grid[32];
      std::snprintf(grid, sizeof grid, "step_%06zu", i);
      x << "   <Grid Name=\"" << grid << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << s.time << "\"/>\n";
      topology(x, s);
      for (const auto& c : s.columns) {
        if (c.name != "position") continue;
        x << "    <Geometry GeometryType=\"XYZ\">";
        data_item(x, s, c);
        x << "</Geometry>\n";
      }
      for (const auto& c : s.columns) {
        if (c.name == "position") continue;
        x << "    <Attribute Name=\"" << c.name << "\" AttributeType=\""
          << (c.type == FieldType::vec3 ? "Vector" : "Scalar") << "\" Center=\"Node\">";
        data_item(x, s, c);
        x << "</Attribute>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n";
  }
  x << " </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace solvo::writer_hdf5
