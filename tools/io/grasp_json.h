#pragma once
// Grasp JSON files (DESIGN.md): {"contacts":[{"position":[x,y,z],"normal":[nx,ny,nz]}...],
// "friction":0.5, "edges":8, "model":"hard"|"frictionless"|"soft", "torque_scale":1.0,
// "wrench_set":"union"|"minkowski", "torsion":0.1, "scale":"as in the file"}; "scale" names a mesh
// grasp's units and is informational. Unknown keys are refused, so a misspelt
// field never silently falls back to its default.

#include <string>
#include <string_view>

#include "pqh/wrench.h"

namespace pqh::io {

struct GraspFile {
  Outcome outcome;
  Grasp grasp;
};

/// Parses a grasp JSON document; never throws. Fields other than "contacts" take the Grasp
/// defaults when absent. @return invalid_input naming the field for any malformed document.
GraspFile parse_grasp_json(std::string_view text);

/// Writes a grasp as JSON that parse_grasp_json() reads back exactly.
std::string write_grasp_json(const Grasp& grasp);

/// True when the text looks like JSON (first non-blank byte is '{'), so a file can be routed to
/// the grasp parser or the qhull parser.
bool looks_like_json(std::string_view text);

}  // namespace pqh::io
