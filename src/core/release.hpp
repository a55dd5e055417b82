#pragma once
// Giving a container's memory back. `c = {}` does not: it picks the initializer-list assignment,
// which keeps a vector's capacity and a hash map's buckets.

namespace gr1x::detail {

/// Empties `c` and frees what it holds.
template <class Container>
void release(Container& c) {
    Container().swap(c);
}

}  // namespace gr1x::detail
