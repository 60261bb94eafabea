#include "bt/groot2_log.h"

#include "bt/flatbuffer.h"

namespace swarmbt::bt {

std::string groot2LogHeader(std::string_view xml, std::uint64_t start_us) {
  std::string out(kGroot2Magic);
  out += '\x01';  // the protocol version of FileLogger2
  appendLittleEndian(out, xml.size(), 4);
  out += xml;
  appendLittleEndian(out, start_us, 8);
  return out;
}

void appendGroot2Transition(std::string& out, std::uint64_t time_us, const Transition& t) {
  appendLittleEndian(out, time_us, 6);
  appendLittleEndian(out, t.uid, 2);
  appendLittleEndian(out, static_cast<std::uint8_t>(t.to), 1);
}

}  // namespace swarmbt::bt
