#pragma once
// The one check of a TOML table's keys against the keys its reader knows. Every reader of a
// table refuses a key it does not read, so that a typo like `rat = 0` does not pass silently
// on a robot: a component's config (diddy::Config), a calibration file's table, a fault of
// the simulator's schedule, an adaptation rule. The refusal names the key, where it is
// (FILE:LINE, from the source region toml++ keeps for what it parsed from a file), the known
// key it is most likely a typo of, and the keys that are known; the caller says what the
// table is (`config [simulator]`) and the fix.
//
//     const diddy::KnownKeys known{"power_percent", "mps", "fit"};
//     if (const auto unknown = known.unknown_in(table); !unknown.empty())
//         fail(known.describe(unknown) + "; the keys it reads: " + known.listed());
//     // unknown key 'msp' at /home/pi/calibration.toml:4 (did you mean mps?); the keys it
//     // reads: power_percent, mps, fit

#include <toml++/toml.h>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace diddy {

// Where a node was read: "/home/pi/robot.toml:12". "" for a node made in code, and for one
// parsed from text that names no file (a child host's copy of its table), whose lines would
// not be the user's file's.
inline std::string place_of(const toml::node& node) {
    const toml::source_region& source = node.source();
    if (source.begin.line == 0 || !source.path || source.path->empty()) return "";
    return *source.path + ":" + std::to_string(source.begin.line);
}

// The place of a key of the table at hand, for tables whose nodes lost their source regions
// (toml++ does not copy them): diddy::Config::places_under() remembers them.
using PlaceOfKey = std::function<std::string(const std::string& key)>;

// A key of a table that its reader does not know.
struct UnknownKey {
    std::string key;
    std::string place;            // place_of its value, "" when not known
    std::string nearest;          // the known key at most two edits away, "" when none is
    const toml::node* value{};    // in the table it was found in
};

// Edits (insert, delete, replace a character) from one text to the other.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

class KnownKeys {
public:
    // In the order the messages list them.
    KnownKeys(std::initializer_list<std::string> keys) : keys_(keys) {}
    explicit KnownKeys(std::vector<std::string> keys) : keys_(std::move(keys)) {}

    bool contains(std::string_view key) const { return std::find(keys_.begin(), keys_.end(), key) != keys_.end(); }

    // The keys of `table` that are not known, in the table's order. Where a value has no
    // place of its own, `place_of_key` gives it (diddy::Config::places_under()).
    std::vector<UnknownKey> unknown_in(const toml::table& table, const PlaceOfKey& place_of_key = {}) const {
        std::vector<UnknownKey> unknown;
        for (const auto& [key, value] : table) {
            const std::string name(key.str());
            if (contains(name)) continue;
            std::string place = place_of(value);
            if (place.empty() && place_of_key) place = place_of_key(name);
            unknown.push_back({name, std::move(place), nearest(name), &value});
        }
        return unknown;
    }

    // "unknown key 'msp' at FILE:4 (did you mean mps?)", "unknown keys 'a' at FILE:3, 'b' at FILE:4".
    // `with_places = false` leaves the places out, for a message that names the line already.
    static std::string describe(const std::vector<UnknownKey>& unknown, bool with_places = true) {
        std::string text = unknown.size() == 1 ? "unknown key " : "unknown keys ";
        for (std::size_t i = 0; i < unknown.size(); ++i) {
            text += (i == 0 ? "'" : ", '") + unknown[i].key + "'";
            if (with_places && !unknown[i].place.empty()) text += " at " + unknown[i].place;
            if (!unknown[i].nearest.empty()) text += " (did you mean " + unknown[i].nearest + "?)";
        }
        return text;
    }

    // "power_percent, mps, fit"; "none" when no key is known.
    std::string listed() const {
        std::string text;
        for (const auto& key : keys_) text += (text.empty() ? "" : ", ") + key;
        return text.empty() ? "none" : text;
    }

    // Why `table` is refused ("unknown key ...; the keys it reads: ..."), "" when every key in
    // it is known.
    std::string problem(const toml::table& table, const PlaceOfKey& place_of_key = {}) const {
        const auto unknown = unknown_in(table, place_of_key);
        return unknown.empty() ? "" : describe(unknown) + "; the keys it reads: " + listed();
    }

    const std::vector<std::string>& keys() const { return keys_; }

private:
    // A known key at most two edits away, for "did you mean"; the first of the nearest.
    std::string nearest(const std::string& key) const {
        std::string best;
        std::size_t best_distance = 3;
        for (const auto& known : keys_) {
            const std::size_t distance = edit_distance(key, known);
            if (distance < best_distance) {
                best_distance = distance;
                best = known;
            }
        }
        return best;
    }

    std::vector<std::string> keys_;
};

}  // namespace diddy
