#include "bt/flatbuffer.h"

namespace swarmbt::bt {
namespace {

std::size_t roundUp(std::size_t at, std::size_t n) { return (at + n - 1) / n * n; }

void writeLittleEndian(std::string& out, std::size_t at, std::uint64_t value, std::size_t bytes) {
  for (std::size_t i = 0; i < bytes; ++i) out[at + i] = static_cast<char>((value >> (8 * i)) & 0xff);
}

}  // namespace

void appendLittleEndian(std::string& out, std::uint64_t value, std::size_t bytes) {
  out.append(bytes, '\0');
  writeLittleEndian(out, out.size() - bytes, value, bytes);
}

FlatBufferWriter::Field FlatBufferWriter::scalar(std::uint32_t value, std::uint8_t size) {
  if (value == 0) return {};
  return {Field::Kind::Scalar, size, value};
}

FlatBufferWriter::Field FlatBufferWriter::offset() { return {Field::Kind::Offset, 4, 0}; }

FlatBufferWriter::FlatBufferWriter() { put(0, 4); }  // the root offset, filled by the first table

void FlatBufferWriter::alignTo(std::size_t n) { buffer_.resize(roundUp(buffer_.size(), n), '\0'); }

void FlatBufferWriter::put(std::uint32_t value, std::size_t bytes) { appendLittleEndian(buffer_, value, bytes); }

void FlatBufferWriter::pointHere(std::size_t slot) {
  writeLittleEndian(buffer_, slot, buffer_.size() - slot, 4);  // uoffset_t: from the slot, forward
}

std::vector<std::size_t> FlatBufferWriter::table(std::size_t slot, std::span<const Field> fields) {
  // The vtable lists the fields up to the last one present.
  std::size_t count = fields.size();
  while (count > 0 && fields[count - 1].kind == Field::Kind::Absent) --count;
  alignTo(2);
  const std::size_t vtable = buffer_.size();
  const std::size_t vtableBytes = 4 + 2 * count;
  const std::size_t start = roundUp(vtable + vtableBytes, 4);  // the table: its soffset first
  // Field positions: after the soffset, each at a multiple of its size.
  std::vector<std::size_t> at(fields.size(), 0);
  std::size_t end = start + 4;
  for (std::size_t i = 0; i < count; ++i) {
    if (fields[i].kind == Field::Kind::Absent) continue;
    end = roundUp(end, fields[i].size);
    at[i] = end;
    end += fields[i].size;
  }
  put(static_cast<std::uint32_t>(vtableBytes), 2);
  put(static_cast<std::uint32_t>(end - start), 2);
  for (std::size_t i = 0; i < count; ++i) put(at[i] == 0 ? 0 : static_cast<std::uint32_t>(at[i] - start), 2);
  alignTo(4);
  pointHere(slot);
  put(static_cast<std::uint32_t>(start - vtable), 4);  // soffset_t: the vtable is that far before
  std::vector<std::size_t> slots(fields.size(), 0);
  for (std::size_t i = 0; i < count; ++i) {
    if (fields[i].kind == Field::Kind::Absent) continue;
    buffer_.resize(at[i], '\0');
    put(fields[i].value, fields[i].size);
    if (fields[i].kind == Field::Kind::Offset) slots[i] = at[i];
  }
  return slots;
}

void FlatBufferWriter::string(std::size_t slot, std::string_view text) {
  alignTo(4);
  pointHere(slot);
  put(static_cast<std::uint32_t>(text.size()), 4);
  buffer_ += text;
  buffer_ += '\0';
}

void FlatBufferWriter::vector16(std::size_t slot, std::span<const std::uint16_t> values) {
  alignTo(4);
  pointHere(slot);
  put(static_cast<std::uint32_t>(values.size()), 4);
  for (std::uint16_t v : values) put(v, 2);
}

std::vector<std::size_t> FlatBufferWriter::vectorOfOffsets(std::size_t slot, std::size_t count) {
  alignTo(4);
  pointHere(slot);
  put(static_cast<std::uint32_t>(count), 4);
  std::vector<std::size_t> slots;
  for (std::size_t i = 0; i < count; ++i) {
    slots.push_back(buffer_.size());
    put(0, 4);
  }
  return slots;
}

std::string FlatBufferWriter::finish() {
  alignTo(4);
  return buffer_;
}

}  // namespace swarmbt::bt
