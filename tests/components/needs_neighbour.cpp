// A test component that needs a library its RUNPATH finds relative to itself ($ORIGIN): the
// host must open it although it opens a private copy of the component from elsewhere.
#include <diddy/register_component.hpp>

extern "C" const char* diddy_test_neighbour_greeting();

namespace {

class NeedsNeighbour final : public diddy::Component {
public:
    using Component::Component;
    diddy::Result on_start() override { return diddy::Result::success(diddy_test_neighbour_greeting()); }
};

}  // namespace

DIDDY_REGISTER_COMPONENT(NeedsNeighbour, "needs_neighbour", "0.1")
