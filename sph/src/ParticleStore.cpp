#include "sph/ParticleStore.hpp"

#include <numeric>

namespace sph {

ParticleStore::ParticleStore() { m_idField = addField<std::uint32_t>("id", 0u); }

std::optional<std::size_t> ParticleStore::findIndex(const std::string& name) const {
  for (std::size_t k = 0; k < m_fields.size(); ++k)
    if (m_fields[k]->name() == name) return k;
  return std::nullopt;
}

std::size_t ParticleStore::append(std::size_t count) {
  const std::size_t first = m_size;
  m_size += count;
  for (auto& field : m_fields) field->resize(m_size);
  auto ids = get(m_idField);
  for (std::size_t i = first; i < m_size; ++i) ids[i] = m_nextId++;
  return first;
}

void ParticleStore::resizeForRestore(std::size_t count, std::uint32_t nextId) {
  m_size = count;
  for (auto& field : m_fields) field->resize(m_size);
  m_nextId = nextId;
}

void ParticleStore::resize(std::size_t count) {
  m_size = count;
  for (auto& field : m_fields) field->resize(m_size);
}

void ParticleStore::compact(std::span<const bool> keep) {
  if (keep.size() != m_size) throw std::invalid_argument("ParticleStore::compact: mask size differs from store size");
  std::vector<std::uint32_t> kept;
  kept.reserve(m_size);
  for (std::size_t i = 0; i < m_size; ++i)
    if (keep[i]) kept.push_back(static_cast<std::uint32_t>(i));
  for (auto& field : m_fields) {
    field->permute(kept);
    field->resize(kept.size());
  }
  m_size = kept.size();
}

void ParticleStore::applyPermutation(std::span<const std::uint32_t> newToOld) {
  if (newToOld.size() != m_size) throw std::invalid_argument("ParticleStore::applyPermutation: wrong length");
  std::vector<bool> seen(m_size, false);
  for (const auto old : newToOld) {
    if (old >= m_size || seen[old]) throw std::invalid_argument("ParticleStore::applyPermutation: not a permutation");
    seen[old] = true;
  }
  for (auto& field : m_fields) field->permute(newToOld);
}

}  // namespace sph
