#include "bt/groot1_log.h"

#include <vector>

#include "bt/flatbuffer.h"

namespace swarmbt::bt {
namespace {

using Field = FlatBufferWriter::Field;

// The field order of each table in BT_logger.fbs.
void writePortConfig(FlatBufferWriter& fb, std::size_t slot, const OutlinePort& port) {
  const Field fields[] = {FlatBufferWriter::offset(), FlatBufferWriter::offset()};  // port_name, remap
  const auto slots = fb.table(slot, fields);
  fb.string(slots[0], port.name);
  fb.string(slots[1], port.value);
}

void writeTreeNode(FlatBufferWriter& fb, std::size_t slot, const OutlineNode& node) {
  const Field fields[] = {FlatBufferWriter::scalar(node.uid, 2),  // uid
                          FlatBufferWriter::offset(),             // children_uid
                          FlatBufferWriter::scalar(0, 1),         // status: IDLE, the default
                          FlatBufferWriter::offset(),             // instance_name
                          FlatBufferWriter::offset(),             // registration_name
                          FlatBufferWriter::offset()};            // port_remaps
  const auto slots = fb.table(slot, fields);
  fb.vector16(slots[1], node.children);
  fb.string(slots[3], node.name);
  fb.string(slots[4], node.id);
  // BehaviorTree.CPP lists the input ports, then the output ports.
  std::vector<const OutlinePort*> ports;
  for (const OutlinePort& p : node.ports)
    if (!p.output) ports.push_back(&p);
  for (const OutlinePort& p : node.ports)
    if (p.output) ports.push_back(&p);
  const auto portSlots = fb.vectorOfOffsets(slots[5], ports.size());
  for (std::size_t i = 0; i < ports.size(); ++i) writePortConfig(fb, portSlots[i], *ports[i]);
}

void writePortModel(FlatBufferWriter& fb, std::size_t slot, const OutlinePortModel& port) {
  const Field fields[] = {FlatBufferWriter::offset(),                      // port_name
                          FlatBufferWriter::scalar(port.output ? 1 : 0, 1),  // direction: INPUT 0, OUTPUT 1
                          FlatBufferWriter::offset(),                      // type_info
                          FlatBufferWriter::offset()};                     // description
  const auto slots = fb.table(slot, fields);
  fb.string(slots[0], port.name);
  fb.string(slots[2], port.type);
  fb.string(slots[3], port.description);
}

void writeNodeModel(FlatBufferWriter& fb, std::size_t slot, const OutlineModel& model) {
  const Field fields[] = {FlatBufferWriter::offset(),                                     // registration_name
                          FlatBufferWriter::scalar(static_cast<std::uint32_t>(model.kind), 1),  // type
                          FlatBufferWriter::offset()};                                    // ports
  const auto slots = fb.table(slot, fields);
  fb.string(slots[0], model.id);
  const auto portSlots = fb.vectorOfOffsets(slots[2], model.ports.size());
  for (std::size_t i = 0; i < model.ports.size(); ++i) writePortModel(fb, portSlots[i], model.ports[i]);
}

}  // namespace

std::string groot1LogHeader(const TreeOutline& outline) {
  FlatBufferWriter fb;
  const std::uint16_t root = outline.nodes.empty() ? 0 : outline.nodes.front().uid;
  const Field fields[] = {FlatBufferWriter::scalar(root, 2), FlatBufferWriter::offset(),  // root_uid, nodes,
                          FlatBufferWriter::offset()};                                   // node_models
  const auto slots = fb.table(FlatBufferWriter::rootSlot(), fields);
  const auto nodeSlots = fb.vectorOfOffsets(slots[1], outline.nodes.size());
  for (std::size_t i = 0; i < outline.nodes.size(); ++i) writeTreeNode(fb, nodeSlots[i], outline.nodes[i]);
  const auto modelSlots = fb.vectorOfOffsets(slots[2], outline.models.size());
  for (std::size_t i = 0; i < outline.models.size(); ++i) writeNodeModel(fb, modelSlots[i], outline.models[i]);
  const std::string buffer = fb.finish();
  std::string out;
  appendLittleEndian(out, buffer.size(), 4);
  return out + buffer;
}

void appendGroot1Transition(std::string& out, std::uint64_t time_us, const Transition& t) {
  appendLittleEndian(out, time_us / 1000000, 4);
  appendLittleEndian(out, time_us % 1000000, 4);
  appendLittleEndian(out, t.uid, 2);
  appendLittleEndian(out, static_cast<std::uint8_t>(t.from), 1);
  appendLittleEndian(out, static_cast<std::uint8_t>(t.to), 1);
}

}  // namespace swarmbt::bt
