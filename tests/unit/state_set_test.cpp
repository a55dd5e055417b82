#include <gr1x/state_set.hpp>

#include <catch2/catch.hpp>

#include <cstddef>
#include <random>
#include <vector>

using gr1x::bit_set;

TEST_CASE("bit_set::insert_range adds exactly the ids of the range, across word boundaries", "[state_set]") {
    std::mt19937_64 rng(11);
    for (std::size_t size : {1, 63, 64, 65, 127, 128, 129, 300}) {
        for (int round = 0; round < 200; ++round) {
            bit_set set(size);
            std::vector<bool> expected(size);
            for (int k = 0; k < 3; ++k) {
                std::size_t first = rng() % (size + 1), last = rng() % (size + 1);
                if (first > last) std::swap(first, last);
                set.insert_range(first, last);
                for (std::size_t i = first; i < last; ++i) expected[i] = true;
            }
            for (std::size_t i = 0; i < size; ++i) REQUIRE(set.contains(i) == expected[i]);
            std::size_t members = 0;
            for (bool b : expected) members += b;
            CHECK(set.count() == members);  // nothing beyond size() either
        }
    }
}
