#pragma once
/// \file
/// Umbrella header: the whole pipeline parse -> spec IR -> compile -> game -> solve ->
/// strategy / counterstrategy -> verify.
///
///     auto parsed = gr1x::parse_file("arbiter.structuredslugs", gr1x::input_format::structuredslugs);
///     if (!parsed.spec) { for (auto& d : parsed.errors) std::cerr << gr1x::to_string(d) << '\n'; }
///     gr1x::game g = gr1x::compile(*parsed.spec);
///     gr1x::solve_result r = gr1x::solve(g, {.init = gr1x::init_mode::ae});

#include <gr1x/analyze.hpp>
#include <gr1x/compile.hpp>
#include <gr1x/diagnostic.hpp>
#include <gr1x/error.hpp>
#include <gr1x/expr.hpp>
#include <gr1x/game.hpp>
#include <gr1x/generate.hpp>
#include <gr1x/on_the_fly.hpp>
#include <gr1x/parse.hpp>
#include <gr1x/solve.hpp>
#include <gr1x/spec.hpp>
#include <gr1x/spec_writer.hpp>
#include <gr1x/state_set.hpp>
#include <gr1x/play.hpp>
#include <gr1x/stepper.hpp>
#include <gr1x/strategy.hpp>
#include <gr1x/strategy_io.hpp>
#include <gr1x/verify.hpp>
#include <gr1x/workspace.hpp>
