#include "xml/groot_names.h"

#include <cctype>
#include <initializer_list>

#include "nodes/arg_types.h"
#include "xml/expand.h"
#include "xml/values.h"
#include "xml/writer.h"

namespace swarmbt::xml {
namespace {

bool allDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

/// "m12" -> "-12", "12" -> "12"; empty when the token is not [m]digits.
std::string signedDigits(std::string_view token) {
  const bool negative = !token.empty() && token[0] == 'm';
  const std::string_view digits = negative ? token.substr(1) : token;
  if (!allDigits(digits)) return {};
  return (negative ? "-" : "") + std::string(digits);
}

std::vector<std::string_view> splitTokens(std::string_view s) {
  std::vector<std::string_view> tokens;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = s.find('_', start);
    tokens.push_back(s.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return tokens;
}

/// The arguments encoded in `rest` ("" or "_tok_tok...") for the behaviour's parameters.
std::optional<std::vector<std::string>> decodeArgs(std::string_view rest, const Behaviour& b) {
  std::vector<std::string> args;
  if (b.params.empty()) {
    if (!rest.empty()) return std::nullopt;
    return args;
  }
  if (rest.size() < 2 || rest[0] != '_') return std::nullopt;
  const std::vector<std::string_view> tokens = splitTokens(rest.substr(1));
  std::size_t t = 0;
  for (nodes::ArgType type : b.params) {
    const nodes::ArgTypeInfo& info = nodes::info(type);
    if (info.entry || t >= tokens.size()) return std::nullopt;
    std::string text = signedDigits(tokens[t++]);
    if (text.empty()) return std::nullopt;
    if (!info.integer) {
      if (t >= tokens.size() || !allDigits(tokens[t])) return std::nullopt;
      text += "." + std::string(tokens[t++]);
    }
    std::string why;
    const auto parsed = parseArgText(text, &why);
    if (!parsed || !std::holds_alternative<double>(*parsed)) return std::nullopt;
    const double value = std::get<double>(*parsed);
    if (nodes::checkLiteral(type, value)) return std::nullopt;
    args.push_back(formatLiteral(type, value));
  }
  if (t != tokens.size()) return std::nullopt;
  return args;
}

}  // namespace

std::string_view toString(BehaviourView view) {
  switch (view) {
    case BehaviourView::Leaf: return "leaf";
    case BehaviourView::Subtree: return "subtree";
    case BehaviourView::Inline: return "inline";
  }
  return "?";
}

std::optional<BehaviourView> behaviourViewFromString(std::string_view text) {
  for (BehaviourView v : {BehaviourView::Leaf, BehaviourView::Subtree, BehaviourView::Inline})
    if (toString(v) == text) return v;
  return std::nullopt;
}

std::string canonicalArgText(std::string_view text, const nodes::ArgType* type) {
  std::string why;
  const auto parsed = parseArgText(text, &why);
  if (!parsed) return std::string(text);
  if (const auto* ref = std::get_if<EntryRef>(&*parsed)) return "{" + ref->name + "}";
  if (const auto* v = std::get_if<PolarLiteral>(&*parsed)) return formatPolar(*v);
  const double number = std::get<double>(*parsed);
  if (type && !nodes::info(*type).entry) return formatLiteral(*type, number);
  return isIntegerText(text) ? formatInteger(number) : formatReal(number);
}

std::string escapeComment(std::string_view text) {
  const bool bad = text.find("--") != std::string_view::npos || (!text.empty() && text.back() == '-') ||
                   text.substr(0, kEscapedComment.size()) == kEscapedComment;
  if (!bad) return std::string(text);
  std::string out(kEscapedComment);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '&')
      out += "&amp;";
    else if (text[i] == '-' && (i + 1 == text.size() || text[i + 1] == '-'))
      out += "&#45;";
    else
      out += text[i];
  }
  return out;
}

std::string unescapeComment(std::string_view text) {
  if (text.substr(0, kEscapedComment.size()) != kEscapedComment) return std::string(text);
  text.remove_prefix(kEscapedComment.size());
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.substr(i, 5) == "&#45;") {
      out += '-';
      i += 4;
    } else if (text.substr(i, 5) == "&amp;") {
      out += '&';
      i += 4;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string behaviourTreeId(const BehaviourCall& call) {
  std::string id = call.behaviour->name;
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    const nodes::ArgType* type = i < call.behaviour->params.size() ? &call.behaviour->params[i] : nullptr;
    std::string text = canonicalArgText(call.args[i], type);
    if (type && !nodes::info(*type).integer && text.find('.') == std::string::npos) text += ".0";
    id += '_';
    for (char c : text) id += c == '-' ? 'm' : c == '.' ? '_' : c;
  }
  return id;
}

std::vector<BehaviourCall> parseBehaviourTreeId(std::string_view id, const BehaviourLibrary& library) {
  // Drop a "__N" disambiguation suffix.
  if (const std::size_t at = id.rfind("__"); at != std::string_view::npos && at > 0 && allDigits(id.substr(at + 2)))
    id = id.substr(0, at);
  std::vector<BehaviourCall> calls;
  for (const Behaviour& b : library.all()) {
    if (id.substr(0, b.name.size()) != b.name) continue;
    if (auto args = decodeArgs(id.substr(b.name.size()), b)) calls.push_back({&b, std::move(*args)});
  }
  return calls;
}

bool showsBehaviour(const tinyxml2::XMLElement& tree, const BehaviourCall& call, const BehaviourLibrary& library) {
  const tinyxml2::XMLElement* body = tree.FirstChildElement();
  if (!body) return false;
  tinyxml2::XMLDocument scratch;
  tinyxml2::XMLElement* shown = scratch.NewElement("shown");
  tinyxml2::XMLElement* expected = scratch.NewElement("expected");
  scratch.InsertEndChild(shown);
  scratch.InsertEndChild(expected);
  appendExpanded(*body, library, *shown);
  tinyxml2::XMLElement* element = scratch.NewElement(call.behaviour->name.c_str());
  for (std::size_t i = 0; i < call.args.size(); ++i)
    element->SetAttribute(("arg" + std::to_string(i)).c_str(), call.args[i].c_str());
  appendExpanded(*element, library, *expected);
  const tinyxml2::XMLElement* a = shown->FirstChildElement();
  const tinyxml2::XMLElement* b = expected->FirstChildElement();
  return a && b && writeCanonicalElement(*a, library) == writeCanonicalElement(*b, library);
}

std::string grootHeaderText(const GrootHeader& header) {
  return " Written by swarmbt groot for Groot " + std::to_string(static_cast<int>(header.version)) +
         " (behaviours: " + std::string(toString(header.behaviours)) +
         "; source BTCPP_format: " + (header.source_format ? *header.source_format : std::string("none")) +
         "). Convert back with: swarmbt compact FILE ";
}

std::optional<GrootHeader> parseGrootHeader(std::string_view comment) {
  // Read by hand, not by std::regex, whose matcher recurses once per character (a long
  // comment overflowed the stack, issue 29).
  std::size_t at = 0;
  while (at < comment.size() && std::string_view(" \t\n\v\f\r").find(comment[at]) != std::string_view::npos) ++at;
  auto take = [&](std::string_view word) {
    if (comment.substr(at, word.size()) != word) return false;
    at += word.size();
    return true;
  };
  auto takeOneOf = [&](std::initializer_list<std::string_view> words) -> std::optional<std::string> {
    for (std::string_view w : words)
      if (take(w)) return std::string(w);
    return std::nullopt;
  };
  if (!take("Written by swarmbt groot for Groot ")) return std::nullopt;
  const auto version = takeOneOf({"1", "2"});
  if (!version || !take(" (behaviours: ")) return std::nullopt;
  const auto behaviours = takeOneOf({"leaf", "subtree", "inline"});
  if (!behaviours || !take("; source BTCPP_format: ")) return std::nullopt;
  const auto format = takeOneOf({"none", "3", "4"});
  if (!format || !take(").")) return std::nullopt;
  if (comment.substr(at).find_first_of("\n\r") != std::string_view::npos) return std::nullopt;  // one line, as before
  GrootHeader header;
  header.version = *version == "2" ? GrootVersion::Groot2 : GrootVersion::Groot1;
  header.behaviours = *behaviourViewFromString(*behaviours);
  if (*format != "none") header.source_format = *format;
  return header;
}

}  // namespace swarmbt::xml
