#pragma once
// Per sensor, what the writer saw of its numbering: measurement_t.seq goes +1 per
// measurement within one session of the sensor component (measurement_t.session), so a gap
// is loss on the way. A new session is a sensor that started again, or another run on the
// same bus (a replay, a second robot): its numbers are its own, never a gap in this one's.
// A seq that goes back within a session is a restart too (not loss: counting starts again),
// and so is one that jumps ahead by more than kMaxGap: no sensor loses a million in a row,
// a forged seq must not count as a million losses.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace diddy::dbwriter {

struct SensorLoss {       // one sensor_loss row
    int64_t last_seq = 0;  // in its newest session
    int64_t received = 0;
    int64_t lost = 0;      // over all its sessions
    int64_t session = 0;   // the newest session
};

struct SeqObservation {
    int64_t lost = 0;         // measurements missing just before this one
    bool restarted = false;   // seq did not go forward in its session: the sensor started again
    bool new_session = false; // the first of a session this writer has not seen (recently)
    int64_t previous_seq = 0;
};

class LossTracker {
public:
    // How many sessions of one sensor are followed at once: enough for two runs interleaving
    // on one bus, bounded against a flood of made-up ones.
    static constexpr std::size_t kSessionsPerSensor = 8;
    // The most sensors followed: made-up names beyond it push out the longest unheard.
    static constexpr std::size_t kMaxSensors = 4096;
    static constexpr int64_t kMaxGap = 1'000'000;

    // Continues from what an earlier writer stored (sensor_loss), so loss while no writer
    // ran shows up as a gap too. Not counted in lost_total().
    void resume(const std::string& sensor, const SensorLoss& stored);

    // A session's first seq is where its numbering starts: nothing before it counts as lost.
    SeqObservation observe(const std::string& sensor, int64_t session, int64_t seq);

    const SensorLoss* find(const std::string& sensor) const;
    int64_t lost_total() const { return lost_total_; }  // since this tracker was made

private:
    struct Tracked {
        SensorLoss totals;
        std::vector<std::pair<int64_t, int64_t>> sessions;  // (session, last seq), the newest last
        uint64_t heard = 0;                                  // when, in observations
    };
    void make_room();

    std::map<std::string, Tracked> sensors_;
    uint64_t observations_ = 0;
    int64_t lost_total_ = 0;
};

}  // namespace diddy::dbwriter
