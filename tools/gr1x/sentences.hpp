#pragma once
// How reports name the parts of a spec: blamed conjuncts as sentences (file, line, text) and
// valuations as a person reads them (locations by their regions).

#include "common.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace gr1x::cli {

/// A blamed sentence: one per source line (a sentence may make several conjuncts); all the
/// topology conjuncts of an LTLMoP map are one entry, "(topology)".
struct sentence {
    std::string file;
    std::uint32_t line = 0;
    std::string text;
    std::uint32_t spec_line = 0;
};

std::vector<sentence> sentences_of(const spec& s, const std::vector<conjunct_ref>& refs);
nlohmann::ordered_json sentences_json(const std::vector<sentence>& list);

/// "in deck (p7), person, radio": integers with their value (locations by their regions),
/// Booleans by name when true; inputs only when `inputs_only`.
std::string describe(const loaded_spec& l, const valuation& v, bool inputs_only = false);

}  // namespace gr1x::cli
