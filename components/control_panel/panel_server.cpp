#include "panel_server.hpp"

#include "web_assets.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netdb.h>
#include <pthread.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace diddy::panel {

namespace {

using Clock = std::chrono::steady_clock;

// A stream is sent a state at least this often, so that the page's ages go on while the
// robot stands still.
constexpr auto kStreamHeartbeat = std::chrono::milliseconds(500);

// httplib's thread pool, with its threads named so that `top -H` and the benchmark can tell
// the panel's threads from the host's.
class NamedThreadPool final : public httplib::TaskQueue {
public:
    explicit NamedThreadPool(std::size_t threads) : pool_(threads) {}
    void enqueue(std::function<void()> task) override {
        pool_.enqueue([task = std::move(task)] {
            pthread_setname_np(pthread_self(), "panel-http");
            task();
        });
    }
    void shutdown() override { pool_.shutdown(); }

private:
    httplib::ThreadPool pool_;
};

void send_json(httplib::Response& response, int status, const std::string& json) {
    response.status = status;
    response.set_header("Cache-Control", "no-store");
    response.set_content(json, "application/json");
}

// Why a listen would fail, from a socket of our own: httplib says only that it did.
std::string listen_error(const std::string& address, int port) {
    addrinfo hints{};
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
    addrinfo* found = nullptr;
    if (const int error = getaddrinfo(address.c_str(), std::to_string(port).c_str(), &hints, &found); error != 0) {
        return "bind = \"" + address + "\" is no address of this machine (" + gai_strerror(error) +
               "): set [control_panel] bind to one of its addresses, \"127.0.0.1\" or \"0.0.0.0\"";
    }
    std::string why = "the server did not start";
    const int fd = socket(found->ai_family, found->ai_socktype, found->ai_protocol);
    const int yes = 1;
    if (fd >= 0) setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (fd < 0 || bind(fd, found->ai_addr, found->ai_addrlen) != 0) {
        const int error = errno;
        why = std::strerror(error);
        if (error == EADDRINUSE) {
            why += " (another panel, in another host, or another program): set [control_panel] port to a free one, e.g. " +
                   std::to_string(port + 1);
        } else if (error == EADDRNOTAVAIL) {
            why += ": set [control_panel] bind to an address of this machine, \"127.0.0.1\" or \"0.0.0.0\"";
        } else if (error == EACCES) {
            why += ": ports below 1024 need root; set [control_panel] port to 1024 or above";
        }
    }
    if (fd >= 0) close(fd);
    freeaddrinfo(found);
    return "cannot listen on " + address + ":" + std::to_string(port) + ": " + why;
}

bool same_origin(const httplib::Request& request) {
    // A page of another site may post to this machine's loopback address; its browser says so
    // in Origin. The panel's own page sends Origin equal to the Host it was loaded from.
    if (!request.has_header("Origin")) return true;
    const std::string origin = request.get_header_value("Origin");
    const std::string host = request.get_header_value("Host");
    return origin == "http://" + host;
}

}  // namespace

ActionAnswer action_answer(int status, bool ok, const std::string& message) {
    return {status, nlohmann::json{{"ok", ok}, {"message", message}}.dump(-1, ' ', false,
                                                                           nlohmann::json::error_handler_t::replace)};
}

PanelServer::PanelServer(const PanelSettings& settings, AccessToken token, PanelHandlers handlers)
    : settings_(settings), token_(std::move(token)), handlers_(std::move(handlers)),
      server_(std::make_unique<httplib::Server>()) {}

PanelServer::~PanelServer() { stop(); }

std::optional<std::string> PanelServer::start() {
    // One thread for each stream the panel allows, and a few for the page and the buttons, so
    // that a full house of streams never keeps a button's request waiting.
    const std::size_t threads = static_cast<std::size_t>(settings_.max_clients) + 4;
    server_->new_task_queue = [threads] { return new NamedThreadPool(threads); };
    server_->set_keep_alive_timeout(1);  // an idle browser connection holds a thread no longer than this
    server_->set_read_timeout(5);
    server_->set_write_timeout(5);       // a phone that stopped reading loses its stream after 5 s
    server_->set_payload_max_length(16 * 1024);
    // httplib's default adds SO_REUSEPORT, with which a second panel on the same port would
    // start too and share the browsers with the first at random: only SO_REUSEADDR (a
    // restarted panel gets its port back at once), so that the second one fails and says so.
    server_->set_socket_options([](socket_t socket) {
        const int yes = 1;
        setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    routes();
    if (!server_->bind_to_port(settings_.bind, settings_.port)) return listen_error(settings_.bind, settings_.port);
    listener_ = std::thread([this] {
        pthread_setname_np(pthread_self(), "panel-listen");
        server_->listen_after_bind();
    });
    return std::nullopt;
}

void PanelServer::stop() {
    stopping_ = true;
    if (server_) server_->stop();
    if (listener_.joinable()) listener_.join();
}

void PanelServer::routes() {
    httplib::Server& server = *server_;

    // The page's files: whatever web/ holds (web_assets.hpp); anything else is not found.
    server.Get(R"(/|/[A-Za-z0-9_.-]+\.(html|js|css|svg))", [](const httplib::Request& request, httplib::Response& response) {
        const WebAsset* asset = find_web_asset(request.path);
        if (asset == nullptr) {
            response.status = 404;
            return;
        }
        response.set_header("Cache-Control", "no-cache");
        response.set_content(asset->content.data(), asset->content.size(), std::string(asset->content_type));
    });

    server.Get("/api/state", [this](const httplib::Request&, httplib::Response& response) {
        send_json(response, 200, handlers_.state());
    });
    server.Get("/api/history", [this](const httplib::Request&, httplib::Response& response) {
        send_json(response, 200, handlers_.history());
    });
    server.Get("/api/libraries", [this](const httplib::Request&, httplib::Response& response) {
        send_json(response, 200, handlers_.libraries());
    });

    server.Get("/api/map", [this](const httplib::Request&, httplib::Response& response) {
        send_json(response, 200, handlers_.map());
    });

    server.Get("/api/events", [this](const httplib::Request&, httplib::Response& response) {
        if (++streams_ > settings_.max_clients) {
            --streams_;
            const ActionAnswer full = action_answer(
                503, false,
                "the panel already streams to as many browsers as it may (max_clients = " +
                    std::to_string(settings_.max_clients) + "): close one, or raise max_clients in [control_panel]");
            send_json(response, full.status, full.json);
            return;
        }
        response.set_header("Cache-Control", "no-store");
        const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / settings_.update_rate_hz));
        struct Stream {
            uint64_t sent_version = 0;
            Clock::time_point sent_at{};
            Clock::time_point slot{};  // the send slots keep their period: 30 a second, not a little less
            bool first = true;
        };
        auto stream = std::make_shared<Stream>();
        response.set_chunked_content_provider(
            "text/event-stream",
            [this, period, stream](std::size_t, httplib::DataSink& sink) {
                // One event a call: wait for the next slot, then send the newest state if it
                // changed (or the heartbeat is due). Nothing queues up: a slow browser misses
                // the states in between, never gets them late.
                while (!stopping_) {
                    const auto now = Clock::now();
                    const auto next = stream->slot + period;
                    if (!stream->first && now < next) {
                        std::this_thread::sleep_for(std::min<Clock::duration>(next - now, std::chrono::milliseconds(50)));
                        continue;
                    }
                    const uint64_t version = handlers_.version();
                    if (!stream->first && version == stream->sent_version && now - stream->sent_at < kStreamHeartbeat) {
                        std::this_thread::sleep_for(std::min<Clock::duration>(period, std::chrono::milliseconds(50)));
                        continue;
                    }
                    const std::string event = "event: state\ndata: " + handlers_.state() + "\n\n";
                    // The next slot one period after this one; after a stall, from now.
                    stream->slot = stream->first || now - next >= period ? now : next;
                    stream->first = false;
                    stream->sent_version = version;
                    stream->sent_at = now;
                    return sink.write(event.data(), event.size());
                }
                return false;  // the panel stops: the stream ends
            },
            [this](bool) { --streams_; });
    });

    const auto control = [this](const std::function<ActionAnswer(const std::string&)>& action) {
        return [this, action](const httplib::Request& request, httplib::Response& response) {
            if (!same_origin(request)) {
                const ActionAnswer refused = action_answer(
                    403, false, "a request from a page of another site (Origin " + request.get_header_value("Origin") +
                                    ") is refused: use the panel's own page");
                send_json(response, refused.status, refused.json);
                return;
            }
            const std::string offered = request.has_header("X-Diddy-Token") ? request.get_header_value("X-Diddy-Token")
                                                                            : request.get_param_value("token");
            if (!token_.accepts(offered)) {
                const ActionAnswer refused = action_answer(
                    403, false,
                    std::string(offered.empty() ? "this control action needs the panel's token"
                                                : "the token given is not the panel's") +
                        ": the panel is bound to " + settings_.bind +
                        ", beyond this machine; open the link with ?token=... that the panel logged at start");
                send_json(response, refused.status, refused.json);
                return;
            }
            if (request.get_header_value("Content-Type").rfind("application/json", 0) != 0) {
                const ActionAnswer refused =
                    action_answer(415, false, "send the request as JSON, with Content-Type: application/json");
                send_json(response, refused.status, refused.json);
                return;
            }
            const ActionAnswer answer = action(request.body);
            send_json(response, answer.status, answer.json);
        };
    };
    server.Post("/api/route", control(handlers_.route));
    server.Post("/api/host", control(handlers_.host));
    server.Post("/api/obstacle", control(handlers_.obstacle));
    server.Post("/api/task", control(handlers_.task));

    server.set_exception_handler([](const httplib::Request&, httplib::Response& response, std::exception_ptr error) {
        std::string what = "unknown error";
        try {
            if (error) std::rethrow_exception(error);
        } catch (const std::exception& caught) {
            what = caught.what();
        } catch (...) {
        }
        const ActionAnswer failed = action_answer(500, false, "the panel failed on this request: " + what);
        send_json(response, failed.status, failed.json);
    });
}

}  // namespace diddy::panel
