// Groot's own log formats, byte for byte (docs/tree-logs.md): the hand-written flatbuffer of
// Groot 1's .fbl (bt/flatbuffer.h, bt/groot1_log.h) and Groot 2's .btlog (bt/groot2_log.h),
// against bytes worked out by hand, and a small flatbuffer reader that parses what the
// writer wrote for the reference controller.
#include <gtest/gtest.h>

#include <cstring>

#include "bt/file_io.h"
#include "bt/flatbuffer.h"
#include "bt/groot1_log.h"
#include "bt/groot2_log.h"
#include "xml/tree_outline.h"

namespace swarmbt::bt {
namespace {

std::string bytes(std::initializer_list<int> list) {
  std::string out;
  for (int b : list) out += static_cast<char>(b);
  return out;
}
std::string le32(std::uint32_t v) { return bytes({int(v & 0xff), int((v >> 8) & 0xff), int((v >> 16) & 0xff), int(v >> 24)}); }
std::string hex(const std::string& s) {
  std::string out;
  char buf[4];
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned char>(s[i]));
    out += (i % 16 == 0 ? "\n" : " ") + std::string(buf);
  }
  return out;
}

// A table with a uint16 scalar (field 0), an absent field (1) and a string (2):
//   0: uoffset of the root table (16)
//   4: vtable: 10 bytes, table 12 bytes, field 0 at +4, field 1 absent, field 2 at +8; 2 bytes pad
//  16: soffset 12 (the vtable is 12 bytes before), 20: the uint16 7, 2 bytes pad, 24: uoffset 4
//  28: the string: length 2, "hi", NUL, 1 byte of padding to 4.
TEST(FlatBuffer, SmallTableByHand) {
  FlatBufferWriter fb;
  const FlatBufferWriter::Field fields[] = {FlatBufferWriter::scalar(7, 2), FlatBufferWriter::scalar(0, 1),
                                            FlatBufferWriter::offset()};
  const auto slots = fb.table(FlatBufferWriter::rootSlot(), fields);
  EXPECT_EQ(slots[0], 0u);
  EXPECT_EQ(slots[2], 24u);
  fb.string(slots[2], "hi");
  const std::string expected = bytes({16, 0, 0, 0,                          // root offset
                                      10, 0, 12, 0, 4, 0, 0, 0, 8, 0, 0, 0,  // vtable, pad
                                      12, 0, 0, 0, 7, 0, 0, 0, 4, 0, 0, 0,   // table
                                      2, 0, 0, 0, 'h', 'i', 0, 0});          // string, pad
  EXPECT_EQ(fb.finish(), expected) << hex(fb.finish());
}

// One node, <AlwaysSuccess/>, worked out by hand (offsets in the flatbuffer, after the size):
//    0  root uoffset 16
//    4  BehaviorTree vtable: 10 bytes, table 16, root_uid +4, nodes +8, node_models +12; pad
//   16  table: soffset 12, root_uid 1 (+2 pad), nodes -> 32, node_models -> 128
//   32  nodes: count 1, [0] -> 56
//   40  TreeNode vtable: 16 bytes, table 24, uid +4, children +8, status absent (IDLE),
//       instance_name +12, registration_name +16, port_remaps +20
//   56  table: soffset 16, uid 1 (+2 pad), children -> 80, instance_name -> 84,
//       registration_name -> 104, port_remaps -> 124
//   80  children: count 0;  84 "AlwaysSuccess" (13, NUL, 2 pad);  104 the same;  124 count 0
//  128  node_models: count 1, [0] -> 148
//  136  NodeModel vtable: 10 bytes, table 16, registration_name +4, type +8, ports +12; pad
//  148  table: soffset 12, registration_name -> 164, type 1 (ACTION, +3 pad), ports -> 184
//  164  "AlwaysSuccess";  184 ports: count 0;  188 the end.
TEST(Groot1Log, OneNodeByHand) {
  TreeOutline outline;
  outline.main_tree = "MainTree";
  outline.nodes.push_back({1, "AlwaysSuccess", "AlwaysSuccess", OutlineKind::Action, {}, {}, "", 0});
  outline.models.push_back({"AlwaysSuccess", OutlineKind::Action, {}});
  const std::string name = "AlwaysSuccess";
  const std::string str = le32(13) + name + bytes({0, 0, 0});
  std::string fb;
  fb += le32(16);
  fb += bytes({10, 0, 16, 0, 4, 0, 8, 0, 12, 0, 0, 0});
  fb += le32(12) + bytes({1, 0, 0, 0}) + le32(32 - 24) + le32(128 - 28);
  fb += le32(1) + le32(56 - 36);
  fb += bytes({16, 0, 24, 0, 4, 0, 8, 0, 0, 0, 12, 0, 16, 0, 20, 0});
  fb += le32(16) + bytes({1, 0, 0, 0}) + le32(80 - 64) + le32(84 - 68) + le32(104 - 72) + le32(124 - 76);
  fb += le32(0) + str + str + le32(0);
  fb += le32(1) + le32(148 - 132);
  fb += bytes({10, 0, 16, 0, 4, 0, 8, 0, 12, 0, 0, 0});
  fb += le32(12) + le32(164 - 152) + bytes({1, 0, 0, 0}) + le32(184 - 160);
  fb += str + le32(0);
  ASSERT_EQ(fb.size(), 188u);
  const std::string header = groot1LogHeader(outline);
  EXPECT_EQ(header, le32(188) + fb) << hex(header);
}

// A transition at 10.1 s: uint32 10 s, uint32 100,000 us, uid 5, RUNNING (1) -> SUCCESS (2).
TEST(Groot1Log, TransitionByHand) {
  std::string out;
  appendGroot1Transition(out, 10'100'000, {5, NodeState::Running, NodeState::Success});
  EXPECT_EQ(out, bytes({10, 0, 0, 0, 0xa0, 0x86, 0x01, 0, 5, 0, 1, 2}));
  EXPECT_EQ(out.size(), kGroot1TransitionBytes);
}

// "BTCPP4-FileLogger2", protocol 1, the XML's size and text, the start time (0), then a
// transition at 10.1 s: 10,100,000 = 0x9a1d20 in 6 bytes, uid 5, SUCCESS (2).
TEST(Groot2Log, HeaderAndTransitionByHand) {
  std::string out = groot2LogHeader("<root/>");
  appendGroot2Transition(out, 10'100'000, {5, NodeState::Running, NodeState::Success});
  const std::string expected = std::string("BTCPP4-FileLogger2") + bytes({1, 7, 0, 0, 0}) + "<root/>" +
                               bytes({0, 0, 0, 0, 0, 0, 0, 0}) + bytes({0x20, 0x1d, 0x9a, 0, 0, 0, 5, 0, 2});
  EXPECT_EQ(out, expected) << hex(out);
}

/// Reads a flatbuffer as its format says (flatbuffers.dev, "FlatBuffers internals"), checking
/// what flatbuffers' Verifier checks: bounds, alignment, forward offsets, NUL-ended strings.
class Reader {
 public:
  explicit Reader(std::string buffer) : b_(std::move(buffer)) {}
  struct Table {
    std::size_t at;
  };
  Table root() const { return {follow(0)}; }
  std::size_t field(Table t, int i) const {
    const std::size_t vtable = t.at - static_cast<std::int32_t>(u32(t.at));
    aligned(vtable, 2);
    const std::size_t vsize = u16(vtable);
    if (4 + 2 * static_cast<std::size_t>(i) >= vsize) return 0;
    const std::size_t off = u16(vtable + 4 + 2 * static_cast<std::size_t>(i));
    EXPECT_LT(off, u16(vtable + 2)) << "a field inside its table";
    return off == 0 ? 0 : t.at + off;
  }
  std::uint32_t scalar(Table t, int i, int size) const {
    const std::size_t f = field(t, i);
    if (f == 0) return 0;
    aligned(f, static_cast<std::size_t>(size));
    return size == 1 ? static_cast<unsigned char>(b_.at(f)) : size == 2 ? u16(f) : u32(f);
  }
  Table table(Table t, int i) const { return {target(field(t, i))}; }
  std::string string(Table t, int i) const {
    const std::size_t s = target(field(t, i));
    const std::size_t n = u32(s);
    EXPECT_EQ(b_.at(s + 4 + n), '\0');
    return b_.substr(s + 4, n);
  }
  std::vector<std::uint16_t> vector16(Table t, int i) const {
    const std::size_t v = target(field(t, i));
    std::vector<std::uint16_t> out;
    for (std::size_t k = 0; k < u32(v); ++k) out.push_back(u16(v + 4 + 2 * k));
    return out;
  }
  std::vector<Table> tables(Table t, int i) const {
    const std::size_t v = target(field(t, i));
    std::vector<Table> out;
    for (std::size_t k = 0; k < u32(v); ++k) out.push_back({target(v + 4 + 4 * k)});
    return out;
  }

 private:
  /// Where the offset field at `slot` points (0: the field is absent, which no reader here expects).
  std::size_t target(std::size_t slot) const {
    EXPECT_NE(slot, 0u) << "an absent offset field";
    return follow(slot);
  }
  std::size_t follow(std::size_t slot) const {
    aligned(slot, 4);
    const std::uint32_t o = u32(slot);
    EXPECT_GT(o, 0u) << "offsets point forward";
    aligned(slot + o, 4);
    return slot + o;
  }
  void aligned(std::size_t at, std::size_t n) const { EXPECT_EQ(at % n, 0u) << "aligned to " << n << " at " << at; }
  std::uint32_t u16(std::size_t at) const {
    return static_cast<unsigned char>(b_.at(at)) | static_cast<unsigned char>(b_.at(at + 1)) << 8;
  }
  std::uint32_t u32(std::size_t at) const { return u16(at) | u16(at + 2) << 16; }
  std::string b_;
};

// The reference controller's outline, in both views, read back field by field.
TEST(Groot1Log, ReaderGetsTheOutlineBack) {
  const auto library = xml::BehaviourLibrary::shipped();
  const auto text = readTextFile(std::string(SWARMBT_SOURCE_DIR) + "/examples/controllers/transport.xml");
  ASSERT_TRUE(text);
  Diagnostics d;
  const auto doc = xml::readTreeText(*text, "transport.xml", library, d);
  ASSERT_TRUE(doc);
  for (auto view : {xml::BehaviourView::Leaf, xml::BehaviourView::Subtree}) {
    const auto outline = xml::outlineTree(*doc, library, view, xml::OutlineNames::Groot1, d);
    ASSERT_TRUE(outline) << formatAll(d);
    const std::string file = groot1LogHeader(*outline);
    ASSERT_GE(file.size(), 4u);
    const std::uint32_t size = static_cast<unsigned char>(file[0]) | static_cast<unsigned char>(file[1]) << 8 |
                               static_cast<unsigned char>(file[2]) << 16 | static_cast<unsigned char>(file[3]) << 24;
    ASSERT_EQ(size + 4, file.size());
    EXPECT_EQ(size % 4, 0u);
    const Reader r(file.substr(4));
    const auto tree = r.root();
    EXPECT_EQ(r.scalar(tree, 0, 2), 1u);  // root_uid
    const auto nodes = r.tables(tree, 1);
    ASSERT_EQ(nodes.size(), outline->nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const OutlineNode& n = outline->nodes[i];
      EXPECT_EQ(r.scalar(nodes[i], 0, 2), n.uid);
      EXPECT_EQ(r.vector16(nodes[i], 1), n.children);
      EXPECT_EQ(r.scalar(nodes[i], 2, 1), 0u);  // IDLE
      EXPECT_EQ(r.string(nodes[i], 3), n.name);
      EXPECT_EQ(r.string(nodes[i], 4), n.id);
      const auto ports = r.tables(nodes[i], 5);
      ASSERT_EQ(ports.size(), n.ports.size());
      std::size_t k = 0;
      for (bool output : {false, true})  // inputs first, as BehaviorTree.CPP writes them
        for (const OutlinePort& p : n.ports)
          if (p.output == output) {
            EXPECT_EQ(r.string(ports[k], 0), p.name);
            EXPECT_EQ(r.string(ports[k], 1), p.value);
            ++k;
          }
    }
    const auto models = r.tables(tree, 2);
    ASSERT_EQ(models.size(), outline->models.size());
    for (std::size_t i = 0; i < models.size(); ++i) {
      const OutlineModel& m = outline->models[i];
      EXPECT_EQ(r.string(models[i], 0), m.id);
      EXPECT_EQ(r.scalar(models[i], 1, 1), static_cast<std::uint32_t>(m.kind));
      const auto ports = r.tables(models[i], 2);
      ASSERT_EQ(ports.size(), m.ports.size());
      for (std::size_t k = 0; k < ports.size(); ++k) {
        EXPECT_EQ(r.string(ports[k], 0), m.ports[k].name);
        EXPECT_EQ(r.scalar(ports[k], 1, 1), m.ports[k].output ? 1u : 0u);
        EXPECT_EQ(r.string(ports[k], 2), m.ports[k].type);
        EXPECT_EQ(r.string(ports[k], 3), m.ports[k].description);
      }
    }
  }
}

}  // namespace
}  // namespace swarmbt::bt
