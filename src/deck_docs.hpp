#pragma once
// Text generated from the deck schema's declarations (src/deck_schema.cpp) and
// a deck's resolved record (Deck::resolved), never from a table of its own:
// `sph keys` (describe_deck_keys, declared in src/deck.hpp), `sph keys
// --markdown` (the deck reference, committed as docs/deck-reference.md) and
// `sph explain`.
#include <string>

#include "src/deck.hpp"

namespace sph::driver {

/// The deck reference in Markdown: the units, then per section a table of its
/// keys (type, unit, default or derived rule, range or choices with their
/// dimensions, variant, meaning), the entries of its choice keys and its rules.
std::string deck_reference_markdown();

/// A loaded deck for a human: per section (an array's entries by index) every
/// resolved key, its SI value and unit (and the value as written when that had
/// a unit), its origin ("deck line N", "--set", "default", "derived: rule") and
/// its meaning (the declaration's doc; for a choice, the chosen entry's too).
std::string explain_deck(const Deck& deck);

/// `text` as one Markdown table cell: '|', '*' and '<' escaped, line breaks as spaces.
std::string markdown_cell(const std::string& text);

}  // namespace sph::driver
