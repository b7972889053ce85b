#pragma once
// Writes a benchmark component's report so that a reader polling for the file never sees
// half of it: the text goes to a temporary file first, which is then renamed into place.

#include <cstdio>
#include <fstream>
#include <string>

namespace diddy::bench {

// Returns false when the file could not be written.
inline bool write_report_file(const std::string& path, const std::string& text) {
    const std::string partial = path + ".partial";
    {
        std::ofstream file(partial, std::ios::trunc);
        file << text;
        if (!file.flush()) {
            return false;
        }
    }
    return std::rename(partial.c_str(), path.c_str()) == 0;
}

}  // namespace diddy::bench
