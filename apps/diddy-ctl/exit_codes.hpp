#pragma once
// diddy-ctl's exit codes, one list for every command (the README's diddy-ctl section names them).

namespace diddy::ctl {

inline constexpr int kRefused = 1;   // a mistake, or a request that was refused
inline constexpr int kNoAnswer = 3;  // no host (or no component) answered in time

}  // namespace diddy::ctl
