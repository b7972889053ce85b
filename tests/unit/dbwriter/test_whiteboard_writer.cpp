#include "schema.hpp"
#include "temporary_directory.hpp"
#include "test_helpers.hpp"
#include "whiteboard_reader.hpp"
#include "whiteboard_writer.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace diddy::dbwriter;
namespace whiteboard = diddy::whiteboard;

namespace {

constexpr int64_t kSecond = 1000000;
constexpr int64_t kStart = 1700000000 * kSecond;  // 2023-11-14 22:13:20 UTC

// Opens the file as a separate connection would: what is committed, nothing more.
struct Connection {
    sqlite3* database = nullptr;
    explicit Connection(const std::filesystem::path& file) { sqlite3_open(file.c_str(), &database); }
    ~Connection() { sqlite3_close(database); }
};

}  // namespace

TEST_CASE("the writer creates the schema in WAL mode with foreign keys on") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    WhiteboardWriter writer(file, Synchronous::normal);
    REQUIRE(std::filesystem::exists(file));
    for (const char* table : {"sensor", "measurement", "dataLoad", "sensor_loss"}) {
        CHECK(query_int(writer.handle(), std::string("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = '") +
                                             table + "'") == 1);
    }
    CHECK(query_text(writer.handle(), "PRAGMA journal_mode") == "wal");
    CHECK(query_int(writer.handle(), "PRAGMA foreign_keys") == 1);
    CHECK(query_int(writer.handle(), "PRAGMA synchronous") == 1);  // NORMAL
    CHECK(writer.last_measurement_id() == 0);
}

TEST_CASE("synchronous full is set when asked for") {
    TemporaryDirectory directory;
    WhiteboardWriter writer(directory.path / "whiteboard.db", Synchronous::full);
    CHECK(query_int(writer.handle(), "PRAGMA synchronous") == 2);  // FULL
}

TEST_CASE("a measurement is stored with the thesis's timestamp text and its loads") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    WhiteboardWriter writer(file, Synchronous::normal);
    writer.begin();
    const int64_t id = writer.insert(make_measurement("sim_mag", 7, kStart + 123456));
    writer.commit();
    Connection reader(file);
    CHECK(query_text(reader.database, "SELECT timestamp FROM measurement WHERE id = " + std::to_string(id)) ==
          "2023-11-14 22:13:20");
    CHECK(query_int(reader.database, "SELECT utime FROM measurement") == kStart + 123456);
    CHECK(query_int(reader.database, "SELECT seq FROM measurement") == 7);
    CHECK(query_int(reader.database, "SELECT COUNT(*) FROM dataLoad WHERE measurement_id = " + std::to_string(id)) == 2);
    CHECK(query_text(reader.database, "SELECT group_concat(description || '=' || value, ',') FROM dataLoad") ==
          "x=7.0,y=-7.0");
}

TEST_CASE("Figure 8.44's query returns the newest measurements first with the thesis's columns") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    WhiteboardWriter writer(file, Synchronous::normal);
    writer.begin();
    for (int64_t seq = 1; seq <= 3; ++seq) writer.insert(make_measurement("sim_mag", seq, kStart + seq * kSecond));
    writer.commit();

    Connection reader(file);
    sqlite3_stmt* statement = nullptr;
    REQUIRE(sqlite3_prepare_v2(reader.database, whiteboard::kThesisQuery, -1, &statement, nullptr) == SQLITE_OK);
    const std::vector<std::string> expected_columns{"mID", "sID", "sName", "timestamp", "dID", "dmID", "value", "description"};
    REQUIRE(sqlite3_column_count(statement) == static_cast<int>(expected_columns.size()));
    for (int column = 0; column < sqlite3_column_count(statement); ++column) {
        CHECK(sqlite3_column_name(statement, column) == expected_columns[static_cast<std::size_t>(column)]);
    }
    std::vector<std::string> timestamps;
    std::vector<std::string> names;
    while (sqlite3_step(statement) == SQLITE_ROW) {
        timestamps.push_back(reinterpret_cast<const char*>(sqlite3_column_text(statement, 3)));
        names.push_back(reinterpret_cast<const char*>(sqlite3_column_text(statement, 2)));
        CHECK(sqlite3_column_int64(statement, 0) == sqlite3_column_int64(statement, 5));  // m.id = d.measurement_id
    }
    sqlite3_finalize(statement);
    REQUIRE(timestamps.size() == 6);  // 3 measurements, 2 loads each
    CHECK(timestamps.front() == whiteboard::timestamp_text(kStart + 3 * kSecond, false));
    CHECK(timestamps.back() == whiteboard::timestamp_text(kStart + 1 * kSecond, false));
    CHECK(names.front() == "sim_mag");
}

TEST_CASE("each sensor is registered once, also across writers") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    {
        WhiteboardWriter writer(file, Synchronous::normal);
        writer.begin();
        for (int64_t seq = 1; seq <= 10; ++seq) {
            writer.insert(make_measurement("sim_mag", seq, kStart + seq));
            writer.insert(make_measurement("sim_accel", seq, kStart + seq));
        }
        writer.commit();
    }
    WhiteboardWriter again(file, Synchronous::normal);
    again.begin();
    again.insert(make_measurement("sim_mag", 11, kStart + 11));
    again.commit();
    CHECK(query_int(again.handle(), "SELECT COUNT(*) FROM sensor") == 2);
    CHECK(query_int(again.handle(), "SELECT COUNT(DISTINCT sensor_id) FROM measurement WHERE sensor_id IN "
                                    "(SELECT id FROM sensor WHERE name = 'sim_mag')") == 1);
    CHECK(query_int(again.handle(), "SELECT COUNT(*) FROM measurement") == 21);
}

TEST_CASE("the whiteboard reader reads back what was written") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    WhiteboardWriter writer(file, Synchronous::normal);
    std::vector<diddy::measurement_t> written;
    std::vector<int64_t> ids;
    writer.begin();
    for (int64_t seq = 1; seq <= 5; ++seq) {
        written.push_back(make_measurement(seq % 2 ? "sim_mag" : "sim_accel", seq, kStart + seq * 1000));
        ids.push_back(writer.insert(written.back()));
    }
    writer.commit();
    CHECK(writer.last_measurement_id() == ids.back());

    whiteboard::WhiteboardReader reader(file);
    const auto all = reader.read_between(0, ids.back(), 100);
    REQUIRE(all.size() == written.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        CHECK(all[i].id == ids[i]);
        CHECK(all[i].utime == written[i].utime);
        CHECK(all[i].sensor == written[i].sensor);
        CHECK(all[i].seq == written[i].seq);
        REQUIRE(all[i].loads.size() == 2);
        CHECK(all[i].loads[0].description == "x");
        CHECK(all[i].loads[0].value == static_cast<double>(written[i].seq));
        CHECK(all[i].loads[1].description == "y");
        CHECK(all[i].loads[1].value == -static_cast<double>(written[i].seq));
    }
    const auto newer = reader.read_between(ids[2], ids.back(), 100);
    REQUIRE(newer.size() == 2);
    CHECK(newer.front().seq == 4);
    const auto first_two = reader.read_between(0, ids.back(), 2);  // whole measurements, loads and all
    REQUIRE(first_two.size() == 2);
    CHECK(first_two.back().id == ids[1]);
    CHECK(first_two.back().loads.size() == 2);
}

TEST_CASE("the whiteboard reader reads a measurement that has no loads") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    WhiteboardWriter writer(file, Synchronous::normal);
    writer.begin();
    auto empty = make_measurement("sim_mag", 1, kStart);
    empty.loads.clear();
    empty.n_loads = 0;
    const int64_t empty_id = writer.insert(empty);
    const int64_t full_id = writer.insert(make_measurement("sim_mag", 2, kStart + 1000));
    writer.commit();

    whiteboard::WhiteboardReader reader(file);
    const auto rows = reader.read_between(0, full_id, 100);
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].id == empty_id);
    CHECK(rows[0].loads.empty());
    CHECK(rows[1].loads.size() == 2);
}

TEST_CASE("what is not committed is not readable and a rollback leaves no trace") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    WhiteboardWriter writer(file, Synchronous::normal);
    writer.begin();
    writer.insert(make_measurement("sim_mag", 1, kStart));
    Connection reader(file);
    CHECK(query_int(reader.database, "SELECT COUNT(*) FROM measurement") == 0);
    writer.rollback();
    CHECK(query_int(reader.database, "SELECT COUNT(*) FROM measurement") == 0);
    CHECK(query_int(reader.database, "SELECT COUNT(*) FROM sensor") == 0);
    writer.begin();  // the sensor is registered again after the rollback
    writer.insert(make_measurement("sim_mag", 2, kStart));
    writer.commit();
    CHECK(query_int(reader.database, "SELECT COUNT(*) FROM measurement m JOIN sensor s ON s.id = m.sensor_id") == 1);
}

TEST_CASE("a failed BEGIN or COMMIT says so, and the writer goes on with the next transaction") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    WhiteboardWriter writer(file, Synchronous::normal);
    writer.begin();
    CHECK_THROWS_WITH(writer.begin(), Catch::Contains("cannot begin a transaction on") && Catch::Contains(file.string()));
    writer.insert(make_measurement("sim_mag", 1, kStart));
    writer.commit();  // the first transaction is unharmed
    // A COMMIT that fails: a foreign key deferred to it and broken.
    writer.begin();
    query_text(writer.handle(), "PRAGMA defer_foreign_keys = ON");
    query_text(writer.handle(), "INSERT INTO dataLoad(measurement_id, value, description) VALUES(999, 1.0, 'x')");
    CHECK_THROWS_WITH(writer.commit(), Catch::Contains("cannot commit to whiteboard") && Catch::Contains("FOREIGN KEY"));
    CHECK_FALSE(writer.in_transaction());  // rolled back
    writer.begin();
    writer.insert(make_measurement("sim_mag", 2, kStart));
    writer.commit();
    Connection reader(file);
    CHECK(query_int(reader.database, "SELECT COUNT(*) FROM measurement") == 2);
    CHECK(query_int(reader.database, "SELECT COUNT(*) FROM dataLoad WHERE measurement_id = 999") == 0);
}

TEST_CASE("sensor_loss rows are saved and read back") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    {
        WhiteboardWriter writer(file, Synchronous::normal);
        writer.begin();
        writer.insert(make_measurement("sim_mag", 1, kStart));
        writer.save_loss("sim_mag", {10, 8, 2});
        writer.save_loss("sim_mag", {12, 10, 2});  // an update, not a second row
        writer.commit();
    }
    WhiteboardWriter writer(file, Synchronous::normal);
    const auto stored = writer.stored_losses();
    REQUIRE(stored.size() == 1);
    CHECK(stored.at("sim_mag").last_seq == 12);
    CHECK(stored.at("sim_mag").received == 10);
    CHECK(stored.at("sim_mag").lost == 2);
}

TEST_CASE("a file that is not a SQLite database is refused with the file and the fix") {
    TemporaryDirectory directory;
    const auto file = directory.path / "notes.txt";
    write_text_file(file);
    CHECK_THROWS_WITH(WhiteboardWriter(file, Synchronous::normal),
                      Catch::Contains(file.string()) && Catch::Contains("not a SQLite database"));
}

TEST_CASE("a full disk fails the transaction and leaves the earlier commits intact") {
    TemporaryDirectory directory;
    const auto file = directory.path / "whiteboard.db";
    int64_t committed = 0;
    {
        WhiteboardWriter writer(file, Synchronous::normal);
        writer.begin();
        for (int64_t seq = 1; seq <= 100; ++seq) writer.insert(make_measurement("sim_mag", seq, kStart + seq));
        writer.commit();
        committed = 100;
        // SQLite's own limit on the file's size fails writes with SQLITE_FULL, as a full disk does.
        const int64_t pages = query_int(writer.handle(), "PRAGMA page_count");
        query_text(writer.handle(), "PRAGMA max_page_count = " + std::to_string(pages + 2));
        std::string failure;
        try {
            writer.begin();
            for (int64_t seq = 101; seq <= 100000; ++seq) writer.insert(make_measurement("sim_mag", seq, kStart + seq));
            writer.commit();
        } catch (const WriterError& error) {
            failure = error.what();
            writer.rollback();
        }
        CHECK_THAT(failure, Catch::Contains("full") && Catch::Contains(file.string()));
    }
    Connection reader(file);
    CHECK(query_text(reader.database, "PRAGMA integrity_check") == "ok");
    CHECK(query_int(reader.database, "SELECT COUNT(*) FROM measurement") == committed);
    CHECK(query_int(reader.database, "SELECT MAX(seq) FROM measurement") == 100);
}

TEST_CASE("retention deletes the oldest measurements and their loads a batch at a time") {
    TemporaryDirectory directory;
    WhiteboardWriter writer(directory.path / "whiteboard.db", Synchronous::normal);
    writer.begin();
    for (int64_t seq = 1; seq <= 100; ++seq) writer.insert(make_measurement("sim_mag", seq, kStart + seq * kSecond));
    writer.commit();
    const WhiteboardWriter::Retention by_count{30, 0, 0, false};
    CHECK(writer.delete_oldest(by_count, 50) == 50);  // at most one batch
    CHECK(writer.delete_oldest(by_count, 50) == 20);  // the rest beyond the newest 30
    CHECK(writer.delete_oldest(by_count, 50) == 0);
    CHECK(query_int(writer.handle(), "SELECT COUNT(*) FROM measurement") == 30);
    CHECK(query_int(writer.handle(), "SELECT MIN(seq) FROM measurement") == 71);
    CHECK(query_int(writer.handle(), "SELECT COUNT(*) FROM dataLoad") == 60);
    // By age: older than the 91st second goes.
    CHECK(writer.delete_oldest({0, kStart + 91 * kSecond, 0, true}, 500) == 20);
    CHECK(query_int(writer.handle(), "SELECT MIN(seq) FROM measurement") == 91);
    // The newest measurement always stays, so ids keep growing.
    CHECK(writer.delete_oldest({0, 0, kStart + 1000 * kSecond, true}, 500) == 0);  // a sim-time cut-off: not these rows
    CHECK(writer.delete_oldest({0, kStart + 1000 * kSecond, 0, true}, 500) == 9);
    CHECK(query_int(writer.handle(), "SELECT COUNT(*) FROM measurement") == 1);
    CHECK(query_text(writer.handle(), "PRAGMA foreign_key_check") == "");
}
