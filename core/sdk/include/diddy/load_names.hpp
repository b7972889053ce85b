#pragma once
// The descriptions of a measurement's loads (dataload_t.description, the whiteboard's
// dataLoad.description), beside the channel names in channels.hpp: the sensor components
// write them, the pathfinder and the tools read them.

namespace diddy::load {

inline constexpr const char* bearing = "bearing";    // magnetometer: compass degrees, [0, 360)
inline constexpr const char* x = "x";                // accelerometer: m/s^2, body frame, forward
inline constexpr const char* y = "y";                // left
inline constexpr const char* z = "z";                // up
inline constexpr const char* breaking = "breaking";  // 1 while the robot decelerates, else 0 (the thesis's spelling)

}  // namespace diddy::load
