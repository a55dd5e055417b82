#include "compile/id_by_key.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <random>

using gr1x::detail::id_by_key;

TEST_CASE("id_by_key agrees with a map through growth, clear and refill", "[compile][memo]") {
    std::mt19937_64 rng(11);
    id_by_key table(3);
    std::map<std::array<std::uint32_t, 3>, std::uint32_t> expected;
    for (int round = 0; round < 2; ++round) {
        for (std::uint32_t k = 0; k < 20000; ++k) {
            // Small values, so that keys repeat and differ in one word only.
            const std::array<std::uint32_t, 3> key{static_cast<std::uint32_t>(rng() % 30), static_cast<std::uint32_t>(rng() % 30),
                                                   static_cast<std::uint32_t>(rng() % 30)};
            const std::uint32_t found = table.find(key);
            const auto it = expected.find(key);
            REQUIRE((found != id_by_key::absent) == (it != expected.end()));
            if (it != expected.end()) {
                CHECK(found == it->second);
                continue;
            }
            const std::uint32_t id = k % 7 == 0 ? id_by_key::absent - 1 : k;  // the largest id it may hold, too
            table.insert(key, id);
            expected.emplace(key, id);
        }
        CHECK(table.size() == expected.size());
        table.clear();
        CHECK(table.size() == 0);
        for (const auto& [key, id] : expected) CHECK(table.find(key) == id_by_key::absent);
        expected.clear();  // the second round refills the kept memory
    }
}

TEST_CASE("id_by_key takes 64-bit keys as two words", "[compile][memo]") {
    id_by_key table(2);
    table.insert(std::uint64_t{5} << 32, 1);
    table.insert(5, 2);
    CHECK(table.find(std::uint64_t{5} << 32) == 1);
    CHECK(table.find(5) == 2);
    CHECK(table.find(std::array<std::uint32_t, 2>{5, 0}) == 2);
    CHECK(table.find(std::uint64_t{5} << 33) == id_by_key::absent);
}
