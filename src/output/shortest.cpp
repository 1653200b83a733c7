// The shortest round-trip text of a double (shortest.hpp): Dragonbox's digits, std::to_chars's
// layout. libstdc++'s std::to_chars (Ryu) takes about 40 ns for a 17-digit double here and
// Dragonbox's digits about 12 ns, which a history row of four such values feels (NFR-OUT-1);
// the digits' text is formed in SSE2 registers and stored in blocks (no load of a block just
// stored), and write_shortest is compiled flat (Dragonbox inlined into it).
#include "output/shortest.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace flexb::out::detail {

namespace {

/// 10^0 … 10^19.
constexpr std::array<std::uint64_t, 20> kPow10 = [] {
  std::array<std::uint64_t, 20> p{};
  std::uint64_t v = 1;
  for (auto& x : p) {
    x = v;
    v *= 10U;
  }
  return p;
}();

/// "00" "01" … "99": two digits per division.
constexpr std::array<char, 200> kTwoDigits = [] {
  std::array<char, 200> t{};
  for (std::size_t i = 0; i < 100; ++i) {
    t[2 * i] = static_cast<char>('0' + i / 10);
    t[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

#if defined(__SSE2__)

// x86-64 (SSE2, always there): the digits in vector lanes, all 16 stored at once. About a
// third fewer instructions than pairs from a table and no chain of dependent divisions.

/// The 8 decimal digits of v < 10^8 in the eight 16-bit lanes, the first digit in lane 0 (W.
/// Muła, "SSE: conversion integers to decimal representation", 2011): v's two halves x of 4
/// digits, each in four lanes, divided by 1000, 100, 10 and 1 at once by the high halves of two
/// products (4x · {8389, 5243, 13108, 2^15} / 2^16, then · {2^7, 2^11, 2^13, 2^15} / 2^16:
/// floor(x / 10^j) for every x < 10^4; checked for every v < 10^8), then each lane less ten
/// times the lane before it.
__m128i eight_digit_lanes(const std::uint32_t v) {
  const auto high = static_cast<int>(v / 10000U);
  const auto low = static_cast<int>(v % 10000U);
  const __m128i halves =  // 4·high, 4·low in lanes 0, 1 (< 2^16: no carry between the lanes)
      _mm_slli_epi64(_mm_unpacklo_epi16(_mm_cvtsi32_si128(high), _mm_cvtsi32_si128(low)), 2);
  const __m128i doubled = _mm_unpacklo_epi16(halves, halves);
  const __m128i spread = _mm_unpacklo_epi32(doubled, doubled);  // 4·high ×4, 4·low ×4
  constexpr short k2e15 = -32768;  // the bits of 2^15 for the unsigned products
  const __m128i divisors = _mm_setr_epi16(8389, 5243, 13108, k2e15, 8389, 5243, 13108, k2e15);
  const __m128i shifts =
      _mm_setr_epi16(1 << 7, 1 << 11, 1 << 13, k2e15, 1 << 7, 1 << 11, 1 << 13, k2e15);
  const __m128i quotients = _mm_mulhi_epu16(_mm_mulhi_epu16(spread, divisors), shifts);
  const __m128i tens_before = _mm_slli_epi64(_mm_mullo_epi16(quotients, _mm_set1_epi16(10)), 16);
  return _mm_sub_epi16(quotients, tens_before);
}

/// The 16 decimal digits of v < 10^16 (leading zeros included) as characters in the 16 bytes.
__m128i sixteen_digits(const std::uint64_t v) {
  constexpr std::uint64_t k1e8 = 100000000U;
  const __m128i digits =
      _mm_packus_epi16(eight_digit_lanes(static_cast<std::uint32_t>(v / k1e8)),
                       eight_digit_lanes(static_cast<std::uint32_t>(v % k1e8)));
  return _mm_add_epi8(digits, _mm_set1_epi8('0'));
}

/// Writes the 16 decimal digits of v < 10^16 at p (leading zeros included) in one store.
void write_sixteen(char* p, const std::uint64_t v) {
  const __m128i text = sixteen_digits(v);
  std::memcpy(p, &text, sizeof text);
}

/// 16 bytes of ones, then 16 of zeros: from place 16 − j on, ones in the first j bytes.
constexpr std::array<unsigned char, 32> kFirstBytes = [] {
  std::array<unsigned char, 32> t{};
  for (std::size_t i = 0; i < 16; ++i) {
    t[i] = 0xFFU;
  }
  return t;
}();

/// Ones in the first j bytes (0 ≤ j ≤ 16).
__m128i first_bytes(const int j) {
  __m128i mask;
  std::memcpy(&mask, &kFirstBytes[static_cast<std::size_t>(16 - j)], sizeof mask);
  return mask;
}

/// Writes the 17 digits of v < 10^17 with a decimal point after the first k (1 ≤ k ≤ 16) at p
/// (18 chars). Digits 1 … 16 are stored one place on (where the fraction goes), then over
/// p + 1 … p + 16 the same register's bytes before the point, the point and the bytes after it
/// shifted by one: stores only. (Moving the integer part in memory instead loads what was just
/// stored at another offset, which stalls store forwarding: the hottest instruction of the
/// history row, NFR-OUT-1.)
void write_with_point(char* p, const std::uint64_t v, const int k) {
  constexpr std::uint64_t k1e16 = 10000000000000000U;
  const std::uint64_t first = v / k1e16;
  p[0] = static_cast<char>('0' + static_cast<int>(first));
  const __m128i text = sixteen_digits(v - first * k1e16);  // digits 1 … 16
  std::memcpy(p + 2, &text, sizeof text);
  const __m128i before = first_bytes(k - 1);  // digits 1 … k − 1 of text
  const __m128i through = first_bytes(k);
  const __m128i point = _mm_andnot_si128(before, _mm_and_si128(through, _mm_set1_epi8('.')));
  const __m128i shifted = _mm_andnot_si128(through, _mm_slli_si128(text, 1));
  const __m128i joined =
      _mm_or_si128(_mm_or_si128(_mm_and_si128(before, text), point), shifted);
  std::memcpy(p + 1, &joined, sizeof joined);
}

#else  // other machines: pairs of digits from a table

/// Writes the 8 decimal digits of v < 10^8 at p (leading zeros included): four independent
/// pairs, not a chain of divisions.
void write_eight(char* p, const std::uint32_t v) {
  const std::uint32_t high = v / 10000U;
  const std::uint32_t low = v % 10000U;
  const auto pair = [](char* at, const std::uint32_t two) {
    std::memcpy(at, &kTwoDigits[std::size_t{2} * two], 2);
  };
  pair(p, high / 100U);
  pair(p + 2, high % 100U);
  pair(p + 4, low / 100U);
  pair(p + 6, low % 100U);
}

/// Writes the 16 decimal digits of v < 10^16 at p (leading zeros included).
void write_sixteen(char* p, const std::uint64_t v) {
  constexpr std::uint64_t k1e8 = 100000000U;
  write_eight(p, static_cast<std::uint32_t>(v / k1e8));
  write_eight(p + 8, static_cast<std::uint32_t>(v % k1e8));
}

#endif

/// Writes the 17 decimal digits of v < 10^17 (leading zeros included): the first at lead, the
/// other 16 from rest on (rest = lead + 1: all in a row; lead + 2: room for a point after the
/// first).
void write_seventeen(char* lead, char* rest, const std::uint64_t v) {
  constexpr std::uint64_t k1e16 = 10000000000000000U;
  const std::uint64_t first = v / k1e16;
  *lead = static_cast<char>('0' + static_cast<int>(first));
  write_sixteen(rest, v - first * k1e16);
}

#if !defined(__SSE2__)

/// Writes the 17 digits of v < 10^17 with a decimal point after the first k (1 ≤ k ≤ 16) at p
/// (18 chars): the digits one place on, then those before the point one place back.
void write_with_point(char* p, const std::uint64_t v, const int k) {
  write_seventeen(p + 1, p + 2, v);
  for (int i = 0; i < k; ++i) {
    p[i] = p[i + 1];
  }
  p[k] = '.';
}

#endif

/// Number of decimal digits of m ≥ 1 (Anderson, "Bit Twiddling Hacks": floor(log10 m) from the
/// bit width, log10 2 ≈ 1233/4096, corrected by one comparison).
int count_digits(const std::uint64_t m) {
  const int t = (static_cast<int>(std::bit_width(m)) * 1233) >> 12;
  return t - (m < kPow10[static_cast<std::size_t>(t)] ? 1 : 0) + 1;
}

/// The exponent part e±XX (e±XXX from 100 on) of the scientific form.
char* write_exponent(char* p, const int e10) {
  *p++ = 'e';
  *p++ = e10 < 0 ? '-' : '+';
  const int a = e10 < 0 ? -e10 : e10;
  if (a >= 100) {
    *p++ = static_cast<char>('0' + a / 100);
  }
  std::memcpy(p, &kTwoDigits[2 * static_cast<std::size_t>(a % 100)], 2);
  return p + 2;
}

// The layouts write a whole block of 17 digits whatever the length, so that every store has a
// length fixed at compile time; kShortestMax is the room that needs.

/// Fixed form of the n digits (left-aligned in the 17 of aligned) with the decimal point after
/// k of them: k ≤ 0 gives 0.000ddd (−k ≤ 3: a longer run of zeros is longer than the
/// scientific form), 0 < k < n d.ddd, k = n the integer.
char* write_fixed(char* p, const std::uint64_t aligned, const int n, const int k) {
  if (k <= 0) {
    assert(k >= -3);
    constexpr std::array<char, 5> kLeading{'0', '.', '0', '0', '0'};
    std::memcpy(p, kLeading.data(), kLeading.size());
    p += 2 - k;
    write_seventeen(p, p + 1, aligned);
    return p + n;
  }
  if (k == n) {
    write_seventeen(p, p + 1, aligned);
    return p + n;
  }
  write_with_point(p, aligned, k);  // 0 < k < n ≤ 17
  return p + n + 1;
}

/// Scientific form d[.ddd]e±XX of the n digits (left-aligned in the 17 of aligned) and the
/// decimal exponent e10 of the first.
char* write_scientific(char* p, const std::uint64_t aligned, const int n, const int e10) {
  write_seventeen(p, p + 2, aligned);
  if (n == 1) {
    return write_exponent(p + 1, e10);
  }
  p[1] = '.';
  return write_exponent(p + n + 1, e10);
}

}  // namespace

// flatten: Dragonbox's to_decimal inlined (about 130 instructions fewer a history row).
[[gnu::flatten]] char* write_shortest(char* first, const double x) {
  if (!std::isfinite(x) || x == 0.0) {
    return std::to_chars(first, first + kShortestMax, x).ptr;
  }
  const auto d = fmt::detail::dragonbox::to_decimal(x);
  std::uint64_t m = d.significand;
  int e = d.exponent;
  while (m % 10U == 0U) {  // Dragonbox removes them; the layout below relies on it
    m /= 10U;
    ++e;
  }
  const int n = count_digits(m);  // ≤ 17: the shortest digits of a double
  const int k = n + e;            // x = 0.d1 … dn × 10^k
  const int e10 = k - 1;
  const int a = e10 < 0 ? -e10 : e10;
  const int scientific = n + (n > 1 ? 1 : 0) + 2 + (a >= 100 ? 3 : 2);
  const int fixed = k <= 0 ? 2 - k + n : (k < n ? n + 1 : k);
  if (fixed <= scientific && k > n) {  // fixed, padded: std::to_chars decides its digits
    return std::to_chars(first, first + kShortestMax, x).ptr;
  }
  char* p = first;
  if (x < 0.0) {
    *p++ = '-';
  }
  const std::uint64_t aligned = m * kPow10[static_cast<std::size_t>(17 - n)];  // 17 digits
  return fixed <= scientific ? write_fixed(p, aligned, n, k)
                             : write_scientific(p, aligned, n, e10);
}

}  // namespace flexb::out::detail
