#pragma once
// gr1x serve. The command line is read by `gr1x` itself (so that --help and bad options
// behave like every other command); the server runs in the helper executable gr1x-serve,
// installed beside gr1x, which alone links the HTTP library.

#include "common.hpp"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <functional>
#include <string>

namespace gr1x::cli {

struct serve_options : common_options {
    std::string host = "127.0.0.1";
    int port = 8080;
    std::size_t max_sessions = 64;
};

/// Adds the `serve` subcommand; when it is selected, `run` becomes `body(options)`.
void add_serve_subcommand(CLI::App& app, std::function<int()>& run, std::function<int(const serve_options&)> body);

/// Runs the server until it is stopped (gr1x-serve only).
int run_serve(const serve_options& o);

}  // namespace gr1x::cli
