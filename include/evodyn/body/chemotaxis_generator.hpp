#pragma once
// The chemotaxis agent of a template MJCF (mjcf/chemotaxis.xml) with its sensors or motors
// moved: the sites the task reads the chemical at (sensor_left, sensor_right) and the sites its
// two motors push at (motor_left, motor_right). Nothing else of the world changes.
#include <optional>
#include <string>

namespace evodyn {

// Unset fields keep the template's value.
struct ChemotaxisVariation {
  // Radians either side of the midline (the heading, +x) of the sensor sites: they move onto the
  // rim of the body (radius r of the geom "body") at (r cos a, +-r sin a), left at +y, keeping
  // their height.
  std::optional<double> sensor_angle;
  // The motor sites' lateral distance from the midline (+-offset in y, left at +y; x and height
  // kept): the lever arm by which one motor alone turns the body.
  std::optional<double> motor_offset;
};

// Checks the variation's values (bounds: body/chemotaxis_features.hpp); Error names the feature.
void check_variation(const ChemotaxisVariation& variation);

// The varied MJCF text. `source` names the template in errors (malformed XML, a site the
// variation moves that it lacks, no geom "body" to put the sensors on the rim of).
std::string generate_chemotaxis_body(const std::string& template_xml, const std::string& source,
                                     const ChemotaxisVariation& variation);

}  // namespace evodyn
