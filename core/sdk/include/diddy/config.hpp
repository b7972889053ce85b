#pragma once
// A component's own config: the TOML table named after its instance in the host's config.
// Reading a key with the wrong type throws ConfigError naming the key, what it held and
// what was expected, so a typo in a config file is a clear FAILED state, not a silent default.

#include <toml++/toml.h>

#include <array>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace diddy {

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Config {
public:
    Config() = default;
    Config(std::string section, toml::table table) : section_(std::move(section)), table_(std::move(table)) {}

    bool contains(const std::string& key) const { return table_.contains(key); }

    // The value at key, or fallback when the key is absent.
    template <class T>
    T get(const std::string& key, T fallback) const {
        const toml::node* node = table_.get(key);
        if (node == nullptr) {
            return fallback;
        }
        if constexpr (std::is_floating_point_v<T>) {
            if (auto integer = node->value_exact<int64_t>()) {  // allow `rate = 100` for a double
                return static_cast<T>(*integer);
            }
        }
        if (auto value = node->value_exact<T>()) {
            return *value;
        }
        std::ostringstream found;
        found << node->type();
        throw ConfigError("config [" + section_ + "] " + key + ": expected " + type_name<T>() + ", found " +
                          found.str() + "; fix the value in the host's config file");
    }

    // A list of N numbers, e.g. `offset_ut = [1.5, -0.3, 0.0]`, or fallback when the key is absent.
    template <std::size_t N>
    std::array<double, N> get_array(const std::string& key, std::array<double, N> fallback) const {
        const toml::node* node = table_.get(key);
        if (node == nullptr) {
            return fallback;
        }
        const toml::array* list = node->as_array();
        std::array<double, N> values{};
        bool fits = list != nullptr && list->size() == N;
        for (std::size_t i = 0; fits && i < N; ++i) {
            auto value = list->get(i)->value<double>();  // integers convert too
            fits = value.has_value();
            if (fits) values[i] = *value;
        }
        if (!fits) {
            throw ConfigError("config [" + section_ + "] " + key + ": expected a list of " + std::to_string(N) +
                              " numbers, e.g. " + key + " = [0.0, 0.0, 0.0]; fix the value in the host's config file");
        }
        return values;
    }

    const toml::table& table() const { return table_; }
    const std::string& section() const { return section_; }

private:
    template <class T>
    static std::string type_name() {
        if constexpr (std::is_same_v<T, bool>) return "a boolean";
        else if constexpr (std::is_integral_v<T>) return "an integer";
        else if constexpr (std::is_floating_point_v<T>) return "a number";
        else if constexpr (std::is_same_v<T, std::string>) return "a string";
        else return "another type";
    }

    std::string section_;
    toml::table table_;
};

}  // namespace diddy
