#include "map_yaml.hpp"

#include "map_error.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

namespace diddy::map {
namespace fs = std::filesystem;
namespace {

class YamlReader {
public:
    YamlReader(const fs::path& file, YAML::Node root) : file_(file), root_(std::move(root)) {}

    // "FILE:LINE" of a node read from the file (yaml-cpp counts lines from 0), "FILE" without one.
    std::string where(const YAML::Node& node) const {
        const YAML::Mark mark = node.Mark();
        if (mark.is_null()) return file_.string();
        return file_.string() + ":" + std::to_string(mark.line + 1);
    }

    YAML::Node required(const char* key, const char* example) const {
        const YAML::Node node = root_[key];
        if (!node) {
            throw MapError(file_.string() + ": the key '" + key + "' is missing: add it, e.g. '" + example +
                           "' (docs/maps.md lists the keys)");
        }
        return node;
    }

    [[noreturn]] void wrong_type(const YAML::Node& node, const char* key, const char* should_be,
                                 const char* example) const {
        const std::string found = node.IsScalar() ? "'" + node.Scalar() + "'" : node.IsSequence() ? "a list" : "a mapping";
        throw MapError(where(node) + ": " + key + " must be " + should_be + ", not " + found + ": write e.g. '" +
                       example + "'");
    }

    double number(const YAML::Node& node, const char* key, const char* example) const {
        double value = 0.0;
        if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
            wrong_type(node, key, "a number", example);
        return value;
    }

    double number(const char* key, const char* example) const { return number(required(key, example), key, example); }

    const YAML::Node& root() const { return root_; }

private:
    fs::path file_;
    YAML::Node root_;
};

YAML::Node parse(const fs::path& yaml) {
    std::error_code error;
    if (!fs::is_regular_file(yaml, error)) {
        throw MapError("map file " + yaml.string() + " not found: give the path of a map's .yaml file (the shipped " +
                       "maps are maps/arena.yaml, maps/room.yaml and maps/warehouse.yaml)");
    }
    std::ifstream file(yaml);
    if (!file) throw MapError("cannot read the map file " + yaml.string() + ": check its permissions");
    try {
        return YAML::Load(file);
    } catch (const YAML::ParserException& e) {
        throw MapError(yaml.string() + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML (" + e.msg +
                       "): correct the line; docs/maps.md shows a map's YAML");
    }
}

// negate is 0 or 1 in map_saver's files; true and false mean the same.
bool negate_of(const YamlReader& reader) {
    const YAML::Node node = reader.required("negate", "negate: 0");
    int number = 0;
    if (node.IsScalar() && YAML::convert<int>::decode(node, number) && (number == 0 || number == 1)) return number == 1;
    bool flag = false;
    if (node.IsScalar() && YAML::convert<bool>::decode(node, flag)) return flag;
    reader.wrong_type(node, "negate", "0 or 1", "negate: 0");
}

WorldPoint origin_of(const YamlReader& reader) {
    const char* example = "origin: [0.0, 0.0, 0.0]";
    const YAML::Node node = reader.required("origin", example);
    if (!node.IsSequence() || node.size() != 3) reader.wrong_type(node, "origin", "a list [x, y, yaw]", example);
    const WorldPoint origin{reader.number(node[0], "origin's x", example), reader.number(node[1], "origin's y", example)};
    if (reader.number(node[2], "origin's yaw", example) != 0.0) {
        throw MapError(reader.where(node) + ": origin's yaw must be 0: diddy does not rotate maps; rotate the " +
                       "image in an image editor instead and set the yaw to 0");
    }
    return origin;
}

MapMode mode_of(const YamlReader& reader) {
    const YAML::Node node = reader.root()["mode"];
    if (!node) return MapMode::trinary;
    const std::optional<MapMode> mode = node.IsScalar() ? map_mode_from_name(node.Scalar()) : std::nullopt;
    if (!mode) reader.wrong_type(node, "mode", "trinary, scale or raw", "mode: trinary");
    return *mode;
}

double threshold(const YamlReader& reader, const char* key, const char* example) {
    const YAML::Node node = reader.required(key, example);
    const double value = reader.number(node, key, example);
    if (value < 0.0 || value > 1.0) {
        throw MapError(reader.where(node) + ": " + key + " is " + node.Scalar() +
                       ", outside 0..1: a threshold is an occupancy probability; map_saver writes '" + example + "'");
    }
    return value;
}

}  // namespace

MapDescription read_map_yaml(const fs::path& yaml) {
    const YamlReader reader(yaml, parse(yaml));
    if (!reader.root().IsMap()) {
        throw MapError(yaml.string() + ": a map's YAML is a mapping of keys (image:, resolution:, origin:, ...), " +
                       "and this file holds none: docs/maps.md shows one");
    }

    MapDescription map;
    map.yaml = yaml;

    const YAML::Node image = reader.required("image", "image: my-map.pgm");
    if (!image.IsScalar() || image.Scalar().empty()) reader.wrong_type(image, "image", "a file name", "image: my-map.pgm");
    map.image = fs::path(image.Scalar());
    if (map.image.is_relative()) map.image = yaml.parent_path() / map.image;
    map.image_line = image.Mark().line + 1;

    const YAML::Node resolution = reader.required("resolution", "resolution: 0.05");
    map.resolution = reader.number(resolution, "resolution", "resolution: 0.05");
    if (map.resolution <= 0.0) {
        throw MapError(reader.where(resolution) + ": resolution must be above 0 (metres per pixel), not " +
                       resolution.Scalar() + ": write e.g. 'resolution: 0.05'");
    }
    map.origin = origin_of(reader);

    map.pixel_rule.negate = negate_of(reader);
    map.pixel_rule.mode = mode_of(reader);
    map.pixel_rule.occupied_thresh = threshold(reader, "occupied_thresh", "occupied_thresh: 0.65");
    map.pixel_rule.free_thresh = threshold(reader, "free_thresh", "free_thresh: 0.196");
    if (map.pixel_rule.free_thresh >= map.pixel_rule.occupied_thresh) {
        throw MapError(reader.where(reader.root()["free_thresh"]) + ": free_thresh (" +
                       reader.root()["free_thresh"].Scalar() + ") must be below occupied_thresh (" +
                       reader.root()["occupied_thresh"].Scalar() +
                       "): swap them, or use map_saver's 'free_thresh: 0.196' and 'occupied_thresh: 0.65'");
    }
    return map;
}

}  // namespace diddy::map
