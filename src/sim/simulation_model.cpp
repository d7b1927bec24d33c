#include <tinyxml2.h>

#include <string>

#include "evodyn/sim/mujoco_model.hpp"

namespace evodyn {
namespace {

// Removes every <geom group="2"> under `element`; returns how many went.
int remove_display_geoms(tinyxml2::XMLElement* element) {
  int removed = 0;
  for (tinyxml2::XMLElement* child = element->FirstChildElement(); child;) {
    tinyxml2::XMLElement* next = child->NextSiblingElement();
    if (std::string(child->Name()) == "geom" && child->IntAttribute("group", -1) == kDisplayGeomGroup) {
      element->DeleteChild(child);
      ++removed;
    } else {
      removed += remove_display_geoms(child);
    }
    child = next;
  }
  return removed;
}

// The document's text without its display-only geoms, or empty when it has none (or TinyXML2
// could not read it: MuJoCo then sees the original, for its own error message).
std::string without_display_geoms(tinyxml2::XMLDocument& doc, tinyxml2::XMLError read) {
  if (read != tinyxml2::XML_SUCCESS || !doc.RootElement() || remove_display_geoms(doc.RootElement()) == 0) return {};
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace

ModelPtr load_simulation_model(const std::string& path) {
  const std::filesystem::path resolved = resolve_model_path(path);
  tinyxml2::XMLDocument doc;
  const std::string stripped = without_display_geoms(doc, doc.LoadFile(resolved.c_str()));
  if (stripped.empty()) return load_model(path);
  return load_model_from_string(stripped, path, std::filesystem::absolute(resolved));
}

ModelPtr load_simulation_model_from_string(const std::string& xml, const std::string& name,
                                           const std::filesystem::path& as_file) {
  tinyxml2::XMLDocument doc;
  const std::string stripped = without_display_geoms(doc, doc.Parse(xml.c_str(), xml.size()));
  return load_model_from_string(stripped.empty() ? xml : stripped, name, as_file);
}

}  // namespace evodyn
