#include "app/cli_messages.h"

#include <algorithm>
#include <string_view>

#include "bt/limits.h"

namespace swarmbt::app {

CLI::Validator quotingValue(CLI::Validator check) {
  const std::string description = check.get_description();
  return CLI::Validator(
      [check](std::string& text) -> std::string {
        std::string value = text;
        std::string why;
        try {
          why = check(value);
        } catch (const CLI::ValidationError&) {
          throw CLI::ValidationError(bt::quoted(text));  // CLI11 puts the option's name before it
        }
        if (why.empty()) {
          text = value;
        } else if (const auto at = why.find(text); at != std::string::npos) {
          why.replace(at, text.size(), bt::quoted(text));
        }
        return why;
      },
      description);
}

std::string usageErrorMessage(const CLI::App* app, const CLI::Error& e) {
  std::string message = CLI::FailureMessage::simple(app, e);  // e.what(), then "Run with --help ..."
  if (!dynamic_cast<const CLI::ExtrasError*>(&e)) return message;
  // "The following arguments were not expected: A B ...": arguments of the command line, or
  // pieces of them ("-i=X" leaves "-=X"), joined by spaces.
  const std::string what = e.what();
  const std::size_t list = what.find(": ");
  if (list == std::string::npos) return message;
  std::string shown = what.substr(0, list + 2);
  for (std::size_t at = list + 2; at <= what.size();) {
    const std::size_t end = std::min(what.find(' ', at), what.size());
    shown += bt::quoted(std::string_view(what).substr(at, end - at)) + (end < what.size() ? " " : "");
    at = end + 1;
  }
  return message.replace(0, what.size(), shown);
}

}  // namespace swarmbt::app
