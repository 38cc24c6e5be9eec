// What the planar and the spatial registries (kernels/registry.cpp,
// kernels/3d/registry3.cpp) share about their tables: an entry is a
// KernelInfo (`info`) plus how to bind it; the catalogue is the infos in
// table order, and an entry is found by its kernel's name.
#pragma once

#include <string_view>
#include <vector>

#include "kernels/registry.hpp"

namespace fc {

template <class Entry>
std::vector<KernelInfo> infos_of(const std::vector<Entry>& table) {
  std::vector<KernelInfo> out;
  for (const Entry& e : table) out.push_back(e.info);
  return out;
}

template <class Entry>
const Entry* find_entry_in(const std::vector<Entry>& table, std::string_view name) {
  for (const Entry& e : table)
    if (e.info.name == name) return &e;
  return nullptr;
}

}  // namespace fc
