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

}  // namespace

ModelPtr load_simulation_model(const std::string& path) {
  const std::filesystem::path resolved = resolve_model_path(path);
  tinyxml2::XMLDocument doc;
  // A file TinyXML2 cannot read goes to MuJoCo as it is, for MuJoCo's own error message.
  if (doc.LoadFile(resolved.c_str()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) return load_model(path);
  if (remove_display_geoms(doc.RootElement()) == 0) return load_model(path);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return load_model_from_string(printer.CStr(), path, std::filesystem::absolute(resolved));
}

}  // namespace evodyn
