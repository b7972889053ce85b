#pragma once
// A component's own config: the TOML table named after its instance in the host's config.
//
// Read every key in the component's constructor, with its default and, for numbers, the
// range it must lie in:
//
//     rate_ = config().get<double>("rate", 1.0, diddy::at_least(0.0));
//     source_ = config().get_choice("source", "whiteboard", {"whiteboard", "direct"});
//
// A value of the wrong type, out of its range, not finite, or not one of the choices throws
// ConfigError naming the key, the value and what is allowed. The config remembers which keys
// were asked for: after the constructor, the host makes the instance FAILED when the table
// holds a key that was never asked for (a typo like `rat = 0` must not pass silently on a robot),
// naming it with its file and line (diddy/known_keys.hpp, the check every table reader shares).

#include <diddy/known_keys.hpp>

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace diddy {

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Where a number must lie. Bounds are doubles, so one range serves integers and reals.
struct Range {
    std::optional<double> min;
    std::optional<double> max;
    bool min_inclusive = true;
    bool max_inclusive = true;

    bool contains(double value) const {
        if (min && (min_inclusive ? value < *min : value <= *min)) return false;
        if (max && (max_inclusive ? value > *max : value >= *max)) return false;
        return true;
    }
    // "at least 0", "above 0 and below 180", "from 0 to 100"
    std::string describe() const {
        const std::string low = min ? (min_inclusive ? "at least " : "above ") + number_text(*min) : "";
        const std::string high = max ? (max_inclusive ? "at most " : "below ") + number_text(*max) : "";
        if (min && max && min_inclusive && max_inclusive) return "from " + number_text(*min) + " to " + number_text(*max);
        if (min && max) return low + " and " + high;
        return min ? low : high;
    }

    static std::string number_text(double value) {
        char text[32];
        std::snprintf(text, sizeof text, "%.15g", value);
        return text;
    }
};

inline Range at_least(double min) { return {min, std::nullopt, true, true}; }
inline Range above(double min) { return {min, std::nullopt, false, true}; }
inline Range at_most(double max) { return {std::nullopt, max, true, true}; }
inline Range below(double max) { return {std::nullopt, max, true, false}; }
inline Range between(double min, double max) { return {min, max, true, true}; }  // bounds included
// A duration in milliseconds: from 1 ms to a day. Beyond a day it is a mistake, and it keeps
// the microseconds and nanoseconds it becomes far from overflowing.
inline Range duration_ms() { return between(1, 86'400'000); }

class Config {
public:
    Config() = default;
    // `table` as parsed: the places of its keys are taken from it (a copy of a toml++ table
    // has none), so that a refusal can name the file and the line.
    Config(std::string section, const toml::table& table)
        : section_(std::move(section)), table_(table) {
        auto places = std::make_shared<Places>();
        remember_places(table, "", *places);
        places_ = std::move(places);
    }

    // This table without `keys` (what the host takes out before the component reads it),
    // the places kept.
    Config without(std::initializer_list<const char*> keys) const {
        Config rest = *this;
        for (const char* key : keys) rest.table_.erase(key);
        rest.asked_.clear();
        return rest;
    }

    // The table at `key` (which must be one) as a Config of its own named `section`, the
    // places kept: `[crasher.isolation]` of `[crasher]`.
    Config child(const std::string& key, std::string section) const {
        Config part(std::move(section), *table_.get(key)->as_table());
        auto places = std::make_shared<Places>();
        const std::string prefix = key + ".";
        for (const auto& [path, place] : *places_) {
            if (path.compare(0, prefix.size(), prefix) == 0) (*places)[path.substr(prefix.size())] = place;
        }
        part.places_ = std::move(places);
        return part;
    }

    bool contains(const std::string& key) const {
        asked_.insert(key);
        return table_.contains(key);
    }

    // The value at key, or fallback when the key is absent. Numbers must lie in `range` and be
    // finite; an integer is accepted where a real number is asked for (`rate = 100`).
    template <class T>
    T get(const std::string& key, T fallback, Range range = {}) const {
        asked_.insert(key);
        const toml::node* node = table_.get(key);
        if (node == nullptr) {
            return fallback;
        }
        T value{};
        if (!read(*node, value)) {
            std::ostringstream found;
            found << node->type();
            throw ConfigError(where(key) + ": expected " + type_name<T>() + ", found " + found.str() + fix());
        }
        if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
            check_number(key, static_cast<double>(value), range);
        }
        return value;
    }

    // One of `choices`, or fallback when the key is absent.
    std::string get_choice(const std::string& key, const std::string& fallback,
                           std::initializer_list<const char*> choices) const {
        const std::string value = get<std::string>(key, fallback);
        std::string listed;
        for (const char* choice : choices) {
            if (value == choice) return value;
            listed += (listed.empty() ? "\"" : ", \"") + std::string(choice) + "\"";
        }
        throw ConfigError(where(key) + " = \"" + value + "\": expected one of " + listed + fix());
    }

    // A list of N numbers, e.g. `offset_ut = [1.5, -0.3, 0.0]`, each finite and in `range`.
    template <std::size_t N>
    std::array<double, N> get_array(const std::string& key, std::array<double, N> fallback, Range range = {}) const {
        asked_.insert(key);
        const toml::node* node = table_.get(key);
        if (node == nullptr) {
            return fallback;
        }
        std::array<double, N> values{};
        if (!read_numbers(node->as_array(), values)) {
            throw ConfigError(where(key) + ": expected a list of " + std::to_string(N) + " numbers, e.g. " + key +
                              " = [0.0, 0.0, 0.0]" + fix());
        }
        for (double value : values) check_number(key, value, range);
        return values;
    }

    // A list of lists of N numbers, e.g. `route = [[1.5, 1.0], [2.5, 3.5]]`, each number finite
    // and in `range`; at least one entry. The error names the entry (counting from 1).
    template <std::size_t N>
    std::vector<std::array<double, N>> get_arrays(const std::string& key, Range range = {}) const {
        asked_.insert(key);
        const toml::node* node = table_.get(key);
        if (node == nullptr) return {};
        const toml::array* list = node->as_array();
        const std::string example = std::string(", e.g. ") + key + " = [" + (N == 2 ? "[1.5, 1.0], [2.5, 3.5]" : "[...]") + "]";
        if (list == nullptr || list->empty()) {
            throw ConfigError(where(key) + ": expected a list of lists of " + std::to_string(N) + " numbers" + example +
                              fix());
        }
        std::vector<std::array<double, N>> values;
        for (std::size_t entry = 0; entry < list->size(); ++entry) {
            std::array<double, N> value{};
            if (!read_numbers(list->get(entry)->as_array(), value)) {
                throw ConfigError(where(key) + ": entry " + std::to_string(entry + 1) + " is not a list of " +
                                  std::to_string(N) + " numbers" + example + fix());
            }
            for (double number : value) check_number(key, number, range);
            values.push_back(value);
        }
        return values;
    }

    // A list of strings, e.g. `magnetometers = ["sim_mag", "mag_b"]`, or fallback when the key is absent.
    std::vector<std::string> get_strings(const std::string& key, std::vector<std::string> fallback) const {
        asked_.insert(key);
        const toml::node* node = table_.get(key);
        if (node == nullptr) {
            return fallback;
        }
        const toml::array* list = node->as_array();
        const std::string expected = ": expected a list of strings, e.g. " + key + " = [\"name\"]";
        if (list == nullptr) {
            std::ostringstream found;
            found << node->type();
            throw ConfigError(where(key) + expected + ", found " + found.str() + fix());
        }
        std::vector<std::string> values;
        for (std::size_t i = 0; i < list->size(); ++i) {
            auto value = list->get(i)->value_exact<std::string>();
            if (!value) {
                std::ostringstream found;
                found << list->get(i)->type();
                throw ConfigError(where(key) + expected + ", found " + found.str() + " as entry " +
                                  std::to_string(i + 1) + fix());
            }
            values.push_back(*value);
        }
        return values;
    }

    // Keys of the table that no getter has asked for: most likely typos.
    std::vector<std::string> unknown_keys() const {
        std::vector<std::string> unknown;
        for (const auto& key : KnownKeys(known_keys()).unknown_in(table_)) unknown.push_back(key.key);
        return unknown;
    }
    // The keys asked for so far, in order: what the component reads.
    std::vector<std::string> known_keys() const { return {asked_.begin(), asked_.end()}; }

    // Why the table is refused, or "" when every key in it was asked for: `config [pathfinder]:
    // unknown key 'destinaton_margin_m' at FILE:LINE (did you mean destination_margin_m?); the keys
    // it reads: ...; fix the key in the host's config file`.
    std::string unknown_keys_problem() const {
        const std::string problem = KnownKeys(known_keys()).problem(table_, places_under(""));
        if (problem.empty()) return "";
        return "config [" + section_ + "]: " + problem + "; fix the key in the host's config file";
    }

    // Where the keys of the table at `path` in this one were ("fault[2]": the second
    // [[simulator.fault]]), for KnownKeys::unknown_in: "FILE:LINE", or "" when not known.
    PlaceOfKey places_under(const std::string& path) const {
        return [places = places_, prefix = path.empty() ? path : path + "."](const std::string& key) {
            const auto found = places->find(prefix + key);
            return found == places->end() ? std::string() : found->second;
        };
    }

    const toml::table& table() const { return table_; }
    const std::string& section() const { return section_; }

private:
    template <class T>
    static bool read(const toml::node& node, T& value) {
        if constexpr (std::is_floating_point_v<T>) {
            if (auto integer = node.value_exact<int64_t>()) {
                value = static_cast<T>(*integer);
                return true;
            }
        }
        if (auto exact = node.value_exact<T>()) {
            value = *exact;
            return true;
        }
        return false;
    }

    void check_number(const std::string& key, double value, const Range& range) const {
        if (!std::isfinite(value)) {
            throw ConfigError(where(key) + " = " + Range::number_text(value) + ": must be a finite number" + fix());
        }
        if (!range.contains(value)) {
            throw ConfigError(where(key) + " = " + Range::number_text(value) + ": must be " + range.describe() + fix());
        }
    }

    // Every node's place by its path in the table ("fault[2].kind"), while it still has one.
    using Places = std::map<std::string, std::string>;
    static void remember_places(const toml::node& node, const std::string& path, Places& places) {
        if (!path.empty()) {
            if (std::string place = place_of(node); !place.empty()) places[path] = std::move(place);
        }
        if (const toml::table* table = node.as_table()) {
            for (const auto& [key, value] : *table) {
                remember_places(value, path.empty() ? std::string(key.str()) : path + "." + std::string(key.str()), places);
            }
        } else if (const toml::array* array = node.as_array()) {
            for (std::size_t i = 0; i < array->size(); ++i) {
                remember_places(*array->get(i), path + "[" + std::to_string(i + 1) + "]", places);
            }
        }
    }

    // `list` holds exactly N numbers (integers convert too): into `values`.
    template <std::size_t N>
    static bool read_numbers(const toml::array* list, std::array<double, N>& values) {
        if (list == nullptr || list->size() != N) return false;
        for (std::size_t i = 0; i < N; ++i) {
            const auto value = list->get(i)->value<double>();
            if (!value) return false;
            values[i] = *value;
        }
        return true;
    }

    std::string where(const std::string& key) const { return "config [" + section_ + "] " + key; }
    static std::string fix() { return "; fix the value in the host's config file"; }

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
    std::shared_ptr<const Places> places_ = std::make_shared<const Places>();  // shared by copies: a Config does not change after it is made
    mutable std::set<std::string> asked_;  // read in the constructor, on the host's control thread
};

}  // namespace diddy
