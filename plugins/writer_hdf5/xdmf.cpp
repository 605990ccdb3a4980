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
    << ":/" << c.name << "</DataItem>";
}

// Polyvertex cells, one per point: the Xdmf3 reader of ParaView makes cells only from a
// connectivity DataItem (without one a grid opens with N points, 0 cells and draws nothing),
// so each step file holds /polyvertex = 0, 1, ..., N - 1.
void topology(std::ostringstream& x, const std::string& h5, long long particles) {
  x << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << particles
    << "\" NodesPerElement=\"1\"";
  if (particles == 0) {
    x << "/>\n";
    return;
  }
  x << ">\n     <DataItem Dimensions=\"" << particles
    << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5 << ":/polyvertex</DataItem>\n"
    << "    </Topology>\n";
}
}  // namespace

std::string xdmf_document(const std::vector<std::string>& files,
                          const std::vector<XdmfStep>& steps) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const XdmfStep& s = steps[i];
    const std::string& h5_name = files[i];
    x << "   <Grid Name=\"" << s.group.substr(1) << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << s.time << "\"/>\n";
    topology(x, h5_name, s.particles);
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
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace solvo::writer_hdf5
