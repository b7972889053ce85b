// libFuzzer harness over every decode path: the first byte picks the type (fuzzed_types.hpp),
// the rest is the packet. diddy::wire::decode must never throw or crash, LCM's decode must
// succeed on whatever well_formed() accepts, and LCM's re-encoding of an accepted message
// must be accepted again. Anything else aborts, and
// libFuzzer keeps the input as a crash file.
#include "fuzzed_types.hpp"
#include "wire_samples.hpp"

#include "diddy/wire_check.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

[[noreturn]] void fail(const char* type, const char* what, const std::string& why) {
    std::fprintf(stderr, "decode_fuzzer: %s: %s: %s\n", type, what, why.c_str());
    std::abort();
}

struct RoundTrip {
    const std::uint8_t* data;
    std::size_t size;

    template <class T>
    void operator()() const {
        T message{};
        std::string why;
        if (!diddy::wire::decode(data, size, message, &why)) {
            // decode() turns an exception out of LCM into false: that must never happen to a
            // packet the check let through.
            if (diddy::wire::well_formed<T>(data, size)) {
                fail(T::getTypeName(), "well-formed, yet LCM's decode failed", why);
            }
            return;
        }
        // encoded() keeps what encode wrote: fewer bytes than getEncodedSize() when a decoded
        // string holds a NUL, since LCM's encode writes strlen() characters.
        const test::wire::Bytes again = test::wire::encoded(message);
        T decoded{};
        if (again.empty() || !diddy::wire::decode(again.data(), again.size(), decoded, &why)) {
            fail(T::getTypeName(), "the re-encoded message is refused", why);
        }
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) {
        return 0;
    }
    fuzz::with_type(data[0], RoundTrip{data + 1, size - 1});
    return 0;
}
