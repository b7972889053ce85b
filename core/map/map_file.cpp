#include "map_file.hpp"

#include "map_error.hpp"
#include "map_image.hpp"
#include "map_yaml.hpp"

#include <vector>

namespace diddy::map {

OccupancyGrid load_map(const std::filesystem::path& yaml) {
    const MapDescription description = read_map_yaml(yaml);
    std::error_code error;
    if (!std::filesystem::is_regular_file(description.image, error)) {
        throw MapError(yaml.string() + ":" + std::to_string(description.image_line) + ": the map image " +
                       description.image.string() + " does not exist: the image key names it relative to " +
                       "the YAML's folder; correct the name or put the image there");
    }
    const MapImage image = read_map_image(description.image);
    std::vector<std::int8_t> values(image.lightness.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = cell_value(image.lightness[i], image.alpha[i], description.pixel_rule);
    return OccupancyGrid(image.width, image.height, description.resolution, description.origin, std::move(values),
                         description.image);
}

}  // namespace diddy::map
