#include "mjcf_edit.hpp"

#include <sstream>

#include "evodyn/base/error.hpp"
#include "evodyn/base/number_format.hpp"

namespace evodyn::mjcf_edit {

using tinyxml2::XMLElement;

std::string describe(const XMLElement* element) {
  const char* name = element->Attribute("name");
  return std::string("<") + element->Name() + (name ? std::string(" name=\"") + name + "\"" : "") + ">";
}

XMLElement* find_named(XMLElement* root, const char* tag, const std::string& name) {
  for (auto* child = root->FirstChildElement(); child; child = child->NextSiblingElement()) {
    if (std::string(child->Name()) == tag && child->Attribute("name", name.c_str())) return child;
    if (auto* found = find_named(child, tag, name)) return found;
  }
  return nullptr;
}

std::vector<double> numbers_of(const XMLElement* element, const char* attribute, std::size_t count,
                               const std::string& source) {
  const char* text = element->Attribute(attribute);
  std::vector<double> values;
  if (text) {
    std::istringstream in(text);
    for (double v; in >> v;) values.push_back(v);
    if (!in.eof()) values.clear();
  }
  if (values.size() != count)
    throw Error(source + ": " + describe(element) + " needs " + attribute + " with " + std::to_string(count) + " numbers");
  return values;
}

void set_numbers(XMLElement* element, const char* attribute, const std::vector<double>& values) {
  std::string text;
  for (const double v : values) {
    if (!text.empty()) text += ' ';
    text += format_shortest(v);
  }
  element->SetAttribute(attribute, text.c_str());
}

}  // namespace evodyn::mjcf_edit
