#include "xml/controller.h"

#include "xml/builder.h"

namespace swarmbt::xml {

namespace {

constexpr const char* kExplorationTree = R"(<BehaviorTree ID="MainTree"><Exploration/></BehaviorTree>)";

std::shared_ptr<const BehaviourLibrary> shippedIfNull(std::shared_ptr<const BehaviourLibrary> library) {
  return library ? std::move(library) : std::make_shared<const BehaviourLibrary>(BehaviourLibrary::shipped());
}

}  // namespace

std::shared_ptr<const BehaviourLibrary> loadLibrary(const std::vector<std::string>& extraFiles, bt::Diagnostics& out) {
  BehaviourLibrary library = BehaviourLibrary::shipped();
  const std::size_t before = out.size();
  for (const std::string& file : extraFiles) library.loadFile(file, out);
  if (out.size() > before) return nullptr;
  return std::make_shared<const BehaviourLibrary>(std::move(library));
}

std::optional<Controller> Controller::checked(std::optional<TreeDocument> document,
                                              std::shared_ptr<const BehaviourLibrary> library, bt::Diagnostics& out) {
  if (!document) return std::nullopt;
  // Reading checks with the builder's own rules; building once more makes build() safe to
  // promise a tree.
  const std::size_t before = out.size();
  if (!buildTree(*document, *library, 1, out) || out.size() > before) return std::nullopt;
  return Controller(std::make_shared<const TreeDocument>(std::move(*document)), std::move(library));
}

std::optional<Controller> Controller::readFile(const std::string& path, bt::Diagnostics& out,
                                               std::shared_ptr<const BehaviourLibrary> library) {
  library = shippedIfNull(std::move(library));
  return checked(readTreeFile(path, *library, out), library, out);
}

std::optional<Controller> Controller::readText(std::string_view text, const std::string& file, bt::Diagnostics& out,
                                               std::shared_ptr<const BehaviourLibrary> library) {
  library = shippedIfNull(std::move(library));
  return checked(readTreeText(text, file, *library, out), library, out);
}

std::optional<Controller> Controller::exploration(bt::Diagnostics& out, std::shared_ptr<const BehaviourLibrary> library) {
  return readText(kExplorationTree, "<exploration>", out, std::move(library));
}

std::unique_ptr<bt::Tree> Controller::build(std::uint64_t seed) const {
  bt::Diagnostics ignored;  // checked() built it once without problems; building only reads
  return buildTree(*document_, *library_, seed, ignored);
}

TreeFactory Controller::factory() const {
  return [self = *this](std::size_t, std::uint64_t seed) { return self.build(seed); };
}

TreeFactory elementFactory(const tinyxml2::XMLElement& body, std::shared_ptr<const BehaviourLibrary> library,
                               std::string file) {
  return [&body, library = std::move(library), file = std::move(file)](std::size_t, std::uint64_t seed) {
    bt::Diagnostics ignored;  // the caller checked the element
    return buildTree(body, *library, seed, ignored, file);
  };
}

}  // namespace swarmbt::xml
