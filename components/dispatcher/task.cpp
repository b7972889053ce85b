#include "task.hpp"

#include <array>
#include <utility>

namespace diddy::dispatch {

namespace {

constexpr std::array<std::pair<TaskState, std::string_view>, 9> kNames{{
    {TaskState::queued, "queued"},
    {TaskState::assigned, "assigned"},
    {TaskState::to_pickup, "to_pickup"},
    {TaskState::loading, "loading"},
    {TaskState::to_dropoff, "to_dropoff"},
    {TaskState::unloading, "unloading"},
    {TaskState::delivered, "delivered"},
    {TaskState::stranded, "stranded"},
    {TaskState::cancelled, "cancelled"},
}};

}  // namespace

std::string_view state_name(TaskState state) {
    for (const auto& [known, name] : kNames) {
        if (known == state) return name;
    }
    return "queued";
}

std::optional<TaskState> state_from_name(std::string_view name) {
    for (const auto& [state, known] : kNames) {
        if (known == name) return state;
    }
    return std::nullopt;
}

bool is_finished(TaskState state) { return state == TaskState::delivered || state == TaskState::cancelled; }

bool carries_load(TaskState state) {
    return state == TaskState::loading || state == TaskState::to_dropoff || state == TaskState::unloading ||
           state == TaskState::stranded;
}

}  // namespace diddy::dispatch
