// Internal to the output module: the shortest round-trip text of a double, as the plain
// std::to_chars(first, last, x) writes it, from the shortest digits of the Dragonbox algorithm
// (J. Jeon, "Dragonbox: A New Floating-Point Binary-to-Decimal Conversion Algorithm", 2020;
// the implementation of the {fmt} library, Debian libfmt-dev). Not part of the interface.
#pragma once

namespace flexb::out::detail {

/// The room write_shortest needs at first: the longest text, "-2.2250738585072014e-308", is 24
/// chars, but the layout writes whole blocks of digits past the text's end (up to 19 chars).
inline constexpr int kShortestMax = 48;

/// Writes x at first (room for kShortestMax chars; those past the text may be overwritten)
/// and returns the end of the text. The text is
/// byte for byte that of std::to_chars(first, first + kShortestMax, x): the shortest digits
/// that read back to x, in fixed or scientific form, whichever is shorter (fixed on a tie),
/// the exponent of at least two digits ("1e-05"). Non-finite values, zeros and fixed forms
/// that would pad digits with zeros are handed to std::to_chars itself.
[[nodiscard]] char* write_shortest(char* first, double x);

}  // namespace flexb::out::detail
