#pragma once
// The dispatcher's tasks as the whiteboard holds them (whiteboard::TaskReader), in the
// dispatcher's own terms.

#include "dispatcher.hpp"

#include <filesystem>

namespace diddy::dispatch {

// Throws whiteboard::WhiteboardError naming the file and the fix; a task whose state is no
// state of task.hpp (a newer dispatcher's) is left out, and named in `skipped`.
RecoveredTasks read_tasks(const std::filesystem::path& whiteboard, std::vector<std::string>* skipped);

}  // namespace diddy::dispatch
