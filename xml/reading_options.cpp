#include "xml/reading_options.h"

namespace swarmbt::xml {

namespace {
ReadingOptions& current() {
  static ReadingOptions options;
  return options;
}
}  // namespace

const ReadingOptions& readingOptions() { return current(); }

void setReadingOptions(const ReadingOptions& options) { current() = options; }

}  // namespace swarmbt::xml
