#pragma once
// diddy-ctl's exit codes, one list for every command (main.cpp's --help lists them).

namespace diddy::ctl {

inline constexpr int kRefused = 1;   // a mistake, or a request that was refused
inline constexpr int kNoAnswer = 3;  // no host (or no component) answered in time
// goto --wait:
inline constexpr int kArrivalUnknown = 4;  // the pathfinder stopped there but cannot know it arrived
inline constexpr int kPathfinderGone = 5;  // the pathfinder that took the goal stopped, went or lost its host
inline constexpr int kNotDriven = 6;       // no robot component is ACTIVE: nothing drives the motors
inline constexpr int kNotThere = 7;        // the pathfinder says it arrived, the simulator's true robot is not there

}  // namespace diddy::ctl
