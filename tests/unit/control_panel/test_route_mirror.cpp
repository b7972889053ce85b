// The route the page shows, followed from the commands, their answers and the estimate.

#include "route_mirror.hpp"

#include <diddy/command_t.hpp>

#include <catch2/catch.hpp>

using namespace diddy::panel;
using diddy::command_t;

namespace {

std::vector<Point> points(const RouteMirror& mirror) { return {mirror.waypoints().begin(), mirror.waypoints().end()}; }

}  // namespace

TEST_CASE("route mirror: accepted commands build the route, refused ones do not", "[route mirror]") {
    RouteMirror mirror;
    mirror.on_command(1, command_t::GOTO, {2, 3});
    CHECK(points(mirror).empty());  // not answered yet
    mirror.on_reply(1, true, 1000);
    CHECK(points(mirror) == std::vector<Point>{{2, 3}});
    mirror.on_command(2, command_t::APPEND, {4, 1});
    mirror.on_reply(2, true, 1010);
    mirror.on_command(3, command_t::APPEND, {11, 1});
    mirror.on_reply(3, false, 1020);  // the pathfinder refused it (outside its arena)
    CHECK(points(mirror) == std::vector<Point>{{2, 3}, {4, 1}});
    mirror.on_reply(2, true, 1030);  // a second pathfinder's answer to the same command
    CHECK(points(mirror).size() == 2);
    mirror.on_command(4, command_t::CANCEL, {});
    mirror.on_reply(4, true, 1040);
    CHECK(points(mirror).empty());
}

TEST_CASE("route mirror: waypoints are dropped as the estimate heads for the next", "[route mirror]") {
    RouteMirror mirror;
    mirror.on_command(1, command_t::GOTO, {2, 3});
    mirror.on_command(2, command_t::APPEND, {4, 1});
    mirror.on_reply(1, true, 0);
    mirror.on_reply(2, true, 0);
    mirror.on_destination(Point{2, 3}, 100);
    CHECK(points(mirror).size() == 2);
    mirror.on_destination(Point{4, 1}, 20'000);  // (2, 3) reached
    CHECK(points(mirror) == std::vector<Point>{{4, 1}});
    mirror.on_destination(std::nullopt, 40'000);  // finished
    CHECK(points(mirror).empty());
}

TEST_CASE("route mirror: estimates from before a change do not undo it", "[route mirror]") {
    RouteMirror mirror;
    mirror.on_command(1, command_t::GOTO, {2, 3});
    mirror.on_reply(1, true, 1000);
    mirror.on_destination(std::nullopt, 1005);  // on its way before the GOTO was taken
    CHECK(points(mirror) == std::vector<Point>{{2, 3}});
    mirror.on_destination(Point{2, 3}, 1010);  // the change shows
    mirror.on_destination(std::nullopt, 1015);  // and now no destination is news
    CHECK(points(mirror).empty());

    // A change that never shows (the pathfinder went away) stops being waited for.
    mirror.on_command(2, command_t::GOTO, {5, 5});
    mirror.on_reply(2, true, 2000);
    mirror.on_destination(std::nullopt, 2500);
    CHECK(points(mirror).size() == 1);
    mirror.on_destination(std::nullopt, 3001);
    CHECK(points(mirror).empty());
}

TEST_CASE("route mirror: a route set before the panel listened shows its head", "[route mirror]") {
    RouteMirror mirror;
    mirror.on_destination(Point{7, 7}, 0);
    CHECK(points(mirror) == std::vector<Point>{{7, 7}});
    mirror.on_reply(99, true, 0);  // an answer to a command it never saw: nothing to apply
    CHECK(points(mirror) == std::vector<Point>{{7, 7}});
}
