// The shortest round-trip text of a double (shortest.hpp): Dragonbox's digits, std::to_chars's
// layout. libstdc++'s std::to_chars (Ryu) takes about 40 ns for a 17-digit double here and
// Dragonbox's digits about 12 ns, which a history row of four such values feels (NFR-OUT-1).
#include "output/shortest.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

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

/// Writes the 17 decimal digits of v < 10^17 at p (leading zeros included).
void write_seventeen(char* p, const std::uint64_t v) {
  constexpr std::uint64_t k1e8 = 100000000U;
  const std::uint64_t upper = v / k1e8;  // < 10^9
  p[0] = static_cast<char>('0' + static_cast<int>(upper / k1e8));
  write_eight(p + 1, static_cast<std::uint32_t>(upper % k1e8));
  write_eight(p + 9, static_cast<std::uint32_t>(v % k1e8));
}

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
    write_seventeen(p, aligned);
    return p + n;
  }
  if (k == n) {
    write_seventeen(p, aligned);
    return p + n;
  }
  write_seventeen(p + 1, aligned);
  for (int i = 0; i < k; ++i) {  // the integer part one place left (bytes: a wide load of the
    p[i] = p[i + 1];             // digits just stored as pairs would stall store forwarding)
  }
  p[k] = '.';
  return p + n + 1;
}

/// Scientific form d[.ddd]e±XX of the n digits (left-aligned in the 17 of aligned) and the
/// decimal exponent e10 of the first.
char* write_scientific(char* p, const std::uint64_t aligned, const int n, const int e10) {
  write_seventeen(p + 1, aligned);
  p[0] = p[1];
  if (n == 1) {
    return write_exponent(p + 1, e10);
  }
  p[1] = '.';
  return write_exponent(p + n + 1, e10);
}

}  // namespace

char* write_shortest(char* first, const double x) {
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
