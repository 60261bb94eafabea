#include "xml/xml_errors.h"

#include "bt/xml_prescan.h"

namespace swarmbt::xml {

std::string describeXmlError(const tinyxml2::XMLDocument& doc) {
  using tinyxml2::XMLError;
  std::string what;
  switch (doc.ErrorID()) {
    case XMLError::XML_ERROR_EMPTY_DOCUMENT: return "empty file: expected an XML document with <root> or <BehaviorTree>";
    case XMLError::XML_ERROR_MISMATCHED_ELEMENT: what = "a closing tag does not match its opening tag"; break;
    case XMLError::XML_ERROR_PARSING_ELEMENT: what = "an element is not closed or is badly formed"; break;
    case XMLError::XML_ERROR_PARSING_ATTRIBUTE: what = "an attribute is badly formed"; break;
    case XMLError::XML_ERROR_PARSING_TEXT: what = "text outside the elements cannot be read"; break;
    case XMLError::XML_ERROR_PARSING_COMMENT: what = "a comment is not closed"; break;
    case XMLError::XML_ERROR_PARSING_DECLARATION: what = "the <?xml ...?> declaration is badly formed"; break;
    case XMLError::XML_ERROR_PARSING_CDATA: what = "a CDATA section is badly formed"; break;
    case XMLError::XML_ERROR_PARSING: what = "the document cannot be parsed"; break;
    case XMLError::XML_ELEMENT_DEPTH_EXCEEDED:
      what = "elements are nested more than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) + " deep";
      break;
    default: what = doc.ErrorName(); break;
  }
  return "malformed XML: " + what;
}

std::string prescanProblem(std::string_view text, int& line) {
  const std::string problem = bt::prescanXml(text, line);
  return problem.empty() ? problem : "malformed XML: " + problem;
}

}  // namespace swarmbt::xml
