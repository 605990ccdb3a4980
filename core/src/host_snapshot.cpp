#include "solvo/host_snapshot.hpp"

#include <algorithm>

namespace solvo {

const HostColumn& HostSnapshot::column(const std::string& name) const {
  for (const auto& c : columns)
    if (c.info.name == name) return c;
  throw Error("snapshot: no exported column '" + name + "'");
}

HostSnapshot snapshot_exported(const ParticleSet& particles, const std::vector<std::string>& only,
                               const std::string& what) {
  std::vector<std::string> exported;
  for (const FieldInfo& info : particles.fields())
    if (info.exported) exported.push_back(info.name);
  for (const std::string& name : only)
    if (std::find(exported.begin(), exported.end(), name) == exported.end()) {
      std::string names;
      for (const std::string& e : exported) names += (names.empty() ? "" : ", ") + e;
      throw Error(what + ": no exported column '" + name + "' (there are: " + names + ")");
    }
  HostSnapshot s;
  s.size = particles.size();
  for (const FieldInfo& info : particles.fields()) {
    if (!info.exported) continue;
    if (!only.empty() && info.name != "position" &&
        std::find(only.begin(), only.end(), info.name) == only.end())
      continue;
    HostColumn c{info, std::vector<unsigned char>(element_size(info.type) * std::size_t(s.size))};
    particles.download_raw(info.name, c.bytes.data());
    s.columns.push_back(std::move(c));
  }
  return s;
}

HostSnapshot select_particles(const HostSnapshot& snapshot, const std::vector<char>& keep) {
  HostSnapshot out;
  for (const char k : keep) out.size += k ? 1 : 0;
  for (const HostColumn& c : snapshot.columns) {
    const std::size_t elem = element_size(c.info.type);
    HostColumn d{c.info, std::vector<unsigned char>(elem * std::size_t(out.size))};
    std::size_t to = 0;
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (keep[i]) std::copy_n(c.bytes.data() + i * elem, elem, d.bytes.data() + (to++) * elem);
    out.columns.push_back(std::move(d));
  }
  return out;
}

std::vector<std::pair<std::string, HostSnapshot>> FieldSelection::snapshot_blocks(
    const ParticleSet& particles, const OutputBlocks* blocks) const {
  std::vector<std::pair<std::string, HostSnapshot>> out;
  if (!blocks || blocks->blocks.empty()) {
    out.emplace_back("particles", snapshot(particles));
    return out;
  }
  const auto phase = particles.download<std::int32_t>("phase");
  std::vector<char> main(phase.size(), 1);
  for (const OutputBlock& b : blocks->blocks)
    for (std::size_t i = 0; i < phase.size(); ++i)
      if (phase[i] == b.phase) main[i] = 0;
  out.emplace_back("particles", select_particles(snapshot(particles), main));
  for (const OutputBlock& b : blocks->blocks) {
    std::vector<char> mine(phase.size());
    for (std::size_t i = 0; i < phase.size(); ++i) mine[i] = phase[i] == b.phase;
    // The block's own columns, exported or not (position always): its particles' columns
    // need not clutter the main block.
    HostSnapshot own;
    own.size = particles.size();
    for (const FieldInfo& info : particles.fields()) {
      if (info.name != "position" &&
          std::find(b.columns.begin(), b.columns.end(), info.name) == b.columns.end())
        continue;
      HostColumn c{info,
                   std::vector<unsigned char>(element_size(info.type) * std::size_t(own.size))};
      particles.download_raw(info.name, c.bytes.data());
      own.columns.push_back(std::move(c));
    }
    out.emplace_back(b.name, select_particles(own, mine));
  }
  return out;
}

namespace {

std::vector<std::string> field_list(const std::string& text) {
  std::vector<std::string> names;
  std::string name;
  for (const char c : text + ",") {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!name.empty()) names.push_back(name);
      name.clear();
    } else {
      name += c;
    }
  }
  return names;
}

}  // namespace

void FieldSelection::declare(Schema& s) {
  s.string("fields", "",
           "columns to write, separated by commas (\"phase, velocity\"; position always); "
           "empty: every exported column");
}

FieldSelection::FieldSelection(const Parameters& p)
    : names_(field_list(p.string("fields"))), what_("fields (" + p.location("fields") + ")") {}

}  // namespace solvo
