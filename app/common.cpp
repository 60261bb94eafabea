#include "app/common.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>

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

std::optional<std::vector<std::uint64_t>> consecutiveSeeds(std::uint64_t first, int runs, const std::string& command) {
  const auto more = static_cast<std::uint64_t>(std::max(runs, 1) - 1);
  if (more > std::numeric_limits<std::uint64_t>::max() - first) {
    std::cerr << "swarmbt " << command << ": --runs " << runs << " from seed " << first
              << " goes past the largest seed, 18446744073709551615\n";
    return std::nullopt;
  }
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < runs; ++k) seeds.push_back(first + static_cast<std::uint64_t>(k));
  return seeds;
}

std::vector<std::string> withLibraries(const std::string& file, const std::vector<std::string>& libraries) {
  std::vector<std::string> inputs{file};
  inputs.insert(inputs.end(), libraries.begin(), libraries.end());
  return inputs;
}

bool outputIsAnInput(const std::string& output, const std::vector<std::string>& inputs, const std::string& command) {
  if (output.empty() || output == "-") return false;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (input.empty() || !std::filesystem::equivalent(output, input, ec) || ec) continue;
    std::cerr << "swarmbt " << command << ": the output " << output << " is the input " << input
              << "; write to another file (nothing was written)\n";
    return true;
  }
  return false;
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
