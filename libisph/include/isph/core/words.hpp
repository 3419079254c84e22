#pragma once
/// \file words.hpp
/// The scene's word for each value of an enum: one table per enum (`Words<E>::table`, specialised
/// beside the enum), read by the scene reader (its error lists the words) and written back
/// wherever a value is named.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isph {

/// Pairs each word with its value: `static constexpr std::array<std::pair<const char*, E>, N>
/// table`.
template <class E>
struct Words;

/// The value named by `word`, or nothing when no entry of the table has that word.
template <class E>
std::optional<E> from_word(std::string_view word) {
  for (const auto& [w, e] : Words<E>::table)
    if (word == w) return e;
  return std::nullopt;
}

/// The word of value e.
template <class E>
const char* word_of(E e) {
  for (const auto& [w, v] : Words<E>::table)
    if (v == e) return w;
  return "?";
}

/// Every word of E's table, in order.
template <class E>
std::vector<std::string> words_of() {
  std::vector<std::string> out;
  for (const auto& [w, e] : Words<E>::table)
    out.emplace_back(w);
  return out;
}

} // namespace isph
