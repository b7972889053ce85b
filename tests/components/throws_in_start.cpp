// A test component whose on_start() throws: the host must mark it FAILED with this message.
#include <diddy/register_component.hpp>

#include <stdexcept>

namespace {

class ThrowsInStart final : public diddy::Component {
public:
    using Component::Component;
    diddy::Result on_start() override { throw std::runtime_error("the motors are on fire"); }
};

}  // namespace

DIDDY_REGISTER_COMPONENT(ThrowsInStart, "throws_in_start", "0.1")
