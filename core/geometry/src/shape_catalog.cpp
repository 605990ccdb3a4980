#include "solvo/geometry/shape_catalog.hpp"

#include <filesystem>

#include "solvo/error.hpp"
#ifdef SOLVO_WITH_TERRAIN
#include "solvo/geometry/heightfield.hpp"
#endif
#ifdef SOLVO_WITH_MESHES
#include "solvo/geometry/mesh.hpp"
#endif

namespace solvo::geometry {

namespace {

Vec3d vec(const Parameters& p, const std::string& key) {
  const Vec3 v = p.vec3(key);
  return {double(v.x), double(v.y), double(v.z)};
}

void transform_keys(Schema& s) {
  s.vec3("translate", std::array<double, 3>{0, 0, 0}, "m", "moves the shape by this vector");
  s.vec3("rotate", std::array<double, 3>{0, 0, 0}, "deg",
         "rotation in degrees about x, then y, then z, about the shape's own origin (the centre of "
         "a primitive)");
  s.real("scale", 1.0, "1", "uniform scale factor, applied before rotation").positive();
}

ShapeType type(std::string name, std::string doc, std::function<void(Schema&)> declare,
               decltype(ShapeType::make) make, bool parts = false) {
  ShapeType t;
  t.name = std::move(name);
  t.doc = std::move(doc);
  declare(t.schema);
  transform_keys(t.schema);
  t.takes_parts = parts;
  t.make = std::move(make);
  return t;
}

std::vector<ShapeType> build_types() {
  std::vector<ShapeType> t;
  t.push_back(type(
      "sphere", "a ball of the given radius centred at the origin",
      [](Schema& s) { s.real("radius", 0.5, "m", "radius").positive(); },
      [](const Parameters& p, auto, auto&) { return make_sphere(p.real("radius")); }));
  t.push_back(type(
      "box", "an axis-aligned box centred at the origin",
      [](Schema& s) {
        s.vec3("size", std::array<double, 3>{1, 1, 1}, "m", "edge lengths");
      },
      [](const Parameters& p, auto, auto&) { return make_box(vec(p, "size")); }));
  t.push_back(type(
      "rounded_box", "a box whose edges and corners are rounded",
      [](Schema& s) {
        s.vec3("size", std::array<double, 3>{1, 1, 1}, "m", "edge lengths, rounding included");
        s.real("rim", 0.1, "m", "radius of the rounded edges").at_least(0);
      },
      [](const Parameters& p, auto, auto&) {
        return make_rounded_box(vec(p, "size"), p.real("rim"));
      }));
  t.push_back(type(
      "cylinder", "a capped cylinder with its axis along y",
      [](Schema& s) {
        s.real("radius", 0.5, "m", "radius").positive();
        s.real("height", 1.0, "m", "length along the axis").positive();
      },
      [](const Parameters& p, auto, auto&) {
        return make_cylinder(p.real("radius"), p.real("height"));
      }));
  t.push_back(type(
      "pill", "an antacid tablet: a cylinder along y with rounded rims",
      [](Schema& s) {
        s.real("radius", 0.0125, "m", "radius").positive();
        s.real("height", 0.006, "m", "thickness along the axis").positive();
        s.real("rim", 0.002, "m", "radius of the rounded rims").at_least(0);
      },
      [](const Parameters& p, auto, auto&) {
        return make_pill(p.real("radius"), p.real("height"), p.real("rim"));
      }));
  t.push_back(type(
      "capsule", "a segment along y swept by a ball",
      [](Schema& s) {
        s.real("radius", 0.25, "m", "radius").positive();
        s.real("length", 0.5, "m", "length of the segment (the capsule is length + 2 radius)")
            .at_least(0);
      },
      [](const Parameters& p, auto, auto&) {
        return make_capsule(p.real("radius"), p.real("length"));
      }));
  t.push_back(type(
      "torus", "a torus in the xz plane around the y axis",
      [](Schema& s) {
        s.real("major_radius", 0.5, "m", "from the axis to the centre of the tube").positive();
        s.real("minor_radius", 0.2, "m", "radius of the tube").positive();
      },
      [](const Parameters& p, auto, auto&) {
        return make_torus(p.real("major_radius"), p.real("minor_radius"));
      }));
#ifdef SOLVO_WITH_MESHES
  t.push_back(type(
      "spiky_cube",
      "the paper's spiky cube (Fig. 13): a cube with a pyramid on each face, centred at the "
      "origin",
      [](Schema& s) {
        s.real("volume", 1.0, "m^3", "enclosed volume").positive();
        s.real("area_at_unit_volume", 8.2, "1",
               "surface area the shape has when scaled to unit volume (a cube has 6)")
            .range(6.01, 50);
      },
      [](const Parameters& p, auto, auto&) {
        return make_mesh_shape(make_spiky_cube(p.real("volume"), p.real("area_at_unit_volume")),
                               "spiky_cube(" + std::to_string(p.real("volume")) + "," +
                                   std::to_string(p.real("area_at_unit_volume")) + ")");
      }));
  t.push_back(type(
      "mesh", "a closed triangle mesh from a file (OBJ, STL, PLY, OFF, glTF, ... through assimp)",
      [](Schema& s) {
        s.path("file", std::nullopt, "mesh file, relative to the scene").input_file();
      },
      [](const Parameters& p, auto, std::vector<std::string>& notes) {
        return load_mesh_shape(p.string("file"), notes);
      }));
#endif
#ifdef SOLVO_WITH_TERRAIN
  t.push_back(type(
      "heightfield",
      "terrain: a grid of heights over a footprint `size` [sx, sz] centred at the origin, the "
      "solid from y = base up to the bilinear surface through them (closed underneath and on "
      "the sides); the heights from a grayscale PNG (8 or 16 bit: gray / max gray x "
      "height_scale), a 2-D NumPy .npy array of floats or integers (value x height_scale), "
      "or, without a file, fractal Perlin noise ((v + 1) / 2 x height_scale); row r of the "
      "grid at z = -sz / 2 + r sz / (rows - 1), column c at x likewise (docs/erosion.md)",
      [](Schema& s) {
        s.path("file", "",
               "PNG (8- or 16-bit grayscale) or .npy (2-D) file of heights, relative to the "
               "scene; empty: procedural noise")
            .input_file();
        s.vec2("size", std::array<double, 2>{1, 1}, "m", "footprint along x and along z")
            .positive();
        s.real("height_scale", 1.0, "m",
               "height of the full gray range (PNG), of a value 1 (.npy) or of the noise's "
               "full range")
            .positive();
        s.real("base", 0.0, "m", "bottom of the solid (local y); columns below it are empty");
        s.integer("seed", 0, "noise: seed of libnoise's Perlin module");
        s.integer("octaves", 6, "noise: octaves of the fractal sum").range(1, 30);
        s.real("frequency", 4.0, "1", "noise: cycles of the first octave across the footprint")
            .positive();
        s.real("persistence", 0.5, "1", "noise: amplitude ratio of each octave to the one before")
            .positive();
        s.real("lacunarity", 2.0, "1", "noise: frequency ratio of each octave to the one before")
            .positive();
        s.integer("resolution", 65, "noise: grid nodes along x and along z").range(2, 4097);
        s.choice("tile", {"none", "x", "z", "xz"}, "none",
                 "noise: axes along which the terrain's two ends match, for a periodic channel "
                 "(the noise blended with itself one footprint away)");
      },
      [](const Parameters& p, auto, auto&) {
        const auto size = p.vec2("size");
        const double scale = p.real("height_scale");
        const std::string& file = p.string("file");
        HeightGrid grid;
        if (!file.empty()) {
          for (const char* key :
               {"seed", "octaves", "frequency", "persistence", "lacunarity", "resolution", "tile"})
            if (p.given(key))
              throw ParameterError(key, "a key of the procedural noise, which 'file' replaces");
          std::string ext = std::filesystem::path(file).extension().string();
          for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
          try {
            if (ext == ".png")
              grid = read_height_png(file, scale);
            else if (ext == ".npy")
              grid = read_height_npy(file, scale);
            else
              throw Error("heightfield '" + file + "': not a .png or .npy file");
          } catch (const Error& e) {
            throw ParameterError("file", e.what());
          }
        } else {
          NoiseSettings n;
          n.seed = int(p.integer("seed"));
          n.octaves = int(p.integer("octaves"));
          n.frequency = p.real("frequency");
          n.persistence = p.real("persistence");
          n.lacunarity = p.real("lacunarity");
          n.resolution = int(p.integer("resolution"));
          const std::string& tile = p.string("tile");
          n.tile_x = tile == "x" || tile == "xz";
          n.tile_z = tile == "z" || tile == "xz";
          grid = noise_heights(n, scale);
        }
        return make_heightfield(std::move(grid), size[0], size[1], p.real("base"));
      }));
#endif
  t.push_back(type(
      "union", "the union of the shapes listed under `of`", [](Schema&) {},
      [](const Parameters&, std::vector<ShapePtr> parts, auto&) {
        return make_union(std::move(parts));
      },
      true));
  t.push_back(type(
      "difference", "the first shape under `of` minus the others", [](Schema&) {},
      [](const Parameters&, std::vector<ShapePtr> parts, auto&) {
        if (parts.empty()) throw Error("difference: `of` needs at least one shape");
        ShapePtr base = parts.front();
        parts.erase(parts.begin());
        return make_difference(std::move(base), std::move(parts));
      },
      true));
  t.push_back(type(
      "intersection", "the part common to all the shapes listed under `of`", [](Schema&) {},
      [](const Parameters&, std::vector<ShapePtr> parts, auto&) {
        return make_intersection(std::move(parts));
      },
      true));
  return t;
}

}  // namespace

const std::vector<ShapeType>& shape_types() {
  static const std::vector<ShapeType> types = build_types();
  return types;
}

const ShapeType* find_shape_type(const std::string& name) {
  for (const auto& t : shape_types())
    if (t.name == name) return &t;
  return nullptr;
}

ShapePtr make_shape(const ShapeType& type, const Parameters& p, std::vector<ShapePtr> parts,
                    std::vector<std::string>& notes) {
  ShapePtr shape = type.make(p, std::move(parts), notes);
  Transform t;
  t.translation = vec(p, "translate");
  t.rotation = Transform::rotation_from_degrees(vec(p, "rotate"));
  t.scale = p.real("scale");
  return make_transformed(std::move(shape), t);
}

}  // namespace solvo::geometry
