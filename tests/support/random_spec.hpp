#pragma once
/// \file
/// Seeded random GR(1) specifications, written as text (slugsin or structuredslugs) so that
/// the parsers are exercised too. Besides the text, the generator keeps its own syntax tree
/// of every line, with its own evaluator, so that a test can check that the parser read each
/// line with the meaning the generator gave it.
///
/// Shape (per spec): 0-3 inputs and 0-3 outputs with at most 256 valuations in all;
/// structuredslugs specs also use small integer variables (`x:0...2`, `c: 1...3`, `k:2...2`);
/// 0-3 lines per init/trans section and 0-3 liveness lines per side, with constant lines,
/// goals over the current state only, the next state only, or both; slugsin lines sometimes
/// use `$ N` buffers (nested too) with `? k`, structuredslugs lines use every infix operator spelling,
/// comparisons, sums, primes, `X` / `next(...)`, and now and then a raw slugsin line.
/// Each section mentions only the variables slugs allows there (slugs.md §1.4).

#include <gr1x/parse.hpp>
#include <gr1x/spec.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace gr1x::test {

struct random_variable {
    std::string name;
    bool input = true;     ///< owned by the environment
    bool integer = false;  ///< declared as name:low...high
    std::int64_t low = 0;
    std::int64_t high = 1;
};

/// An integer term of the generator's syntax tree.
struct random_term {
    enum class kind { constant, variable, sum } k = kind::constant;
    std::int64_t value = 0;  ///< constant
    std::uint32_t var = 0;   ///< variable: index into random_spec::variables
    bool next = false;       ///< variable: its next value
    std::shared_ptr<const random_term> lhs, rhs;  ///< sum

    std::int64_t evaluate(std::span<const std::int64_t> cur, std::span<const std::int64_t> next_values) const;
    bool constant_only() const;
};

/// A Boolean formula of the generator's syntax tree.
struct random_formula {
    enum class kind {
        constant,
        variable,
        negation,
        conjunction,
        disjunction,
        exclusive_or,
        implication,
        equivalence,
        comparison,  ///< `left op right` over integer terms
        next_of,     ///< X f / next(f): the variables inside are all next values (stored with next = true)
        buffer,      ///< slugsin `$ N f0 ... fN-1`: the value of the last element
        recall,      ///< slugsin `? k`: operands[0] is the recalled element
    } k = kind::constant;
    enum class relation { eq, ne, lt, le, gt, ge };

    bool value = false;      ///< constant
    std::uint32_t var = 0;   ///< variable
    bool next = false;       ///< variable
    std::vector<std::shared_ptr<const random_formula>> operands;
    relation rel = relation::eq;                    ///< comparison
    std::shared_ptr<const random_term> left, right;  ///< comparison
    std::size_t recall_index = 0;                   ///< recall

    bool evaluate(std::span<const std::int64_t> cur, std::span<const std::int64_t> next_values) const;
};

struct random_spec {
    std::uint64_t seed = 0;
    input_format format = input_format::slugsin;
    std::string text;
    /// In declaration order, i.e. the order of the text (outputs may come first).
    std::vector<random_variable> variables;
    /// One entry per formula line of the text, per section (indexed by gr1x::section).
    std::array<std::vector<std::shared_ptr<const random_formula>>, section_count> sections;
};

/// The spec of `seed`; the format is chosen by the seed too (about half each).
random_spec make_random_spec(std::uint64_t seed);
/// The spec of `seed` in the given format.
random_spec make_random_spec(std::uint64_t seed, input_format format);

/// The seed, format and whole text of a spec, for a failure message.
std::string describe(const random_spec& r);

/// The number in environment variable `name`, or `fallback` when it is unset: the tests' seed
/// ranges (GR1X_RANDOM_FIRST_SEED, GR1X_RANDOM_SEEDS: e.g. a long hunt with a million seeds).
std::uint64_t seed_setting(const char* name, std::uint64_t fallback);

}  // namespace gr1x::test
