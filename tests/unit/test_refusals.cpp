// What a receiver keeps of a refusal's reason (diddy/refusals.hpp): counted per channel, and
// made safe to show, whatever bytes a hostile packet put into it.

#include <diddy/refusals.hpp>

#include <catch2/catch.hpp>

TEST_CASE("refusals are counted per channel and kind, with the last reason") {
    diddy::Refusals refusals;
    CHECK(refusals.malformed("DIDDY_RAW_MAG", "truncated") == 1);
    CHECK(refusals.malformed("DIDDY_RAW_MAG", "wrong fingerprint") == 2);
    CHECK(refusals.implausible("DIDDY_RAW_MAG", "stamped in the future") == 1);
    CHECK(refusals.malformed("DIDDY_CLOCK", "truncated") == 1);
    const auto all = refusals.snapshot();
    REQUIRE(all.size() == 2);
    CHECK(all[1].channel == "DIDDY_RAW_MAG");
    CHECK(all[1].malformed == 2);
    CHECK(all[1].implausible == 1);
    CHECK(all[1].last == "stamped in the future");
    CHECK(refusals.total() == 4);
}

TEST_CASE("a reason quoting hostile bytes is kept short and printable") {
    diddy::Refusals refusals;
    refusals.implausible("DIDDY_MEASUREMENT", std::string("sensor '\x1b[2J\x80\xff") + "' stamped far ahead");
    CHECK(refusals.snapshot().front().last == "sensor '?[2J?" "?' stamped far ahead");  // split: no trigraph
    const std::string long_reason(10'000, 'x');
    CHECK(diddy::printable(long_reason).size() == 303);  // 300 and "..."
    CHECK(diddy::printable("plain words: 12 ms") == "plain words: 12 ms");
}
