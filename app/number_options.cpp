#include "app/number_options.h"

#include <charconv>
#include <cmath>

#include "bt/limits.h"
#include "bt/number_reader.h"

namespace swarmbt::app {

CLI::Validator integerIn(std::int64_t min, std::int64_t max) {
  const std::string range = std::to_string(min) + ".." + std::to_string(max);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const auto v = bt::readInteger(text, min, max);
        if (!v) return "must be an integer in " + range + ", got \"" + bt::quoted(text) + "\"";
        text = std::to_string(*v);
        return {};
      },
      "INT in " + range);
}

CLI::Validator unsignedInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto v = bt::readUnsigned(text);
        if (!v) return "must be an integer in 0..18446744073709551615, got \"" + bt::quoted(text) + "\"";
        text = std::to_string(*v);
        return {};
      },
      "UINT64");
}

CLI::Validator realNumber() { return realNumberIn(-HUGE_VAL, HUGE_VAL, ""); }

CLI::Validator realNumberIn(double min, double max, const std::string& range) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const auto v = bt::readReal(text);
        if (!v) return "must be a finite number" + (range.empty() ? "" : " within " + range) + ", got \"" + bt::quoted(text) + "\"";
        if (*v < min || *v > max) return "must be within " + range + ", got \"" + bt::quoted(text) + "\"";
        char buf[64];
        const auto res = std::to_chars(buf, buf + sizeof buf, *v);  // shortest exact form: the same double
        text.assign(buf, res.ptr);
        return {};
      },
      "NUMBER");
}

}  // namespace swarmbt::app
