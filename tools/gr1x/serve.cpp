// gr1x serve: the interactive game in a browser. One page (compiled into the binary) and a
// JSON API over play sessions; nothing else is read or served.
//
//   GET    /                         the page
//   GET    /api/game                 the game's description (variables, goals, map)
//   POST   /api/sessions             a new session: {"id", "state"}
//   GET    /api/sessions/ID          its state
//   POST   /api/sessions/ID          a request {"op": "check"|"choose"|"undo"|"restart"|"state", ...}
//   DELETE /api/sessions/ID          ends it
// Errors are {"error": MESSAGE, ...} with a 4xx status, and change nothing.
//
// This file alone links cpp-httplib (and through it OpenSSL, whose loading costs every process
// about 2 ms): it is built into the helper executable gr1x-serve, which `gr1x serve` runs.

#include "play_page.hpp"
#include "play_view.hpp"
#include "serve.hpp"

#include <fmt/core.h>
#include <httplib.h>

#include <iostream>
#include <map>
#include <mutex>
#include <random>

namespace gr1x::cli {
namespace {

class session_store {
public:
    session_store(const play_setup& setup, std::size_t limit) : setup_(setup), limit_(limit) {}

    /// Creates a session; nullopt when `limit` sessions are open.
    std::optional<std::pair<std::string, json>> create() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (sessions_.size() >= limit_) return std::nullopt;
        std::string id;
        do id = fmt::format("{:016x}", random_()); while (sessions_.count(id));
        auto& p = sessions_.emplace(id, std::make_unique<play_state>(setup_.game)).first->second;
        return std::pair{id, state_json(setup_, *p)};
    }

    /// Runs `body` on session `id` under the store's lock; throws bad_request 404 when unknown.
    template <class Body>
    json with(const std::string& id, Body&& body) {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = sessions_.find(id);
        if (it == sessions_.end()) throw bad_request{404, "no session '" + id + "'"};
        return body(*it->second);
    }

    bool erase(const std::string& id) {
        std::lock_guard<std::mutex> lock(mutex_);
        return sessions_.erase(id) > 0;
    }

private:
    const play_setup& setup_;
    std::size_t limit_;
    std::mutex mutex_;
    std::mt19937_64 random_{std::random_device{}()};
    std::map<std::string, std::unique_ptr<play_state>> sessions_;
};

void reply(httplib::Response& res, int status, const json& body) {
    res.status = status;
    res.set_content(body.dump(), "application/json");
}

void reply_error(httplib::Response& res, const bad_request& e) {
    json body = {{"error", e.message}};
    for (const auto& [k, v] : e.details.items()) body[k] = v;
    reply(res, e.status, body);
}

int serve(const serve_options& o) {
    const play_setup setup = load_play(o);
    const json game = game_json(setup);
    session_store store(setup, o.max_sessions);
    httplib::Server server;
    server.set_payload_max_length(1 << 16);
    server.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(play_page, "text/html; charset=utf-8"); });
    server.Get("/api/game", [&](const httplib::Request&, httplib::Response& res) { reply(res, 200, game); });
    server.Post("/api/sessions", [&](const httplib::Request&, httplib::Response& res) {
        const auto created = store.create();
        if (!created) return reply(res, 503, {{"error", fmt::format("too many sessions (at most {}): end one first", o.max_sessions)}});
        reply(res, 201, {{"id", created->first}, {"state", created->second}});
    });
    server.Get(R"(/api/sessions/([0-9a-f]+))", [&](const httplib::Request& req, httplib::Response& res) {
        try {
            reply(res, 200, store.with(req.matches[1], [&](play_state& p) { return state_json(setup, p); }));
        } catch (const bad_request& e) {
            reply_error(res, e);
        }
    });
    server.Post(R"(/api/sessions/([0-9a-f]+))", [&](const httplib::Request& req, httplib::Response& res) {
        try {
            const json request = json::parse(req.body, nullptr, false);
            if (request.is_discarded()) throw bad_request{400, "the body is not JSON"};
            reply(res, 200, store.with(req.matches[1], [&](play_state& p) { return handle_request(setup, p, request); }));
        } catch (const bad_request& e) {
            reply_error(res, e);
        }
    });
    server.Delete(R"(/api/sessions/([0-9a-f]+))", [&](const httplib::Request& req, httplib::Response& res) {
        if (!store.erase(req.matches[1])) return reply_error(res, {404, "no session '" + std::string(req.matches[1]) + "'"});
        res.status = 204;
    });
    server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
        if (res.body.empty()) res.set_content(json{{"error", fmt::format("HTTP {}", res.status)}}.dump(), "application/json");
    });

    const int port = o.port == 0 ? server.bind_to_any_port(o.host) : (server.bind_to_port(o.host, o.port) ? o.port : -1);
    if (port < 0) throw failure{exit_usage, fmt::format("gr1x: error: cannot listen on {}:{}", o.host, o.port)};
    std::cout << fmt::format("gr1x: serving {} at http://{}:{}/ (Ctrl-C stops)", o.spec_path, o.host, port) << std::endl;
    if (!server.listen_after_bind()) throw failure{exit_internal, "gr1x: error: the server stopped"};
    return exit_ok;
}

}  // namespace

int run_serve(const serve_options& o) { return serve(o); }

}  // namespace gr1x::cli
