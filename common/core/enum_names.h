// The reverse of an enum's name function: which enumerator of `all` has
// the exact (case-sensitive) name; nullopt for any other string. `name_of`
// must give every enumerator a distinct name (each enum's tests check it).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace legged {

template <typename Enum, std::size_t N, typename NameOf>
constexpr std::optional<Enum> enum_from_name(const std::array<Enum, N>& all, NameOf name_of, std::string_view name) {
  for (Enum e : all) {
    if (name == name_of(e)) return e;
  }
  return std::nullopt;
}

}  // namespace legged
