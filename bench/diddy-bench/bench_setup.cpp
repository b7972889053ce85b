#include "bench_setup.hpp"

#include <fstream>
#include <sstream>
#include <thread>

namespace diddy::bench {
namespace fs = std::filesystem;

std::string lcm_url_for_port(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

Workspace::Workspace(const BenchPaths& paths, const std::string& scenario) : directory_(paths.work / scenario) {
    fs::remove_all(directory_);
    fs::create_directories(directory_);
}

fs::path Workspace::write_config(const toml::table& config) const {
    const fs::path path = file("config.toml");
    std::ofstream out(path);
    out << config << "\n";
    if (!out.flush()) {
        throw BenchError("cannot write " + path.string());
    }
    return path;
}

std::string contents_of(const fs::path& file) {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void wait_for_file(const fs::path& file, std::chrono::milliseconds timeout, const std::string& what) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!fs::exists(file)) {
        if (std::chrono::steady_clock::now() > deadline) {
            throw BenchError(what + ": " + file.string() + " did not appear within " +
                             std::to_string(timeout.count() / 1000) + " s; see the host logs beside it");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

}  // namespace diddy::bench
