#include "app/common.h"

#include <cerrno>
#include <cstdio>
#include <iostream>

#include "bt/file_io.h"
#include "viz/png_export.h"

namespace swarmbt::app {

void printDiagnostics(const bt::Diagnostics& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << d.format() << "\n";
}

std::optional<xml::BehaviourLibrary> loadLibrary(const std::vector<std::string>& extraFiles) {
  xml::BehaviourLibrary library = xml::BehaviourLibrary::shipped();
  bt::Diagnostics problems;
  for (const auto& f : extraFiles) library.loadFile(f, problems);
  if (!problems.empty()) {
    printDiagnostics(problems);
    return std::nullopt;
  }
  return library;
}

std::optional<xml::TreeDocument> loadTree(const std::string& path, const xml::BehaviourLibrary& library) {
  bt::Diagnostics problems;
  auto doc = xml::readTreeFile(path, library, problems);
  printDiagnostics(problems);
  return doc;
}

namespace {
int outputErrno = 0;  // the first failure's reason (written by the main thread only)
}  // namespace

bool flushStandardOutput() {
  errno = 0;
  if (std::cout.flush() && !std::ferror(stdout)) return true;
  if (outputErrno == 0) outputErrno = errno;
  return false;
}

int standardOutputError() { return outputErrno; }

bool writeOutput(const std::string& path, const std::string& text, const std::string& command) {
  if (path == "-" || path.empty()) {
    std::cout << text;
    return flushStandardOutput();
  }
  std::string why;
  if (!bt::writeFileAtomic(path, text, &why)) {
    std::cerr << "swarmbt " << command << ": cannot write " << path << ": " << why << "\n";
    return false;
  }
  return true;
}

bool writePngBeside(const std::string& svgPath) {
  const bool svgSuffix = svgPath.size() > 4 && svgPath.compare(svgPath.size() - 4, 4, ".svg") == 0;
  const std::string png = (svgSuffix ? svgPath.substr(0, svgPath.size() - 4) : svgPath) + ".png";
  std::string error;
  if (!viz::svgToPng(svgPath, png, 1.0, &error)) {
    std::cerr << png << ": " << error << "\n";
    return false;
  }
  std::cerr << "wrote " << png << "\n";
  return true;
}

void addLibraryOption(CLI::App& app, std::vector<std::string>& files) {
  app.add_option("--library", files, "Extra behaviour library file(s), loaded after the shipped one")
      ->check(CLI::ExistingFile)
      ->expected(1)
           ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace swarmbt::app
