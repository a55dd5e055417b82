#include "compile/chunked_vector.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <numeric>
#include <vector>

using gr1x::detail::chunked_vector;

namespace {

// 2.5 chunks of 2^20 elements: truncation across a chunk boundary and the copying move.
constexpr std::size_t chunk_size = std::size_t{1} << 20;

std::vector<std::uint32_t> iota(std::size_t n) {
    std::vector<std::uint32_t> v(n);
    std::iota(v.begin(), v.end(), 0U);
    return v;
}

}  // namespace

TEST_CASE("chunked_vector keeps its elements across chunks, truncation and the move out", "[compile]") {
    chunked_vector<std::uint32_t> v;
    for (std::uint32_t i = 0; i < 5 * chunk_size / 2; ++i) v.push_back(i);
    REQUIRE(v.size() == 5 * chunk_size / 2);
    CHECK(v[chunk_size - 1] == chunk_size - 1);
    CHECK(v[chunk_size] == chunk_size);
    CHECK(v[2 * chunk_size + 7] == 2 * chunk_size + 7);

    v.truncate(chunk_size + 3);  // into the second chunk_size: the third goes
    CHECK(v.size() == chunk_size + 3);
    v.push_back(42);
    CHECK(v[chunk_size + 3] == 42);
    v.truncate(chunk_size);  // exactly one full chunk_size left
    v.push_back(43);    // starts the second chunk_size again
    CHECK(v[chunk_size] == 43);

    SECTION("several chunks are copied after what the target holds") {
        std::vector<std::uint32_t> out = {7, 8};
        v.move_into(out);
        std::vector<std::uint32_t> expected = {7, 8};
        const std::vector<std::uint32_t> first = iota(chunk_size);
        expected.insert(expected.end(), first.begin(), first.end());
        expected.push_back(43);
        CHECK(out == expected);
        CHECK(v.size() == 0);
    }
    SECTION("one chunk_size moves into an empty target, or is copied when it is less than half full") {
        const std::size_t n = GENERATE(5, chunk_size / 2, chunk_size - 1);
        v.truncate(n);
        std::vector<std::uint32_t> out;
        v.move_into(out);
        CHECK(out == iota(n));
        CHECK(out.capacity() == (n < chunk_size / 2 ? n : chunk_size));
        CHECK(v.size() == 0);
        v.push_back(9);  // usable again
        CHECK(v[0] == 9);
    }
}
