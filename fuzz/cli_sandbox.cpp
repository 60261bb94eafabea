#include "fuzz/cli_sandbox.h"

#include <sys/stat.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fuzz/cli_arguments.h"

namespace swarmbt::fuzz {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

/// `name` at most `most` (written as `text`) on `e`, also when it is not given; a value that
/// is not a number stays, as the fixture has it.
void atMost(XMLElement* e, const char* name, double most, const char* text) {
  if (!e) return;
  double v = 0;
  const auto read = e->QueryDoubleAttribute(name, &v);
  if (read == tinyxml2::XML_NO_ATTRIBUTE || (read == tinyxml2::XML_SUCCESS && v > most)) e->SetAttribute(name, text);
}

XMLElement* child(tinyxml2::XMLDocument& doc, XMLElement* parent, const char* name) {
  if (XMLElement* e = parent->FirstChildElement(name)) return e;
  return parent->InsertFirstChild(doc.NewElement(name))->ToElement();
}

/// A scenario or a GP configuration cut short: 0.6 s of simulated time (6 steps), at most 4
/// individuals, 1 generation and 2 validation seeds, one thread. Any other text as it is.
std::string cutShort(const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return text;
  XMLElement* root = doc.RootElement();
  const std::string name = root->Name();
  if (name == "Scenario") {
    XMLElement* times = child(doc, root, "Times");
    atMost(times, "explore", 0.1, "0.1");
    atMost(times, "control", 0.5, "0.5");
  } else if (name == "evolution") {
    XMLElement* run = child(doc, root, "run");
    atMost(run, "generations", 1, "1");
    atMost(run, "population", 4, "4");
    atMost(run, "evals", 2, "2");
    run->SetAttribute("threads", "1");
    XMLElement* scenario = child(doc, root, "scenario");
    atMost(scenario, "t_sim", 0.5, "0.5");
    atMost(scenario, "t_explore", 0.1, "0.1");
    atMost(root->FirstChildElement("validation"), "seeds", 2, "2");
    atMost(root->FirstChildElement("final_validation"), "seeds", 2, "2");
  } else {
    return text;
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

std::string readSource(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error("cli sandbox: cannot read " + path.string());
  return text.str();
}

}  // namespace

CliSandbox::CliSandbox() {
  std::string name = (fs::temp_directory_path() / "swarmbt-cli-XXXXXX").string();
  if (!::mkdtemp(name.data()))
    throw std::runtime_error("cli sandbox: cannot make a folder in " + fs::temp_directory_path().string());
  root_ = name;
  work_ = root_ / "work";
  fs::create_directory(work_);
  const fs::path source = SWARMBT_SOURCE_DIR;
  for (const std::string& path : cliInputPaths()) {
    if (path == "values.txt") {
      put(path, "# axis values\n0\n1\n");
    } else if (fs::is_directory(source / path)) {
      for (const auto& e : fs::recursive_directory_iterator(source / path))
        if (e.is_regular_file())
          put((path / e.path().lexically_relative(source / path)).generic_string(), cutShort(readSource(e.path())));
    } else {
      put(path, cutShort(readSource(source / path)));
    }
  }
}

CliSandbox::~CliSandbox() {
  std::error_code ec;
  fs::remove_all(root_, ec);
}

void CliSandbox::put(const std::string& path, const std::string& text) {
  const fs::path file = work_ / path;
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  files_[path] = text;
  for (fs::path folder = fs::path(path).parent_path(); !folder.empty(); folder = folder.parent_path())
    folders_.insert(folder.generic_string());
  stamps_[path] = stamp(file).value_or(Stamp{});
}

std::optional<CliSandbox::Stamp> CliSandbox::stamp(const fs::path& file) {
  struct stat s {};
  if (::lstat(file.c_str(), &s) != 0 || !S_ISREG(s.st_mode)) return std::nullopt;
  const long long ns = s.st_mtim.tv_sec * 1000000000LL + s.st_mtim.tv_nsec;
  return Stamp{s.st_ino, static_cast<unsigned long long>(s.st_size), ns};
}

std::optional<std::string> CliSandbox::restore() {
  std::optional<std::string> outside;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root_, ec))
    if (e.path() != work_) {
      outside = "wrote " + e.path().string() + ", outside the scratch folder " + work_.string();
      fs::remove_all(e.path(), ec);
    }
  // Whatever is not a copy goes (a folder the runs made, with all it holds); a copy changed or
  // gone is made again.
  std::vector<fs::path> extra;
  std::set<std::string> intact;
  const fs::recursive_directory_iterator end;
  for (auto it = fs::recursive_directory_iterator(work_, ec); it != end; it.increment(ec)) {
    const std::string path = it->path().lexically_relative(work_).generic_string();
    if (folders_.contains(path) && it->is_directory(ec) && !it->is_symlink(ec)) continue;
    const auto copy = stamps_.find(path);
    if (copy == stamps_.end()) {
      extra.push_back(it->path());
      it.disable_recursion_pending();
    } else if (stamp(it->path()) == copy->second) {
      intact.insert(path);
    }
  }
  for (const fs::path& p : extra) fs::remove_all(p, ec);
  for (const auto& [path, text] : files_)
    if (!intact.contains(path)) {
      fs::remove_all(work_ / path, ec);  // a folder or a link in its place
      put(path, text);
    }
  return outside;
}

}  // namespace swarmbt::fuzz
