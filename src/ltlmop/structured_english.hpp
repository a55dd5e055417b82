#pragma once
// LTLMoP's structured English (reference/ltlmop.md §b): sentences to GR(1) conjuncts of the
// spec IR, each remembering its sentence. The robot's location is one sys integer variable
// (0 .. locations-1), so a region is the disjunction of `location = k` over its pieces.

#include "ltlmop/sectioned_text.hpp"

#include <gr1x/diagnostic.hpp>
#include <gr1x/spec.hpp>
#include <gr1x/workspace.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace gr1x::detail {

/// What the sentences may name. The variables are already declared in the spec: one env
/// Boolean per sensor, one sys Boolean per robot proposition, and `location_variable`.
struct english_vocabulary {
    std::vector<std::uint32_t> sensors;      ///< variable indices of the enabled sensors
    std::vector<std::uint32_t> robot_props;  ///< enabled actions, then customs
    std::uint32_t location_variable = 0;
    /// User regions (not the boundary, not obstacles) and derived regions, by the name a
    /// sentence uses (derived: derived_region::name()), with their location indices.
    struct region_entry {
        std::string name;
        std::vector<std::uint32_t> locations;
    };
    std::vector<region_entry> regions;
    std::string file;  ///< the .spec file, for the conjuncts' and diagnostics' locations
};

/// One line of the Spec text. `spec_line` counts from 1 at the first line after `Spec:`, blank
/// and comment lines included, as LTLMoP numbers sentences.
struct spec_sentence_line {
    text_line line;
    std::uint32_t spec_line = 0;
};

/// The `near`/`within`/`between` phrases the sentences use: the map must be decomposed with
/// these regions before the sentences can be read.
std::vector<derived_region> find_locative_phrases(const std::vector<spec_sentence_line>& lines);

/// Translates every sentence into conjuncts appended to `s` (in sentence order; a sentence
/// that makes k goals appends k liveness conjuncts). Every conjunct gets the sentence's file
/// location, its text, and its spec_line. Returns the errors (none: success); a sentence the
/// grammar does not know is an error that quotes it and names the closest forms. Warnings
/// (e.g. a robot proposition in the present tense in an environment safety) go to `warnings`.
std::vector<diagnostic> translate_structured_english(const std::vector<spec_sentence_line>& lines,
                                                     const english_vocabulary& vocabulary, spec& s,
                                                     std::vector<diagnostic>& warnings);

}  // namespace gr1x::detail
