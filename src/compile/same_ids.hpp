#pragma once
// Key comparison for the compiler's memo tables (words_by_ids, id_by_key).

#include <cstdint>
#include <span>

namespace gr1x::detail {

/// Whether `stored` starts with the ids of `key`. A plain loop: keys are a few ids long, where
/// std::equal's call of memcmp cost more than the comparison (lift_12's reply templates: 9 % of
/// the time in memcmp).
inline bool same_ids(std::span<const std::uint32_t> key, const std::uint32_t* stored) {
    for (std::size_t i = 0; i < key.size(); ++i)
        if (key[i] != stored[i]) return false;
    return true;
}

}  // namespace gr1x::detail
