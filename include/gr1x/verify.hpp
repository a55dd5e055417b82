#pragma once
/// \file
/// Independent checking of strategies and counterstrategies against the specification. This
/// module shares no code with the compiler or the solver: it evaluates the spec's formulas
/// directly on the IR, enumerates legal moves by plain search, and checks the winning
/// condition on the strongly connected components of the machine's graph.

#include <gr1x/solve.hpp>
#include <gr1x/spec.hpp>
#include <gr1x/strategy.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace gr1x {

struct verdict {
    bool correct = true;
    std::string reason;                 ///< why the file is wrong, for a person
    std::optional<std::uint32_t> node;  ///< the offending node, when one can be named
};

/// A strategy is correct when its initial nodes cover the initial condition under `mode`,
/// every step it takes is legal, from every node every legal environment move has a
/// successor with those inputs, and no cycle meets every assumption while missing a guarantee.
verdict verify(const spec& s, const strategy& m, init_mode mode);

/// A counterstrategy is correct when it starts from a losing initial condition under `mode`,
/// every node makes one legal environment move and lists exactly the legal system replies
/// (or a deadlock, when there are none), and every infinite path meets every assumption and
/// misses some guarantee.
verdict verify(const spec& s, const counterstrategy& m, init_mode mode);

}  // namespace gr1x
