#pragma once
/// \file
/// Brute-force satisfiability of one player's part of a small spec, for checking the
/// analysis's unsatisfiability claims: is there an infinite run, from a valuation allowed by
/// the player's initial condition, whose every step satisfies the player's safety (the other
/// player's variables move freely), and that meets the player's goals 0..`goal` infinitely
/// often (no goal requirement without `goal`)? Written from the definition: every valuation
/// is enumerated, and a run exists iff some reachable valuation has a cycle back to itself
/// that meets every required goal (searched over (valuation, goals met so far) pairs).

#include <gr1x/spec.hpp>

#include <cstdint>
#include <optional>

namespace gr1x::test {

bool has_cooperative_run(const spec& s, player p, std::optional<std::uint32_t> goal);

}  // namespace gr1x::test
