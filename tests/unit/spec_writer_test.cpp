// gr1x convert's writers: a spec written as slugsin or structuredslugs and read back has the
// same winning initial condition, on seeded random specs with integers and on a fixed example.

#include "support/parse_helpers.hpp"
#include "support/random_spec.hpp"

#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <sstream>

using namespace gr1x;
using gr1x::test::parse_ok;

namespace {

bool realizable(const spec& s, init_mode mode) { return solve(compile(s), {.init = mode}).realizable; }

}  // namespace

TEST_CASE("random specs written as slugsin and structuredslugs keep their verdicts", "[writer][random]") {
    std::size_t with_integers = 0;
    for (std::uint64_t seed = 1; seed <= 600; ++seed) {
        const test::random_spec r = test::make_random_spec(seed);
        const spec s = parse_ok(r.text, r.format);
        with_integers += std::any_of(s.variables.begin(), s.variables.end(),
                                     [](const variable& v) { return v.type == expr_type::integer; });
        for (input_format to : {input_format::slugsin, input_format::structuredslugs}) {
            const std::string text = write_spec(s, to);
            INFO("seed " << seed << " as " << format_name(to) << "\n" << r.text << "\n---\n" << text);
            const spec again = parse_ok(text, to);
            for (init_mode mode : {init_mode::ae, init_mode::all}) CHECK(realizable(again, mode) == realizable(s, mode));
        }
    }
    CHECK(with_integers > 100);
}

TEST_CASE("integers in slugsin: slugs' bit names, range limits, or LTLMoP's region bits", "[writer]") {
    const spec s = parse_ok("[OUTPUT]\nc:2...4\nflag\n[SYS_INIT]\nc = 3\n[SYS_TRANS]\nc' = c\n", input_format::structuredslugs);
    const std::string slugs = write_spec(s, input_format::slugsin);
    CHECK(slugs.find("[OUTPUT]\nc@0.2.4\nc@1\nflag\n") != std::string::npos);
    CHECK(slugs.find("## Variable limits: 2<=c<=4\n") != std::string::npos);  // 3 values in 2 bits
    CHECK(slugs.find("## Variable limits: 2<=c'<=4\n") != std::string::npos);
    CHECK(slugs.find("# line 5: c = 3\n") != std::string::npos);
    const std::string bits = write_spec(s, input_format::slugsin, {.region_variable = 0});
    CHECK(bits.find("[OUTPUT]\nbit0\nbit1\nflag\n") != std::string::npos);
    // c = 3 is stored as 1: bit0 (most significant) clear, bit1 set.
    CHECK(bits.find("& bit1 ! bit0") != std::string::npos);
    const std::string infix = write_spec(s, input_format::structuredslugs);
    CHECK(infix.find("[OUTPUT]\nc:2...4\nflag\n") != std::string::npos);
    CHECK(infix.find("(c = c')") != std::string::npos);  // operands in the store's order
    CHECK_THROWS_AS(write_spec(s, input_format::ltlmop), usage_error);
}

TEST_CASE("comparisons written as slugsin circuits or as gr1c cases hold for exactly the values they hold for", "[writer]") {
    // Every pair of values, pinned in ENV_INIT: the game has an initial state exactly when the
    // comparison holds there. a's range is not a power of two; c has one value and no bits.
    for (const char* comparison : {"a = b", "a < b", "a <= b", "b < a", "a + 1 <= b + 3", "a + b = 7", "a + b + c < 12",
                                   "a = 4", "4 = a", "a + 2 < 5", "b <= 0", "a + b = b + a", "c = 3", "c + a < 9",
                                   "a + a + a = b + 10", "a + b <= 1"}) {
        for (int a = 2; a <= 7; ++a) {
            for (int b = 0; b <= 4; ++b) {
                const spec s = parse_ok("[INPUT]\na:2...7\nb:0...4\nc:3...3\n[ENV_INIT]\n" + std::string(comparison) + "\na = " +
                                            std::to_string(a) + "\nb = " + std::to_string(b) + "\n",
                                        input_format::structuredslugs);
                for (input_format to : {input_format::slugsin, input_format::spc}) {
                    const std::string text = write_spec(s, to);
                    INFO(comparison << " at a = " << a << ", b = " << b << "\n" << text);
                    CHECK(compile(parse_ok(text, to)).initial().states.size() == compile(s).initial().states.size());
                }
            }
        }
    }
}

TEST_CASE("a comparison in slugsin grows with the integers' bits, not with their values", "[writer]") {
    // slugs' moving-obstacle benchmarks compare sums over 96 positions; spelt out value by
    // value, one such line took 20 MB.
    const spec s = parse_ok("[INPUT]\nx:0...95\n[OUTPUT]\nm:0...2\n[SYS_TRANS]\nx' + 1 <= x + m & x + m <= x' + 1\n",
                            input_format::structuredslugs);
    const std::string text = write_spec(s, input_format::slugsin);
    CHECK(text.size() < 3000);
    CHECK(solve(compile(parse_ok(text, input_format::slugsin))).realizable == solve(compile(s)).realizable);
}

TEST_CASE("a comparison with too many values for gr1c is refused, even when their count passes 2^64", "[writer]") {
    // 2^31 values each (as many as gr1c's numbers count): 2^93 combinations, which a 64-bit
    // product wraps around to 0. The writer then found no case, and wrote []False.
    const spec s = parse_ok("[INPUT]\nx:0...2147483647\ny:0...2147483647\nz:0...2147483647\n[ENV_TRANS]\nx' + y' = z'\n",
                            input_format::structuredslugs);
    CHECK_THROWS_AS(write_spec(s, input_format::spc), usage_error);
    CHECK_NOTHROW(parse_ok(write_spec(s, input_format::slugsin), input_format::slugsin));  // 31 bits each
}

TEST_CASE("a name structuredslugs cannot read back is refused instead of written", "[writer]") {
    // slugsin takes any name without blanks: a lone bit name is a Boolean, and gr1c's X is no keyword there.
    for (const auto& [text, format] : {std::pair{"[INPUT]\nobs@1\n[ENV_TRANS]\nobs@1'\n", input_format::slugsin},
                                       std::pair{"ENV: X;\nSYS: y;\nENVTRANS: [](X' | !X);\n", input_format::spc}}) {
        const spec s = parse_ok(text, format);
        CHECK_THROWS_AS(write_spec(s, input_format::structuredslugs), usage_error);
        CHECK_NOTHROW(parse_ok(write_spec(s, input_format::slugsin), input_format::slugsin));
    }
}

TEST_CASE("gr1c's comparisons with a constant outside the range are written as what they mean", "[writer]") {
    // x = 12 is false for x in 0...3 in gr1c; structuredslugs rejects it as a typo.
    const spec s = parse_ok("ENV: x [0,3];\nSYS: y;\nENVTRANS: [](x = 12 -> x' != 7);\nSYSGOAL: []<>(y | x = 9);\n", input_format::spc);
    const std::string text = write_spec(s, input_format::structuredslugs);
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        if (!line.starts_with("#")) CHECK(line.find("= 12") == std::string::npos);  // comments quote the source
    const spec again = parse_ok(text, input_format::structuredslugs);
    CHECK(solve(compile(again)).realizable == solve(compile(s)).realizable);
    CHECK(again[section::sys_liveness].size() == 1);
}
