#pragma once
// Per sensor, what the writer saw of its numbering: measurement_t.seq goes +1 per
// measurement, so a gap is loss on the way; a seq that goes back is a sensor that restarted
// (not loss: counting starts again from there).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace diddy::dbwriter {

struct SensorLoss {       // one sensor_loss row
    int64_t last_seq = 0;
    int64_t received = 0;
    int64_t lost = 0;
};

struct SeqObservation {
    int64_t lost = 0;        // measurements missing just before this one
    bool restarted = false;  // seq did not go forward: the sensor started again
    int64_t previous_seq = 0;
};

class LossTracker {
public:
    // Continues from what an earlier writer stored (sensor_loss), so loss while no writer
    // ran shows up as a gap too. Not counted in lost_total().
    void resume(const std::string& sensor, const SensorLoss& stored);

    // A sensor's first seq is where its numbering starts: nothing before it counts as lost.
    SeqObservation observe(const std::string& sensor, int64_t seq);

    const SensorLoss* find(const std::string& sensor) const;
    int64_t lost_total() const { return lost_total_; }  // since this tracker was made

private:
    std::map<std::string, SensorLoss> sensors_;
    int64_t lost_total_ = 0;
};

}  // namespace diddy::dbwriter
