// Structural checks of OFF, PLY and STL files against their own headers, so that assimp is
// only given files whose counts, indices and sizes agree with what the file holds.
#include "mesh_precheck.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "solvo/error.hpp"

namespace solvo::geometry::detail {

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool integer_token(const std::string& t, long long& v) {
  if (t.empty()) return false;
  char* end = nullptr;
  v = std::strtoll(t.c_str(), &end, 10);
  return end == t.c_str() + t.size();  // the whole word (a NUL inside is not)
}

bool finite_token(const std::string& t) {
  if (t.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size() && std::isfinite(v);
}

/// Whitespace-separated words of each line, without '#' comments and blank lines.
std::vector<std::vector<std::string>> word_lines(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (!w.empty()) lines.push_back(std::move(w));
  }
  return lines;
}

// OFF (Geomview): [ST][C][N]OFF, "nv nf ne", nv vertex lines of x y z [extras], nf face
// lines "k i_1 ... i_k [colour]". assimp reads one record a line, so the check does too.
void check_off(const std::string& path, const std::string& text) {
  auto fail = [&](const std::string& what) {
    throw Error(path + ": not a valid OFF file: " + what);
  };
  if (text.find('\0') != std::string::npos) fail("it holds binary data (solvo reads ASCII OFF)");
  const auto lines = word_lines(text);
  std::vector<std::string> counts;
  std::size_t at = 0;
  if (lines.empty()) fail("the file is empty");
  const std::string head = lines[0][0];
  const auto off = head.find("OFF");
  if (off == std::string::npos || off + 3 != head.size() || head.find_first_not_of("STCN") < off)
    fail("the first word is '" + head + "', not OFF (or COFF, NOFF, STOFF)");
  counts.assign(lines[0].begin() + 1, lines[0].end());
  at = 1;
  if (counts.empty() && at < lines.size()) counts = lines[at++];
  long long nv = 0, nf = 0, ne = 0;
  if (counts.size() != 3 || !integer_token(counts[0], nv) || !integer_token(counts[1], nf) ||
      !integer_token(counts[2], ne) || nv < 3 || nf < 1 || ne < 0)
    fail("the counts line must be 'vertices faces edges' with at least 3 vertices and 1 face");
  if (std::size_t(nv) + std::size_t(nf) > lines.size() - at)
    fail("the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
         " faces, the file holds " + std::to_string(lines.size() - at) + " lines of data");
  for (long long v = 0; v < nv; ++v, ++at) {
    const auto& w = lines[at];
    if (w.size() < 3 || !finite_token(w[0]) || !finite_token(w[1]) || !finite_token(w[2]))
      fail("vertex " + std::to_string(v) + " is not three finite numbers");
  }
  for (long long f = 0; f < nf; ++f, ++at) {
    const auto& w = lines[at];
    long long k = 0;
    if (!integer_token(w[0], k) || k < 3 || std::size_t(k) + 1 > w.size())
      fail("face " + std::to_string(f) + " is not 'k i_1 ... i_k' with k >= 3");
    for (long long j = 1; j <= k; ++j) {
      long long i = 0;
      if (!integer_token(w[j], i) || i < 0 || i >= nv)
        fail("face " + std::to_string(f) + " names vertex '" + w[j] + "' of " + std::to_string(nv));
    }
  }
}

// PLY: the header, then each element's records, walked through to the end so that every
// count and list length is known to fit in the file and every vertex index is in range.
struct PlyProperty {
  std::string name;
  int size = 0;        ///< bytes of the value (of the items, for a list)
  int count_size = 0;  ///< bytes of a list's length; 0 for a scalar
  bool is_float = false, count_signed = false, item_signed = false;
};
struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

int ply_type(const std::string& t, bool& is_float, bool& is_signed) {
  is_float = t == "float" || t == "float32" || t == "double" || t == "float64";
  is_signed = is_float || t == "char" || t == "int8" || t == "short" || t == "int16" ||
              t == "int" || t == "int32";
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

class PlyData {
 public:
  PlyData(const std::string& text, std::size_t begin, bool ascii, bool big_endian)
      : text_(text), at_(begin), ascii_(ascii), big_(big_endian) {}
  /// ASCII records are one line each, as assimp reads them: start_record() takes the next
  /// line, end_record() is false when words are left on it. No-ops for binary data.
  void start_record() {
    if (!ascii_) return;
    line_end_ = std::min(text_.find('\n', at_), text_.size());
  }
  bool end_record() {
    if (!ascii_) return true;
    const bool rest_blank =
        text_.find_first_not_of(" \t\r", at_) >= line_end_;  // npos, or past this line
    at_ = line_end_ + 1;
    return rest_blank;
  }
  /// The next value as a double; false at the end of the file (or of an ASCII record) or on
  /// a malformed word.
  bool next(int size, bool is_float, bool is_signed, double& v) {
    if (ascii_) {
      const auto b = text_.find_first_not_of(" \t\r", at_);
      if (b == std::string::npos || b >= line_end_) return false;
      auto e = text_.find_first_of(" \t\r\n", b);
      if (e == std::string::npos) e = text_.size();
      const std::string word = text_.substr(b, e - b);
      at_ = e;
      if (!finite_token(word)) return false;
      v = std::strtod(word.c_str(), nullptr);
      return is_float || v == std::floor(v);
    }
    if (at_ + std::size_t(size) > text_.size()) return false;
    unsigned char b[8];
    for (int k = 0; k < size; ++k)
      b[k] = static_cast<unsigned char>(text_[at_ + std::size_t(big_ ? size - 1 - k : k)]);
    at_ += std::size_t(size);
    std::uint64_t u = 0;
    for (int k = size - 1; k >= 0; --k) u = (u << 8) | b[k];
    if (is_float) {
      if (size == 4) {
        float f;
        const auto u32 = std::uint32_t(u);
        std::memcpy(&f, &u32, 4);
        v = f;
      } else {
        std::memcpy(&v, &u, 8);
      }
      return std::isfinite(v);
    }
    if (is_signed && size < 8 && (u >> (8 * size - 1)) & 1) u |= ~std::uint64_t(0) << (8 * size);
    v = is_signed ? double(std::int64_t(u)) : double(u);
    return true;
  }

 private:
  const std::string& text_;
  std::size_t at_, line_end_ = 0;
  bool ascii_, big_;
};

void check_ply(const std::string& path, const std::string& text) {
  auto fail = [&](const std::string& what) {
    throw Error(path + ": not a valid PLY file: " + what);
  };
  std::vector<PlyElement> elements;
  std::string format;
  std::size_t at = 0, data = std::string::npos;
  for (int line_no = 1; at < text.size(); ++line_no) {
    auto e = text.find('\n', at);
    if (e == std::string::npos) e = text.size();
    std::string line = text.substr(at, e - at);
    at = e + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (std::any_of(line.begin(), line.end(), [](char c) {
          return c != '\t' && (static_cast<unsigned char>(c) < 32 || c == 127);
        }))
      fail("line " + std::to_string(line_no) + ": control characters in the header");
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string word; in >> word;) w.push_back(word);
    if (line_no == 1) {
      if (line != "ply") fail("the first line is not 'ply'");
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      data = std::min(at, text.size());
      break;
    }
    if (w[0] == "format" && w.size() == 3 && format.empty()) {
      format = w[1];
    } else if (w[0] == "element" && w.size() == 3) {
      PlyElement el;
      el.name = w[1];
      if (!integer_token(w[2], el.count) || el.count < 0 || el.count > (1ll << 31))
        fail("line " + std::to_string(line_no) + ": bad element count '" + w[2] + "'");
      elements.push_back(el);
    } else if (w[0] == "property" && !elements.empty() && (w.size() == 3 || w.size() == 5)) {
      PlyProperty p;
      bool count_float = false;
      if (w.size() == 5 && w[1] == "list") {
        p.count_size = ply_type(w[2], count_float, p.count_signed);
        p.size = ply_type(w[3], p.is_float, p.item_signed);
        if (count_float) p.count_size = 0;
        p.name = w[4];
      } else if (w.size() == 3) {
        p.size = ply_type(w[1], p.is_float, p.item_signed);
        p.name = w[2];
      }
      if (!p.size || (w.size() == 5 && !p.count_size))
        fail("line " + std::to_string(line_no) + ": unknown property type in '" + line + "'");
      if (p.name.find_first_not_of(
              "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") !=
          std::string::npos)
        fail("line " + std::to_string(line_no) + ": property name '" + p.name + "'");
      elements.back().properties.push_back(p);
    } else {
      fail("line " + std::to_string(line_no) + ": unexpected header line '" + line + "'");
    }
  }
  if (data == std::string::npos) fail("the header has no 'end_header' line");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    fail("the format is '" + format + "', not ascii, binary_little_endian or binary_big_endian");

  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  for (const auto& el : elements) {
    if (el.name == "vertex") vertex = &el;
    if (el.name == "face") face = &el;
  }
  if (!vertex || vertex->count < 3) fail("no 'vertex' element with at least 3 vertices");
  if (!face || face->count < 1) fail("no 'face' element");
  const auto has = [](const PlyElement* el, const std::string& name, bool list) {
    return std::any_of(el->properties.begin(), el->properties.end(), [&](const PlyProperty& p) {
      return p.name == name && (p.count_size != 0) == list;
    });
  };
  if (!has(vertex, "x", false) || !has(vertex, "y", false) || !has(vertex, "z", false))
    fail("the vertices lack one of the properties x, y, z");
  if (!has(face, "vertex_indices", true) && !has(face, "vertex_index", true))
    fail("the faces lack the list property vertex_indices");
  if (format == "ascii" && std::any_of(text.begin() + std::ptrdiff_t(data), text.end(), [](char c) {
        return static_cast<unsigned char>(c) < 32 && !std::isspace(static_cast<unsigned char>(c));
      }))
    fail("control characters in the ASCII data");
  // assimp's binary reader skips whitespace after end_header and so reads the records a few
  // bytes on from where they start (found by fuzz_mesh_ply: an abort in its triangulation):
  // binary data that starts with a whitespace byte cannot be read the same way by both.
  if (format != "ascii" && data < text.size() &&
      std::isspace(static_cast<unsigned char>(text[data])))
    fail("the binary data starts with a whitespace byte after end_header, which readers do "
         "not agree on (a blank line after the header?)");
  PlyData values(text, data, format == "ascii", format == "binary_big_endian");
  for (const auto& el : elements) {
    for (long long r = 0; r < el.count; ++r) {
      values.start_record();
      for (const auto& p : el.properties) {
        double v = 0;
        const std::string where = el.name + " " + std::to_string(r) + ", property " + p.name;
        if (!p.count_size) {
          if (!values.next(p.size, p.is_float, p.item_signed, v))
            fail(where + ": missing or not a finite number (the file ends early?)");
          continue;
        }
        double n = 0;
        if (!values.next(p.count_size, false, p.count_signed, n) || n < 0 ||
            n > double(text.size()))
          fail(where + ": missing, negative or impossible list length (the file ends early?)");
        const bool indices = &el == face;
        if (indices && n < 3) fail(where + ": a face of fewer than 3 vertices");
        for (long long k = 0; k < (long long)n; ++k) {
          if (!values.next(p.size, p.is_float, p.item_signed, v))
            fail(where + ": the list ends early");
          if (indices && (v < 0 || v >= double(vertex->count)))
            fail(where + ": vertex index " + std::to_string((long long)v) + " of " +
                 std::to_string(vertex->count));
        }
      }
      if (!values.end_record())
        fail(el.name + " " + std::to_string(r) + ": more values on its line than declared");
    }
  }
}

// STL: binary files (not starting with "solid") are an 80-byte header, a triangle count and
// 50 bytes a triangle.
void check_stl(const std::string& path, const std::string& text) {
  if (lower(text.substr(0, 5)) == "solid") return;  // ASCII, or read as such by assimp
  if (text.size() < 84)
    throw Error(path + ": not a valid STL file: shorter than a binary STL header (84 bytes)");
  std::uint32_t n = 0;
  for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(text[80 + k]);
  if (n == 0 || text.size() < 84 + 50 * std::uint64_t(n))
    throw Error(path + ": not a valid STL file: the header declares " + std::to_string(n) +
                " triangles, the file holds " + std::to_string((text.size() - 84) / 50));
}

}  // namespace

void precheck_mesh_file(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : lower(path.substr(dot));
  const std::string text = read_all(path);
  // assimp picks its reader by extension and, failing that, by content: both are checked.
  const std::string first = text.substr(0, std::min(text.find_first_of(" \t\r\n"), text.size()));
  const bool off_word = first.size() >= 3 && first.compare(first.size() - 3, 3, "OFF") == 0;
  if (ext == ".ply" || first == "ply") return check_ply(path, text);
  if (ext == ".off" || off_word) return check_off(path, text);
  if (ext == ".stl") check_stl(path, text);
}

}  // namespace solvo::geometry::detail
