#pragma once
// gr1c's .spc format as a target of gr1x convert (reference/peers.md §2).

#include <gr1x/spec_writer.hpp>

#include <string>

namespace gr1x::detail {

/// The spec as gr1c reads it; throws usage_error for what gr1c cannot express.
std::string write_spc(const spec& s, const spec_write_options& options);

}  // namespace gr1x::detail
