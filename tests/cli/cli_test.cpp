// The command-line contract (CONTRACT §3-5): output, exit codes, JSON, -o, errors.

#include "support/run_process.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using gr1x::test::first_line;
using gr1x::test::read_file;
using gr1x::test::run_process;
using gr1x::test::write_temp;

namespace {

const std::string gr1x_cli = GR1X_CLI;
const std::string specs = GR1X_SPECS_DIR;

const char* unrealizable = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\nb' <-> a\n[SYS_LIVENESS]\nb & a'\n";

}  // namespace

TEST_CASE("check prints the verdict first and exits 10 or 20", "[cli]") {
    auto r = run_process(gr1x_cli + " check " + specs + "/slugs/delivery.structuredslugs");
    CHECK(r.exit_code == 10);
    CHECK(first_line(r.out) == "REALIZABLE");
    CHECK(r.out.find("states") != std::string::npos);
    auto u = run_process(gr1x_cli + " check " + write_temp("u.structuredslugs", unrealizable));
    CHECK(u.exit_code == 20);
    CHECK(first_line(u.out) == "UNREALIZABLE");
    auto q = run_process(gr1x_cli + " check --quiet " + specs + "/slugs/delivery.structuredslugs");
    CHECK(q.out == "REALIZABLE\n");
}

TEST_CASE("check --json prints the contract's fields", "[cli]") {
    auto r = run_process(gr1x_cli + " check --json --init all --threads 1 " + specs + "/slugs/delivery.structuredslugs");
    REQUIRE(r.exit_code == 10);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("realizable") == true);
    CHECK(j.at("init") == "all");
    CHECK(j.at("inputs") == nlohmann::json::array({"door_open"}));
    CHECK(j.at("outputs") == nlohmann::json::array({"x", "y", "carrying"}));
    for (const char* field : {"states", "env_nodes", "edges", "initial_states", "winning_initial_states"})
        CHECK(j.at(field).get<std::uint64_t>() > 0);
    CHECK(j.at("edges").get<std::uint64_t>() > j.at("env_nodes").get<std::uint64_t>());
    for (const char* phase : {"parse", "compile", "solve"}) CHECK(j.at("seconds").at(phase).get<double>() >= 0);
    // An early stop leaves the winning count open; --no-early-stop counts it.
    const std::string u = write_temp("u.structuredslugs", unrealizable);
    auto early = nlohmann::json::parse(run_process(gr1x_cli + " check --json " + u).out);
    CHECK(early.at("realizable") == false);
    auto full = nlohmann::json::parse(run_process(gr1x_cli + " check --json --no-early-stop " + u).out);
    CHECK(full.at("complete") == true);
    CHECK(full.at("winning_initial_states") == 0);
}

TEST_CASE("check, synth and counter --on-the-fly explore safety specs and build the whole game for the others", "[cli][on_the_fly]") {
    // The system must step around a ring of 100 values: every state is needed.
    const std::string ring = write_temp("ring.structuredslugs",
                                        "[OUTPUT]\nx:0...99\n[SYS_INIT]\nx = 0\n[SYS_TRANS]\nx < 99 -> x' = x + 1\nx = 99 -> x' = 0\n");
    auto r = run_process(gr1x_cli + " check --on-the-fly --json " + ring);
    REQUIRE(r.exit_code == 10);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("solver") == "on-the-fly");
    CHECK(j.at("states") == 100);
    CHECK(j.at("expanded_states") == 100);
    CHECK(j.at("initial_states") == 1);
    CHECK(j.at("complete") == false);
    CHECK(j.at("winning_initial_states").is_null());
    CHECK(j.at("seconds").at("solve").get<double>() >= 0);
    auto text = run_process(gr1x_cli + " check --on-the-fly " + ring);
    CHECK(first_line(text.out) == "REALIZABLE");
    CHECK(text.out.find("explored: 100 states discovered, 100 expanded") != std::string::npos);
    CHECK(run_process(gr1x_cli + " check --on-the-fly --max-states 50 " + ring).exit_code == 3);
    const std::string long_ring = write_temp("long_ring.structuredslugs", "[OUTPUT]\nx:0...999999\n[SYS_INIT]\nx = 0\n[SYS_TRANS]\n"
                                                                        "x < 999999 -> x' = x + 1\nx = 999999 -> x' = 0\n");
    auto memory = run_process(gr1x_cli + " check --on-the-fly --max-memory 8 " + long_ring);
    CHECK(memory.exit_code == 3);
    CHECK(memory.err.find("memory limit reached") != std::string::npos);
    const std::string machine = write_temp("ring.json", "");
    auto synth = run_process(gr1x_cli + " synth --on-the-fly " + ring + " -o " + machine);
    CHECK(synth.exit_code == 10);
    CHECK(synth.err.find("strategy with 100 nodes") != std::string::npos);
    CHECK(first_line(run_process(gr1x_cli + " verify " + ring + " " + machine).out) == "CORRECT strategy");
    const std::string forced = write_temp("forced.structuredslugs", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n!b\n[SYS_TRANS]\nb' <-> a'\n!(b & b')\n");
    CHECK(run_process(gr1x_cli + " check --on-the-fly " + forced).exit_code == 20);
    auto none = run_process(gr1x_cli + " synth --on-the-fly " + forced);
    CHECK(none.exit_code == 20);
    CHECK(none.out.empty());
    // Two moves with a set: the system has to set b after each and may not twice in a row.
    const std::string counter_file = write_temp("forced.json", "");
    auto counter = run_process(gr1x_cli + " counter --on-the-fly " + forced + " -o " + counter_file);
    CHECK(counter.exit_code == 20);
    CHECK(counter.err.find("counterstrategy with 3 nodes") != std::string::npos);
    CHECK(first_line(run_process(gr1x_cli + " verify " + forced + " " + counter_file).out) == "CORRECT counterstrategy");
    auto no_counter = run_process(gr1x_cli + " counter --on-the-fly " + ring);
    CHECK(no_counter.exit_code == 10);
    CHECK(no_counter.out.empty());
    // A real guarantee: the whole game decides, and says so.
    auto live = run_process(gr1x_cli + " check --on-the-fly --json " + write_temp("u.structuredslugs", unrealizable));
    CHECK(live.exit_code == 20);
    CHECK(live.err.find("building the whole game") != std::string::npos);
    CHECK_FALSE(nlohmann::json::parse(live.out).contains("solver"));
}

TEST_CASE("bad input exits 1 with FILE:LINE:COL diagnostics and no verdict", "[cli]") {
    const std::string bad = write_temp("bad.structuredslugs", "[INPUT]\nx:0...3\n[SYS_TRANS]\nx = y\n");
    auto r = run_process(gr1x_cli + " check " + bad);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    CHECK(first_line(r.err) == bad + ":4:5: error: unknown variable 'y'");
    auto missing = run_process(gr1x_cli + " check /nonexistent/spec.slugsin");
    CHECK(missing.exit_code == 1);
    CHECK(missing.err.find("/nonexistent/spec.slugsin: error: cannot read the file") == 0);
}

TEST_CASE("bad usage exits 2", "[cli]") {
    CHECK(run_process(gr1x_cli).exit_code == 2);
    CHECK(run_process(gr1x_cli + " frobnicate x").exit_code == 2);
    CHECK(run_process(gr1x_cli + " check").exit_code == 2);
    CHECK(run_process(gr1x_cli + " check --init sometimes " + specs + "/slugs/delivery.structuredslugs").exit_code == 2);
    CHECK(run_process(gr1x_cli + " check --threads many " + specs + "/slugs/delivery.structuredslugs").exit_code == 2);
    auto unknown_format = run_process(gr1x_cli + " check " + write_temp("spec.txt", unrealizable));
    CHECK(unknown_format.exit_code == 2);
    CHECK(unknown_format.err.find("--format") != std::string::npos);
    CHECK(run_process(gr1x_cli + " check --format structuredslugs " + write_temp("spec.txt", unrealizable)).exit_code == 20);
}

TEST_CASE("help describes the commands and options", "[cli]") {
    auto top = run_process(gr1x_cli + " --help");
    CHECK(top.exit_code == 0);
    CHECK(top.out.find("check") != std::string::npos);
    CHECK(top.out.find("Exit codes") != std::string::npos);
    auto check = run_process(gr1x_cli + " check --help");
    CHECK(check.exit_code == 0);
    for (const char* option : {"--format", "--init", "--threads", "--max-states", "--max-seconds", "--json", "--output", "--quiet"})
        CHECK(check.out.find(option) != std::string::npos);
}

// The lift with `floors` floors: 193 246 edges with 8, fewer than small_game_edges; 661 030 with
// 9, more, so that TBB runs.
std::string lift(int floors) {
    const auto g = run_process(gr1x_cli + " generate lift --floors " + std::to_string(floors));
    REQUIRE(g.exit_code == 0);
    return write_temp("lift_" + std::to_string(floors) + ".structuredslugs", g.out);
}

TEST_CASE("check --threads beyond the cores runs on the cores, without a warning", "[cli]") {
    const auto r = run_process(gr1x_cli + " check --threads 4096 " + lift(9));
    CHECK(r.exit_code == 10);
    CHECK(r.err.empty());
}

TEST_CASE("small games and one-thread runs do not start TBB", "[cli]") {
    // TBB loads its allocator library when it starts; the dynamic loader names every library it
    // loads when LD_DEBUG=files.
    auto starts_tbb = [](const std::string& args) {
        const auto r = run_process("LD_DEBUG=files " + gr1x_cli + " check " + args);
        REQUIRE(r.exit_code == 10);
        return r.err.find("file=libtbbmalloc") != std::string::npos;
    };
    CHECK_FALSE(starts_tbb(specs + "/slugs/ring40.structuredslugs"));  // 3 360 edges
    CHECK_FALSE(starts_tbb("--threads 2 " + lift(8)));
    CHECK_FALSE(starts_tbb("--threads 1 " + lift(10)));
    CHECK(starts_tbb("--threads 2 " + lift(10)));
    // 640 states whose moves share a few choice nodes (nearly no work for the build's
    // pipeline), and one goal (nothing for the solve to run in parallel).
    const std::string few_states =
        write_temp("few_states.structuredslugs",
                   "[INPUT]\nx:0...7\n[OUTPUT]\ny:0...79\n[ENV_TRANS]\nx' != x & x' != y\n[SYS_TRANS]\ny' != x'\n");
    CHECK_FALSE(starts_tbb("--threads 2 " + few_states));
}

TEST_CASE("check --max-states stops with exit 3 and says how far it got", "[cli]") {
    auto r = run_process(gr1x_cli + " check --max-states 5 " + specs + "/slugs/ring40.structuredslugs");
    CHECK(r.exit_code == 3);
    CHECK(r.out.empty());
    CHECK(r.err.find("state limit reached: more than 5 states") != std::string::npos);
}

TEST_CASE("check and synth --max-seconds stop with exit 3, say what was under way and write nothing", "[cli]") {
    // 2^20 states with 2^20 moves each: minutes of work.
    const std::string spec = write_temp("slow.structuredslugs", "[INPUT]\nx:0...1023\ny:0...1023\n[ENV_TRANS]\nx' != x | y' != y\n");
    const std::string out = write_temp("time_limit_result.txt", "before\n");
    auto check = run_process(gr1x_cli + " check --threads 1 --max-seconds 0.5 -o " + out + " " + spec);
    CHECK(check.exit_code == 3);
    CHECK(check.out.empty());
    CHECK(check.err.find("gr1x: error: time limit reached: more than 0.5 s of wall time (--max-seconds); building the game") == 0);
    CHECK(read_file(out) == "before\n");
    auto synth = run_process(gr1x_cli + " synth --on-the-fly --max-seconds 0.5 " + spec);
    CHECK(synth.exit_code == 3);
    CHECK(synth.out.empty());
    CHECK(synth.err.find("(--max-seconds); exploring") != std::string::npos);
    // A command that ends in time is not affected, and a limit must be a number of seconds.
    const std::string delivery = specs + "/slugs/delivery.structuredslugs";
    CHECK(run_process(gr1x_cli + " check --max-seconds 600 " + delivery).exit_code == 10);
    for (const char* bad : {"-1", "soon", "inf", "1e400"})
        CHECK(run_process(gr1x_cli + " check --max-seconds " + bad + " " + delivery).exit_code == 2);
}

TEST_CASE("the memory limit counts the solver's memory beside the game's", "[cli]") {
    // 200 000 states and 16 guarantees: a game of about 12 MiB; a strategy's ranks need 8 bytes
    // per state and guarantee (about 24 MiB) more, the check alone about 2 MiB on one thread.
    std::string text = "[OUTPUT]\nx:0...199999\n[SYS_INIT]\nx = 0\n[SYS_TRANS]\nx' = x + 1 | x' = 0\n[SYS_LIVENESS]\n";
    for (int k = 0; k < 16; ++k) text += "x = " + std::to_string(k) + "\n";
    const std::string spec = write_temp("many_goals.structuredslugs", text);
    const auto check = run_process(gr1x_cli + " check --threads 1 --max-memory 24 " + spec);
    CHECK(check.exit_code == 10);
    const auto synth = run_process(gr1x_cli + " synth --threads 1 --max-memory 24 " + spec + " -o /dev/null");
    CHECK(synth.exit_code == 3);
    CHECK(synth.err.find("memory limit reached: solving needs about") != std::string::npos);
}

TEST_CASE("check exits 3 with a message, not a crash, when memory runs out", "[cli]") {
#if defined(__SANITIZE_ADDRESS__)
    WARN("skipped: AddressSanitizer needs more address space than the limit this test sets");
#else
    // 2^20 states with 2^20 moves each: far beyond a 60 MB address space (ulimit -v).
    const std::string spec = write_temp("oom.structuredslugs", "[INPUT]\nx:0...1023\ny:0...1023\n[ENV_TRANS]\nx' != x | y' != y\n");
    auto r = run_process("ulimit -v 60000 && " + gr1x_cli + " check --threads 1 " + spec);
    CHECK(r.exit_code == 3);
    CHECK(r.out.empty());
    CHECK(r.err.find("gr1x: error: out of memory") != std::string::npos);
#endif
}

TEST_CASE("the memory limit bounds all the memory of a run, the buffers of the successors included", "[cli]") {
#if defined(__SANITIZE_ADDRESS__)
    WARN("skipped: sanitizer builds keep their own operator new, which is not capped (tools/gr1x/allocator.cpp)");
#else
    // The first state has 2^22 successors, each a state with as many: the game's estimate passes
    // 128 MiB only once they are merged, and before the heap's cap they took 258 MiB at the peak.
    const std::string spec = write_temp("burst.structuredslugs",
                                        "[INPUT]\nx:0...2047\n[OUTPUT]\ny:0...2047\n[ENV_INIT]\nx = 0\n[SYS_INIT]\ny = 0\n"
                                        "[ENV_TRANS]\nx' + x != 2047\n[SYS_TRANS]\ny' + y != 2047\ny' + x' != 2047\n");
    const auto r = run_process(gr1x_cli + " check --threads 2 --max-memory 128 " + spec);
    CHECK(r.exit_code == 3);
    CHECK(r.out.empty());
    CHECK(r.err.find("memory limit reached") != std::string::npos);
    // The cap is 128 + 64 MiB of heap; the rest is the executable, its libraries and stacks.
    CHECK(r.peak_rss_kib <= (128 + 64 + 24) * 1024);
#endif
}

TEST_CASE("a memory limit that strikes while a strategy is written ends the run with exit 3", "[cli]") {
#if defined(__SANITIZE_ADDRESS__)
    WARN("skipped: sanitizer builds keep their own operator new, which is not capped (tools/gr1x/allocator.cpp)");
#else
    // The strategy (215 068 nodes) fits the library's estimate; writing it as JSON passes the cap
    // of 200 + 64 MiB, and nlohmann::json allocates as it frees the unfinished tree: without room
    // for that, the second bad_alloc ended the process with std::terminate (exit 134).
    const std::string spec = "/tmp/gr1x_cli_test_gridworld_40.structuredslugs";
    REQUIRE(run_process(gr1x_cli + " generate gridworld --width 40 --height 5 --obstacles 2 -o " + spec).exit_code == 0);
    const auto r = run_process(gr1x_cli + " synth --threads 1 --max-memory 200 " + spec + " -o /dev/null");
    CHECK(r.exit_code == 3);
    CHECK(r.err.find("memory limit reached") != std::string::npos);
#endif
}

TEST_CASE("gr1x advises its heap, and nothing else below it, for transparent huge pages", "[cli]") {
#if defined(__SANITIZE_ADDRESS__)
    WARN("skipped: sanitizer builds keep their own operator new (tools/gr1x/allocator.cpp)");
#else
    if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage")) {
        WARN("skipped: this kernel has no transparent huge pages");
        return;
    }
    // `play --json` waits for its first request once it has printed the game: then its mappings
    // (name and VmFlags, "hg" for MADV_HUGEPAGE) are read, and closing its input ends it.
    const std::string dir = std::filesystem::temp_directory_path() / "gr1x_cli_test_thp";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directory(dir);
    const auto r = run_process("(cd " + dir + " && mkfifo in && { " + gr1x_cli + " play --json " + specs +
                               "/slugs/ring40.structuredslugs < in > out & } ; pid=$!; exec 3> in; i=0; "
                               "while [ ! -s out ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i+1)); done; "
                               "awk '/^[0-9a-f]+-[0-9a-f]+ /{name=$6} /^VmFlags:.* hg/{print name \"|\"}' /proc/$pid/smaps; "
                               "exec 3>&-; wait $pid)");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("[heap]|") != std::string::npos);
    CHECK(r.out.find("/") == std::string::npos);  // no mapping of a file: the executable, libraries
#endif
}

TEST_CASE("check -o writes the result atomically and leaves the file alone on failure", "[cli]") {
    const std::string out = "/tmp/gr1x_cli_test_result.json";
    std::remove(out.c_str());
    auto r = run_process(gr1x_cli + " check --json -o " + out + " " + specs + "/slugs/delivery.structuredslugs");
    CHECK(r.exit_code == 10);
    CHECK(r.out.empty());
    CHECK(nlohmann::json::parse(read_file(out)).at("realizable") == true);
    const std::string before = read_file(out);
    const std::string bad = write_temp("bad2.slugsin", "[INPUT]\na\n[SYS_TRANS]\n& a\n");
    CHECK(run_process(gr1x_cli + " check --json -o " + out + " " + bad).exit_code == 1);
    CHECK(read_file(out) == before);
    CHECK(run_process(gr1x_cli + " check --max-states 2 -o " + out + " " + specs + "/slugs/ring40.structuredslugs").exit_code == 3);
    CHECK(read_file(out) == before);
    CHECK(run_process(gr1x_cli + " check -o /nonexistent/dir/out.txt " + specs + "/slugs/delivery.structuredslugs").exit_code == 2);
    // A new file gets the usual mode (here 0644 under umask 022), a replaced one keeps its own.
    std::remove(out.c_str());
    CHECK(run_process("umask 022 && " + gr1x_cli + " check -o " + out + " " + specs + "/slugs/delivery.structuredslugs").exit_code == 10);
    namespace fs = std::filesystem;
    CHECK((fs::status(out).permissions() & fs::perms::all) == (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read));
    fs::permissions(out, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    CHECK(run_process(gr1x_cli + " check -o " + out + " " + specs + "/slugs/delivery.structuredslugs").exit_code == 10);
    CHECK((fs::status(out).permissions() & fs::perms::all) == (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
}

TEST_CASE("check -o writes into a pipe or device in place and through a link", "[cli]") {
    const std::string delivery = specs + "/slugs/delivery.structuredslugs";
    // A renamed file would have replaced the pipe (and, run as root, /dev/null itself).
    const std::string fifo = "/tmp/gr1x_cli_test_fifo", got = "/tmp/gr1x_cli_test_fifo_read";
    auto r = run_process("rm -f " + fifo + " " + got + " && mkfifo " + fifo + " && { timeout 10 cat " + fifo + " > " + got + " & } && " +
                         gr1x_cli + " check --json -o " + fifo + " " + delivery + "; code=$?; wait; exit $code");
    CHECK(r.exit_code == 10);
    CHECK(std::filesystem::is_fifo(fifo));
    CHECK(nlohmann::json::parse(read_file(got)).at("realizable") == true);
    CHECK(run_process(gr1x_cli + " check -o /dev/null " + delivery).exit_code == 10);
    CHECK(std::filesystem::is_character_file("/dev/null"));
    // Through a link: the file it names gets the result, the link stays.
    const std::string file = "/tmp/gr1x_cli_test_linked.json", link = "/tmp/gr1x_cli_test_link.json";
    std::remove(file.c_str());
    std::remove(link.c_str());
    std::filesystem::create_symlink(file, link);
    CHECK(run_process(gr1x_cli + " check --json -o " + link + " " + delivery).exit_code == 10);
    CHECK(std::filesystem::is_symlink(link));
    CHECK(nlohmann::json::parse(read_file(file)).at("realizable") == true);
    // A directory is refused.
    CHECK(run_process(gr1x_cli + " check -o /tmp " + delivery).exit_code == 2);
}

TEST_CASE("LTLMoP specs: --init all by default, warnings and errors with their lines", "[cli][ltlmop]") {
    const std::string listing2 = specs + "/paper/listing2_unrealizable.spec";
    auto r = run_process(gr1x_cli + " check --json " + listing2);
    CHECK(r.exit_code == 20);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("init") == "all");
    CHECK(j.at("format") == "ltlmop");
    CHECK(j.at("outputs") == nlohmann::json::array({"radio", "location"}));
    CHECK(run_process(gr1x_cli + " check " + specs + "/paper/listing1_firefighting.spec").exit_code == 10);
    // A spec naming a room the map does not have: no verdict, the sentence's line.
    std::string text = read_file(listing2) + "Visit garage\n";  // line 35
    text.replace(text.find("firefighting.regions"), 20, "gr1x_cli_test_firefighting.regions");
    write_temp("firefighting.regions", read_file(specs + "/paper/firefighting.regions"));
    const std::string bad = write_temp("bad_room.spec", text);
    auto e = run_process(gr1x_cli + " check " + bad);
    CHECK(e.exit_code == 1);
    CHECK(e.out.empty());
    CHECK(e.err.find(bad + ":35:") != std::string::npos);
    CHECK(e.err.find("garage") != std::string::npos);
}

TEST_CASE("convert writes slugsin and structuredslugs that get the same verdict", "[cli][convert]") {
    const std::string listing2 = specs + "/paper/listing2_unrealizable.spec";
    auto s = run_process(gr1x_cli + " convert " + listing2 + " --to slugsin");
    CHECK(s.exit_code == 0);
    CHECK(s.out.find("[OUTPUT]\nradio\nbit0\nbit1\nbit2\n") != std::string::npos);
    CHECK(s.out.find("#   location = 0: ") != std::string::npos);
    const std::string slugsin = write_temp("listing2.slugsin", s.out);
    CHECK(run_process(gr1x_cli + " check --init all " + slugsin).exit_code == 20);
    auto t = run_process(gr1x_cli + " convert " + listing2 + " --to structuredslugs -o /tmp/gr1x_cli_test_listing2.structuredslugs");
    CHECK(t.exit_code == 0);
    CHECK(t.out.empty());
    CHECK(read_file("/tmp/gr1x_cli_test_listing2.structuredslugs").find("location:0...5") != std::string::npos);
    CHECK(run_process(gr1x_cli + " check --init all /tmp/gr1x_cli_test_listing2.structuredslugs").exit_code == 20);
    CHECK(run_process(gr1x_cli + " convert " + listing2 + " --to pdf").exit_code == 2);
    CHECK(run_process(gr1x_cli + " convert " + listing2).exit_code == 2);
}

TEST_CASE("analyze explains the paper's Example 2 and Listing 2", "[cli][analyze]") {
    auto text = run_process(gr1x_cli + " analyze " + specs + "/paper/example2_firefighting.spec");
    CHECK(text.exit_code == 20);
    CHECK(first_line(text.out) == "UNSYNTHESIZABLE");
    CHECK(text.out.find("system unrealizable (deadlock): System is unrealizable because the environment can force a "
                        "safety violation.") != std::string::npos);
    CHECK(text.out.find("example2_firefighting.spec:35: If you did not activate carrying_item then always not porch") !=
          std::string::npos);
    CHECK(text.out.find("then the environment sets: person") != std::string::npos);

    auto r = run_process(gr1x_cli + " analyze --json " + specs + "/paper/listing2_unrealizable.spec");
    CHECK(r.exit_code == 20);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j.at("synthesizable") == false);
    CHECK(j.at("trivial") == false);
    const auto& f = j.at("findings").at(0);
    CHECK(f.at("code") == "goal_unrealizable");
    CHECK(f.at("player") == "sys");
    CHECK(f.at("goal") == 0);
    CHECK(f.at("method") == "paper");
    CHECK(f.at("message") == "System highlighted goal(s) unrealizable: 0");
    bool visit_porch = false;
    for (const auto& s : f.at("sentences")) visit_porch |= s.at("text") == "Visit porch" && s.at("spec_line") == 3;
    CHECK(visit_porch);
    for (const auto& s : f.at("core")) CHECK(s.at("text") != "Always do not radio");
    CHECK(f.at("explanation").at("kind") == "livelock");
    CHECK(f.at("explanation").at("unreached_goal") == 0);

    auto ok = run_process(gr1x_cli + " analyze " + specs + "/paper/listing1_firefighting.spec");
    CHECK(ok.exit_code == 10);
    CHECK(first_line(ok.out) == "SYNTHESIZABLE");
}

TEST_CASE("analyze keeps to --max-memory in the games it builds beside the spec's own", "[cli][analyze]") {
    // The spec's game is small; the environment's part alone leaves y free, and since the
    // environment copies y into x that game has 2^18 states, and a choice of 512 replies per
    // value of y (about 20 MiB).
    const std::string spec = write_temp("free_output.structuredslugs",
                                        "[INPUT]\nx:0...511\n[OUTPUT]\ny:0...511\n[ENV_TRANS]\nx' = y & x' != x\n"
                                        "[SYS_INIT]\ny = 0\n[SYS_TRANS]\ny' = 0\n");
    CHECK(run_process(gr1x_cli + " check --max-memory 8 " + spec).exit_code == 10);
    const auto limited = run_process(gr1x_cli + " analyze --max-memory 8 " + spec);
    CHECK(limited.exit_code == 3);
    CHECK(limited.out.empty());
    CHECK(limited.err.find("memory limit reached: the game would need more than 8 MiB") != std::string::npos);
    const auto roomy = run_process(gr1x_cli + " analyze --max-memory 512 " + spec);
    CHECK(roomy.exit_code == 10);
    CHECK(first_line(roomy.out) == "SYNTHESIZABLE");
}
