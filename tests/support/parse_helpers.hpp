#pragma once
// Small helpers for tests that parse specifications from strings.

#include <gr1x/parse.hpp>

#include <catch2/catch.hpp>

#include <string>

namespace gr1x::test {

/// Parses text that must be valid; fails the test with the diagnostics otherwise.
inline spec parse_ok(const std::string& text, input_format format) {
    parse_result r = parse_string(text, format, "test.spec");
    std::string errors;
    for (const diagnostic& d : r.errors) errors += to_string(d) + "\n";
    INFO(errors);
    REQUIRE(r.spec.has_value());
    return std::move(*r.spec);
}

/// Parses text that must be rejected; returns the first diagnostic as FILE:LINE:COL: error: ...
inline std::string first_error(const std::string& text, input_format format) {
    parse_result r = parse_string(text, format, "test.spec");
    REQUIRE_FALSE(r.spec.has_value());
    REQUIRE_FALSE(r.errors.empty());
    return to_string(r.errors.front());
}

}  // namespace gr1x::test
