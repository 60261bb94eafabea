#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbt::bt {

/// A small FlatBuffers writer (the binary format of flatbuffers.dev, "FlatBuffers internals"),
/// enough for Groot 1's log (bt/groot1_log.h) without the flatbuffers library: tables of
/// scalars and offsets, strings, vectors of uint16 and vectors of tables.
///
/// It lays the buffer out front to back: the root offset, then every object before the objects
/// it refers to, so that each offset points forward (offsets are unsigned), and each table's
/// vtable right before it. Every value sits at a multiple of its size from the buffer's start,
/// as flatbuffers' Verifier checks. A scalar equal to its default (0) is left out of its table,
/// as flatbuffers' own builder does; readers give the default. Little-endian throughout.
///
/// Use: table(rootSlot(), ...) first, then fill each offset slot it returned (with a string,
/// a vector or another table), depth first.
class FlatBufferWriter {
 public:
  /// A field of a table; a table's fields are given in schema order (field i, vtable slot i).
  struct Field {
    enum class Kind { Absent, Scalar, Offset };
    Kind kind = Kind::Absent;
    std::uint8_t size = 0;    ///< bytes of a scalar: 1, 2 or 4
    std::uint32_t value = 0;  ///< the scalar's value
  };
  /// A scalar field (absent when 0, the default of every field Groot 1's schema has).
  static Field scalar(std::uint32_t value, std::uint8_t size);
  /// A field that refers to a string, vector or table written later.
  static Field offset();

  FlatBufferWriter();
  /// The slot of the root offset, at the buffer's start.
  static constexpr std::size_t rootSlot() { return 0; }

  /// Writes a table and points `slot` at it. Returns, per field, the slot of an offset field (to
  /// be filled next), or 0 for the others.
  std::vector<std::size_t> table(std::size_t slot, std::span<const Field> fields);
  void string(std::size_t slot, std::string_view text);
  void vector16(std::size_t slot, std::span<const std::uint16_t> values);
  /// A vector of `count` offsets; returns their slots (to be filled with tables).
  std::vector<std::size_t> vectorOfOffsets(std::size_t slot, std::size_t count);

  /// The buffer so far, padded with zeros to a multiple of 4 bytes.
  std::string finish();

 private:
  void alignTo(std::size_t n);
  void put(std::uint32_t value, std::size_t bytes);
  void pointHere(std::size_t slot);  // the offset at `slot` refers to the end of the buffer

  std::string buffer_;
};

/// `value` as `bytes` little-endian bytes appended to `out`.
void appendLittleEndian(std::string& out, std::uint64_t value, std::size_t bytes);

}  // namespace swarmbt::bt
