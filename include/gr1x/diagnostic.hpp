#pragma once
/// \file
/// Source locations and diagnostics for specification input.

#include <cstdint>
#include <string>
#include <vector>

namespace gr1x {

/// A position in an input file; line and column count from 1.
struct source_location {
    std::string file;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

/// One problem found in the input, anchored at the place that caused it.
struct diagnostic {
    source_location where;
    std::string message;
};

/// Formats a diagnostic the way compilers do: `FILE:LINE:COL: error: MESSAGE`
/// (`FILE: error: MESSAGE` when it concerns the whole file, line 0).
std::string to_string(const diagnostic& d);

}  // namespace gr1x
