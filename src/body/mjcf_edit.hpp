#pragma once
// What the body generators (the insect's, the chemotaxis agent's) do to MJCF elements through
// TinyXML2: find an element by tag and name, read and write an attribute of numbers. Private to
// the body layer, whose public headers never show TinyXML2.
#include <tinyxml2.h>

#include <string>
#include <vector>

namespace evodyn::mjcf_edit {

// `<site name="sensor_left">`: an element as errors show it.
std::string describe(const tinyxml2::XMLElement* element);
// The first element below `root` (depth first) with this tag and name, or null.
tinyxml2::XMLElement* find_named(tinyxml2::XMLElement* root, const char* tag, const std::string& name);
// The attribute's `count` numbers; Error naming `source` and the element when it has not exactly that many.
std::vector<double> numbers_of(const tinyxml2::XMLElement* element, const char* attribute, std::size_t count,
                               const std::string& source);
// Writes the numbers in the shortest form that reads back to the same doubles.
void set_numbers(tinyxml2::XMLElement* element, const char* attribute, const std::vector<double>& values);

}  // namespace evodyn::mjcf_edit
