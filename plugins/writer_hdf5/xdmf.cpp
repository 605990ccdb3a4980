#include "xdmf.hpp"

#include <sstream>

namespace solvo::writer_hdf5 {

namespace {
void data_item(std::ostringstream& x, const std::string& h5, const XdmfStep& s,
               const FieldInfo& c) {
  const bool vec = c.type == FieldType::vec3;
  const bool integer = c.type == FieldType::integer;
  const std::size_t precision =
      c.type == FieldType::vec3 ? element_size(c.type) / 3 : element_size(c.type);
  x << "<DataItem Dimensions=\"" << s.particles << (vec ? " 3" : "") << "\" NumberType=\""
    << (integer ? "Int" : "Float") << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5
    << ':' << s.group << '/' << c.name << "</DataItem>";
}

// Polyvertex cells, one per point: the Xdmf3 reader of ParaView makes cells only from a
// connectivity DataItem (without one a grid opens with N points, 0 cells and draws nothing),
// so each step selects its first N entries of the shared /polyvertex dataset (0, 1, ...)
// with a HyperSlab DataItem: start 0, stride 1, count N (XDMF3 Model and Format, DataItem).
void topology(std::ostringstream& x, const std::string& h5, long long particles,
              long long polyvertex) {
  x << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << particles
    << "\" NodesPerElement=\"1\"";
  if (particles == 0 || polyvertex < particles) {
    x << "/>\n";
    return;
  }
  x << ">\n     <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << particles << "\">\n"
    << "      <DataItem Dimensions=\"3 1\" Format=\"XML\">0 1 " << particles << "</DataItem>\n"
    << "      <DataItem Dimensions=\"" << polyvertex
    << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5 << ":/polyvertex</DataItem>\n"
    << "     </DataItem>\n    </Topology>\n";
}
}  // namespace

std::string xdmf_document(const std::string& h5_name, const std::vector<XdmfStep>& steps,
                          long long polyvertex) {
  return xdmf_document(h5_name, {{"particles", steps}}, polyvertex);
}

std::string xdmf_document(
    const std::string& h5_name,
    const std::vector<std::pair<std::string, std::vector<XdmfStep>>>& collections,
    long long polyvertex) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
  for (const auto& [name, steps] : collections) {
    x << "  <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& s : steps) {
      x << "   <Grid Name=\"" << s.group.substr(s.group.rfind('/') + 1)
        << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << s.time << "\"/>\n";
      topology(x, h5_name, s.particles, polyvertex);
      for (const auto& c : s.columns) {
        if (c.name != "position") continue;
        x << "    <Geometry GeometryType=\"XYZ\">";
        data_item(x, h5_name, s, c);
        x << "</Geometry>\n";
      }
      for (const auto& c : s.columns) {
        if (c.name == "position") continue;
        x << "    <Attribute Name=\"" << c.name << "\" AttributeType=\""
          << (c.type == FieldType::vec3 ? "Vector" : "Scalar") << "\" Center=\"Node\">";
        data_item(x, h5_name, s, c);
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
