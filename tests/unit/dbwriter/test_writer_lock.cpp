#include "temporary_directory.hpp"
#include "writer_lock.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

using diddy::dbwriter::WriterLock;
using diddy::dbwriter::WriterLockError;

TEST_CASE("a second writer lock on one file is refused naming the holder's pid") {
    TemporaryDirectory directory;
    const auto database = directory.path / "whiteboard.db";
    WriterLock first(database);
    CHECK(first.file() == directory.path / "whiteboard.db.writer-lock");
    try {
        WriterLock second(database);
        FAIL("the second lock was granted");
    } catch (const WriterLockError& error) {
        const std::string message = error.what();
        CHECK_THAT(message, Catch::Contains("pid " + std::to_string(getpid())));
        CHECK_THAT(message, Catch::Contains(database.string()));
    }
}

TEST_CASE("the writer lock is free again once its holder is gone") {
    TemporaryDirectory directory;
    const auto database = directory.path / "whiteboard.db";
    { WriterLock first(database); }
    CHECK_NOTHROW(WriterLock(database));
}

TEST_CASE("a writer lock in a missing directory is refused with the path") {
    TemporaryDirectory directory;
    CHECK_THROWS_WITH(WriterLock(directory.path / "no" / "such.db"), Catch::Contains("cannot create the writer lock"));
}
