#pragma once
/// \file
/// The exceptions gr1x throws. Bad user input is reported as diagnostics by the parsers;
/// these types are for what remains: misuse of the API, resource limits and internal faults.

#include <stdexcept>
#include <string>

namespace gr1x {

/// Base of every exception thrown by gr1x.
class error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A precondition of a public function was violated by the caller.
class usage_error : public error {
public:
    using error::error;
};

/// A configured resource limit (states, memory) was reached before the work was done.
/// The message says which limit and how far the work got.
class limit_error : public error {
public:
    using error::error;
};

/// An invariant of gr1x itself failed: always a bug in gr1x.
class internal_error : public error {
public:
    using error::error;
};

}  // namespace gr1x
