#include "solvo/host_snapshot.hpp"

namespace solvo {

const HostColumn& HostSnapshot::column(const std::string& name) const {
  for (const auto& c : columns)
    if (c.info.name == name) return c;
  throw Error("snapshot: no exported column '" + name + "'");
}

HostSnapshot snapshot_exported(const ParticleSet& particles) {
  HostSnapshot s;
  s.size = particles.size();
  for (const FieldInfo& info : particles.fields()) {
    if (!info.exported) continue;
    HostColumn c{info, std::vector<unsigned char>(element_size(info.type) * std::size_t(s.size))};
    particles.download_raw(info.name, c.bytes.data());
    s.columns.push_back(std::move(c));
  }
  return s;
}

}  // namespace solvo
