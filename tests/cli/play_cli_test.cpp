// gr1x play (script transcript, JSON lines) and gr1x serve (its HTTP API, driven with a real
// client against the running binary).

#include "support/run_process.hpp"

#include <httplib.h>
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <string>
#include <thread>

using gr1x::test::read_file;
using gr1x::test::run_process;
using gr1x::test::write_temp;
using json = nlohmann::json;

namespace {

const std::string gr1x_cli = GR1X_CLI;
const std::string listing2 = std::string(GR1X_SPECS_DIR) + "/paper/listing2_unrealizable.spec";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The screens of a transcript, split at their headers.
std::vector<std::string> screens(const std::string& transcript) {
    std::vector<std::string> out;
    for (std::size_t at = transcript.find("== Step"); at != std::string::npos;) {
        const std::size_t next = transcript.find("== Step", at + 1);
        out.push_back(transcript.substr(at, next == std::string::npos ? std::string::npos : next - at));
        at = next;
    }
    return out;
}

// A running `gr1x serve` on a free port, stopped at the end of the test.
class server {
public:
    explicit server(const std::string& spec, const std::string& options = "") {
        const std::string log = "/tmp/gr1x_cli_test_serve.log";
        std::remove(log.c_str());
        const auto r = run_process(gr1x_cli + " serve " + spec + " --port 0 " + options + " >" + log + " 2>&1 & echo $!");
        pid_ = std::stoi(r.out);
        for (int k = 0; k < 200 && port_ == 0; ++k) {
            const std::string text = read_file(log);
            const std::size_t at = text.find("http://127.0.0.1:");
            if (at != std::string::npos && text.find('/', at + 17) != std::string::npos) port_ = std::stoi(text.substr(at + 17));
            else std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        REQUIRE(port_ != 0);
    }
    ~server() { kill(pid_, SIGTERM); }
    httplib::Client client() const { return httplib::Client("127.0.0.1", port_); }

private:
    int pid_ = 0;
    int port_ = 0;
};

json body(const httplib::Result& r) { return json::parse(r->body); }

}  // namespace

TEST_CASE("play --script: the transcript of Fig. 4, an illegal move, and the livelock", "[cli][play]") {
    const std::string script = write_temp("fig4.txt",
                                          "# Fig. 4 of the paper\nmove bedroom\ngo\nmove deck\ngo\nmove kitchen\ngo\n"
                                          "move bedroom\ngo\n");
    const auto r = run_process(gr1x_cli + " play " + listing2 + " --script " + script);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const std::vector<std::string> s = screens(r.out);
    REQUIRE(s.size() == 9);
    CHECK(contains(s[0], "Location: deck"));
    CHECK(contains(s[0], "The environment now sets: fire=off  person=on"));
    CHECK(contains(s[0], "Your goal: Visit porch"));
    CHECK(contains(s[1], "move to bedroom"));
    CHECK(contains(s[2], "== Step 1"));
    CHECK(contains(s[2], "Location: bedroom"));
    CHECK(contains(s[2], "The environment now sets: fire=on  person=off"));
    CHECK(contains(s[4], "== Step 2"));
    CHECK(contains(s[4], "Location: deck"));
    CHECK(contains(s[4], "The environment now sets: fire=off  person=on"));
    // The kitchen: refused with the sentence, and the play stays at step 2.
    CHECK(contains(s[5], "Invalid move because it violates:\n  line 31: If you are sensing person then do not kitchen"));
    CHECK(contains(s[6], "== Step 2"));
    CHECK(contains(r.out, "> go\nInvalid move because it violates:"));
    CHECK(contains(s[8], "== Step 3"));
    CHECK(contains(s[8], "Livelock: the play is back where it was at step 1"));
    CHECK(contains(s[8], "Along it you never reach:\n  line 30: Visit porch"));
}

TEST_CASE("play --on-the-fly: a safety spec against the machine of the local solution", "[cli][play][on_the_fly]") {
    // The system has to copy a into b and may not set b twice in a row: the environment sets a
    // twice and the robot is stuck.
    const std::string forced =
        write_temp("forced.structuredslugs", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n!b\n[SYS_TRANS]\nb' <-> a'\n!(b & b')\n");
    const std::string script = write_temp("forced_play.txt", "toggle b\ngo\n");
    const auto r = run_process(gr1x_cli + " play --on-the-fly " + forced + " --script " + script);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    const std::vector<std::string> s = screens(r.out);
    REQUIRE(s.size() == 3);
    CHECK(contains(s[0], "you play the robot against the environment's counterstrategy"));
    CHECK(contains(s[0], "The environment now sets: a=on"));
    CHECK(contains(s[2], "Checkmate: no possible system moves"));
    CHECK(contains(s[2], "line 9: !(b & b')"));
    // A realizable one: the person plays the environment against the strategy.
    const std::string ring = write_temp("ring_play.structuredslugs", "[INPUT]\nd\n[OUTPUT]\nx:0...3\n[SYS_INIT]\nx = 0\n"
                                                                     "[SYS_TRANS]\nx' = x + 1 | x = 3 & x' = 0\n");
    const auto ring_play = run_process(gr1x_cli + " play --on-the-fly " + ring + " --script " +
                                       write_temp("ring_play.txt", "toggle d\ngo\n"));
    INFO(ring_play.out << ring_play.err);
    REQUIRE(ring_play.exit_code == 0);
    const std::vector<std::string> t = screens(ring_play.out);
    REQUIRE(t.size() == 3);
    CHECK(contains(t[0], "you play the environment against the robot's strategy"));
    CHECK(contains(t[2], "Sensors: d=on"));
    CHECK(contains(t[2], "Actions: x=1"));
}

TEST_CASE("play --script: a line it cannot understand is bad input at its line", "[cli][play]") {
    const std::string script = write_temp("bad.txt", "move bedroom\n  fly away\n");
    const auto r = run_process(gr1x_cli + " play " + listing2 + " --script " + script);
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, script + ":2:3: error: unknown command 'fly'"));
    const auto missing = run_process(gr1x_cli + " play " + listing2 + " --script /nonexistent/script");
    CHECK(missing.exit_code == 1);
    const auto region = run_process(gr1x_cli + " play " + listing2 + " --script " + write_temp("r.txt", "move attic\n"));
    CHECK(region.exit_code == 1);
    CHECK(contains(region.err, ":1:1: error: no region named 'attic'"));
}

TEST_CASE("play --json speaks one JSON line per request", "[cli][play]") {
    const std::string requests = write_temp("requests.jsonl",
                                            "{\"op\": \"choose\", \"values\": {\"location\": \"bedroom\"}}\n"
                                            "{\"op\": \"choose\", \"values\": {\"location\": \"living\"}}\n"
                                            "not json\n"
                                            "{\"op\": \"choose\", \"step\": 7}\n"
                                            "{\"op\": \"check\", \"values\": {\"fire\": true}}\n"
                                            "{\"op\": \"undo\"}\n");
    const auto r = run_process(gr1x_cli + " play " + listing2 + " --json < " + requests);
    REQUIRE(r.exit_code == 0);
    std::vector<json> lines;
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
    REQUIRE(lines.size() == 7);
    CHECK(lines[0]["game"]["person"] == "sys");
    CHECK(lines[0]["game"]["map"]["locations"].size() == 6);
    CHECK(lines[0]["state"]["opponent_move"]["person"] == true);
    CHECK(lines[1]["ok"] == true);
    CHECK(lines[1]["state"]["step"] == 1);
    CHECK(lines[2]["ok"] == false);
    CHECK(lines[2]["status"] == 422);
    CHECK(lines[2]["violations"][0]["text"] == "If you are sensing fire then do not living");
    CHECK(lines[2]["state"]["step"] == 1);
    CHECK(lines[3]["status"] == 400);
    CHECK(lines[4]["status"] == 409);
    CHECK(lines[5]["status"] == 400);
    CHECK(contains(lines[5]["error"], "'fire' belongs to the environment"));
    CHECK(lines[6]["state"]["step"] == 0);
}

TEST_CASE("serve: the page, the game, sessions, and refusals that change nothing", "[cli][serve]") {
    server s(listing2, "--max-sessions 2");
    httplib::Client c = s.client();
    const auto page = c.Get("/");
    REQUIRE(page);
    CHECK(page->status == 200);
    CHECK(contains(page->body, "<svg id=\"map\""));
    const auto game = c.Get("/api/game");
    REQUIRE(game);
    CHECK(body(game)["map"]["locations"].size() == 6);

    const auto created = c.Post("/api/sessions", "", "application/json");
    REQUIRE(created);
    CHECK(created->status == 201);
    const std::string id = body(created)["id"];
    const std::string path = "/api/sessions/" + id;
    CHECK(body(created)["state"]["allowed"]["location"].size() == 2);

    // Illegal: the kitchen while the person is there; out of turn; malformed; unknown.
    const auto kitchen = c.Post(path.c_str(), R"({"op": "choose", "values": {"location": "kitchen"}, "step": 0})", "application/json");
    CHECK(kitchen->status == 422);
    CHECK(body(kitchen)["violations"][0]["text"] == "If you are sensing person then do not kitchen");
    CHECK(c.Post(path.c_str(), R"({"op": "choose", "step": 3})", "application/json")->status == 409);
    CHECK(c.Post(path.c_str(), "{not json", "application/json")->status == 400);
    CHECK(c.Post(path.c_str(), R"({"op": "fly"})", "application/json")->status == 400);
    CHECK(c.Post(path.c_str(), R"({"op": "check", "values": {"location": 99}})", "application/json")->status == 400);
    CHECK(c.Post(path.c_str(), R"({"op": "undo"})", "application/json")->status == 409);
    CHECK(c.Get("/api/sessions/0123456789abcdef")->status == 404);
    CHECK(c.Get("/../../etc/passwd")->status == 404);
    CHECK(c.Get("/specs/paper/listing2_unrealizable.spec")->status == 404);
    const auto unchanged = c.Get(path.c_str());
    CHECK(body(unchanged)["step"] == 0);
    CHECK(body(unchanged)["history"].size() == 1);

    const auto moved = c.Post(path.c_str(), R"({"op": "choose", "values": {"location": "bedroom"}, "step": 0})", "application/json");
    REQUIRE(moved->status == 200);
    CHECK(body(moved)["step"] == 1);
    CHECK(body(moved)["opponent_move"]["fire"] == true);

    // Sessions are separate, and bounded.
    const auto second = c.Post("/api/sessions", "", "application/json");
    CHECK(second->status == 201);
    CHECK(body(second)["state"]["step"] == 0);
    CHECK(c.Post("/api/sessions", "", "application/json")->status == 503);
    CHECK(c.Delete(path.c_str())->status == 204);
    CHECK(c.Get(path.c_str())->status == 404);
    CHECK(c.Post("/api/sessions", "", "application/json")->status == 201);
}
