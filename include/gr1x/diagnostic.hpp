#pragma once
/// \file
/// Source locations and diagnostics for specification input.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gr1x {

/// A position in an input file; line and column count from 1.
struct source_location {
    std::string file;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

/// One problem found in the input, anchored at the place that caused it. Errors stop the
/// work; warnings are worth reading but do not.
struct diagnostic {
    enum class severity : std::uint8_t { error, warning };
    source_location where;
    std::string message;
    severity level = severity::error;

    diagnostic() = default;
    diagnostic(source_location w, std::string m, severity l = severity::error)
        : where(std::move(w)), message(std::move(m)), level(l) {}
};

/// Formats a diagnostic the way compilers do: `FILE:LINE:COL: error: MESSAGE` (or `warning:`;
/// `FILE: error: MESSAGE` when it concerns the whole file, line 0).
std::string to_string(const diagnostic& d);

}  // namespace gr1x
