#pragma once
// LTLMoP specs written with `parser: ltl` (reference/ltlmop.md §b.9): one JTLV-syntax LTL
// conjunct per line, assumptions above a line of dashes and guarantees below it.

#include "ltlmop/structured_english.hpp"

#include <gr1x/diagnostic.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace gr1x::detail {

/// Translates the lines into conjuncts of `s`: a line without a temporal operator is an
/// initial condition, `[](...)` a safety, `[]<>(...)` a liveness goal. Names: `e.x` sensors,
/// `s.x` robot propositions or regions (a bare region name too), `s.bitI` LTLMoP's location bits
/// over `location_count` locations; `FOLLOW_SENSOR_CONSTRAINTS` in the assumptions makes the
/// sensors `sbit0...` follow the map's topology, as LTLMoP's follow example expects.
/// `spec_header` is where the `Spec:` header is, in the file the lines are from.
std::vector<diagnostic> translate_jtlv_ltl(const std::vector<spec_sentence_line>& lines, const english_vocabulary& vocabulary,
                                           const std::vector<std::vector<std::uint32_t>>& neighbours,
                                           const source_location& spec_header, spec& s);

}  // namespace gr1x::detail
