#include "compile/words_by_ids.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <random>
#include <span>
#include <vector>

using gr1x::detail::words_by_ids;

namespace {

// What the memo must behave like: a map from the id list to a copy of the words.
using reference = std::map<std::vector<std::uint32_t>, std::vector<std::uint64_t>>;

std::vector<std::uint64_t> as_vector(std::span<const std::uint64_t> s) { return {s.begin(), s.end()}; }

}  // namespace

TEST_CASE("words_by_ids agrees with a map, and earlier values stay in place while it grows", "[compile][memo]") {
    std::mt19937_64 rng(7);
    words_by_ids memo;
    reference expected;
    std::vector<std::pair<std::vector<std::uint32_t>, std::span<const std::uint64_t>>> handed_out;
    for (int round = 0; round < 2; ++round) {
        for (int k = 0; k < 5000; ++k) {
            std::vector<std::uint32_t> key(rng() % 5);  // the empty list is a key too
            for (auto& id : key) id = static_cast<std::uint32_t>(rng() % 40);
            const auto* known = memo.find(key);
            const auto it = expected.find(key);
            REQUIRE((known != nullptr) == (it != expected.end()));
            if (known) {
                CHECK(as_vector(*known) == it->second);
                continue;
            }
            // Mostly short values, now and then one longer than a pool block.
            const std::size_t length = k % 997 == 0 ? 70000 + rng() % 100 : rng() % 9;
            std::vector<std::uint64_t> value(length);
            for (auto& w : value) w = rng();
            const auto stored = memo.insert(key, value);
            CHECK(as_vector(stored) == value);
            expected.emplace(key, value);
            handed_out.emplace_back(key, stored);
        }
        std::size_t words = 0;
        for (const auto& [key, value] : expected) words += value.size();
        CHECK(memo.words() == words);
        for (const auto& [key, span] : handed_out) CHECK(as_vector(span) == expected.at(key));

        memo.clear();
        CHECK(memo.words() == 0);
        for (const auto& [key, value] : expected) CHECK(memo.find(key) == nullptr);
        expected.clear();
        handed_out.clear();  // the second round refills the kept memory
    }
}
