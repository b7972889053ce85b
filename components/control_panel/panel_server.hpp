#pragma once
// The panel's HTTP server (cpp-httplib, Debian's libcpp-httplib-dev): the page, the state as
// JSON and as a stream of Server-Sent Events, and the control actions. It knows nothing of
// the bus: the component hands it functions. Every browser's stream has a thread of its own
// and is sent only the newest state, at most update_rate_hz: a slow phone gets fewer updates
// and delays no one else.

#include "access_token.hpp"
#include "panel_settings.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace httplib {
class Server;
}

namespace diddy::panel {

// An answer to a control action: the HTTP status and {"ok", "message"} as JSON text.
struct ActionAnswer {
    int status = 200;
    std::string json;
};
ActionAnswer action_answer(int status, bool ok, const std::string& message);

struct PanelHandlers {
    std::function<std::string()> state;      // the newest state as JSON text
    std::function<uint64_t()> version;       // changes whenever the state does
    std::function<std::string()> history;
    std::function<std::string()> libraries;
    std::function<std::string()> map;        // the map's cells (GET /api/map)
    std::function<ActionAnswer(const std::string& body)> route;
    std::function<ActionAnswer(const std::string& body)> host;
    std::function<ActionAnswer(const std::string& body)> obstacle;
    std::function<ActionAnswer(const std::string& body)> task;
};

class PanelServer {
public:
    PanelServer(const PanelSettings& settings, AccessToken token, PanelHandlers handlers);
    ~PanelServer();
    PanelServer(const PanelServer&) = delete;
    PanelServer& operator=(const PanelServer&) = delete;

    // Listens; the error (with the fix) when it cannot.
    std::optional<std::string> start();
    // Ends every stream and request and joins the server's threads.
    void stop();

private:
    void routes();

    PanelSettings settings_;
    AccessToken token_;
    PanelHandlers handlers_;
    std::unique_ptr<httplib::Server> server_;
    std::thread listener_;
    std::atomic<bool> stopping_{false};
    std::atomic<int> streams_{0};
};

}  // namespace diddy::panel
