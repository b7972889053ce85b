#pragma once
// The page's files, built into the .so (cmake/EmbedFiles.cmake writes web_assets.cpp from
// components/control_panel/web/): the panel works from any directory and fetches nothing.

#include <cstddef>
#include <string_view>

namespace diddy::panel {

struct WebAsset {
    std::string_view path;          // "/panel.js"; "/" for index.html
    std::string_view content_type;
    std::string_view content;
};

// nullptr for a path that is not one of them.
const WebAsset* find_web_asset(std::string_view path);

}  // namespace diddy::panel
