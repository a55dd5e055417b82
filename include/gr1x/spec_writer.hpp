#pragma once
/// \file
/// Writes a spec in slugs' formats, so that slugs (or gr1x) can be run on the same file: for
/// example an LTLMoP spec, whose robot location is one integer variable.

#include <gr1x/parse.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gr1x {

struct spec_write_options {
    /// In slugsin, integers become bits. This one (an LTLMoP location) gets LTLMoP's region
    /// bit encoding: bit0, bit1, ..., bit0 the most significant; every other integer gets
    /// slugs' own encoding (name@0.lo.hi, name@1, ..., least significant first).
    std::optional<std::uint32_t> region_variable;
    /// Comment lines written first (without the leading '#').
    std::vector<std::string> header;
};

/// The spec as slugsin, structuredslugs or spc (gr1c) text (throws usage_error for ltlmop).
/// Each formula is preceded by a comment naming its source line and text. Integers that are
/// not a power-of-two range get range constraints, as slugs' own compiler adds them. A
/// comparison in slugsin becomes a circuit over the bits of its integers (in a `$` buffer);
/// in spc one that gr1c cannot say expands over the values of its integers, with a range of
/// values of the one with the largest domain in each case. Throws usage_error when that
/// expansion would exceed 65536 cases or 2^24 combinations, and when a variable's name
/// cannot be read back in the format (structuredslugs and spc allow fewer characters than
/// slugsin).
std::string write_spec(const spec& s, input_format to, const spec_write_options& options = {});

}  // namespace gr1x
