#include "sample_history.hpp"

namespace diddy::panel {

void SampleHistory::add(const Sample& sample) {
    samples_.push_back(sample);
    while (samples_.size() > kCapacity) samples_.pop_front();
}

}  // namespace diddy::panel
