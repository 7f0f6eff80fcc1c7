#include "ff_task/atom_set.h"

#include <algorithm>

namespace refinery::pddl::ff_detail {

namespace {
// Bits per predicate (2 MiB) and for all predicates together (16 MiB): the tables are
// allocated and zeroed for every grounding, i.e. for every plan of a TAMP run.
constexpr std::uint64_t kMaxDenseBits = std::uint64_t{1} << 24;
constexpr std::uint64_t kDenseBudgetBits = std::uint64_t{1} << 27;
}  // namespace

AtomSet::AtomSet(std::size_t num_objects, const std::vector<std::size_t>& arities)
    : num_objects_(std::max<std::uint64_t>(1, num_objects)), bits_per_object_(1) {
  while ((std::uint64_t{1} << bits_per_object_) < num_objects_) ++bits_per_object_;
  tables_.resize(arities.size());
  std::uint64_t budget = kDenseBudgetBits;
  for (std::size_t p = 0; p < arities.size(); ++p) {
    Table& table = tables_[p];
    table.arity = arities[p];
    std::uint64_t atoms = 1;
    bool dense = true;
    for (std::size_t i = 0; i < table.arity && dense; ++i) {
      dense = atoms <= kMaxDenseBits / num_objects_;
      atoms *= num_objects_;
    }
    if (dense && atoms <= budget) {
      budget -= atoms;
      table.kind = Kind::Dense;
      table.bits.assign((atoms + 63) / 64, 0);
    } else {
      table.kind = table.arity * bits_per_object_ <= 64 ? Kind::Packed : Kind::Lists;
    }
  }
}

std::uint64_t AtomSet::index(const Table& table, const int* args) const {
  std::uint64_t at = 0;
  for (std::size_t i = 0; i < table.arity; ++i) {
    const auto arg = static_cast<std::uint64_t>(args[i]);
    at = table.kind == Kind::Dense ? at * num_objects_ + arg : (at << bits_per_object_) | arg;
  }
  return at;
}

bool AtomSet::insert(int pred, const int* args) {
  Table& table = tables_[static_cast<std::size_t>(pred)];
  switch (table.kind) {
    case Kind::Dense: {
      const std::uint64_t at = index(table, args);
      std::uint64_t& word = table.bits[at / 64];
      const std::uint64_t bit = std::uint64_t{1} << (at % 64);
      if ((word & bit) != 0) return false;
      word |= bit;
      return true;
    }
    case Kind::Packed: return table.packed.insert(index(table, args)).second;
    case Kind::Lists: return table.lists.insert(Key(args, args + table.arity)).second;
  }
  return false;
}

bool AtomSet::contains(int pred, const int* args) const {
  const Table& table = tables_[static_cast<std::size_t>(pred)];
  switch (table.kind) {
    case Kind::Dense: {
      const std::uint64_t at = index(table, args);
      return ((table.bits[at / 64] >> (at % 64)) & 1U) != 0;
    }
    case Kind::Packed: return table.packed.count(index(table, args)) != 0;
    case Kind::Lists: return table.lists.count(Key(args, args + table.arity)) != 0;
  }
  return false;
}

}  // namespace refinery::pddl::ff_detail
