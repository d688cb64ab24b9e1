#pragma once
/// Structure-of-arrays particle storage with one registry of fields.
///
///   store ──┬── "id"        uint32  (stable: survives every reordering)
///           ├── "position"  Vec3    ┐
///           ├── "velocity"  Vec3    │ one contiguous std::vector per field,
///           ├── "density"   Real    │ all of length size()
///           └── ...                 ┘
///
/// Every per-particle array, scratch included, is registered here, so that
/// applyPermutation() reorders all of them with one permutation (the z-order
/// sort relies on this) and resize() keeps them the same length. A field is
/// addressed by a typed handle returned at registration; looking up by name is
/// for output and tests.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "sph/Real.hpp"

namespace sph {

/// Typed handle of a field registered in a ParticleStore.
template <class T>
struct FieldId {
  std::size_t index = 0;
};

class ParticleStore {
 public:
  /// Type-erased view of one registered field.
  class FieldBase {
   public:
    explicit FieldBase(std::string name) : m_name(std::move(name)) {}
    virtual ~FieldBase() = default;
    const std::string& name() const { return m_name; }
    virtual const std::type_info& valueType() const = 0;
    virtual void resize(std::size_t n) = 0;
    /// Reorders so that new element k is old element newToOld[k].
    virtual void permute(std::span<const std::uint32_t> newToOld) = 0;
    /// Bytes per value (sizeof(T)).
    virtual std::size_t valueSize() const = 0;
    /// The values' bytes, as stored (for checkpoints: bit-exact).
    virtual std::vector<std::byte> bytes() const = 0;
    /// Overwrites the values with `bytes` (as bytes() gave them); throws
    /// std::invalid_argument unless it holds exactly the current count.
    virtual void assignBytes(std::span<const std::byte> bytes) = 0;
    /// Appends the bytes of the values at `indices`, in that order, to `out`
    /// (halo exchange and migration between processes).
    virtual void pack(std::span<const std::uint32_t> indices, std::vector<std::byte>& out) const = 0;
    /// Overwrites the values from index `first` on with `bytes` (as pack()
    /// gave them); returns the bytes read.
    virtual std::size_t unpack(std::size_t first, std::span<const std::byte> bytes) = 0;

   private:
    std::string m_name;
  };

  template <class T>
  class Field final : public FieldBase {
   public:
    Field(std::string name, T initial) : FieldBase(std::move(name)), m_initial(initial) {}
    const std::type_info& valueType() const override { return typeid(T); }
    void resize(std::size_t n) override { m_values.resize(n, m_initial); }
    void permute(std::span<const std::uint32_t> newToOld) override {
      m_scratch.resize(m_values.size());
      for (std::size_t k = 0; k < newToOld.size(); ++k) m_scratch[k] = m_values[newToOld[k]];
      m_values.swap(m_scratch);
    }
    std::size_t valueSize() const override { return sizeof(T); }
    std::vector<std::byte> bytes() const override {
      std::vector<std::byte> out(m_values.size() * sizeof(T));
      if (!out.empty()) std::memcpy(out.data(), static_cast<const void*>(m_values.data()), out.size());
      return out;
    }
    void assignBytes(std::span<const std::byte> bytes) override {
      if (bytes.size() != m_values.size() * sizeof(T))
        throw std::invalid_argument("particle field '" + name() + "': wrong number of bytes");
      if (!bytes.empty()) std::memcpy(static_cast<void*>(m_values.data()), bytes.data(), bytes.size());
    }
    void pack(std::span<const std::uint32_t> indices, std::vector<std::byte>& out) const override {
      const std::size_t start = out.size();
      out.resize(start + indices.size() * sizeof(T));
      std::byte* to = out.data() + start;
      for (const std::uint32_t i : indices) {
        std::memcpy(to, static_cast<const void*>(&m_values[i]), sizeof(T));
        to += sizeof(T);
      }
    }
    std::size_t unpack(std::size_t first, std::span<const std::byte> bytes) override {
      const std::size_t count = bytes.size() / sizeof(T);
      if (first + count > m_values.size())
        throw std::invalid_argument("particle field '" + name() + "': unpacking past the end");
      if (count > 0) std::memcpy(static_cast<void*>(m_values.data() + first), bytes.data(), count * sizeof(T));
      return count * sizeof(T);
    }
    std::vector<T>& values() { return m_values; }
    const std::vector<T>& values() const { return m_values; }

   private:
    T m_initial;
    std::vector<T> m_values;
    std::vector<T> m_scratch;
  };

  ParticleStore();
  ParticleStore(const ParticleStore&) = delete;
  ParticleStore& operator=(const ParticleStore&) = delete;
  ParticleStore(ParticleStore&&) = default;
  ParticleStore& operator=(ParticleStore&&) = default;

  /// Registers a field; new and existing particles get `initial`.
  /// Throws std::invalid_argument if the name is taken.
  template <class T>
  FieldId<T> addField(const std::string& name, T initial = T{}) {
    if (findIndex(name)) throw std::invalid_argument("particle field '" + name + "' registered twice");
    auto field = std::make_unique<Field<T>>(name, initial);
    field->resize(m_size);
    m_fields.push_back(std::move(field));
    return FieldId<T>{m_fields.size() - 1};
  }

  template <class T>
  std::span<T> get(FieldId<T> id) {
    return std::span<T>(typed<T>(id.index).values());
  }
  template <class T>
  std::span<const T> get(FieldId<T> id) const {
    return std::span<const T>(typed<T>(id.index).values());
  }

  /// Handle of the field `name` if it exists with value type T.
  template <class T>
  std::optional<FieldId<T>> find(const std::string& name) const {
    const auto index = findIndex(name);
    if (!index || m_fields[*index]->valueType() != typeid(T)) return std::nullopt;
    return FieldId<T>{*index};
  }

  std::size_t size() const { return m_size; }
  const std::vector<std::unique_ptr<FieldBase>>& fields() const { return m_fields; }

  /// Appends `count` particles (all fields at their initial values, fresh ids);
  /// returns the index of the first new particle.
  std::size_t append(std::size_t count);

  /// Shortens or lengthens every field to `count` particles, new ones at
  /// their initial values with id 0 and no new ids drawn: room for ghost or
  /// arriving particles whose fields, ids included, are then unpacked
  /// (parallel/Decomposition.hpp).
  void resize(std::size_t count);

  /// Keeps the particles for which keep[i] is true, in order.
  void compact(std::span<const bool> keep);

  /// Reorders every registered field: new particle k is old particle newToOld[k].
  /// newToOld must be a permutation of [0, size()).
  void applyPermutation(std::span<const std::uint32_t> newToOld);

  /// The stable particle ids (registered as field "id").
  std::span<const std::uint32_t> ids() const { return get(m_idField); }
  /// The id the next appended particle gets.
  std::uint32_t nextId() const { return m_nextId; }

  /// Restoring a checkpoint: resizes every field to `count` particles (the
  /// caller then overwrites every field, ids included, with assignBytes) and
  /// sets the next id.
  void resizeForRestore(std::size_t count, std::uint32_t nextId);

 private:
  template <class T>
  Field<T>& typed(std::size_t index) const {
    auto* field = dynamic_cast<Field<T>*>(m_fields.at(index).get());
    if (!field) throw std::logic_error("particle field '" + m_fields[index]->name() + "' has another type");
    return *field;
  }
  std::optional<std::size_t> findIndex(const std::string& name) const;

  std::vector<std::unique_ptr<FieldBase>> m_fields;
  std::size_t m_size = 0;
  std::uint32_t m_nextId = 0;
  FieldId<std::uint32_t> m_idField;
};

}  // namespace sph
